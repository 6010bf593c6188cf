//! Prints PlaneBHoverController's modelDescription.xml (`xml`) or documentation page
//! (`html`), generated from the same declaration the FMU's binary uses.
use fmi_export::FmuModel;

fn main() {
    model_description::describe_main(
        <fmu_plane_b::PlaneBFmu as FmuModel>::description(),
        include_str!("../../../documentation/body.html"),
    );
}

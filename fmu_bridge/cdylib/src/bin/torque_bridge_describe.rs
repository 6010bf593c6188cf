//! Prints TorqueToPositionBridge's modelDescription.xml (`xml`) or documentation page
//! (`html`), generated from the declaration the FMU's binary uses; packaging runs it.
use fmi_export::FmuModel;

fn main() {
    model_description::describe_main(
        <fmu_bridge::BridgeFmu as FmuModel>::description(),
        include_str!("../../../documentation/body.html"),
    );
}

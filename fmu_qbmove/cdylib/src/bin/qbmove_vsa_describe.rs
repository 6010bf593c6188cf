//! Prints QbmoveVSA's modelDescription.xml (`xml`) or documentation page (`html`), generated
//! from the same declaration the FMU's binary uses; the packaging step runs it.
use fmi_export::FmuModel;

fn main() {
    model_description::describe_main(
        <fmu_qbmove::QbmoveFmu as FmuModel>::description(),
        include_str!("../../../documentation/body.html"),
    );
}

//! AerialArmPlantPassThrough through its shared library, loaded as the floor benchmark loads
//! it: it exports the FMI functions only, and a step writes every Real output from the Real
//! inputs (output k gets input k mod n) and nothing else changes.

use fmi_host::conformance::{
    assert_copies_inputs_to_outputs, assert_exports_exactly_the_fmi_functions,
};
use model_description::Causality::{Input, Output, Parameter};
use passthrough_kit::real_vrs;

#[test]
fn exports_fmi_only_and_copies_inputs_to_outputs() {
    let library = "passthrough_plant_fmu";
    let d = passthrough_plant_fmu::description();
    assert_exports_exactly_the_fmi_functions(library);
    assert_copies_inputs_to_outputs(
        library,
        &d.guid(),
        [Input, Output, Parameter].map(|c| real_vrs(d, c)),
    );
}

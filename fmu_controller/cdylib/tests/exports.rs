//! The shared library a host loads exports the FMI 2.0 functions and nothing else, and its
//! GUID is the one in the generated modelDescription.xml (`fmi_host::conformance`).

use fmi_export::FmuModel;
use fmi_host::conformance::{
    assert_accepts_the_guid_of_its_description_only, assert_exports_exactly_the_fmi_functions,
};
use fmu_controller::ControllerFmu;

#[test]
fn the_library_exports_exactly_the_fmi_functions() {
    assert_exports_exactly_the_fmi_functions("fmu_controller_cdylib");
}

#[test]
fn the_library_accepts_the_guid_of_its_model_description_and_no_other() {
    let d = ControllerFmu::description();
    assert_accepts_the_guid_of_its_description_only(
        "fmu_controller_cdylib",
        &d.to_xml(),
        &d.guid(),
    );
}

//! The shared library a host loads exports the FMI 2.0 functions and nothing else, and its
//! GUID is the one in the generated modelDescription.xml.

use fmi_export::FmuModel;
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use fmu_plant3d::Plant3Fmu;
use std::collections::BTreeSet;

#[test]
fn the_library_exports_exactly_the_fmi_functions() {
    let path = cdylib_path("fmu_plant3d_cdylib").expect("cargo builds the cdylib before the tests");
    let exported = exported_symbols(&path).unwrap();
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported, expected, "{}", path.display());
}

#[test]
fn the_library_accepts_the_guid_of_its_model_description_and_no_other() {
    let fmu = Fmu::load(cdylib_path("fmu_plant3d_cdylib").unwrap()).unwrap();
    let xml = Plant3Fmu::description().to_xml();
    let guid = Plant3Fmu::description().guid();
    assert!(xml.contains(&format!("guid=\"{guid}\"")));
    let mut instance = fmu.instantiate("plant3d", &guid).unwrap();
    assert_eq!(instance.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(instance.do_step(0.0, 1e-3), Status::Ok);
    let refused = fmu.instantiate("plant3d", "{00000000-0000-0000-0000-000000000000}");
    assert!(refused.is_err());
}

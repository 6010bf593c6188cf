//! The shared library exports the FMI 2.0 functions and nothing else, and runs a step.

use fmi_export::FmuModel;
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use fmu_qbmove::QbmoveFmu;
use std::collections::BTreeSet;

#[test]
fn the_library_exports_exactly_the_fmi_functions_and_steps() {
    let path = cdylib_path("fmu_qbmove_cdylib").expect("cargo builds the cdylib before the tests");
    let exported = exported_symbols(&path).unwrap();
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported, expected, "{}", path.display());
    let fmu = Fmu::load(path).unwrap();
    let guid = QbmoveFmu::description().guid();
    let mut instance = fmu.instantiate("qbmove", &guid).unwrap();
    assert_eq!(instance.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(instance.do_step(0.0, 1e-3), Status::Ok);
}

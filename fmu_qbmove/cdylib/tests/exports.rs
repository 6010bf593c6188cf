//! What every FMU's shared library must satisfy (`fmu_test_kit`): the FMI 2.0 functions
//! and nothing else exported, and the GUID of the generated modelDescription.xml accepted.

use fmu_qbmove::QbmoveFmu;

const LIBRARY: &str = "fmu_qbmove_cdylib";

#[test]
fn the_library_exports_exactly_the_fmi_functions() {
    fmu_test_kit::exports::only_the_fmi_functions(LIBRARY);
}

#[test]
fn the_library_runs_its_declaration() {
    fmu_test_kit::conformance::runs_its_declaration::<QbmoveFmu>(LIBRARY);
}

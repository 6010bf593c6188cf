//! What every FMU must satisfy (`fmu_test_kit`), and the model's one behaviour.

use example_fmu::{DESCRIPTION, Decay, K, X, X0};
use fmi_host::{Fmu, Status, cdylib_path};

const LIBRARY: &str = "example_fmu_cdylib";

#[test]
fn the_library_exports_exactly_the_fmi_functions() {
    fmu_test_kit::exports::only_the_fmi_functions(LIBRARY);
}

#[test]
fn the_library_runs_its_declaration() {
    fmu_test_kit::conformance::runs_its_declaration::<Decay>(LIBRARY);
}

#[test]
fn x_decays_exactly() {
    let fmu = Fmu::load(cdylib_path(LIBRARY).unwrap()).unwrap();
    let mut i = fmu.instantiate("decay", &DESCRIPTION.guid()).unwrap();
    assert_eq!(i.set_real(&[K.0, X0.0], &[2.0, 3.0]), Status::Ok);
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(i.reals(&[X.0])[0], 3.0 * (-2.0f64 * 0.5).exp());
}

//! What every FMU must satisfy (`fmi_host::conformance`), and the model's one behaviour.

use example_fmu::{DESCRIPTION, vr};
use fmi_host::conformance::{
    assert_accepts_the_guid_of_its_description_only, assert_exports_exactly_the_fmi_functions,
};
use fmi_host::{Fmu, Status, cdylib_path};

const LIBRARY: &str = "example_fmu_cdylib";

#[test]
fn the_library_exports_exactly_the_fmi_functions() {
    assert_exports_exactly_the_fmi_functions(LIBRARY);
}

#[test]
fn the_library_accepts_the_guid_of_its_model_description_and_no_other() {
    let xml = DESCRIPTION.to_xml();
    assert_accepts_the_guid_of_its_description_only(LIBRARY, &xml, &DESCRIPTION.guid());
}

#[test]
fn x_decays_exactly() {
    let fmu = Fmu::load(cdylib_path(LIBRARY).unwrap()).unwrap();
    let mut i = fmu.instantiate("decay", &DESCRIPTION.guid()).unwrap();
    assert_eq!(i.set_real(&[vr::K, vr::X0], &[2.0, 3.0]), Status::Ok);
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(i.reals(&[vr::X])[0], 3.0 * (-2.0f64 * 0.5).exp());
}

//! The bridge through `FmuModel` (no FFI), its declaration and its library.

use fmi_export::{FmuModel, Log, Severity, Values};
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use fmu_bridge::BridgeFmu;
use std::collections::BTreeSet;

struct Silent;

impl Log for Silent {
    fn log(&mut self, _: Severity, _: &str) {}
}

fn vr(name: &str) -> usize {
    BridgeFmu::description().by_name(name).unwrap().vr as usize
}

#[test]
fn declaration_is_valid_and_the_library_exports_fmi_only() {
    if let Err(errors) = BridgeFmu::description().validate() {
        panic!("{errors:#?}");
    }
    let path = cdylib_path("fmu_bridge_cdylib").expect("cargo builds the cdylib before the tests");
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported_symbols(&path).unwrap(), expected);
    let fmu = Fmu::load(path).unwrap();
    let mut instance = fmu
        .instantiate("bridge", &BridgeFmu::description().guid())
        .unwrap();
    assert_eq!(instance.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(instance.do_step(0.0, 1e-3), Status::Ok);
}

#[test]
fn bad_parameters_are_refused_by_name_and_commands_follow_the_inputs() {
    for name in ["ke", "Jm", "stiffness_setting", "omega_servo"] {
        let mut values = Values::from_start_values(BridgeFmu::description());
        values.reals[vr(name)] = 0.0;
        let err = BridgeFmu::new()
            .initialize(&mut values, 0.0, &mut Silent)
            .unwrap_err();
        assert!(err.0.starts_with(name), "{name}: {err}");
    }
    let mut values = Values::from_start_values(BridgeFmu::description());
    let mut fmu = BridgeFmu::new();
    fmu.initialize(&mut values, 0.0, &mut Silent).unwrap();
    // The rotor at 0 and the PVTOL turned by 0.1: the equilibrium is −0.1 relative.
    values.reals[vr("theta1")] = 0.1;
    fmu.update_outputs(&mut values).unwrap();
    assert!((values.reals[vr("equilibrium")] + 0.1).abs() < 1e-15);
    assert_eq!(values.reals[vr("stiffness_ref")], 8.0);
}

//! The bridge through `FmuModel` (no FFI) and its declaration.

use fmi_export::FmuModel;
use fmu_bridge::BridgeFmu;
use fmu_bridge::variables::*;
use fmu_test_kit::{Recorder, start_values};

#[test]
fn declaration_is_valid_fmi() {
    fmu_test_kit::declaration::is_valid_fmi::<BridgeFmu>("TorqueToPositionBridge");
}

#[test]
fn bad_parameters_are_refused_by_name_and_commands_follow_the_inputs() {
    for (name, parameter) in [
        ("ke", KE),
        ("Jm", JM),
        ("stiffness_setting", STIFFNESS_SETTING),
        ("omega_servo", OMEGA_SERVO),
    ] {
        let mut values = start_values::<BridgeFmu>();
        values[parameter] = 0.0;
        let err = BridgeFmu::new()
            .initialize(&mut values, 0.0, &mut Recorder::default())
            .unwrap_err();
        assert!(err.0.starts_with(name), "{name}: {err}");
    }
    let mut values = start_values::<BridgeFmu>();
    let mut fmu = BridgeFmu::new();
    fmu.initialize(&mut values, 0.0, &mut Recorder::default())
        .unwrap();
    // The rotor at 0 and the PVTOL turned by 0.1: the equilibrium is −0.1 relative.
    values[THETA1] = 0.1;
    fmu.update_outputs(&mut values).unwrap();
    assert!((values[EQUILIBRIUM] + 0.1).abs() < 1e-15);
    assert_eq!(values[STIFFNESS_REF], 8.0);
}

//! The variable table is the interface.md contract and a valid FMI 2.0 declaration.

use fmi_export::FmuModel;
use fmu_plant::PlantFmu;
use fmu_plant::variables::*;
use fmu_test_kit::controller_contract::{REAL_PARAMETERS, STATE_INPUTS};
use model_description::{Causality, VarType};

fn check(name: &str, ty: VarType, causality: Causality, unit: Option<&str>) {
    let v = PlantFmu::description()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name} missing"));
    assert_eq!((v.ty, v.causality), (ty, causality), "{name}");
    assert_eq!(v.unit, unit, "{name}");
}

#[test]
fn declaration_is_valid_fmi() {
    fmu_test_kit::declaration::is_valid_fmi::<PlantFmu>("AerialArmPlant");
    assert_eq!(PlantFmu::description().info.default_step_size, 1e-3);
}

#[test]
fn every_interface_name_is_declared_with_its_unit() {
    use Causality::{Input, Output, Parameter};
    use VarType::{Boolean, Integer, Real};
    for (name, unit) in [("u_t", "N"), ("u_r", "N.m"), ("tau", "N.m")] {
        check(name, Real, Input, Some(unit));
        check(&format!("{name}_applied"), Real, Output, Some(unit));
    }
    // The state the controllers' inputs are wired from, with the contract's units.
    for (name, unit) in STATE_INPUTS {
        check(name, Real, Output, Some(unit));
        check(&format!("{name}_meas"), Real, Output, Some(unit));
        check(&format!("{name}_0"), Real, Parameter, Some(unit));
    }
    for (name, unit) in [
        ("xe", "m"),
        ("ze", "m"),
        ("xe_dot", "m/s"),
        ("ze_dot", "m/s"),
    ] {
        check(name, Real, Output, Some(unit));
    }
    check("grasped", Boolean, Output, None);
    // The model (`g` … `ke`) as the controller contract has it, then the plant's own.
    let (model, _) = REAL_PARAMETERS.split_at(14);
    for &(name, unit) in model {
        check(name, Real, Parameter, Some(unit));
    }
    let parameters = [
        ("u_t_min", "N"),
        ("u_t_max", "N"),
        ("u_r_max", "N.m"),
        ("tau_max", "N.m"),
        ("t_g", "s"),
        ("m_o", "kg"),
        ("T_i", "s"),
        ("rate_pos", "Hz"),
        ("rate_att", "Hz"),
        ("noise_pos", "m"),
        ("noise_vel", "m/s"),
        ("noise_theta1", "rad"),
        ("noise_theta1_dot", "rad/s"),
        ("noise_joint", "rad"),
        ("noise_joint_dot", "rad/s"),
        ("integration_step", "s"),
    ];
    for (name, unit) in parameters {
        check(name, Real, Parameter, Some(unit));
    }
    for name in [
        "elastic_joint",
        "limits_enabled",
        "grasp_enabled",
        "noise_enabled",
        "sampling_enabled",
    ] {
        check(name, Boolean, Parameter, None);
    }
    check("noise_seed", Integer, Parameter, None);
}

#[test]
fn applied_inputs_depend_directly_on_their_input_and_nothing_else_does() {
    for v in PlantFmu::description().variables {
        let expected: &[&str] = match v.name {
            "u_t_applied" => &["u_t"],
            "u_r_applied" => &["u_r"],
            "tau_applied" => &["tau"],
            _ => &[],
        };
        assert_eq!(v.depends_on, expected, "{}", v.name);
    }
}

#[test]
fn defaults_are_table_one_and_two() {
    let values = fmu_test_kit::start_values::<PlantFmu>();
    assert!((values[JM] - 0.4100625).abs() < 1e-12);
    assert!((values[J2] - 0.004).abs() < 1e-15);
    assert_eq!(
        (values[U_T_MAX], values[U_R_MAX], values[TAU_MAX]),
        (128.0, 3.0, 5.0)
    );
    assert_eq!(values[PLANAR.grasp], [2.67, 0.5, 0.01]);
    assert_eq!(values[PLANAR.rates], [30.0, 500.0]);
    assert_eq!((values[NOISE_POS], values[NOISE_JOINT_DOT]), (0.01, 0.002));
    assert!(values[LIMITS_ENABLED]);
    assert!(!values[ELASTIC_JOINT]);
}

//! The variable table is the controller contract of interface.md, with the same names,
//! types and units as AerialArmController's, and the adaptor's blocks.

use aerial_arm::hover::lqr::{DEFAULT_WEIGHTS, INPUT_WEIGHT_NAMES, STATE_WEIGHT_NAMES};
use aerial_arm::params::Params;
use fmi_export::FmuModel;
use fmu_hover_controller::HoverFmu;
use fmu_hover_controller::variables::STATE;
use model_description::{Causality, Start, VarType, Variable};

fn var(name: &str) -> &'static Variable {
    HoverFmu::description()
        .by_name(name)
        .unwrap_or_else(|| panic!("{name} missing"))
}

#[test]
fn declaration_is_valid_fmi() {
    let md = HoverFmu::description();
    if let Err(errors) = md.validate() {
        panic!("{errors:#?}");
    }
    assert_eq!(md.info.model_identifier, "AerialArmHoverController");
    assert_eq!(md.info.default_step_size, 1e-3);
}

#[test]
fn the_controller_contract_is_declared() {
    let units = [
        "m", "m", "rad", "rad", "rad", "m/s", "m/s", "rad/s", "rad/s", "rad/s",
    ];
    for (name, unit) in STATE.iter().zip(units) {
        let v = var(name);
        assert_eq!(
            (v.ty, v.causality, v.unit),
            (VarType::Real, Causality::Input, Some(unit))
        );
    }
    for (name, unit) in [("u_t", "N"), ("u_r", "N.m"), ("tau", "N.m")] {
        let v = var(name);
        assert_eq!(
            (v.ty, v.causality, v.unit),
            (VarType::Real, Causality::Output, Some(unit))
        );
        assert_eq!(v.depends_on, &STATE, "{name} feeds the state through");
    }
    for (name, unit) in [
        ("x1_d", "m"),
        ("z1_d", "m"),
        ("theta12_d", "rad"),
        ("x1_ref", "m"),
    ] {
        assert_eq!(var(name).unit, Some(unit));
    }
    for name in ["x1_d", "z1_d", "theta12_d"] {
        assert!(var(name).depends_on.is_empty());
    }
    let model = [
        ("g", "m/s2"),
        ("m1", "kg"),
        ("mm", "kg"),
        ("m2", "kg"),
        ("J1", "kg.m2"),
        ("J2", "kg.m2"),
        ("Jm", "kg.m2"),
        ("d2x", "m"),
        ("d2z", "m"),
        ("dex", "m"),
        ("dez", "m"),
        ("dGx", "m"),
        ("dGz", "m"),
        ("ke", "N.m/rad"),
    ];
    for (name, unit) in model {
        let v = var(name);
        assert_eq!(
            (v.ty, v.causality, v.unit),
            (VarType::Real, Causality::Parameter, Some(unit))
        );
    }
    for (name, ty) in [
        ("elastic_joint", VarType::Boolean),
        ("known_object_mass", VarType::Boolean),
        ("trajectory", VarType::Integer),
        ("t_g", VarType::Real),
        ("m_o", VarType::Real),
        ("osc_period", VarType::Real),
        ("osc_amplitude", VarType::Real),
    ] {
        assert_eq!(
            (var(name).ty, var(name).causality),
            (ty, Causality::Parameter),
            "{name}"
        );
    }
    for (i, name) in STATE_WEIGHT_NAMES.iter().enumerate() {
        assert_eq!(var(name).start, Start::Real(DEFAULT_WEIGHTS.state[i]));
    }
    for (i, name) in INPUT_WEIGHT_NAMES.iter().enumerate() {
        assert_eq!(var(name).start, Start::Real(DEFAULT_WEIGHTS.input[i]));
    }
}

#[test]
fn defaults_are_table_one_and_the_exact_controllers_trajectory_defaults() {
    let p = Params::nominal(false);
    for (name, value) in [
        ("m1", p.m1),
        ("J2", p.j2),
        ("Jm", p.jm),
        ("d2z", p.d2z),
        ("g", p.g),
    ] {
        assert_eq!(var(name).start, Start::Real(value), "{name}");
    }
}

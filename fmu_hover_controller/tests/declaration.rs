//! The variable table is the controller contract of interface.md, with the same names,
//! types and units as AerialArmController's, and the adaptor's blocks.

use aerial_arm::hover::lqr::{DEFAULT_WEIGHTS, INPUT_WEIGHT_NAMES, STATE_WEIGHT_NAMES};
use aerial_arm::params::Params;
use fmi_export::FmuModel;
use fmu_hover_controller::HoverFmu;
use fmu_hover_controller::variables::STATE;
use model_description::{Start, Variable};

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
    fmu_test_kit::controller_contract::is_declared(HoverFmu::description());
    for name in ["u_t", "u_r", "tau"] {
        assert_eq!(
            var(name).depends_on,
            &STATE,
            "{name} feeds the state through"
        );
    }
    for name in ["x1_d", "z1_d", "theta12_d"] {
        assert!(var(name).depends_on.is_empty());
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

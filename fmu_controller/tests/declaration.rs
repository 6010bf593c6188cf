//! The variable table is the interface.md contract and a valid FMI 2.0 declaration.

use aerial_arm::control::{MEASUREMENT_NAMES, REFERENCE_NAMES};
use fmi_export::{FmuModel, Values};
use fmu_controller::ControllerFmu;
use fmu_controller::variables::*;
use fmu_test_kit::controller_contract;
use model_description::{Causality, Real, Reals, VarType};

#[test]
fn declaration_is_valid_fmi() {
    fmu_test_kit::declaration::is_valid_fmi::<ControllerFmu>("AerialArmController");
    assert_eq!(
        ControllerFmu::description().info.model_name,
        "AerialArmController"
    );
}

#[test]
fn every_interface_name_is_declared_with_its_unit() {
    let md = ControllerFmu::description();
    controller_contract::is_declared(md);
    // Optional in the contract, declared by this controller.
    for (name, _) in controller_contract::REFERENCE_INPUTS {
        assert!(md.by_name(name).is_some(), "{name}");
    }
    let zoh = md.variable(VarType::Boolean, ZOH_COMPENSATION.0).unwrap();
    assert_eq!(
        (zoh.name, zoh.causality, zoh.unit),
        ("zoh_compensation", Causality::Parameter, None)
    );
}

/// Model parameters have the plant's Table I defaults.
#[test]
fn model_defaults_are_table_one() {
    let p = aerial_arm::params::Params::nominal(false);
    let values: Values = fmu_test_kit::start_values::<ControllerFmu>();
    for (handle, x) in [
        (G, p.g),
        (M1, p.m1),
        (MM, p.mm),
        (M2, p.m2),
        (J1, p.j1),
        (J2, p.j2),
        (JM, p.jm),
        (D2X, p.d2x),
        (D2Z, p.d2z),
        (DEX, p.dex),
        (DEZ, p.dez),
        (DGX, p.dgx),
        (DGZ, p.dgz),
        (KE, p.ke),
        (OSC_PERIOD, 0.255),
        (T_G, 2.67),
        (M_O, 0.5),
    ] {
        assert_eq!(values[handle], x, "{handle:?}");
    }
}

#[test]
fn only_the_direct_control_outputs_depend_on_the_inputs() {
    let all: Vec<&str> = MEASUREMENT_NAMES
        .iter()
        .chain(&REFERENCE_NAMES)
        .copied()
        .collect();
    for v in ControllerFmu::description().variables {
        match v.name {
            "u_r" | "tau" => assert_eq!(v.depends_on, all.as_slice(), "{}", v.name),
            _ => assert!(v.depends_on.is_empty(), "{}", v.name),
        }
    }
}

/// Value references are dense per type, and the ones hosts saved are kept: the Reals
/// appended after the first release keep theirs, behind every earlier one.
#[test]
fn value_references_are_the_released_ones() {
    let md = ControllerFmu::description();
    for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
        let mut vrs: Vec<u32> = md
            .variables
            .iter()
            .filter(|v| v.ty == ty)
            .map(|v| v.vr)
            .collect();
        vrs.sort_unstable();
        assert_eq!(vrs, (0..vrs.len() as u32).collect::<Vec<_>>(), "{ty:?}");
    }
    assert_eq!(md.count(VarType::Real), 53);
    assert_eq!((GRASP_Z_AFTER, OSC_PEAK_TIME), (Real(51), Real(52)));
    assert_eq!(
        (U_T_FLOOR, TRAJECTORY.0, ZOH_COMPENSATION.0),
        (Real(50), 0, 3)
    );
}

/// The blocks not checked against a list of names at compile time.
#[test]
fn the_unnamed_blocks_are_in_the_order_the_adaptor_reads_them() {
    let md = ControllerFmu::description();
    let names = |block: Reals<3>| -> [&str; 3] {
        std::array::from_fn(|i| md.variable(VarType::Real, block.at(i).0).unwrap().name)
    };
    assert_eq!(names(COMMANDS), ["u_t", "u_r", "tau"]);
    assert_eq!(names(DESIRED), ["x1_d", "z1_d", "theta12_d"]);
    assert_eq!(names(DESIRED_START), ["x1_d0", "z1_d0", "theta12_d0"]);
}

//! The variable table: a valid FMI 2.0 declaration whose shared names are AerialArmPlant's.

use fmi_export::{FmuModel, Values};
use fmu_plant::PlantFmu;
use fmu_plant3d::Plant3Fmu;
use fmu_plant3d::variables::vr;
use model_description::VarType;

#[test]
fn declaration_is_valid_fmi() {
    let md = Plant3Fmu::description();
    if let Err(errors) = md.validate() {
        panic!("{errors:#?}");
    }
    assert_eq!(md.info.model_identifier, "AerialArm3DPlant");
}

/// Planar variables the 3D plant need not declare: none since it has the external-joint
/// coupling (QbmoveVSA) too.
const EXTERNAL_JOINT: [&str; 0] = [];

/// Every variable of the planar plant (but the external-joint coupling) exists here with the same type, causality,
/// variability, unit and start value: a controller or a scenario written for the planar
/// plant sets and reads the 3D plant by the same names and gets the same meaning.
#[test]
fn every_planar_plant_variable_is_declared_alike() {
    let planar = PlantFmu::description();
    let full = Plant3Fmu::description();
    let (pv, fv) = (
        Values::from_start_values(planar),
        Values::from_start_values(full),
    );
    for p in planar.variables {
        if EXTERNAL_JOINT.contains(&p.name) {
            continue;
        }
        let f = full
            .by_name(p.name)
            .unwrap_or_else(|| panic!("{} missing", p.name));
        assert_eq!(
            (p.ty, p.causality, p.variability, p.unit),
            (f.ty, f.causality, f.variability, f.unit),
            "{}",
            p.name
        );
        let (a, b) = (p.vr as usize, f.vr as usize);
        match p.ty {
            VarType::Real => assert_eq!(pv.reals[a], fv.reals[b], "{}", p.name),
            VarType::Integer => assert_eq!(pv.integers[a], fv.integers[b], "{}", p.name),
            VarType::Boolean => assert_eq!(pv.booleans[a], fv.booleans[b], "{}", p.name),
        }
        assert_eq!((p.min, p.max), (f.min, f.max), "{}", p.name);
    }
}

#[test]
fn value_references_are_dense_and_blocks_in_order() {
    let md = Plant3Fmu::description();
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
    let name_of = |vr: u32| md.variable(VarType::Real, vr).unwrap().name;
    let plane_a = [
        "x1",
        "z1",
        "theta1",
        "theta12",
        "theta1m",
        "x1_dot",
        "z1_dot",
        "theta1_dot",
        "theta12_dot",
        "theta1m_dot",
    ];
    for (i, name) in plane_a.iter().enumerate() {
        let i = i as u32;
        assert_eq!(name_of(vr::X1 + i), *name);
        assert_eq!(name_of(vr::X1_MEAS + i), format!("{name}_meas"));
        assert_eq!(name_of(vr::X1_0 + i), format!("{name}_0"));
    }
    let plane_b = ["y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot"];
    for (i, name) in plane_b.iter().enumerate() {
        assert_eq!(name_of(vr::Y1 + i as u32), *name);
        assert_eq!(name_of(vr::Y1_MEAS + i as u32), format!("{name}_meas"));
    }
    let initial_b = ["y1", "roll", "yaw", "y1_dot", "roll_dot", "yaw_dot"];
    for (i, name) in initial_b.iter().enumerate() {
        assert_eq!(name_of(vr::Y1_0 + i as u32), format!("{name}_0"));
    }
    for (i, name) in ["u_t", "u_r", "tau", "u_roll", "u_yaw"].iter().enumerate() {
        assert_eq!(name_of(vr::U_T + i as u32), *name);
        assert_eq!(
            name_of(vr::U_T_APPLIED + i as u32),
            format!("{name}_applied")
        );
    }
    for (i, name) in aerial_arm::params::MODEL_PARAMETER_NAMES.iter().enumerate() {
        assert_eq!(name_of(vr::G + i as u32), *name);
    }
    let noise = [
        "noise_pos",
        "noise_vel",
        "noise_theta1",
        "noise_theta1_dot",
        "noise_joint",
        "noise_joint_dot",
    ];
    for (i, name) in noise.iter().enumerate() {
        assert_eq!(name_of(vr::NOISE_POS + i as u32), *name);
    }
    for (i, name) in ["q_w", "q_x", "q_y", "q_z"].iter().enumerate() {
        assert_eq!(name_of(vr::Q_W + i as u32), *name);
    }
    for (i, name) in ["xe", "ye", "ze", "xe_dot", "ye_dot", "ze_dot"]
        .iter()
        .enumerate()
    {
        assert_eq!(name_of(vr::XE + i as u32), *name);
    }
    assert_eq!(name_of(vr::ALPHA + 3), "beta_dot");
    assert_eq!(name_of(vr::OMEGA_X + 2), "omega_z");
}

//! PlaneBHoverController as a host sees it: a valid declaration, the FMI functions only,
//! and, wired to AerialArm3DPlant through the adaptors, a hovering vehicle whose lateral
//! offset and yaw rate it removes.

use fmi_export::{FmuModel, Values};
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use fmu_plane_b::PlaneBFmu;
use fmu_plane_b::variables::{MEASURED, MEASUREMENT_NAMES, U_ROLL, U_T, U_YAW};
use fmu_plant3d::Plant3Fmu;
use fmu_test_kit::Recorder;
use model_description::ModelDescription;
use std::collections::BTreeSet;

/// The plant's variable `name`: the plant is wired by name, as a host wires two FMUs.
fn plant_vr(md: &ModelDescription, name: &str) -> usize {
    md.by_name(name).unwrap_or_else(|| panic!("{name}")).vr as usize
}

#[test]
fn declaration_is_valid_and_the_library_exports_the_fmi_functions() {
    fmu_test_kit::declaration::is_valid_fmi::<PlaneBFmu>("PlaneBHoverController");
    let path = cdylib_path("fmu_plane_b_cdylib").expect("cargo builds the cdylib before the tests");
    let expected: BTreeSet<String> = FMI2_CS_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(exported_symbols(&path).unwrap(), expected);
    let fmu = Fmu::load(path).unwrap();
    let mut i = fmu
        .instantiate("plane_b", &PlaneBFmu::description().guid())
        .unwrap();
    assert_eq!(i.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
}

#[test]
fn every_input_has_its_plant_output_and_every_output_its_plant_input() {
    let (c, p) = (PlaneBFmu::description(), Plant3Fmu::description());
    for name in [
        "y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12",
    ] {
        assert!(p.by_name(&format!("{name}_meas")).is_some(), "{name}");
        assert!(c.by_name(name).is_some(), "{name}");
    }
    for name in ["u_roll", "u_yaw", "u_t"] {
        assert!(
            p.by_name(name).is_some() && c.by_name(name).is_some(),
            "{name}"
        );
    }
}

#[test]
fn hovering_it_removes_a_lateral_offset_and_a_yaw_rate() {
    let pmd = Plant3Fmu::description();
    let mut pv = Values::from_start_values(pmd);
    let mut cv = fmu_test_kit::start_values::<PlaneBFmu>();
    pv.reals[plant_vr(pmd, "y1_0")] = 0.5;
    pv.reals[plant_vr(pmd, "yaw_dot_0")] = 0.5;
    // Hover at θ12 = 0 (model.md): u_t = ms g, u_r = −dGx u_t, held open loop (Plane-A is
    // AerialArmController's job; here z1 just sags by the tilt's thrust loss).
    pv.reals[plant_vr(pmd, "u_t")] = 1.5 * 9.81;
    pv.reals[plant_vr(pmd, "u_r")] = -0.01 * 1.5 * 9.81;
    let mut plant = Plant3Fmu::new();
    let mut ctrl = PlaneBFmu::new();
    plant
        .initialize(&mut pv, 0.0, &mut Recorder::default())
        .unwrap();
    let wire = |pv: &Values, cv: &mut Values| {
        for (i, name) in MEASUREMENT_NAMES[..8].iter().enumerate() {
            cv[MEASURED.at(i)] = pv.reals[plant_vr(pmd, &format!("{name}_meas"))];
        }
        cv[U_T] = pv.reals[plant_vr(pmd, "u_t_applied")];
    };
    wire(&pv, &mut cv);
    ctrl.initialize(&mut cv, 0.0, &mut Recorder::default())
        .unwrap();
    let h = 1e-3;
    for k in 0..8000 {
        let t = k as f64 * h;
        wire(&pv, &mut cv);
        ctrl.update_outputs(&mut cv).unwrap();
        for (name, handle) in [("u_roll", U_ROLL), ("u_yaw", U_YAW)] {
            pv.reals[plant_vr(pmd, name)] = cv[handle];
        }
        ctrl.do_step(&mut cv, t, h, &mut Recorder::default())
            .unwrap();
        plant
            .do_step(&mut pv, t, h, &mut Recorder::default())
            .unwrap();
    }
    let (y, yaw) = (
        pv.reals[plant_vr(pmd, "y1")],
        pv.reals[plant_vr(pmd, "yaw")],
    );
    // Quadruple pole at −3 rad/s: after 8 s the linear model leaves ~1e-7 m of 0.5 m.
    assert!(y.abs() < 1e-3 && yaw.abs() < 1e-3, "y {y}, yaw {yaw}");
}

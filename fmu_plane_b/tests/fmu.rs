//! PlaneBHoverController as a host sees it: a valid declaration, the FMI functions only,
//! and, wired to AerialArm3DPlant through the adaptors, a hovering vehicle whose lateral
//! offset and yaw rate it removes.

use fmi_export::{FmuModel, Log, Severity, Values};
use fmi_host::{FMI2_CS_FUNCTIONS, Fmu, Status, cdylib_path, exported_symbols};
use fmu_plane_b::PlaneBFmu;
use fmu_plant3d::Plant3Fmu;
use model_description::ModelDescription;
use std::collections::BTreeSet;

struct Quiet;

impl Log for Quiet {
    fn log(&mut self, _: Severity, _: &str) {}
}

fn vr(md: &ModelDescription, name: &str) -> usize {
    md.by_name(name).unwrap_or_else(|| panic!("{name}")).vr as usize
}

#[test]
fn declaration_is_valid_and_the_library_exports_the_fmi_functions() {
    if let Err(errors) = PlaneBFmu::description().validate() {
        panic!("{errors:#?}");
    }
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
    let (pmd, cmd) = (Plant3Fmu::description(), PlaneBFmu::description());
    let mut pv = Values::from_start_values(pmd);
    let mut cv = Values::from_start_values(cmd);
    pv.reals[vr(pmd, "y1_0")] = 0.5;
    pv.reals[vr(pmd, "yaw_dot_0")] = 0.5;
    // Hover at θ12 = 0 (model.md): u_t = ms g, u_r = −dGx u_t, held open loop (Plane-A is
    // AerialArmController's job; here z1 just sags by the tilt's thrust loss).
    pv.reals[vr(pmd, "u_t")] = 1.5 * 9.81;
    pv.reals[vr(pmd, "u_r")] = -0.01 * 1.5 * 9.81;
    let mut plant = Plant3Fmu::new();
    let mut ctrl = PlaneBFmu::new();
    plant.initialize(&mut pv, 0.0, &mut Quiet).unwrap();
    let wire = |pv: &Values, cv: &mut Values| {
        for name in [
            "y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12",
        ] {
            cv.reals[vr(cmd, name)] = pv.reals[vr(pmd, &format!("{name}_meas"))];
        }
        cv.reals[vr(cmd, "u_t")] = pv.reals[vr(pmd, "u_t_applied")];
    };
    wire(&pv, &mut cv);
    ctrl.initialize(&mut cv, 0.0, &mut Quiet).unwrap();
    let h = 1e-3;
    for k in 0..8000 {
        let t = k as f64 * h;
        wire(&pv, &mut cv);
        ctrl.update_outputs(&mut cv).unwrap();
        for name in ["u_roll", "u_yaw"] {
            pv.reals[vr(pmd, name)] = cv.reals[vr(cmd, name)];
        }
        ctrl.do_step(&mut cv, t, h, &mut Quiet).unwrap();
        plant.do_step(&mut pv, t, h, &mut Quiet).unwrap();
    }
    let (y, yaw) = (pv.reals[vr(pmd, "y1")], pv.reals[vr(pmd, "yaw")]);
    // Quadruple pole at −3 rad/s: after 8 s the linear model leaves ~1e-7 m of 0.5 m.
    assert!(y.abs() < 1e-3 && yaw.abs() < 1e-3, "y {y}, yaw {yaw}");
}

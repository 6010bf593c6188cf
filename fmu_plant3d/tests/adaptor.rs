//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI): the same start
//! values in both plant FMUs give the same Plane-A outputs, and the out-of-plane parameters
//! and inputs reach the plant.

use fmi_export::{FmuModel, Log, Severity, Values};
use fmu_plant::PlantFmu;
use fmu_plant3d::Plant3Fmu;
use model_description::{ModelDescription, VarType};

#[derive(Default)]
struct Recorder(Vec<(Severity, String)>);

impl Log for Recorder {
    fn log(&mut self, severity: Severity, message: &str) {
        self.0.push((severity, message.to_string()));
    }
}

fn index(md: &ModelDescription, name: &str, ty: VarType) -> usize {
    let v = md.by_name(name).unwrap_or_else(|| panic!("{name}"));
    assert_eq!(v.ty, ty);
    v.vr as usize
}

fn set(md: &ModelDescription, values: &mut Values, name: &str, x: f64) {
    values.reals[index(md, name, VarType::Real)] = x;
}

fn get(md: &ModelDescription, values: &Values, name: &str) -> f64 {
    values.reals[index(md, name, VarType::Real)]
}

fn set_bool(md: &ModelDescription, values: &mut Values, name: &str, b: bool) {
    values.booleans[index(md, name, VarType::Boolean)] = b;
}

/// The planar plant's outputs the controller reads, and the others shared by name.
const SHARED: [&str; 27] = [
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
    "x1_meas",
    "z1_meas",
    "theta1_meas",
    "theta12_meas",
    "theta1m_meas",
    "x1_dot_meas",
    "z1_dot_meas",
    "theta1_dot_meas",
    "theta12_dot_meas",
    "theta1m_dot_meas",
    "xe",
    "ze",
    "xe_dot",
    "ze_dot",
    "u_t_applied",
    "u_r_applied",
    "tau_applied",
];

#[test]
fn both_plant_fmus_agree_on_every_shared_output() {
    for elastic in [false, true] {
        let (pmd, fmd) = (PlantFmu::description(), Plant3Fmu::description());
        let mut pv = Values::from_start_values(pmd);
        let mut fv = Values::from_start_values(fmd);
        for (md, v) in [(pmd, &mut pv), (fmd, &mut fv)] {
            set_bool(md, v, "elastic_joint", elastic);
            set_bool(md, v, "grasp_enabled", true);
            set_bool(md, v, "noise_enabled", true);
            set_bool(md, v, "sampling_enabled", true);
            set(md, v, "t_g", 0.3);
            set(md, v, "theta12_0", 0.4);
            set(md, v, "theta12_dot_0", 1.0);
            set(md, v, "u_t", 15.5);
            set(md, v, "u_r", -0.1);
            set(md, v, "tau", 0.05);
        }
        let mut planar = PlantFmu::new();
        let mut full = Plant3Fmu::new();
        planar
            .initialize(&mut pv, 0.0, &mut Recorder::default())
            .unwrap();
        full.initialize(&mut fv, 0.0, &mut Recorder::default())
            .unwrap();
        let mut worst = 0.0_f64;
        for k in 0..600 {
            let t = k as f64 * 1e-3;
            planar
                .do_step(&mut pv, t, 1e-3, &mut Recorder::default())
                .unwrap();
            full.do_step(&mut fv, t, 1e-3, &mut Recorder::default())
                .unwrap();
            for name in SHARED {
                worst = worst.max((get(pmd, &pv, name) - get(fmd, &fv, name)).abs());
            }
        }
        // Rounding only (aerial_arm's plant3d tests bound the same comparison at 1e-9).
        assert!(worst < 1e-9, "elastic={elastic}: {worst}");
        assert_eq!(get(fmd, &fv, "y1"), 0.0);
    }
}

#[test]
fn out_of_plane_inputs_and_initial_values_act() {
    let md = Plant3Fmu::description();
    let mut v = Values::from_start_values(md);
    set(md, &mut v, "y1_0", 0.5);
    set(md, &mut v, "yaw_dot_0", 0.2);
    set(md, &mut v, "u_t", 1.5 * 9.81);
    set(md, &mut v, "u_r", -0.14715);
    set(md, &mut v, "u_roll", 10.0);
    set(md, &mut v, "u_yaw", -0.5);
    let mut fmu = Plant3Fmu::new();
    let mut log = Recorder::default();
    fmu.initialize(&mut v, 0.0, &mut log).unwrap();
    assert_eq!(get(md, &v, "y1"), 0.5);
    assert_eq!(get(md, &v, "u_roll_applied"), 3.0, "clamped at u_roll_max");
    assert_eq!(get(md, &v, "u_yaw_applied"), -0.5);
    for k in 0..100 {
        fmu.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    // 3 N m on J1x (plus the link's share) for 0.1 s: roll rate about 3/0.04 · 0.1.
    assert!(get(md, &v, "roll_dot") > 1.0, "{}", get(md, &v, "roll_dot"));
    assert!(get(md, &v, "yaw_dot") < 0.2);
    let q: f64 = ["q_w", "q_x", "q_y", "q_z"]
        .iter()
        .map(|n| get(md, &v, n).powi(2))
        .sum();
    assert!((q - 1.0).abs() < 1e-15);
    let mut bad = Values::from_start_values(md);
    set(md, &mut bad, "J1z", 0.0);
    let err = Plant3Fmu::new()
        .initialize(&mut bad, 0.0, &mut log)
        .err()
        .unwrap();
    assert!(err.0.starts_with("J1z"), "{}", err.0);
}

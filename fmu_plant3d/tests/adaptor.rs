//! The adaptor through `FmuModel`, as the FMI layer drives it (no FFI): the same start
//! values in both plant FMUs give the same Plane-A outputs, and the out-of-plane parameters
//! and inputs reach the plant.

use fmi_export::FmuModel;
use fmu_plant::PlantFmu;
use fmu_plant::variables as flat;
use fmu_plant3d::Plant3Fmu;
use fmu_plant3d::variables::{self as full, *};
use fmu_test_kit::{Recorder, start_values};
use model_description::Real;

/// The planar plant's outputs the controller reads, and the others shared by name, as
/// (planar, 3D) handle pairs.
fn shared() -> Vec<(Real, Real)> {
    let blocks = [
        (flat::STATE, full::PLANE_A),
        (flat::MEASURED, full::PLANE_A_MEASURED),
    ];
    let block_pairs = blocks
        .into_iter()
        .flat_map(|(p, f)| (0..10).map(move |i| (p.at(i), f.at(i))));
    let applied = (0..3).map(|i| (flat::APPLIED.at(i), full::APPLIED.at(i)));
    let end_effector = [
        (flat::XE, full::XE),
        (flat::ZE, full::ZE),
        (flat::XE_DOT, full::XE_DOT),
        (flat::ZE_DOT, full::ZE_DOT),
    ];
    block_pairs.chain(end_effector).chain(applied).collect()
}

#[test]
fn both_plant_fmus_agree_on_every_shared_output() {
    let shared = shared();
    assert_eq!(shared.len(), 27);
    for elastic in [false, true] {
        let mut pv = start_values::<PlantFmu>();
        let mut fv = start_values::<Plant3Fmu>();
        for (v, planar) in [(&mut pv, flat::PLANAR), (&mut fv, full::PLANAR)] {
            v[planar.elastic_joint] = elastic;
            v[planar.grasp_enabled] = true;
            v[planar.noise_enabled] = true;
            v[planar.sampling_enabled] = true;
            v[planar.grasp.at(0)] = 0.3; // t_g
            v[planar.initial.at(3)] = 0.4; // theta12_0
            v[planar.initial.at(8)] = 1.0; // theta12_dot_0
        }
        pv[flat::INPUTS] = [15.5, -0.1, 0.05];
        fv[full::INPUTS] = [15.5, -0.1, 0.05, 0.0, 0.0];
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
            for &(p, f) in &shared {
                worst = worst.max((pv[p] - fv[f]).abs());
            }
        }
        // Rounding only (aerial_arm's plant3d tests bound the same comparison at 1e-9).
        assert!(worst < 1e-9, "elastic={elastic}: {worst}");
        assert_eq!(fv[Y1], 0.0);
    }
}

#[test]
fn out_of_plane_inputs_and_initial_values_act() {
    let mut v = start_values::<Plant3Fmu>();
    v[Y1_0] = 0.5;
    v[YAW_DOT_0] = 0.2;
    v[U_T] = 1.5 * 9.81;
    v[U_R] = -0.14715;
    v[U_ROLL] = 10.0;
    v[U_YAW] = -0.5;
    let mut fmu = Plant3Fmu::new();
    let mut log = Recorder::default();
    fmu.initialize(&mut v, 0.0, &mut log).unwrap();
    assert_eq!(v[Y1], 0.5);
    assert_eq!(v[U_ROLL_APPLIED], 3.0, "clamped at u_roll_max");
    assert_eq!(v[U_YAW_APPLIED], -0.5);
    for k in 0..100 {
        fmu.do_step(&mut v, k as f64 * 1e-3, 1e-3, &mut log)
            .unwrap();
    }
    // 3 N m on J1x (plus the link's share) for 0.1 s: roll rate about 3/0.04 · 0.1.
    assert!(v[ROLL_DOT] > 1.0, "{}", v[ROLL_DOT]);
    assert!(v[YAW_DOT] < 0.2);
    let q: f64 = v[ATTITUDE].iter().map(|c| c.powi(2)).sum();
    assert!((q - 1.0).abs() < 1e-15);
    let mut bad = start_values::<Plant3Fmu>();
    bad[J1Z] = 0.0;
    let err = Plant3Fmu::new()
        .initialize(&mut bad, 0.0, &mut log)
        .err()
        .unwrap();
    assert!(err.0.starts_with("J1z"), "{}", err.0);
}

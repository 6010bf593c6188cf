//! The external-joint mode: Case-R's equations with no rotor and the joint torque as an
//! input, reacted on the PVTOL; the stiffness input extrapolates the torque over a step.

use super::{moving_state, plant, run};
use crate::dynamics::{THETA1, THETA12, accelerations, energy, linear_momentum};
use crate::plant::{Plant, PlantConfig};

fn external(config: PlantConfig) -> Plant {
    Plant::with_external_joint(config, 0.0).expect("valid configuration")
}

fn free() -> PlantConfig {
    let mut config = PlantConfig::nominal(false);
    config.params.g = 0.0;
    config.initial = moving_state();
    config
}

#[test]
fn case_e_is_refused_by_name() {
    let err = Plant::with_external_joint(PlantConfig::nominal(true), 0.0).unwrap_err();
    assert!(err.starts_with("elastic_joint"), "{err}");
    let mut p = external(PlantConfig::nominal(false));
    let err = p.step_joint(0.0, 1e-3, [0.0; 3], -1.0).unwrap_err();
    assert!(err.starts_with("joint_stiffness"), "{err}");
    let mut builtin = plant(PlantConfig::nominal(false));
    assert!(builtin.step_joint(0.0, 1e-3, [0.0; 3], 0.0).is_err());
}

#[test]
fn the_torque_drives_the_link_and_is_reacted_on_the_pvtol_without_rotor_inertia() {
    // At rest, g = 0: θ̈1 = −τ / J1 exactly, and the link row sees mL (not mL + Jm).
    let mut config = PlantConfig::nominal(false);
    config.params.g = 0.0;
    let p = external(config);
    let params = p.dynamics_params();
    assert_eq!(params.jm, 0.0);
    let tau = 0.1;
    let acc = accelerations(&params, &p.q(), &p.qd(), &[0.0, 0.0, tau], &[0.0; 2]);
    assert!((acc[THETA1] + tau / params.j1).abs() < 1e-15);
    let d2_sq = params.d2z * params.d2z;
    let reduced = params.ml() - params.m2 * params.m2 * d2_sq / params.ms();
    assert!((acc[THETA12] - tau / reduced).abs() < 1e-12);
    // The torque is not clamped at the motor's tau_max = 5 N m: the device limits itself.
    assert_eq!(p.apply_limits([0.0, 0.0, 7.0])[2], 7.0);
}

#[test]
fn internal_torque_conserves_momentum_and_the_spring_energy() {
    // A linear spring on the relative angle, fed back at each 1 ms step with its stiffness:
    // the mode is ω = √(k (1/J1 + 1/mL')) ≈ 28 rad/s. Energy (with the spring's ½ k q²) is
    // conserved up to the coupling's residual error: the held-and-extrapolated torque is
    // exact for a linear spring, so only RK4's truncation remains (< 1e-8 over 5 s), and the
    // linear momentum is conserved as for any internal torque.
    let k = 8.0;
    let mut p = external(free());
    let params = p.dynamics_params();
    let spring_energy = |q: &[f64; 5]| 0.5 * k * (q[THETA12] - q[THETA1]).powi(2);
    let e0 = energy(&params, &p.q(), &p.qd()) + spring_energy(&p.q());
    let m0 = linear_momentum(&params, &p.q(), &p.qd());
    let h = 1e-3;
    let (mut e_drift, mut m_drift) = (0.0_f64, 0.0_f64);
    for n in 0..5000 {
        let q = p.q();
        let tau = -k * (q[THETA12] - q[THETA1]);
        p.step_joint(n as f64 * h, h, [0.0, 0.0, tau], k).unwrap();
        let e = energy(&params, &p.q(), &p.qd()) + spring_energy(&p.q());
        let m = linear_momentum(&params, &p.q(), &p.qd());
        e_drift = e_drift.max(((e - e0) / e0).abs());
        m_drift = m_drift.max((m[0] - m0[0]).hypot(m[1] - m0[1]));
    }
    assert!(e_drift < 1e-8, "energy {e_drift}");
    assert!(m_drift < 1e-10, "momentum {m_drift}");

    // Without the stiffness input the held torque lags by h/2: a negative damping k h / 2
    // that pumps energy in, by far more than the truncation (here ≳ 1e-3 over 5 s).
    let mut held = external(free());
    for n in 0..5000 {
        let q = held.q();
        let tau = -k * (q[THETA12] - q[THETA1]);
        held.step_joint(n as f64 * h, h, [0.0, 0.0, tau], 0.0)
            .unwrap();
    }
    let e = energy(&params, &held.q(), &held.qd()) + spring_energy(&held.q());
    assert!((e - e0) / e0 > 1e-3, "held: {}", (e - e0) / e0);
}

#[test]
fn zero_torque_is_a_free_link_in_both_step_calls() {
    let mut a = external(free());
    let mut b = external(free());
    run(&mut a, 1e-3, 100, [0.0; 3]);
    for n in 0..100 {
        b.step_joint(n as f64 * 1e-3, 1e-3, [0.0; 3], 0.0).unwrap();
    }
    assert_eq!(a.truth(), b.truth());
}

//! The bridge alone (its rotor is the controller's model) and with the device: the torque the
//! Qbmove puts on a moving link follows the believed model's ke (θm − θ12).

use super::bridge::{Bridge, BridgeParams, JM_BELIEVED, OMEGA_SERVO, Shaft};
use super::{Command, Qbmove, QbmoveParams};

/// The stiffness and damping `aerialarm identify` finds at stiffness_ref = 8: the springs
/// in series with the servos, which also give way under the pretension.
const KE_ID: f64 = super::bridge::KE_IDENTIFIED;
const C_ID: f64 = super::bridge::C_IDENTIFIED;

fn params() -> BridgeParams {
    BridgeParams {
        ke: KE_ID,
        c: C_ID,
        jm: JM_BELIEVED,
        stiffness_ref: 8.0,
        omega: OMEGA_SERVO,
        zeta: 1.0,
        max_step: 1e-4,
    }
}

#[test]
fn the_believed_rotor_is_the_case_e_rotor() {
    // Link still at 0.1, τ constant: θm oscillates about θ12 + τ/ke at √(ke/Jm).
    let mut b = Bridge::new(params(), 0.0, 0.0).unwrap();
    let (tau, th12) = (0.2, 0.1);
    let h = 1e-3;
    for _ in 0..500 {
        b.step(h, tau, th12, 0.0).unwrap();
    }
    let w = (KE_ID / JM_BELIEVED).sqrt();
    let centre = th12 + tau / KE_ID;
    let expected = centre + (0.0 - centre) * (w * 0.5).cos();
    // RK4 at ω dt = 4.4e-4: phase error per step (ω dt)⁵/120 ≈ 1e-19, nothing over 5000.
    assert!(
        (b.rotor().0 - expected).abs() < 1e-10,
        "{} vs {expected}",
        b.rotor().0
    );
    assert!(
        Bridge::new(
            BridgeParams {
                ke: 0.0,
                ..params()
            },
            0.0,
            0.0
        )
        .unwrap_err()
        .starts_with("ke")
    );
}

#[test]
fn commands_track_the_rotor_relative_to_the_housing() {
    // At rest, rotor at θ1 + 0.05: the equilibrium is 0.05 relative, and with no motion and
    // τ balancing the spring (θ̈m = 0) the reference is the equilibrium.
    let b = Bridge::new(params(), 0.15, 0.0).unwrap();
    let s = Shaft {
        theta12: 0.12,
        theta1: 0.1,
        theta12_dot: 0.0,
        theta1_dot: 0.0,
    };
    let tau = KE_ID * (0.15 - 0.12);
    let (e, r) = b.commands(tau, &s);
    assert!((e - 0.05).abs() < 1e-15 && (r - e).abs() < 1e-15, "{e} {r}");
    // The PVTOL gets the model's reaction −τ instead of the device's −τ_joint.
    assert_eq!(Bridge::pvtol_torque(1.0, 0.5, 0.25), 0.75);
}

#[test]
fn the_device_realizes_the_model_torque_on_a_moving_link() {
    // The link forced through q(t) = A sin(ω t) at the report's 4 Hz, the PVTOL still; the
    // controller's τ chosen to make the rotor follow θm = q + B sin(ω t + φ) (so the
    // model torque is ke B sin(ω t + φ), ≈ 0.3 N m). The Qbmove, commanded by the bridge,
    // must put that torque on the link up to what the linear model misses: the sinh
    // hardening at the deflection B = 0.04 rad, (a B)²/8 ≈ 1.6 % of the torque, the
    // servo-model inversion's dropped terms and the co-simulation's 1 ms hold.
    let bp = params();
    let (a, b_amp, w, phi) = (0.2, 0.04, 2.0 * std::f64::consts::PI * 4.0, 0.7);
    let rotor = |t: f64| a * (w * t).sin() + b_amp * (w * t + phi).sin();
    let rotor_dot = |t: f64| a * w * (w * t).cos() + b_amp * w * (w * t + phi).cos();
    let rotor_ddot = |t: f64| -(w * w) * rotor(t);
    let link = |t: f64| a * (w * t).sin();
    let mut bridge = Bridge::new(bp, rotor(0.0), rotor_dot(0.0)).unwrap();
    let qp = QbmoveParams::qbmove();
    let cmd = |theta_eq: f64| Command::EqStiffness {
        eq: theta_eq,
        stiffness: bp.stiffness_ref,
    };
    let s0 = Shaft {
        theta12: link(0.0),
        theta1: 0.0,
        theta12_dot: a * w,
        theta1_dot: 0.0,
    };
    let tau0 = JM_BELIEVED * rotor_ddot(0.0) + KE_ID * (rotor(0.0) - link(0.0));
    let (_, r0) = bridge.commands(tau0, &s0);
    let mut dev = Qbmove::new(qp, cmd(r0), link(0.0), 0.0).unwrap();
    let h = 1e-3;
    let (mut worst, mut peak) = (0.0_f64, 0.0_f64);
    for k in 0..2000 {
        let t = k as f64 * h;
        let s = Shaft {
            theta12: link(t),
            theta1: 0.0,
            theta12_dot: a * w * (w * t).cos(),
            theta1_dot: 0.0,
        };
        let tau = JM_BELIEVED * rotor_ddot(t) + KE_ID * (bridge.rotor().0 - link(t));
        let (_, r) = bridge.commands(tau, &s);
        if t > 0.5 {
            // After the start-up transient of the servos (ten 10 ms time constants).
            let model = bridge.link_torque(link(t));
            let real = dev.torque(link(t));
            worst = worst.max((real - model).abs());
            peak = peak.max(model.abs());
        }
        dev.step(t, h, cmd(r), s.theta12, s.theta12_dot).unwrap();
        bridge.step(h, tau, s.theta12, s.theta12_dot).unwrap();
    }
    println!("worst torque error {worst:.4} N m of a {peak:.4} N m peak");
    assert!(peak > 0.25, "{peak}");
    assert!(worst < 0.05 * peak, "worst {worst} of {peak}");
}

//! The torque-to-position bridge of the report (Sec. III): the exact-linearizing controller
//! commands a motor torque τ for the Case-E model it believes — a rotor of inertia Jm behind
//! a linear spring ke — while the Qbmove takes positions. The bridge turns one into the
//! other by feedback linearization, with the identified parameters (ke, c) and a
//! second-order model of the device's position servo (ω, ζ):
//!
//! 1. It integrates the believed rotor, Jm θ̈m = τ − ke (θm − θ12) (absolute angles), and
//!    returns θm, θ̇m as the controller's `theta1m_meas`, `theta1m_dot_meas`: to the
//!    controller the rotor is exactly the one its model has.
//! 2. The torque the model then puts on the link is ke (θm − θ12). The device, identified
//!    as τ = ke (e − q) − c q̇ about its equilibrium e (q = θ12 − θ1 relative), gives it for
//!    e = θm − θ1 + (c / ke) q̇: the equilibrium follows the rotor relative to the housing,
//!    advanced to cancel the device's damping (the controller has no damping term).
//! 3. The equilibrium is the servos' output, ë = ω² (r − e) − 2ζω ė; inverting that model
//!    gives the reference r = e + (2ζ/ω) ė + ë / ω², with ė ≈ θ̇m − θ̇1 and ë ≈ θ̈m (the
//!    PVTOL's angular acceleration and the small c q̈ / ke are not measured and left out).
//!
//! 4. The believed rotor's motor torque τ reacts on the PVTOL in the controller's model
//!    (J1 θ̈1 = u_r − τ + …), the device's shaft torque τ_joint in the plant: the bridge
//!    passes the controller's u_r on as u_r − τ + τ_joint, so that the PVTOL feels what the
//!    controller's model says (the thrusters supply the believed rotor's reaction).
//!
//! The stiffness command is constant: the setting under which ke was identified.

use serde::{Deserialize, Serialize};

/// The bridge's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BridgeParams {
    /// Identified stiffness, the controller's ke [N m/rad].
    pub ke: f64,
    /// Identified damping [N m s/rad].
    pub c: f64,
    /// The believed rotor's inertia, the controller's Jm [kg m²].
    pub jm: f64,
    /// The device's stiffness setting (`stiffness_ref`) under which ke was identified.
    pub stiffness_ref: f64,
    /// The servo model: natural frequency [rad/s] and damping ratio.
    pub omega: f64,
    pub zeta: f64,
    /// Integration step of the believed rotor [s].
    pub max_step: f64,
}

/// Default servo model: the Qbmove's position loop, ω = √(kp / J) = √(250 / 0.0233) and
/// ζ = kd / (2 √(kp J)) = 1 at its defaults.
pub const OMEGA_SERVO: f64 = 103.58;
pub const ZETA_SERVO: f64 = 1.0;
/// Default identified stiffness and damping: `aerialarm identify` on QbmoveVSA + the arm
/// at stiffness_ref = 8, the springs in series with the servos (docs/qbmove.md).
pub const KE_IDENTIFIED: f64 = 7.789;
pub const C_IDENTIFIED: f64 = 0.0022;
/// The device setting they were identified at.
pub const STIFFNESS_SETTING: f64 = 8.0;
/// Default believed rotor inertia: Table I's Jm, the controller's own. The rotor is the
/// bridge's (integrated here, its reaction supplied through u_r), so the controller may
/// believe any Jm; the report's gains and trajectories are made for this one (with the
/// Qbmove's own 2 × 0.0233 the ideal Case-E oscillation study itself diverges).
pub const JM_BELIEVED: f64 = crate::params::JM_NOMINAL;
/// Default integration step of the believed rotor [s]: its fastest mode, √(ke / Jm) at the
/// defaults, is far below 1 / step, so RK4's error is negligible.
pub const DEFAULT_BRIDGE_STEP: f64 = 1e-4;

impl BridgeParams {
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("ke", self.ke),
            ("Jm", self.jm),
            ("stiffness_setting", self.stiffness_ref),
            ("omega_servo", self.omega),
            ("integration_step", self.max_step),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be positive and finite"));
            }
        }
        for (name, v) in [("c", self.c), ("zeta_servo", self.zeta)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be non-negative and finite"));
            }
        }
        Ok(())
    }
}

/// The plant's angles the bridge reads (measured): link, attitude and their rates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Shaft {
    pub theta12: f64,
    pub theta1: f64,
    pub theta12_dot: f64,
    pub theta1_dot: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bridge {
    params: BridgeParams,
    theta_m: f64,
    omega_m: f64,
}

impl Bridge {
    /// The believed rotor at `theta_m` (absolute) with rate `omega_m`.
    pub fn new(params: BridgeParams, theta_m: f64, omega_m: f64) -> Result<Self, String> {
        params.validate()?;
        for (name, v) in [("theta1m_0", theta_m), ("theta1m_dot_0", omega_m)] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        Ok(Bridge {
            params,
            theta_m,
            omega_m,
        })
    }

    pub fn params(&self) -> &BridgeParams {
        &self.params
    }

    /// The believed rotor: θm, θ̇m (absolute).
    pub fn rotor(&self) -> (f64, f64) {
        (self.theta_m, self.omega_m)
    }

    /// θ̈m for the torque τ with the link at θ12.
    pub fn rotor_acceleration(&self, tau: f64, theta12: f64) -> f64 {
        (tau - self.params.ke * (self.theta_m - theta12)) / self.params.jm
    }

    /// The PVTOL torque to apply for the controller's `u_r`: the model's reaction −τ in
    /// place of the device's −τ_joint.
    pub fn pvtol_torque(u_r: f64, tau: f64, tau_joint: f64) -> f64 {
        u_r - tau + tau_joint
    }

    /// The torque the believed model puts on the link: ke (θm − θ12).
    pub fn link_torque(&self, theta12: f64) -> f64 {
        self.params.ke * (self.theta_m - theta12)
    }

    /// The device's equilibrium e that realizes the model's torque, and the servo
    /// reference that makes the equilibrium follow it (both relative to the housing).
    pub fn commands(&self, tau: f64, s: &Shaft) -> (f64, f64) {
        let p = &self.params;
        let q_dot = s.theta12_dot - s.theta1_dot;
        let e = self.theta_m - s.theta1 + p.c / p.ke * q_dot;
        let e_dot = self.omega_m - s.theta1_dot;
        let e_ddot = self.rotor_acceleration(tau, s.theta12);
        let r = e + 2.0 * p.zeta / p.omega * e_dot + e_ddot / (p.omega * p.omega);
        (e, r)
    }

    /// Advance the believed rotor over [t, t + h] with τ held and the link at
    /// θ12 + θ̇12 s, by RK4 steps of at most `max_step`.
    pub fn step(&mut self, h: f64, tau: f64, theta12: f64, theta12_dot: f64) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("invalid step h = {h}"));
        }
        for (name, v) in [
            ("tau", tau),
            ("theta12", theta12),
            ("theta12_dot", theta12_dot),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        let n = (h / self.params.max_step).ceil().max(1.0);
        if n > 1e8 {
            return Err(format!(
                "a step of h = {h} s needs more than 1e8 integration steps"
            ));
        }
        let dt = h / n;
        let (ke, jm) = (self.params.ke, self.params.jm);
        let acc = |x: f64, s: f64| (tau - ke * (x - (theta12 + theta12_dot * s))) / jm;
        for i in 0..n as usize {
            let s0 = i as f64 * dt;
            let (x, v) = (self.theta_m, self.omega_m);
            let a1 = acc(x, s0);
            let a2 = acc(x + 0.5 * dt * v, s0 + 0.5 * dt);
            let v2 = v + 0.5 * dt * a1;
            let a3 = acc(x + 0.5 * dt * v2, s0 + 0.5 * dt);
            let v3 = v + 0.5 * dt * a2;
            let a4 = acc(x + dt * v3, s0 + dt);
            let v4 = v + dt * a3;
            self.theta_m = x + dt / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
            self.omega_m = v + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        }
        if !(self.theta_m.is_finite() && self.omega_m.is_finite()) {
            return Err("the believed rotor's state became non-finite".to_string());
        }
        Ok(())
    }
}

//! The Plane-B and yaw feedback.
//!
//! Lateral: with e = y_c − y_ref the near-hover model (`model.rs`) is the chain
//! e⁽⁴⁾ = (u_t / (ms J_φ)) u_roll, whose states are measured: e, ė = ẏ_c, ë = (u_t/ms) sin φ,
//! e⃛ = (u_t/ms) cos φ φ̇. The law u_roll = −(ms J_φ / u_t) Σ k_i e⁽ⁱ⁾ with k from a quadruple
//! pole at `pole_y` places the linearized error's poles there for any hover thrust; dividing
//! by the measured u_t (not a constant) is what keeps them there while Plane-A's controller
//! changes the thrust (the grasp, the altitude steps). Why a fourth-order chain and not a
//! cascade: it is the planar controller's own structure for x1, so the two planes are
//! designed alike. Yaw: J_ψ ψ̈ = u_yaw, a PD with a double pole at `pole_yaw` on the wrapped
//! error (so a yaw measured across ±π does not command a full turn).

use serde::{Deserialize, Serialize};

use super::model::near_hover;
use crate::params::Params;
use crate::plant3d::OutOfPlane;

/// Below this thrust [N] the lateral gain is not raised further (the chain has no control
/// authority at u_t = 0; the planar controller's `u_t_floor` plays the same role).
pub const U_T_FLOOR: f64 = 1.0;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneBConfig {
    /// The controller's (nominal) model: Table I and the 3D plant's out-of-plane choices.
    pub model: Params,
    pub out_of_plane: OutOfPlane,
    /// Quadruple pole of the lateral error [rad/s]. Default −3: slower than Plane-A's x1
    /// (−5), so that roll stays small while Plane-A manoeuvres, and within the ±3 N m roll
    /// limit for metre-scale offsets (0.5 m asks ≈ 0.2 N m).
    pub pole_y: f64,
    /// Double pole of the yaw error [rad/s]. Default −4.
    pub pole_yaw: f64,
    pub y_ref: f64,
    pub yaw_ref: f64,
}

impl PlaneBConfig {
    pub const fn nominal(elastic_joint: bool) -> Self {
        PlaneBConfig {
            model: Params::nominal(elastic_joint),
            out_of_plane: OutOfPlane::nominal(),
            pole_y: -3.0,
            pole_yaw: -4.0,
            y_ref: 0.0,
            yaw_ref: 0.0,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        self.model.validate()?;
        for (name, pole) in [("pole_y", self.pole_y), ("pole_yaw", self.pole_yaw)] {
            if !(pole < 0.0 && pole.is_finite()) {
                return Err(format!("{name} = {pole} rad/s must be negative and finite"));
            }
        }
        for (name, v) in [
            ("J1x", self.out_of_plane.j1x),
            ("J1z", self.out_of_plane.j1z),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be positive and finite"));
            }
        }
        for (name, v) in [
            ("J2a", self.out_of_plane.j2_axial),
            ("y1_ref", self.y_ref),
            ("yaw_ref", self.yaw_ref),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        Ok(())
    }
}

/// What the controller reads: the 3D plant's measured outputs and the thrust.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlaneBMeasurement {
    pub y: f64,
    pub y_dot: f64,
    pub roll: f64,
    pub yaw: f64,
    pub roll_dot: f64,
    pub yaw_dot: f64,
    /// Plane-A pitch θ1 and absolute link angle θ12 (their difference is the joint angle).
    pub theta1: f64,
    pub theta12: f64,
    pub u_t: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneBController {
    config: PlaneBConfig,
    gains: [f64; 4],
}

impl PlaneBController {
    pub fn new(config: PlaneBConfig) -> Result<Self, String> {
        config.validate()?;
        let l = -config.pole_y;
        Ok(PlaneBController {
            config,
            gains: [l * l * l * l, 4.0 * l * l * l, 6.0 * l * l, 4.0 * l],
        })
    }

    pub fn config(&self) -> &PlaneBConfig {
        &self.config
    }

    /// [u_roll, u_yaw] for the measurement `m`; finite for any finite `m`.
    pub fn outputs(&self, m: &PlaneBMeasurement) -> [f64; 2] {
        let c = &self.config;
        let p = &c.model;
        let nh = near_hover(p, &c.out_of_plane, m.theta12 - m.theta1);
        let ms = p.ms();
        let u_t = m.u_t.max(U_T_FLOOR);
        let (s, co) = m.roll.sin_cos();
        let e = [
            m.y - nh.kappa * s - c.y_ref,
            m.y_dot - nh.kappa * co * m.roll_dot,
            u_t / ms * s,
            u_t / ms * co * m.roll_dot,
        ];
        let k = &self.gains;
        let v = k[0] * e[0] + k[1] * e[1] + k[2] * e[2] + k[3] * e[3];
        let u_roll = -ms * nh.roll_inertia / u_t * v;
        let l = -c.pole_yaw;
        let turn = 2.0 * std::f64::consts::PI;
        let mut yaw_error = (m.yaw - c.yaw_ref) % turn;
        if yaw_error > std::f64::consts::PI {
            yaw_error -= turn;
        } else if yaw_error < -std::f64::consts::PI {
            yaw_error += turn;
        }
        let u_yaw = -nh.yaw_inertia * (2.0 * l * m.yaw_dot + l * l * yaw_error);
        [u_roll, u_yaw]
    }
}

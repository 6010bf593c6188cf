//! The external-joint mode: the joint torque is an input (from a device simulated
//! elsewhere, e.g. the Qbmove VSA FMU) instead of the built-in motor and spring.
//!
//! The torque acts on the link and is reacted on the PVTOL, like Case-R's motor torque, but
//! with no rotor inertia on the link side: the device's own inertias are in its model. So
//! the dynamics are Case-R's with Jm = 0 and τ the input. The device's motors' reaction on
//! the housing beyond the shaft torque (their J θ̈ while they accelerate) is not passed
//! back: a choice, documented in `docs/qbmove.md`.
//!
//! Over one communication step the input torque is held, corrected through the device's
//! stiffness σ (another input, 0 if unknown): τ(t) = τ_in − σ (q(t) − q(t_k)), with
//! q = θ12 − θ1 the relative joint angle and t_k the step's start, where the device
//! evaluated τ_in. A held spring torque lags the motion by half a step, which on a joint
//! of stiffness σ is a negative damping σ h / 2; the first-order correction removes it.

use serde::{Deserialize, Serialize};

use crate::dynamics::{TAU, THETA1, THETA12};
use crate::params::Params;

/// The external joint's state during a step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExternalJoint {
    /// ∂τ/∂q is −σ: the stiffness of the device at the step's start [N m/rad].
    pub stiffness: f64,
    /// Relative joint angle at the step's start [rad].
    pub q_start: f64,
}

impl ExternalJoint {
    /// For a state restored from bytes: what `step_joint` could have left.
    pub fn check_restored(&self) -> Result<(), String> {
        if self.stiffness >= 0.0 && self.stiffness.is_finite() && self.q_start.is_finite() {
            Ok(())
        } else {
            Err("the external joint's stiffness or start angle is not valid".to_string())
        }
    }

    /// The relative joint angle θ12 − θ1 of the configuration `q`.
    #[inline]
    pub fn relative(q: &[f64; 5]) -> f64 {
        q[THETA12] - q[THETA1]
    }

    /// The inputs at configuration `q`: `u` with its torque extrapolated through σ.
    #[inline]
    pub fn inputs(&self, u: &[f64; 3], q: &[f64; 5]) -> [f64; 3] {
        let mut v = *u;
        v[TAU] -= self.stiffness * (Self::relative(q) - self.q_start);
        v
    }

    /// The parameters the dynamics use in this mode: Case-R with no rotor on the link.
    #[inline]
    pub fn dynamics_params(p: &Params) -> Params {
        Params {
            elastic_joint: false,
            jm: 0.0,
            ..*p
        }
    }
}

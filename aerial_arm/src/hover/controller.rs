//! The near-hover controller: the LQR about hover around the desired state, with gravity
//! compensation at the desired link angle.
//!
//! ```text
//! u = u*(θ12_d) − K (x − x_d)
//! ```
//!
//! x is the measured state; x_d = (x1_d, z1_d, 0, θ12_d, θ1m*(θ12_d), ẋ1_d, ż1_d, 0, θ̇12_d,
//! θ̇12_d) comes from the same references and trajectory generator (TG) as
//! AerialArmController's (`crate::control::reference` and `tg`), so both controllers are
//! asked for exactly the same desired outputs; u*(θ12) and θ1m*(θ12) are the hover inputs and
//! motor angle that hold the link still at θ12. K is fixed, designed once about the hover at
//! the desired start pose (and, when the object mass is known, once more for the model after
//! the grasp, switched in at t_g). Nothing else is scheduled: this is the linear controller a
//! near-hover design gives, the baseline exact linearization is compared against.

use crate::control::ControllerConfig;
use crate::control::gains::quadruple_pole;
use crate::control::reference::{initial_tg_state, reference};
use crate::control::tg::{self, TgState};
use crate::dynamics::hover_inputs;
use crate::params::Params;
use serde::{Deserialize, Serialize};

use super::lqr::{Gain, Weights, design};

/// Instants within this of t_g count as t_g (the plant and AerialArmController use the same).
const TIME_SNAP: f64 = 1e-9;

/// One controller run: the trajectory part is AerialArmController's own configuration (its
/// LC poles and thrust floor are not used here), plus the LQR weights.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HoverConfig {
    pub base: ControllerConfig,
    pub weights: Weights,
}

/// A model and the LQR gain designed for it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Law {
    model: Params,
    gain: Gain,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HoverController {
    config: HoverConfig,
    before: Law,
    after: Law,
    tg_coefficients: [[f64; 4]; 3],
    tg_lambda_max: f64,
    tg: TgState,
}

/// What the controller computes at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoverOutputs {
    pub u: [f64; 3],
    pub y_d: [f64; 3],
}

impl HoverController {
    /// Validated, with the gains designed and the TG at the start of the run at t0.
    pub fn new(config: HoverConfig, t0: f64, _refs: &[f64; 3]) -> Result<Self, String> {
        config.base.validate()?;
        let base = &config.base;
        let theta12 = base.desired_start[2];
        let law = |model: Params, when: &str| -> Result<Law, String> {
            let (gain, _) = design(&model, theta12, &config.weights)
                .map_err(|e| format!("LQR design {when}: {e}"))?;
            Ok(Law { model, gain })
        };
        let before = law(base.model, "for the model")?;
        let after = if base.known_object_mass {
            law(
                base.model.after_grasp(base.m_o),
                "for the model after the grasp",
            )?
        } else {
            before
        };
        let mut c = HoverController {
            config,
            before,
            after,
            tg_coefficients: base.tg_poles.map(quadruple_pole),
            tg_lambda_max: base.tg_poles.iter().fold(0.0, |m, p| m.max(-p)),
            tg: [[0.0; 4]; 3],
        };
        c.restart(t0);
        Ok(c)
    }

    /// The TG at rest at the desired start (trajectory 1: on its profile at t0), as
    /// AerialArmController starts it.
    pub fn restart(&mut self, t0: f64) {
        let base = &self.config.base;
        self.tg = initial_tg_state(base, t0);
    }

    fn law_at(&self, t: f64) -> &Law {
        if self.config.base.known_object_mass && t >= self.config.base.t_g - TIME_SNAP {
            &self.after
        } else {
            &self.before
        }
    }

    /// u and y_d at `t` for the measured state `meas` (a pure function of the TG state and
    /// the inputs: direct feedthrough, no internal dynamics besides the TG).
    pub fn outputs(&self, t: f64, meas: &[f64; 10]) -> Result<HoverOutputs, String> {
        if let Some((i, v)) = meas.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(format!("measured input {i} = {v} is not finite"));
        }
        let law = self.law_at(t);
        let [x, z, th12] = self.tg.map(|s| s[0]);
        let [x_dot, z_dot, th12_dot] = self.tg.map(|s| s[1]);
        let (u_star, th1m_star) = hover_inputs(&law.model, th12);
        let desired = [
            x, z, 0.0, th12, th1m_star, x_dot, z_dot, 0.0, th12_dot, th12_dot,
        ];
        let u: [f64; 3] = std::array::from_fn(|k| {
            let feedback: f64 = (0..10)
                .map(|j| law.gain[k][j] * (meas[j] - desired[j]))
                .sum();
            u_star[k] - feedback
        });
        Ok(HoverOutputs {
            u,
            y_d: [x, z, th12],
        })
    }

    /// Advance the TG from `t` to `t + h` with the reference inputs `refs` held. A step that
    /// would need more than [`tg::MAX_SUBSTEPS`] substeps (fast TG poles, a long step) is
    /// refused, as the exact-linearizing controller refuses it, instead of running for hours
    /// (the robustness suite's finite extremes found it).
    pub fn step(&mut self, t: f64, h: f64, refs: &[f64; 3]) -> Result<(), String> {
        tg::check_substeps(h, self.tg_lambda_max)?;
        let base = &self.config.base;
        tg::advance(
            &self.tg_coefficients,
            self.tg_lambda_max,
            &mut self.tg,
            t,
            h,
            |s| reference(base, s, refs),
        );
        Ok(())
    }

    pub fn config(&self) -> &HoverConfig {
        &self.config
    }

    /// The gain in use at `t`.
    pub fn gain_at(&self, t: f64) -> &Gain {
        &self.law_at(t).gain
    }
}

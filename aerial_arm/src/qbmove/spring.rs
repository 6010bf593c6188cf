//! The elastic elements: τ on the shaft from spring i is −k_i sinh(a_i (q − θ_i)), with the
//! deflection q − θ_i saturated at ±`max_def` (the mechanical stop).
//!
//! This is the model qbrobotics / Centro "E. Piaggio" publish in their Gazebo plugin of the
//! qbmove (its `tauElastic`), with its default k_i = 0.0019 N m, a_i = 8.9992 1/rad and
//! max_def = 0.8 rad. With the two motors at θ_{1,2} = e ± p the shaft torque is
//! −2 k cosh(a p) sinh(a (q − e)) (identical springs): a stiffness 2 a k cosh(a p) at the
//! equilibrium e, tuned by the preset p, and a spring that hardens with the deflection.

use serde::{Deserialize, Serialize};

/// The plugin's spring parameters: k [N m], a [1/rad], the stop [rad].
pub const SPRING_K_QB: f64 = 0.0019;
pub const SPRING_A_QB: f64 = 8.9992;
pub const MAX_DEF_QB: f64 = 0.8;

/// The two elastic elements of the device.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Springs {
    /// Torque scale k_i [N m].
    pub k: [f64; 2],
    /// Hardening rate a_i [1/rad].
    pub a: [f64; 2],
    /// Deflection at which each element reaches its stop [rad].
    pub max_def: f64,
}

impl Springs {
    /// The Gazebo plugin's defaults (see the module comment).
    pub const fn qbmove() -> Self {
        Springs {
            k: [SPRING_K_QB; 2],
            a: [SPRING_A_QB; 2],
            max_def: MAX_DEF_QB,
        }
    }

    /// Each element's deflection q − θ_i, saturated at the stop.
    #[inline]
    fn deflections(&self, q: f64, theta: &[f64; 2]) -> [f64; 2] {
        [0, 1].map(|i| (q - theta[i]).clamp(-self.max_def, self.max_def))
    }

    /// Torque of each element on the shaft; the motor i feels the opposite.
    #[inline]
    pub fn torques(&self, q: f64, theta: &[f64; 2]) -> [f64; 2] {
        let d = self.deflections(q, theta);
        [0, 1].map(|i| -self.k[i] * (self.a[i] * d[i]).sinh())
    }

    /// Total torque on the output shaft [N m].
    #[inline]
    pub fn shaft_torque(&self, q: f64, theta: &[f64; 2]) -> f64 {
        let t = self.torques(q, theta);
        t[0] + t[1]
    }

    /// The shaft's stiffness −∂τ/∂q [N m/rad]: the exact derivative of
    /// [`Springs::shaft_torque`], so an element past its stop contributes nothing (it is
    /// saturated, as in the plugin's torque; the plugin's own stiffness formula keeps the
    /// saturated cosh instead, which is not the derivative of its torque).
    #[inline]
    pub fn stiffness(&self, q: f64, theta: &[f64; 2]) -> f64 {
        (0..2)
            .filter(|&i| (q - theta[i]).abs() < self.max_def)
            .map(|i| self.a[i] * self.k[i] * (self.a[i] * (q - theta[i])).cosh())
            .sum()
    }

    /// Stiffness at the equilibrium for the preset p (motors at e ± p, shaft at e).
    pub fn stiffness_at_preset(&self, preset: f64) -> f64 {
        self.stiffness(0.0, &[preset, -preset])
    }

    /// The preset that gives `stiffness` at the equilibrium: the inverse of the strictly
    /// increasing [`Springs::stiffness_at_preset`] on [0, `preset_max`], by bisection (it
    /// covers unequal springs too, where no closed form exists). `None` outside the range.
    pub fn preset_for_stiffness(&self, stiffness: f64, preset_max: f64) -> Option<f64> {
        let (lo_s, hi_s) = (
            self.stiffness_at_preset(0.0),
            self.stiffness_at_preset(preset_max),
        );
        if !(lo_s..=hi_s).contains(&stiffness) {
            return None;
        }
        let (mut lo, mut hi) = (0.0, preset_max);
        // 60 halvings of at most 0.8 rad: below 1e-18 rad, i.e. to rounding.
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.stiffness_at_preset(mid) < stiffness {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    pub fn validate(&self) -> Result<(), String> {
        for (i, name) in ["1", "2"].iter().enumerate() {
            for (what, v) in [("spring_k", self.k[i]), ("spring_a", self.a[i])] {
                if !(v > 0.0 && v.is_finite()) {
                    return Err(format!("{what}{name} = {v} must be positive and finite"));
                }
            }
        }
        if !(self.max_def > 0.0 && self.max_def.is_finite()) {
            return Err(format!(
                "max_def = {} must be positive and finite",
                self.max_def
            ));
        }
        Ok(())
    }
}

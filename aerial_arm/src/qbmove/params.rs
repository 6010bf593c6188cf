//! The device's parameters. Defaults are the Gazebo plugin's published ones where it has
//! them (springs, motor inertia and damping, torque limit, position gain); the two that are
//! ours are marked.

use serde::{Deserialize, Serialize};

use super::spring::Springs;

/// Measurement rate of the device's encoders: the report's "state measurements at 500 Hz".
pub const RATE_MEAS: f64 = 500.0;

/// Default integration step of the motors' dynamics: 0.1 ms. The fastest mode is the PD loop
/// on the motor inertia (ω = √(kp / J) ≈ 104 rad/s at the defaults; the springs add at most
/// a k cosh(a max_def) ≈ 11 N m/rad, under 5 %), so ω h ≈ 0.01 and RK4's error per step
/// (ω h)⁵ / 120 is ~1e-12.
pub const DEFAULT_QB_STEP: f64 = 1e-4;

/// Motor inertia, viscous friction, position gain and torque limit: the plugin's values.
pub const JM_QB: f64 = 0.0233;
pub const BM_QB: f64 = 0.0019;
pub const KP_QB: f64 = 250.0;
pub const TAU_MAX_QB: f64 = 6.0;
/// 2 √(kp J), critically damped, to four digits (a test checks it).
pub const KD_QB: f64 = 4.827;
/// Our largest preset (see [`QbmoveParams::preset_max`]).
pub const PRESET_MAX_QB: f64 = 0.7;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct QbmoveParams {
    pub springs: Springs,
    /// Motor inertia, output side [kg m²] (plugin: `mot_i_J` = 0.0233).
    pub jm: f64,
    /// Motor viscous friction [N m s/rad] (plugin: `mot_i_D` = 0.0019).
    pub bm: f64,
    /// Position-loop proportional gain [N m/rad] (plugin: `ctrl_i_P` = 250).
    pub kp: f64,
    /// Position-loop derivative gain [N m s/rad]. **Ours**: 2 √(kp J) ≈ 4.83, a critically
    /// damped loop (≈ 10 ms). The plugin's 40 overdamps it to a 0.16 s dominant lag, too
    /// slow for the report's 4 Hz joint oscillation, which the real device follows.
    pub kd: f64,
    /// Motor torque limit [N m] (plugin: `mot_i_tauMax` = 6).
    pub tau_max: f64,
    /// Largest stiffness preset accepted [rad]. **Ours**: 0.7, leaving 0.1 rad of deflection
    /// before an element reaches its 0.8 rad stop at the stiffest setting (9.3 N m/rad).
    pub preset_max: f64,
    /// Encoder sample rate [Hz].
    pub rate_meas: f64,
    /// Integration step [s].
    pub max_step: f64,
}

impl QbmoveParams {
    pub const fn qbmove() -> Self {
        QbmoveParams {
            springs: Springs::qbmove(),
            jm: JM_QB,
            bm: BM_QB,
            kp: KP_QB,
            kd: KD_QB,
            tau_max: TAU_MAX_QB,
            preset_max: PRESET_MAX_QB,
            rate_meas: RATE_MEAS,
            max_step: DEFAULT_QB_STEP,
        }
    }

    /// The stiffness range at the equilibrium [N m/rad]: presets 0 and `preset_max`.
    pub fn stiffness_range(&self) -> (f64, f64) {
        (
            self.springs.stiffness_at_preset(0.0),
            self.springs.stiffness_at_preset(self.preset_max),
        )
    }

    /// Physical consistency, naming the FMI variable at fault.
    pub fn validate(&self) -> Result<(), String> {
        self.springs.validate()?;
        let positive = [
            ("motor_J", self.jm),
            ("kp_motor", self.kp),
            ("tau_max_motor", self.tau_max),
            ("rate_meas", self.rate_meas),
            ("integration_step", self.max_step),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be positive and finite"));
            }
        }
        for (name, v) in [("motor_D", self.bm), ("kd_motor", self.kd)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be non-negative and finite"));
            }
        }
        if !(self.preset_max > 0.0 && self.preset_max < self.springs.max_def) {
            return Err(format!(
                "preset_max = {} must be in (0, max_def = {}): at the stop the stiffness \
                 would vanish",
                self.preset_max, self.springs.max_def
            ));
        }
        if self.max_step > 1e-3 {
            return Err(format!(
                "integration_step = {} s must be at most 1e-3 s (the motors' PD loop is a \
                 ~100 rad/s mode)",
                self.max_step
            ));
        }
        Ok(())
    }
}

//! How the device is commanded. The firmware takes either the two motor references or an
//! equilibrium and a stiffness preset, and maps the latter as qbrobotics' plugin does:
//! θ_ref,1 = e + p, θ_ref,2 = e − p. We add the stiffness itself as a command (the preset
//! that gives it at the equilibrium, from the spring model): what a torque bridge wants.

use serde::{Deserialize, Serialize};

use super::params::QbmoveParams;

/// Largest motor reference accepted [rad]. The qbmove's motors turn through a few turns of
/// their multi-turn encoder; ±π is our bound, so that a reference past it (a unit error,
/// degrees for radians) is refused rather than wound up.
pub const MOTOR_REF_MAX: f64 = std::f64::consts::PI;

/// The stiffness command by default [N m/rad], near the stiff end of the presets' range
/// (0.034 to 9.3 N m/rad with the plugin's springs).
pub const STIFFNESS_REF_DEFAULT: f64 = 8.0;

/// One command, as set on the FMU's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Command {
    /// `command_mode` = 0: the motor references [rad].
    Motors([f64; 2]),
    /// `command_mode` = 1: the equilibrium e [rad] and the preset p [rad].
    EqPreset { eq: f64, preset: f64 },
    /// `command_mode` = 2: the equilibrium e [rad] and the stiffness at it [N m/rad].
    EqStiffness { eq: f64, stiffness: f64 },
}

impl Command {
    /// The motor references, or why the command is not one the device can take (naming the
    /// FMI input at fault).
    pub fn motor_refs(&self, p: &QbmoveParams) -> Result<[f64; 2], String> {
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be finite"))
            }
        };
        let refs = match *self {
            Command::Motors(r) => {
                finite("motor_ref_1", r[0])?;
                finite("motor_ref_2", r[1])?;
                r
            }
            Command::EqPreset { eq, preset } => {
                finite("theta_eq", eq)?;
                finite("preset", preset)?;
                if !(0.0..=p.preset_max).contains(&preset) {
                    return Err(format!(
                        "preset = {preset} rad must be in [0, preset_max = {}] rad",
                        p.preset_max
                    ));
                }
                [eq + preset, eq - preset]
            }
            Command::EqStiffness { eq, stiffness } => {
                finite("theta_eq", eq)?;
                finite("stiffness_ref", stiffness)?;
                let (lo, hi) = p.stiffness_range();
                let preset = p
                    .springs
                    .preset_for_stiffness(stiffness, p.preset_max)
                    .ok_or_else(|| {
                        format!(
                            "stiffness_ref = {stiffness} N.m/rad is outside the device's \
                             range [{lo:.6}, {hi:.6}] N.m/rad (presets 0 to preset_max = {})",
                            p.preset_max
                        )
                    })?;
                [eq + preset, eq - preset]
            }
        };
        for (name, r) in ["motor_ref_1", "motor_ref_2"].iter().zip(refs) {
            if r.abs() > MOTOR_REF_MAX {
                return Err(format!(
                    "{name} = {r} rad (from the command) is beyond the motors' ±{MOTOR_REF_MAX} rad"
                ));
            }
        }
        Ok(refs)
    }
}

//! Everything that defines one controller run, its documented defaults and its validation.
//! Error messages name the FMI parameter (interface.md), so the FMU adaptor can pass them on.

use serde::{Deserialize, Serialize};

use super::gains::validate_pole;
use super::reference::{OSC_PEAK_TIME, OSC_PERIOD};
use crate::params::Params;

/// LC poles [rad/s] for (x1, z1, θ12), each of multiplicity four. Why these values: see
/// the module documentation of `control` (tuned with 30 Hz positions, 1 ms control step).
pub const DEFAULT_LC_POLES: [f64; 3] = [-5.0, -10.0, -8.0];

/// TG poles [rad/s] for (x1, z1, θ12), each of multiplicity four. The positions are shaped
/// slowly (a 1 m step of x1_ref peaks at 0.13 λ² ≈ 3.3 m/s²); θ12 faster so that the
/// link-oscillation reference at 24.6 rad/s passes with a moderate gain correction.
pub const DEFAULT_TG_POLES: [f64; 3] = [-5.0, -5.0, -20.0];

/// Below this thrust [N] the u_r column of the decoupling matrix is regularized.
pub const DEFAULT_U_T_FLOOR: f64 = 1.0;

/// Which desired trajectory the TG is driven with (FMI `trajectory`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Trajectory {
    /// 0: hold the desired start pose.
    Hold,
    /// 1: the aerial-grasp composite trajectory of report Sec. II-A.
    Grasp,
    /// 2: the high-speed link oscillation of report Sec. II-B, position held.
    Oscillation,
    /// 3: follow the `x1_ref`, `z1_ref`, `theta12_ref` inputs.
    External,
}

impl Trajectory {
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            0 => Ok(Trajectory::Hold),
            1 => Ok(Trajectory::Grasp),
            2 => Ok(Trajectory::Oscillation),
            3 => Ok(Trajectory::External),
            _ => Err(format!(
                "trajectory = {code} must be 0 (hold), 1 (aerial grasp), 2 (link oscillation) \
                 or 3 (follow x1_ref, z1_ref, theta12_ref)"
            )),
        }
    }

    pub fn code(self) -> i32 {
        self as i32
    }
}

/// The steps and plateaus of trajectory 1, relative to the desired start pose; how they
/// are shaped and why these defaults: [`super::reference`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspShape {
    /// `grasp_x_travel` [m]: the x1 step at t = 0.
    pub x_travel: f64,
    /// `grasp_z_amplitude` [m]: z1's plateau from t = 0 to t_g (positive: down).
    pub z_amplitude: f64,
    /// `grasp_z_after` [m]: z1's plateau from t_g on (negative: above the start).
    pub z_after: f64,
    /// `grasp_theta12_amplitude` [rad]: θ12's plateau from t = 0, reached before t_g.
    pub theta12_amplitude: f64,
}

/// Trajectory 2's θ12 sinusoid.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Oscillation {
    /// `osc_period` [s]; the report's free-swing period of Table I's Case-E arm, 0.255 s.
    pub period: f64,
    /// `osc_amplitude` [rad] of the desired θ12 after the ramp. The report's 0.2 rad: its
    /// Fig. 5 insets (θ12 maxima 0.18–0.22 rad, θ̇12 4.8–5.1 rad/s = 0.2 · 2π/0.255).
    pub amplitude: f64,
    /// `osc_ramp` [s]: the amplitude grows linearly from 0 over this time from t = 0.
    pub ramp: f64,
    /// `osc_peak_time` [s]: θ12_d − θ12_d0 = a(t) cos(2π (t − peak_time)/period).
    pub peak_time: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerConfig {
    /// The controller's model (its nominal, possibly wrong, belief about the plant).
    pub model: Params,
    pub trajectory: Trajectory,
    /// `x1_d0`, `z1_d0`, `theta12_d0`: where the TG starts (trajectories 0, 2, 3) and the
    /// offset of trajectory 1.
    pub desired_start: [f64; 3],
    /// `t_g` [s]: the grasp instant (model switch, and the timing of trajectory 1).
    pub t_g: f64,
    /// `m_o` [kg]: the object mass the controller assumes when `known_object_mass`.
    pub m_o: f64,
    /// `known_object_mass`: switch the model to `model.after_grasp(m_o)` at t_g.
    pub known_object_mass: bool,
    pub grasp_shape: GraspShape,
    pub oscillation: Oscillation,
    /// `lc_pole_x1`, `lc_pole_z1`, `lc_pole_theta12` [rad/s].
    pub lc_poles: [f64; 3],
    /// `tg_pole_x1`, `tg_pole_z1`, `tg_pole_theta12` [rad/s].
    pub tg_poles: [f64; 3],
    /// `u_t_floor` [N].
    pub u_t_floor: f64,
}

pub const LC_POLE_NAMES: [&str; 3] = ["lc_pole_x1", "lc_pole_z1", "lc_pole_theta12"];
pub const TG_POLE_NAMES: [&str; 3] = ["tg_pole_x1", "tg_pole_z1", "tg_pole_theta12"];

impl ControllerConfig {
    /// Table I model, trajectory 0 at the origin, the report's grasp and oscillation
    /// scenarios as read from its figures (the defaults of trajectories 1 and 2), and the
    /// default poles (`const`, for the FMU variable tables).
    pub const fn nominal(elastic_joint: bool) -> Self {
        ControllerConfig {
            model: Params::nominal(elastic_joint),
            trajectory: Trajectory::Hold,
            desired_start: [0.0; 3],
            t_g: 2.67,
            m_o: 0.5,
            known_object_mass: false,
            grasp_shape: GraspShape {
                x_travel: 10.0,
                z_amplitude: 0.36,
                z_after: -0.4,
                theta12_amplitude: 0.5,
            },
            oscillation: Oscillation {
                period: OSC_PERIOD,
                amplitude: 0.2,
                ramp: 3.0,
                peak_time: OSC_PEAK_TIME,
            },
            lc_poles: DEFAULT_LC_POLES,
            tg_poles: DEFAULT_TG_POLES,
            u_t_floor: DEFAULT_U_T_FLOOR,
        }
    }

    /// Consistency of every parameter, naming the FMI variable at fault.
    pub fn validate(&self) -> Result<(), String> {
        self.model.validate()?;
        for (name, pole) in LC_POLE_NAMES.iter().zip(self.lc_poles) {
            validate_pole(name, pole)?;
        }
        for (name, pole) in TG_POLE_NAMES.iter().zip(self.tg_poles) {
            validate_pole(name, pole)?;
        }
        let finite = [
            ("x1_d0", self.desired_start[0]),
            ("z1_d0", self.desired_start[1]),
            ("theta12_d0", self.desired_start[2]),
            ("t_g", self.t_g),
            ("m_o", self.m_o),
            ("grasp_x_travel", self.grasp_shape.x_travel),
            ("grasp_z_amplitude", self.grasp_shape.z_amplitude),
            ("grasp_z_after", self.grasp_shape.z_after),
            (
                "grasp_theta12_amplitude",
                self.grasp_shape.theta12_amplitude,
            ),
            ("osc_amplitude", self.oscillation.amplitude),
            ("osc_peak_time", self.oscillation.peak_time),
        ];
        for (name, value) in finite {
            if !value.is_finite() {
                return Err(format!("{name} = {value} must be finite"));
            }
        }
        if !(self.u_t_floor > 0.0 && self.u_t_floor.is_finite()) {
            return Err(format!(
                "u_t_floor = {} N must be positive and finite",
                self.u_t_floor
            ));
        }
        if self.known_object_mass {
            if self.m_o < 0.0 {
                return Err(format!("m_o = {} kg must be non-negative", self.m_o));
            }
            self.model.after_grasp(self.m_o).validate().map_err(|e| {
                format!("controller model after the grasp (m_o = {}): {e}", self.m_o)
            })?;
        }
        match self.trajectory {
            Trajectory::Grasp if self.t_g <= 0.0 => Err(format!(
                "t_g = {} s must be positive for trajectory = 1 (the grasp happens after the start)",
                self.t_g
            )),
            Trajectory::Oscillation => {
                let osc = &self.oscillation;
                if !(osc.period > 0.0 && osc.period.is_finite()) {
                    return Err(format!(
                        "osc_period = {} s must be positive and finite",
                        osc.period
                    ));
                }
                if !(osc.ramp >= 0.0 && osc.ramp.is_finite()) {
                    return Err(format!(
                        "osc_ramp = {} s must be non-negative and finite",
                        osc.ramp
                    ));
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_is_valid_and_each_bad_parameter_is_named() {
        for elastic in [false, true] {
            assert!(ControllerConfig::nominal(elastic).validate().is_ok());
        }
        let mut c = ControllerConfig::nominal(true);
        c.lc_poles[2] = 1.0;
        assert!(c.validate().unwrap_err().contains("lc_pole_theta12"));
        let mut c = ControllerConfig::nominal(true);
        c.tg_poles[0] = 0.0;
        assert!(c.validate().unwrap_err().contains("tg_pole_x1"));
        let mut c = ControllerConfig::nominal(true);
        c.model.ke = 0.0;
        assert!(c.validate().unwrap_err().contains("ke"));
        let mut c = ControllerConfig::nominal(false);
        c.model.m2 = -1.0;
        assert!(c.validate().unwrap_err().contains("m2"));
        let mut c = ControllerConfig::nominal(false);
        c.u_t_floor = 0.0;
        assert!(c.validate().unwrap_err().contains("u_t_floor"));
        let mut c = ControllerConfig::nominal(false);
        c.trajectory = Trajectory::Oscillation;
        c.oscillation.period = 0.0;
        assert!(c.validate().unwrap_err().contains("osc_period"));
        let mut c = ControllerConfig::nominal(false);
        c.known_object_mass = true;
        c.m_o = -0.1;
        assert!(c.validate().unwrap_err().contains("m_o"));
        assert!(
            Trajectory::from_code(4)
                .unwrap_err()
                .contains("trajectory = 4")
        );
        for code in 0..4 {
            assert_eq!(Trajectory::from_code(code).unwrap().code(), code);
        }
    }
}

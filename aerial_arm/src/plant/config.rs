//! Everything that defines one plant run, and its consistency check.
//!
//! Error messages name the offending quantity by its FMI variable name (interface.md), so the
//! FMU adaptor can pass them to the user unchanged.

use serde::{Deserialize, Serialize};

use crate::params::Params;

/// Default upper bound on the integrator's step: 0.25 ms. RK4's phase error per step on a
/// mode ω is (ω h)⁵ / 120; the fastest mode of the nominal system (the Case-E joint at
/// ke = 50 N m/rad, ω ≈ 62 rad/s) has ω h ≈ 0.015, which keeps a 10 s run within ~3e-7 rad
/// of phase and its energy within ~4e-9 relative (figures in `plant/tests/`), while a 1 ms
/// communication step costs only four RK4 steps (≈ 0.7 µs). Four times coarser (1 ms) is
/// 256 times less accurate.
/// Bounds that keep a step's work finite: every sample instant and every RK4 substep is a
/// unit of work, so a 1e300 Hz sensor or a 1e-308 s integration step would never finish.
/// 100 kHz sensors and 0.1 µs substeps are far beyond any physical use of this model; 10 ms
/// is where RK4 stops resolving the stiffest joint mode (ke = 50).
pub const MAX_SENSOR_RATE: f64 = 1e5;
pub const MIN_MAX_STEP: f64 = 1e-7;
pub const MAX_MAX_STEP: f64 = 1e-2;

pub const DEFAULT_MAX_STEP: f64 = 2.5e-4;

/// The rate at which noise is redrawn when noise is on but sampling is off: the report's
/// 1 kHz dynamics rate. Drawing per communication step instead would make the noise depend on
/// the host's step.
pub const NOISE_REDRAW_RATE: f64 = 1000.0;

/// The report's sensor rates [Hz]: a camera-like rate for positions and linear velocities,
/// the IMU's and encoders' for angles and angular rates.
pub const REPORT_RATE_POS: f64 = 30.0;
pub const REPORT_RATE_ATT: f64 = 500.0;

/// Actuator limits: hard clamps applied before the dynamics see the inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    pub enabled: bool,
    pub u_t_min: f64,
    pub u_t_max: f64,
    /// Symmetric bound on the PVTOL torque u_r.
    pub u_r_max: f64,
    /// Symmetric bound on the motor torque τ.
    pub tau_max: f64,
}

impl Limits {
    /// Table I: u_t ∈ [0, 128] N, u_r ∈ [−3, 3] N m, τ ∈ [−5, 5] N m (`const`, so FMU
    /// variable tables can take their start values from it).
    pub const fn table_one() -> Self {
        Limits {
            enabled: true,
            u_t_min: 0.0,
            u_t_max: 128.0,
            u_r_max: 3.0,
            tau_max: 5.0,
        }
    }

    /// The inputs the actuators actually deliver.
    #[inline]
    pub fn apply(&self, u: [f64; 3]) -> [f64; 3] {
        if !self.enabled {
            return u;
        }
        [
            u[0].clamp(self.u_t_min, self.u_t_max),
            u[1].clamp(-self.u_r_max, self.u_r_max),
            u[2].clamp(-self.tau_max, self.tau_max),
        ]
    }

    fn validate(&self) -> Result<(), String> {
        finite(&[
            ("u_t_min", self.u_t_min),
            ("u_t_max", self.u_t_max),
            ("u_r_max", self.u_r_max),
            ("tau_max", self.tau_max),
        ])?;
        if !self.enabled {
            return Ok(());
        }
        if self.u_t_min > self.u_t_max {
            return Err(format!(
                "u_t_min = {} must not exceed u_t_max = {}",
                self.u_t_min, self.u_t_max
            ));
        }
        for (name, value) in [("u_r_max", self.u_r_max), ("tau_max", self.tau_max)] {
            if value < 0.0 {
                return Err(format!("{name} = {value} must be non-negative"));
            }
        }
        Ok(())
    }
}

/// The aerial grasp of report Sec. II-A: an object of mass `m_o` at rest is attached to the
/// end effector at `t_g`, with an impact lasting `t_i`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grasp {
    pub t_g: f64,
    /// Zero is allowed (a grasp of nothing: no impact, the parameters only go through the
    /// report's J2 formula); negative is not.
    pub m_o: f64,
    pub t_i: f64,
}

impl Grasp {
    /// Table I: t_g = 2.67 s, m_o = 0.5 kg, T_i = 0.01 s.
    pub const fn table_one() -> Self {
        Grasp {
            t_g: 2.67,
            m_o: 0.5,
            t_i: 0.01,
        }
    }

    fn validate(&self, params: &Params) -> Result<(), String> {
        finite(&[("t_g", self.t_g), ("m_o", self.m_o), ("T_i", self.t_i)])?;
        if self.m_o < 0.0 {
            return Err(format!("m_o = {} must be non-negative", self.m_o));
        }
        if self.t_i <= 0.0 {
            return Err(format!("T_i = {} must be positive", self.t_i));
        }
        params
            .after_grasp(self.m_o)
            .validate()
            .map_err(|e| format!("after the grasp (m_o = {}): {e}", self.m_o))
    }
}

/// Table II's noise levels, as 3-sigma values (the report's convention).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseLevels {
    /// x1, z1 [m].
    pub pos: f64,
    /// ẋ1, ż1 [m/s].
    pub vel: f64,
    /// θ1 [rad].
    pub theta1: f64,
    /// θ̇1 [rad/s].
    pub theta1_dot: f64,
    /// θ12 and θ1m [rad] (encoders are better than the attitude estimate).
    pub joint: f64,
    /// θ̇12 and θ̇1m [rad/s].
    pub joint_dot: f64,
}

impl NoiseLevels {
    pub const fn table_two() -> Self {
        NoiseLevels {
            pos: 0.01,
            vel: 0.02,
            theta1: 0.01,
            theta1_dot: 0.02,
            joint: 0.001,
            joint_dot: 0.002,
        }
    }

    /// Per-channel standard deviations σ = (3σ) / 3, in the measured-state order.
    pub fn sigma(&self) -> [f64; 10] {
        let s = |three_sigma: f64| three_sigma / 3.0;
        [
            s(self.pos),
            s(self.pos),
            s(self.theta1),
            s(self.joint),
            s(self.joint),
            s(self.vel),
            s(self.vel),
            s(self.theta1_dot),
            s(self.joint_dot),
            s(self.joint_dot),
        ]
    }
}

/// The FMI parameter that sets each measured channel's noise level.
const SIGMA_PARAMETER: [&str; 10] = [
    "noise_pos",
    "noise_pos",
    "noise_theta1",
    "noise_joint",
    "noise_joint",
    "noise_vel",
    "noise_vel",
    "noise_theta1_dot",
    "noise_joint_dot",
    "noise_joint_dot",
];

/// The measurement model: sample-and-hold at two rates and additive Gaussian noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorConfig {
    pub noise_enabled: bool,
    pub seed: u64,
    pub sampling_enabled: bool,
    /// Positions and linear velocities [Hz] (a camera-like rate; report: 30 Hz).
    pub rate_pos: f64,
    /// Angles and angular rates [Hz] (IMU and encoders; report: 500 Hz).
    pub rate_att: f64,
    /// Standard deviation of each measured channel, in the order
    /// x1, z1, θ1, θ12, θ1m, ẋ1, ż1, θ̇1, θ̇12, θ̇1m.
    pub sigma: [f64; 10],
}

impl SensorConfig {
    /// Ideal sensors (no noise, no sampling) with the report's rates and Table II levels
    /// ready to be switched on.
    pub fn ideal() -> Self {
        SensorConfig {
            noise_enabled: false,
            seed: 0,
            sampling_enabled: false,
            rate_pos: REPORT_RATE_POS,
            rate_att: REPORT_RATE_ATT,
            sigma: NoiseLevels::table_two().sigma(),
        }
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        finite(&[("rate_pos", self.rate_pos), ("rate_att", self.rate_att)])?;
        if self.sampling_enabled {
            for (name, rate) in [("rate_pos", self.rate_pos), ("rate_att", self.rate_att)] {
                if !(rate > 0.0 && rate <= MAX_SENSOR_RATE) {
                    return Err(format!(
                        "{name} = {rate} Hz must be in (0, {MAX_SENSOR_RATE}] when \
                         sampling_enabled = true"
                    ));
                }
            }
        }
        for (sigma, name) in self.sigma.iter().zip(SIGMA_PARAMETER) {
            if !(*sigma >= 0.0 && sigma.is_finite()) {
                return Err(format!(
                    "{name} = {} (3-sigma) must be non-negative and finite",
                    3.0 * sigma
                ));
            }
        }
        Ok(())
    }
}

/// Initial-state FMI names, in the order of `q` then `q̇`.
const INITIAL_NAMES: [&str; 10] = [
    "x1_0",
    "z1_0",
    "theta1_0",
    "theta12_0",
    "theta1m_0",
    "x1_dot_0",
    "z1_dot_0",
    "theta1_dot_0",
    "theta12_dot_0",
    "theta1m_dot_0",
];

/// One plant run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantConfig {
    /// The true parameters (before any grasp).
    pub params: Params,
    pub limits: Limits,
    /// `None`: no grasp during the run.
    pub grasp: Option<Grasp>,
    pub sensors: SensorConfig,
    /// Initial (q, q̇), q = [x1, z1, θ1, θ12, θ1m]. In Case-R θ1m and θ̇1m are ignored and
    /// set to θ12 and θ̇12 (the motor is rigidly geared to the link).
    pub initial: ([f64; 5], [f64; 5]),
    /// Upper bound on the integrator's step [s] (FMI `integration_step`).
    pub max_step: f64,
}

impl PlantConfig {
    /// Table I parameters and limits, no grasp, ideal sensors, at rest at the origin.
    pub fn nominal(elastic_joint: bool) -> Self {
        PlantConfig {
            params: Params::nominal(elastic_joint),
            limits: Limits::table_one(),
            grasp: None,
            sensors: SensorConfig::ideal(),
            initial: ([0.0; 5], [0.0; 5]),
            max_step: DEFAULT_MAX_STEP,
        }
    }

    /// Physical and numerical consistency, naming the offending FMI variable.
    pub fn validate(&self) -> Result<(), String> {
        self.params.validate()?;
        self.limits.validate()?;
        if let Some(grasp) = &self.grasp {
            grasp.validate(&self.params)?;
        }
        self.sensors.validate()?;
        let (q, qd) = &self.initial;
        for (value, name) in q.iter().chain(qd.iter()).zip(INITIAL_NAMES) {
            finite(&[(name, *value)])?;
        }
        if !(MIN_MAX_STEP..=MAX_MAX_STEP).contains(&self.max_step) {
            return Err(format!(
                "integration_step = {} s must be in [{MIN_MAX_STEP}, {MAX_MAX_STEP}] s",
                self.max_step
            ));
        }
        Ok(())
    }

    /// Angular frequency [rad/s] of the Case-E joint mode with the base free: the link's
    /// free-floating inertia and the rotor on either side of the spring. `None` in Case-R.
    /// RK4 loses accuracy as ω h approaches 1 and is unstable beyond ω h ≈ 2.8, so this is
    /// what `max_step` must resolve.
    pub fn joint_frequency(&self) -> Option<f64> {
        let p = &self.params;
        if !p.elastic_joint {
            return None;
        }
        let d2_sq = p.d2x * p.d2x + p.d2z * p.d2z;
        let link = p.ml() - p.m2 * p.m2 * d2_sq / p.ms();
        Some((p.ke * (1.0 / link + 1.0 / p.jm)).sqrt())
    }
}

fn finite(values: &[(&str, f64)]) -> Result<(), String> {
    for (name, value) in values {
        if !value.is_finite() {
            return Err(format!("{name} = {value} must be finite"));
        }
    }
    Ok(())
}

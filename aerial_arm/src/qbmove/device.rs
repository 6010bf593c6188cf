//! The device's dynamics: each motor i, of inertia J on the output side of its gearbox,
//!
//!   J θ̈_i = sat(kp (r_i − θ_i) − kd θ̇_i, ±τ_max) − b θ̇_i − τ_i(q, θ_i),
//!
//! where τ_i is spring i's torque on the shaft (the motor feels its opposite) and r_i the
//! motor reference. The output shaft is the link's, simulated by the plant: over one
//! communication step its angle is taken as q(t) + q̇(t) s (the inputs' first-order hold;
//! the plant receives the resulting torque, and the stiffness to extrapolate it).
//!
//! Motor angles are relative to the housing; the housing's own rotation (the PVTOL's θ̈1)
//! does not enter the motors' equations: a choice, as the rotors' absolute inertia J is
//! already the gearbox-reflected one and θ̈1 stays small near hover.

use serde::{Deserialize, Serialize};

use super::command::Command;
use super::params::QbmoveParams;

/// Instants closer than this are one (as the plant's sensors do).
const SNAP: f64 = 1e-12;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Qbmove {
    params: QbmoveParams,
    theta: [f64; 2],
    omega: [f64; 2],
    refs: [f64; 2],
    time: f64,
    /// Held samples: motor 1, motor 2, output shaft [rad].
    measured: [f64; 3],
    /// Index of the next sample instant k / rate_meas.
    next_sample: f64,
}

impl Qbmove {
    /// The device at `start_time` with both motors at rest at the references `command`
    /// gives, the shaft at `q`; the first sample is taken here.
    pub fn new(
        params: QbmoveParams,
        command: Command,
        q: f64,
        start_time: f64,
    ) -> Result<Self, String> {
        params.validate()?;
        if !start_time.is_finite() {
            return Err(format!("start time = {start_time} must be finite"));
        }
        let refs = command.motor_refs(&params)?;
        let mut dev = Qbmove {
            params,
            theta: refs,
            omega: [0.0; 2],
            refs,
            time: start_time,
            measured: [refs[0], refs[1], q],
            next_sample: (start_time * params.rate_meas + SNAP).floor() + 1.0,
        };
        dev.measured = dev.sample(q);
        Ok(dev)
    }

    pub fn params(&self) -> &QbmoveParams {
        &self.params
    }

    /// Motor angles [rad] and rates [rad/s].
    pub fn motors(&self) -> ([f64; 2], [f64; 2]) {
        (self.theta, self.omega)
    }

    /// The references in force (after the command map).
    pub fn refs(&self) -> [f64; 2] {
        self.refs
    }

    /// Torque on the output shaft with the shaft at `q` [N m].
    pub fn torque(&self, q: f64) -> f64 {
        self.params.springs.shaft_torque(q, &self.theta)
    }

    /// Stiffness −∂τ/∂q with the shaft at `q` [N m/rad].
    pub fn stiffness(&self, q: f64) -> f64 {
        self.params.springs.stiffness(q, &self.theta)
    }

    /// Motor torques the PD loops command now (after the limit) [N m].
    pub fn motor_torques(&self) -> [f64; 2] {
        let p = &self.params;
        [0, 1].map(|i| {
            (p.kp * (self.refs[i] - self.theta[i]) - p.kd * self.omega[i])
                .clamp(-p.tau_max, p.tau_max)
        })
    }

    /// The encoders' held samples: motor 1, motor 2, shaft [rad].
    pub fn measured(&self) -> [f64; 3] {
        self.measured
    }

    fn sample(&self, q: f64) -> [f64; 3] {
        [self.theta[0], self.theta[1], q]
    }

    /// Advance from `t` to `t + h` with the command held and the shaft at q + q̇ s; every
    /// sample instant inside the step is an integration boundary.
    pub fn step(
        &mut self,
        t: f64,
        h: f64,
        command: Command,
        q: f64,
        q_dot: f64,
    ) -> Result<(), String> {
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(format!("invalid step from t = {t} by h = {h}"));
        }
        for (name, v) in [("q_link", q), ("q_link_dot", q_dot)] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        if h / self.params.max_step > 1e8 {
            return Err(format!(
                "a step of h = {h} s needs more than 1e8 integration steps"
            ));
        }
        self.refs = command.motor_refs(&self.params)?;
        let t_end = t + h;
        let period = 1.0 / self.params.rate_meas;
        let mut now = t;
        while now < t_end - SNAP {
            let sample_at = self.next_sample * period;
            let next = (now + self.params.max_step).min(sample_at).min(t_end);
            let next = if t_end - next < SNAP { t_end } else { next };
            self.rk4(now - t, next - now, q, q_dot);
            now = next;
            if (now - sample_at).abs() < SNAP {
                self.measured = self.sample(q + q_dot * (now - t));
                self.next_sample += 1.0;
            }
        }
        if self
            .theta
            .iter()
            .chain(self.omega.iter())
            .any(|v| !v.is_finite())
        {
            return Err(format!(
                "the motors' state became non-finite at t = {t_end}"
            ));
        }
        self.time = t_end;
        Ok(())
    }

    /// Motor accelerations with the shaft at `q`.
    #[inline]
    fn accelerations(&self, theta: &[f64; 2], omega: &[f64; 2], q: f64) -> [f64; 2] {
        let p = &self.params;
        let spring = p.springs.torques(q, theta);
        [0, 1].map(|i| {
            let u =
                (p.kp * (self.refs[i] - theta[i]) - p.kd * omega[i]).clamp(-p.tau_max, p.tau_max);
            (u - p.bm * omega[i] - spring[i]) / p.jm
        })
    }

    /// One RK4 step of the motors, the shaft at q + q̇ (s0 + ·).
    fn rk4(&mut self, s0: f64, h: f64, q: f64, q_dot: f64) {
        let shaft = |s: f64| q + q_dot * (s0 + s);
        let along = |x: &[f64; 2], dx: &[f64; 2], s: f64| [x[0] + s * dx[0], x[1] + s * dx[1]];
        let (x, v) = (self.theta, self.omega);
        let a1 = self.accelerations(&x, &v, shaft(0.0));
        let (x2, v2) = (along(&x, &v, 0.5 * h), along(&v, &a1, 0.5 * h));
        let a2 = self.accelerations(&x2, &v2, shaft(0.5 * h));
        let (x3, v3) = (along(&x, &v2, 0.5 * h), along(&v, &a2, 0.5 * h));
        let a3 = self.accelerations(&x3, &v3, shaft(0.5 * h));
        let (x4, v4) = (along(&x, &v3, h), along(&v, &a3, h));
        let a4 = self.accelerations(&x4, &v4, shaft(h));
        let w = h / 6.0;
        self.theta = [0, 1].map(|i| x[i] + w * (v[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]));
        self.omega = [0, 1].map(|i| v[i] + w * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]));
    }
}

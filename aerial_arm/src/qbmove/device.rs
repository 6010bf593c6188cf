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
//!
//! The encoders (motor 1, motor 2, shaft; angles and rates) are sampled and held at
//! `rate_meas`; with [`EncoderNoise::enabled`] each sample carries seeded Gaussian noise of
//! Table II's encoder levels, drawn by the plant's own sensor code
//! (`crate::plant::sensors`) so that both devices share one noise model.

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::command::Command;
use super::params::QbmoveParams;
use crate::plant::NoiseLevels;
use crate::plant::sensors::{MAX_SAMPLE_INDEX, gaussian, noise_stream};

/// The stream of the seed the encoders draw from: the plant's sensors draw from streams 0
/// and 1 of theirs, so a plant and a device given the same seed do not share draws.
const NOISE_STREAM: u64 = 2;

/// The encoders' noise: on or off, its seed, and its standard deviations.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EncoderNoise {
    pub enabled: bool,
    pub seed: u64,
    /// σ of the three angle channels [rad].
    pub sigma_angle: f64,
    /// σ of the three rate channels [rad/s].
    pub sigma_rate: f64,
}

impl EncoderNoise {
    /// Table II's encoder levels (3σ = 0.001 rad and 0.002 rad/s, the plant's `noise_joint`
    /// and `noise_joint_dot`: the Qbmove's encoders are the arm's joint encoders), on or off.
    pub fn table_two(enabled: bool, seed: u64) -> Self {
        let levels = NoiseLevels::table_two();
        EncoderNoise {
            enabled,
            seed,
            sigma_angle: levels.joint / 3.0,
            sigma_rate: levels.joint_dot / 3.0,
        }
    }
}

/// Instants closer than this are one (as the plant's sensors do).
const SNAP: f64 = 1e-12;

/// The index of the first sample instant strictly after `time`, or why there is none.
fn first_sample_after(time: f64, rate: f64) -> Result<f64, String> {
    if !time.is_finite() {
        return Err(format!("time = {time} must be finite"));
    }
    if time * rate >= MAX_SAMPLE_INDEX {
        return Err(format!(
            "t = {time} s is beyond the encoders' clock at {rate} Hz (its sample index would \
             pass 2^52, where consecutive instants are no longer distinct)"
        ));
    }
    Ok((time * rate + SNAP).floor() + 1.0)
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Qbmove {
    params: QbmoveParams,
    theta: [f64; 2],
    omega: [f64; 2],
    refs: [f64; 2],
    time: f64,
    /// Held samples: motor 1, motor 2, output shaft [rad], then their rates [rad/s].
    measured: [f64; 6],
    noise: EncoderNoise,
    rng: ChaCha8Rng,
    /// Index of the next sample instant k / rate_meas.
    next_sample: f64,
}

impl Qbmove {
    /// The device at `start_time` with both motors at rest at the references `command`
    /// gives, the shaft at `q` and at rest, noiseless encoders; the first sample is taken
    /// here.
    pub fn new(
        params: QbmoveParams,
        command: Command,
        q: f64,
        start_time: f64,
    ) -> Result<Self, String> {
        Self::with_encoders(
            params,
            EncoderNoise::table_two(false, 0),
            command,
            (q, 0.0),
            start_time,
        )
    }

    /// As [`Qbmove::new`], with the shaft at `shaft` = (q, q̇) and the encoders' `noise`.
    pub fn with_encoders(
        params: QbmoveParams,
        noise: EncoderNoise,
        command: Command,
        shaft: (f64, f64),
        start_time: f64,
    ) -> Result<Self, String> {
        let (q, q_dot) = shaft;
        params.validate()?;
        let next_sample =
            first_sample_after(start_time, params.rate_meas).map_err(|e| format!("start {e}"))?;
        let refs = command.motor_refs(&params)?;
        let mut dev = Qbmove {
            params,
            theta: refs,
            omega: [0.0; 2],
            refs,
            time: start_time,
            measured: [refs[0], refs[1], q, 0.0, 0.0, q_dot],
            next_sample,
            noise,
            rng: noise_stream(noise.seed, NOISE_STREAM),
        };
        dev.sample(q, q_dot);
        Ok(dev)
    }

    /// For a device restored from bytes: valid parameters, a finite state, and an encoder
    /// clock whose next sample is the first after the device's time (as `new` and `step`
    /// leave it), so that a doctored one cannot make a step sample without end.
    pub fn check_restored(&self) -> Result<(), String> {
        self.params.validate()?;
        let expected = first_sample_after(self.time, self.params.rate_meas)?;
        if (self.next_sample - expected).abs() > 1.0 {
            return Err(format!(
                "the encoders' clock (sample {}) does not belong to a device at t = {} s",
                self.next_sample, self.time
            ));
        }
        let mut state = self.theta.iter().chain(&self.omega).chain(&self.refs);
        if !state.all(|x| x.is_finite()) || !self.measured.iter().all(|x| x.is_finite()) {
            return Err("the restored motors or encoders are not finite".to_string());
        }
        Ok(())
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

    /// The encoders' held samples: motor 1, motor 2, shaft [rad], then motor 1, motor 2,
    /// shaft rates [rad/s].
    pub fn measured(&self) -> [f64; 6] {
        self.measured
    }

    /// The encoders' noise.
    pub fn noise(&self) -> &EncoderNoise {
        &self.noise
    }

    /// Takes a sample with the shaft at `q`, `q_dot`: the truth, plus one draw per channel
    /// in channel order when the noise is on (off, the truth itself, bit for bit).
    fn sample(&mut self, q: f64, q_dot: f64) {
        self.measured = [
            self.theta[0],
            self.theta[1],
            q,
            self.omega[0],
            self.omega[1],
            q_dot,
        ];
        if self.noise.enabled {
            for (i, m) in self.measured.iter_mut().enumerate() {
                let sigma = if i < 3 {
                    self.noise.sigma_angle
                } else {
                    self.noise.sigma_rate
                };
                *m += gaussian(&mut self.rng, sigma);
            }
        }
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
                self.sample(q + q_dot * (now - t), q_dot);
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

#[cfg(test)]
mod restore_tests {
    use super::*;

    #[test]
    fn a_start_past_the_encoders_clock_and_a_doctored_clock_are_refused() {
        let p = QbmoveParams::qbmove();
        let cmd = Command::EqStiffness {
            eq: 0.0,
            stiffness: 5.0,
        };
        // 1e15 s at 500 Hz is sample 5e17 > 2^52: `next_sample += 1.0` would stand still.
        let err = Qbmove::new(p, cmd, 0.0, 1e15).unwrap_err();
        assert!(err.contains("2^52"), "{err}");
        let dev = Qbmove::new(p, cmd, 0.0, 2.0).unwrap();
        assert_eq!(dev.check_restored(), Ok(()));
        let mut doctored = dev.clone();
        doctored.next_sample -= 100.0; // a hundred samples behind its time
        assert!(
            doctored
                .check_restored()
                .unwrap_err()
                .contains("encoders' clock")
        );
        let mut doctored = dev;
        doctored.omega[1] = f64::NAN;
        assert!(
            doctored
                .check_restored()
                .unwrap_err()
                .contains("not finite")
        );
    }
}

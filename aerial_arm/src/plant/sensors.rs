//! The measured state: two sample-and-hold clocks and seeded Gaussian noise.
//!
//! Sample instants lie on fixed grids k / rate counted from t = 0 (computed as `k as f64 /
//! rate`, never by accumulation, so they cannot drift), and the plant's integrator stops
//! exactly on each of them. The noise of each channel group comes from its own ChaCha8
//! stream, drawn in a fixed channel order at each of that group's instants; so the sequence
//! depends only on the seed and the instants, never on the host's communication step or on
//! how the two groups' instants interleave.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

use super::config::{NOISE_REDRAW_RATE, SensorConfig};

/// Channels in the measured-state order x1, z1, θ1, θ12, θ1m, ẋ1, ż1, θ̇1, θ̇12, θ̇1m.
/// Positions and linear velocities (the camera's group).
const POSITION_CHANNELS: [usize; 4] = [0, 1, 5, 6];
/// Angles and angular rates (the IMU's and encoders' group).
const ATTITUDE_CHANNELS: [usize; 6] = [2, 3, 4, 7, 8, 9];

/// Two instants closer than this are one instant: it absorbs the rounding of host times like
/// `n · h`, and no meaningful substep is this short.
pub(crate) const SNAP: f64 = 1e-9;

/// The last sample index a clock may reach: up to 2^52 every integer, hence every instant
/// k / rate, is distinct in f64; beyond, `k + 1` can name the same instant as `k` and a
/// clock would never pass the time (at 500 Hz this is 285 000 years of simulated time).
pub(crate) const MAX_SAMPLE_INDEX: f64 = 4_503_599_627_370_496.0;

/// A grid of instants k / rate, k ∈ ℕ; the next one not yet taken.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Clock {
    /// 0 means the group has no instants (its channels follow the truth exactly).
    rate: f64,
    next_k: u64,
}

impl Clock {
    fn new(rate: f64, start_time: f64) -> Self {
        let mut clock = Clock { rate, next_k: 0 };
        if rate > 0.0 {
            // The first instant strictly after the start (the start itself is sampled by
            // `Sensors::new`); a guess from the division, then corrected for its rounding.
            clock.next_k = ((start_time * rate).floor().max(0.0)) as u64;
            while clock.instant() <= start_time + SNAP {
                clock.next_k += 1;
            }
            while clock.next_k > 0 && clock.instant_of(clock.next_k - 1) > start_time + SNAP {
                clock.next_k -= 1;
            }
        }
        clock
    }

    fn instant_of(&self, k: u64) -> f64 {
        k as f64 / self.rate
    }

    /// The next instant, or +∞ for a clock with no instants.
    fn instant(&self) -> f64 {
        if self.rate > 0.0 {
            self.instant_of(self.next_k)
        } else {
            f64::INFINITY
        }
    }
}

/// Sensor state that must survive an FMU state save/restore bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensors {
    config: SensorConfig,
    /// Whether θ1m is a separate coordinate (Case-E); in Case-R its channels copy θ12's.
    elastic_joint: bool,
    position_clock: Clock,
    attitude_clock: Clock,
    position_rng: ChaCha8Rng,
    attitude_rng: ChaCha8Rng,
    /// The true state at the last sample instant (used when sampling is on).
    held: [f64; 10],
    /// The noise drawn at the last instant of each channel's group.
    noise: [f64; 10],
}

impl Sensors {
    /// Sensors at `start_time`, where the first sample is taken from `truth`; a start the
    /// clocks cannot count from ([`Sensors::check_time`]) is refused.
    pub fn new(
        config: SensorConfig,
        elastic_joint: bool,
        start_time: f64,
        truth: &[f64; 10],
    ) -> Result<Self, String> {
        Self::check_time(&config, start_time)?;
        let (rate_pos, rate_att) = clock_rates(&config);
        let position_rng = noise_stream(config.seed, 0);
        let attitude_rng = noise_stream(config.seed, 1);
        let mut sensors = Sensors {
            config,
            elastic_joint,
            position_clock: Clock::new(rate_pos, start_time),
            attitude_clock: Clock::new(rate_att, start_time),
            position_rng,
            attitude_rng,
            held: *truth,
            noise: [0.0; 10],
        };
        sensors.sample_positions(truth);
        sensors.sample_attitude(truth);
        Ok(sensors)
    }

    /// Refuses a time at which the configured clocks' sample indices pass
    /// [`MAX_SAMPLE_INDEX`]: a start time of 1e300 s, or a restored state's.
    fn check_time(config: &SensorConfig, time: f64) -> Result<(), String> {
        let (rate_pos, rate_att) = clock_rates(config);
        let fastest = rate_pos.max(rate_att);
        if time * fastest >= MAX_SAMPLE_INDEX {
            return Err(format!(
                "t = {time} s is beyond the sensors' clock at {fastest} Hz (its sample index \
                 would pass 2^52, where consecutive instants are no longer distinct)"
            ));
        }
        Ok(())
    }

    /// For a state restored from bytes at `time`: the configuration is valid, each clock has
    /// the rate `new` derives from it, and its next instant is the first after `time`, as
    /// `fire` leaves it. Otherwise a doctored clock (a rate of 1e300 Hz, an instant far
    /// behind the time) would make `fire` and the integrator take samples without end.
    pub fn check_restored(&self, time: f64) -> Result<(), String> {
        self.config.validate()?;
        Self::check_time(&self.config, time)?;
        let rates = clock_rates(&self.config);
        for (name, clock, rate) in [
            ("position", &self.position_clock, rates.0),
            ("attitude", &self.attitude_clock, rates.1),
        ] {
            let fresh = Clock::new(rate, time);
            if clock.rate.to_bits() != rate.to_bits() || clock.next_k.abs_diff(fresh.next_k) > 1 {
                return Err(format!(
                    "the {name} sensors' clock ({} Hz, sample {}) does not belong to a run at \
                     t = {time} s with {rate} Hz",
                    clock.rate, clock.next_k
                ));
            }
        }
        if !self.held.iter().chain(&self.noise).all(|x| x.is_finite()) {
            return Err("the sensors' held samples are not finite".to_string());
        }
        Ok(())
    }

    /// The earliest instant not yet taken (+∞ if none), where the integrator must stop.
    #[inline]
    pub fn next_instant(&self) -> f64 {
        self.position_clock
            .instant()
            .min(self.attitude_clock.instant())
    }

    /// Take every sample due at `t` (within [`SNAP`]) from the true state there.
    #[inline]
    pub fn fire(&mut self, t: f64, truth: &[f64; 10]) {
        while self.position_clock.instant() <= t + SNAP {
            self.sample_positions(truth);
            self.position_clock.next_k += 1;
        }
        while self.attitude_clock.instant() <= t + SNAP {
            self.sample_attitude(truth);
            self.attitude_clock.next_k += 1;
        }
    }

    /// What the sensors report when the true state is `truth`.
    #[inline]
    pub fn measured(&self, truth: &[f64; 10]) -> [f64; 10] {
        let base = if self.config.sampling_enabled {
            &self.held
        } else {
            truth
        };
        let mut out = [0.0; 10];
        for (o, (b, n)) in out.iter_mut().zip(base.iter().zip(self.noise.iter())) {
            *o = b + n;
        }
        if !self.elastic_joint {
            // One encoder: the rigidly geared motor angle is the link angle.
            out[4] = out[3];
            out[9] = out[8];
        }
        out
    }

    fn sample_positions(&mut self, truth: &[f64; 10]) {
        sample(
            &POSITION_CHANNELS,
            &self.config,
            &mut self.position_rng,
            truth,
            &mut self.held,
            &mut self.noise,
        );
    }

    fn sample_attitude(&mut self, truth: &[f64; 10]) {
        sample(
            &ATTITUDE_CHANNELS,
            &self.config,
            &mut self.attitude_rng,
            truth,
            &mut self.held,
            &mut self.noise,
        );
    }
}

/// The (position, attitude) clocks' rates for `config`. Sampling on: the configured rates.
/// Sampling off with noise: the noise alone is redrawn on the 1 kHz grid. Neither: no
/// instants at all, the truth passes through.
fn clock_rates(config: &SensorConfig) -> (f64, f64) {
    match (config.sampling_enabled, config.noise_enabled) {
        (true, _) => (config.rate_pos, config.rate_att),
        (false, true) => (NOISE_REDRAW_RATE, NOISE_REDRAW_RATE),
        (false, false) => (0.0, 0.0),
    }
}

/// The noise generator of one channel group: stream `stream` of the ChaCha8 generator seeded
/// with `seed`. Every seeded sensor in the crate (this plant's two groups, the Qbmove's
/// encoders) draws from its own stream of the seed, so one seed set on several devices gives
/// each its own, independent draws.
pub(crate) fn noise_stream(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

/// One zero-mean Gaussian draw of standard deviation `sigma` from `rng`.
#[inline]
pub(crate) fn gaussian(rng: &mut ChaCha8Rng, sigma: f64) -> f64 {
    let standard: f64 = rng.sample(StandardNormal);
    sigma * standard
}

/// One group's sample: hold the truth and draw fresh noise, channel by channel in order.
#[inline]
fn sample(
    channels: &[usize],
    config: &SensorConfig,
    rng: &mut ChaCha8Rng,
    truth: &[f64; 10],
    held: &mut [f64; 10],
    noise: &mut [f64; 10],
) {
    for &i in channels {
        held[i] = truth[i];
        if config.noise_enabled {
            noise[i] = gaussian(rng, config.sigma[i]);
        }
    }
}

#[cfg(test)]
mod restored_tests {
    use super::*;

    fn sampled() -> Sensors {
        let mut config = SensorConfig::ideal();
        config.sampling_enabled = true;
        config.noise_enabled = true;
        let mut sensors = Sensors::new(config, true, 0.0, &[0.1; 10]).unwrap();
        // As a run leaves them after 0.25 s of 1 ms steps.
        for k in 1..=250 {
            sensors.fire(k as f64 * 1e-3, &[0.2; 10]);
        }
        sensors
    }

    #[test]
    fn the_sensors_of_a_real_run_pass() {
        assert_eq!(sampled().check_restored(0.25), Ok(()));
    }

    #[test]
    fn a_doctored_clock_or_sample_is_refused() {
        let mut fast = sampled();
        fast.attitude_clock.rate = 1e300;
        assert!(fast.check_restored(0.25).unwrap_err().contains("attitude"));
        let mut behind = sampled();
        behind.position_clock.next_k = 0;
        assert!(
            behind
                .check_restored(0.25)
                .unwrap_err()
                .contains("position")
        );
        // The right clocks, but for another time.
        assert!(sampled().check_restored(100.0).is_err());
        let mut held = sampled();
        held.held[3] = f64::NAN;
        assert!(held.check_restored(0.25).is_err());
    }
}

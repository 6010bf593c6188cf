//! The 3D plant's measurements, made by the planar plant's sensor model itself.
//!
//! Two instances of `plant::sensors::Sensors`, unchanged: one sees the Plane-A state in the
//! planar order with the planar configuration, so that with the same seed and the same
//! Plane-A truth the 3D plant measures bit for bit what the planar plant does; the other
//! sees the out-of-plane channels laid into the same ten slots, so that each gets its group
//! (camera or IMU), its rate and its Table II level: y, ẏ in the position group, roll,
//! yaw and their rates in the attitude group (at the levels of θ1 and θ̇1: the same IMU).
//! Its generator is keyed by the seed XOR a constant, a stream independent of Plane-A's.

use serde::{Deserialize, Serialize};

use crate::plant::SensorConfig;
use crate::plant::sensors::Sensors;

/// Where each out-of-plane channel (y, ẏ, roll, yaw, roll rate, yaw rate) sits in the
/// planar sensor's ten slots: slots 0, 1, 5, 6 are the position group, the rest attitude.
const SLOTS: [usize; 6] = [0, 5, 2, 3, 7, 8];

/// Which planar slot's noise level each out-of-plane channel takes: x1 (pos), ẋ1 (vel),
/// θ1, θ1, θ̇1, θ̇1.
const LEVEL_OF: [usize; 6] = [0, 5, 2, 2, 7, 7];

/// The seed offset of the out-of-plane generator (the 64-bit golden ratio, a fixed bit mix).
const OUT_OF_PLANE_KEY: u64 = 0x9E37_79B9_7F4A_7C15;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensors3 {
    plane_a: Sensors,
    plane_b: Sensors,
}

fn slots(b: &[f64; 6]) -> [f64; 10] {
    let mut out = [0.0; 10];
    for (value, slot) in b.iter().zip(SLOTS) {
        out[slot] = *value;
    }
    out
}

impl Sensors3 {
    /// For a state restored from bytes at `time`: both instances' own check.
    pub fn check_restored(&self, time: f64) -> Result<(), String> {
        self.plane_a.check_restored(time)?;
        self.plane_b.check_restored(time)
    }

    pub fn new(
        config: SensorConfig,
        elastic_joint: bool,
        start_time: f64,
        plane_a: &[f64; 10],
        plane_b: &[f64; 6],
    ) -> Result<Self, String> {
        let mut sigma = [0.0; 10];
        for (slot, level) in SLOTS.iter().zip(LEVEL_OF) {
            sigma[*slot] = config.sigma[level];
        }
        let b_config = SensorConfig {
            seed: config.seed ^ OUT_OF_PLANE_KEY,
            sigma,
            ..config
        };
        Ok(Sensors3 {
            plane_a: Sensors::new(config, elastic_joint, start_time, plane_a)?,
            // `true`: no slot is a copy of another (that is Case-R's θ1m = θ12 in Plane-A).
            plane_b: Sensors::new(b_config, true, start_time, &slots(plane_b))?,
        })
    }

    /// Both instances have the same rates, hence the same instants.
    #[inline]
    pub fn next_instant(&self) -> f64 {
        self.plane_a.next_instant()
    }

    #[inline]
    pub fn fire(&mut self, t: f64, plane_a: &[f64; 10], plane_b: &[f64; 6]) {
        self.plane_a.fire(t, plane_a);
        self.plane_b.fire(t, &slots(plane_b));
    }

    /// Measured (Plane-A in the planar order, out-of-plane y, ẏ, roll, yaw, roll rate, yaw
    /// rate) for the true values given.
    #[inline]
    pub fn measured(&self, plane_a: &[f64; 10], plane_b: &[f64; 6]) -> ([f64; 10], [f64; 6]) {
        let b = self.plane_b.measured(&slots(plane_b));
        (self.plane_a.measured(plane_a), SLOTS.map(|slot| b[slot]))
    }
}

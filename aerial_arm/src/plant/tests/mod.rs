//! Physics and behaviour tests of the plant. Tolerances are justified where they are set.

mod accuracy;
mod conservation;
mod equilibria;
mod external_joint;
mod grasp;
mod lagrange;
mod noise;
mod sampling;
mod stepping;

use super::{Plant, PlantConfig};

/// Step `plant` from its current time by `n` communication steps of `h` with `u` held,
/// computing each step's start as `t0 + k h` like a host that does not accumulate time.
fn run(plant: &mut Plant, h: f64, n: usize, u: [f64; 3]) {
    let t0 = plant.time();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        plant.step(t, h, u).expect("step failed");
    }
}

/// A plant from `config` at t = 0.
fn plant(config: PlantConfig) -> Plant {
    Plant::new(config, 0.0).expect("valid configuration")
}

/// Largest absolute componentwise difference.
fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// A generic moving state: every coordinate and rate non-zero.
fn moving_state() -> ([f64; 5], [f64; 5]) {
    ([0.1, -0.2, 0.3, 0.7, 0.9], [0.5, -0.3, 1.0, 2.0, -1.5])
}

//! Physics tests of the 3D plant. Tolerances are justified where they are set.

mod conservation;
mod external_joint;
mod gyroscopic;
mod manifold;
mod planar;

use super::{Plant3, Plant3Config};

/// Step `plant` by `n` communication steps of `h` from its current time, inputs from `u(t)`.
fn run(plant: &mut Plant3, h: f64, n: usize, u: impl Fn(f64) -> [f64; 5]) {
    let t0 = plant.time();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        plant.step(t, h, u(t)).expect("step failed");
    }
}

fn plant(config: Plant3Config) -> Plant3 {
    Plant3::new(config, 0.0).expect("valid configuration")
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

//! The cost of a communication step, 3D against planar (run in release:
//! `cargo test --release -p aerial_arm --lib plant3d::tests::cost -- --ignored --nocapture`).
//! Not a pass/fail figure (the machine decides it); it is what docs/model3d.md quotes.

use std::time::Instant;

use super::plant;
use crate::plant::Plant;
use crate::plant3d::{OutOfPlaneInitial, Plant3Config};

#[test]
#[ignore = "timing: run in release"]
fn step_cost_against_the_planar_plant() {
    let mut config = Plant3Config::nominal(true);
    config.initial = OutOfPlaneInitial {
        yaw_dot: 0.5,
        ..OutOfPlaneInitial::default()
    };
    let mut full = plant(config);
    let mut flat = Plant::new(config.planar, 0.0).unwrap();
    let (h, n) = (1e-3, 20_000);
    let u = [14.715, -0.14715, 0.0];
    let started = Instant::now();
    for k in 0..n {
        flat.step(k as f64 * h, h, u).unwrap();
    }
    let planar = started.elapsed().as_secs_f64() / n as f64;
    let started = Instant::now();
    for k in 0..n {
        full.step(k as f64 * h, h, [u[0], u[1], u[2], 0.0, 0.0])
            .unwrap();
    }
    let three_d = started.elapsed().as_secs_f64() / n as f64;
    println!(
        "1 ms communication step (4 RK4 substeps): planar {:.2} µs, 3D {:.2} µs ({:.1}x)",
        planar * 1e6,
        three_d * 1e6,
        three_d / planar
    );
    assert!(full.state().is_finite());
}

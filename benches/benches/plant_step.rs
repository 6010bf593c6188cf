//! `aerial_arm::plant::Plant` in plain Rust: the cost of one 1 ms communication step at hover
//! (θ12 = 0.5 rad, Case-E), with ideal sensors and with sampling and noise on. Moved here
//! from the plant's test modules, where it sat as an `#[ignore]`d test although it measures
//! rather than checks. No target: the plant FMU's bench (`plant_fmu`) holds the FMU's.
//! `cargo bench -p perf --bench plant_step`.

use std::hint::black_box;

use aerial_arm::dynamics::hover_inputs;
use aerial_arm::plant::{Plant, PlantConfig};
use perf::timing::{conclude, measure, report};

const STEP: f64 = 1e-3;
const STEPS: usize = 10_000;

fn main() {
    println!("plant in Rust (one 1 ms step), 10 s at hover");
    for sensors in [false, true] {
        // At hover angles stay small, as in closed loop (the trigonometric functions are
        // slower on the large arguments an open-loop tumble would reach).
        let mut config = PlantConfig::nominal(true);
        let (u, theta1m) = hover_inputs(&config.params, 0.5);
        config.initial = ([0.0, 0.0, 0.0, 0.5, theta1m], [0.0; 5]);
        config.sensors.noise_enabled = sensors;
        config.sensors.sampling_enabled = sensors;
        let summary = measure(3, 31, STEPS, |watch| {
            let mut plant = Plant::new(config, 0.0).expect("valid configuration");
            watch.start();
            for k in 0..STEPS {
                plant
                    .step(k as f64 * STEP, STEP, black_box(u))
                    .expect("hover is a valid run");
            }
            watch.stop();
            black_box(plant.measured());
        });
        report(
            &format!("plant; sampling and noise {sensors}"),
            &summary,
            STEP,
            None,
        );
    }
    conclude("plant_step", true);
}

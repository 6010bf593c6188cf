//! The plants in plain Rust: the cost of one 1 ms communication step of
//! `aerial_arm::plant::Plant` at hover (θ12 = 0.5 rad, Case-E), with ideal sensors and with
//! sampling and noise on, and of the 3D plant (`Plant3`) against the planar one on the same
//! run (what docs/model3d.md quotes). Moved here from the plants' test modules, where they
//! sat as `#[ignore]`d tests although they measure rather than check. No target: the plant
//! FMU's bench (`plant_fmu`) holds the FMU's. `cargo bench -p perf --bench plant_step`.

use std::hint::black_box;

use aerial_arm::dynamics::hover_inputs;
use aerial_arm::plant::{Plant, PlantConfig};
use aerial_arm::plant3d::{OutOfPlaneInitial, Plant3, Plant3Config};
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
    three_d_against_planar();
    conclude("plant_step", true);
}

/// Case-E with a yaw spin (every out-of-plane term at work), open loop at the hover thrust.
fn three_d_against_planar() {
    let mut config = Plant3Config::nominal(true);
    config.initial = OutOfPlaneInitial {
        yaw_dot: 0.5,
        ..OutOfPlaneInitial::default()
    };
    let u = [14.715, -0.14715, 0.0];
    let planar = measure(3, 31, STEPS, |watch| {
        let mut plant = Plant::new(config.planar, 0.0).expect("valid configuration");
        watch.start();
        for k in 0..STEPS {
            plant
                .step(k as f64 * STEP, STEP, black_box(u))
                .expect("a valid run");
        }
        watch.stop();
        black_box(plant.truth());
    });
    let full = measure(3, 31, STEPS, |watch| {
        let mut plant = Plant3::new(config, 0.0).expect("valid configuration");
        watch.start();
        for k in 0..STEPS {
            plant
                .step(
                    k as f64 * STEP,
                    STEP,
                    black_box([u[0], u[1], u[2], 0.0, 0.0]),
                )
                .expect("a valid run");
        }
        watch.stop();
        black_box(plant.state());
    });
    report("planar plant, yaw-spin run", &planar, STEP, None);
    report("3D plant, same run", &full, STEP, None);
    println!("3D / planar: {:.1}x (medians)", full.median / planar.median);
}

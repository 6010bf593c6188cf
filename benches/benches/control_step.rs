//! `aerial_arm::control::Controller` in plain Rust: the cost of one control step (outputs +
//! step) on the measurements of a recorded native closed-loop run of each study, so the
//! branches and values are those of a real run. Moved here from `aerial_arm`'s test modules,
//! where it sat as an `#[ignore]`d test although it measures rather than checks. Target: at
//! most 5 µs per step, as for the controller FMU. `cargo bench -p perf --bench control_step`.

use std::hint::black_box;

use aerial_arm::control::Controller;
use perf::closed_loop::record;
use perf::study::{STEP, STEPS, Study};
use perf::timing::{conclude, measure, report};

const TARGET: f64 = 5e-6;
const NO_REFERENCE: [f64; 3] = [0.0; 3];

fn main() {
    println!("controller in Rust (outputs + step), 1 ms steps, recorded 10 s studies");
    let mut met = true;
    for study in Study::ALL {
        let rec = record(&study);
        let summary = measure(3, 31, STEPS, |watch| {
            let mut ctrl = Controller::new(study.controller_config()).expect("valid controller");
            ctrl.initialize(0.0, &rec.meas[0], &NO_REFERENCE)
                .expect("finite start");
            watch.start();
            for (k, meas) in rec.meas.iter().enumerate() {
                let t = k as f64 * STEP;
                let out = ctrl
                    .outputs(black_box(t), black_box(meas), &NO_REFERENCE)
                    .expect("the recorded run succeeded");
                black_box(out);
                ctrl.step(t, STEP, meas, &NO_REFERENCE)
                    .expect("the recorded run succeeded");
            }
            watch.stop();
        });
        met &= report(
            &format!("controller; {}", study.label()),
            &summary,
            STEP,
            Some(TARGET),
        );
    }
    conclude("control_step", met);
}

//! The plant and the controller through their Rust API: a whole closed-loop study steps
//! without a single heap allocation, and neither owns any heap memory. Its own binary, with
//! one test, because the allocation counters are process-wide.

use std::alloc::System;

use aerial_arm::control::Controller;
use aerial_arm::plant::Plant;
use perf::counting_alloc::{INSTRUMENTED_SYSTEM, StatsAlloc, measure};
use perf::study::{STEP, STEPS, Study};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Run by `cargo test` as a plain program (`harness = false`): libtest's own threads
/// would allocate now and then while a region is measured (the counters are process-wide),
/// which made the check fail on a loaded machine.
fn main() {
    a_closed_loop_study_allocates_nothing();
    println!("native_heap: ok");
}

fn a_closed_loop_study_allocates_nothing() {
    let refs = [0.0; 3];
    let mut report = Vec::new();
    for study in Study::ALL {
        let ((mut plant, mut controller), built) = measure(GLOBAL, || {
            let plant = Plant::new(study.plant_config(), 0.0).expect("valid plant");
            let mut c = Controller::new(study.controller_config()).expect("valid controller");
            c.initialize(0.0, &plant.measured(), &refs)
                .expect("finite start");
            (plant, c)
        });
        let (x1, stepped) = measure(GLOBAL, || {
            for k in 0..STEPS {
                let t = k as f64 * STEP;
                let meas = plant.measured();
                let out = controller.outputs(t, &meas, &refs).expect("finite");
                controller.step(t, STEP, &meas, &refs).expect("finite");
                plant.step(t, STEP, out.u).expect("finite");
            }
            plant.truth()[0]
        });
        report.push((study.label(), built, stepped));
        // The loop ran: x1 travels metres along the grasp trajectory.
        assert!(x1 > 5.0, "{}: x1 = {x1}", study.label());
    }
    println!(
        "Plant: {} B, Controller: {} B, both inline (no heap)",
        size_of::<Plant>(),
        size_of::<Controller>()
    );
    for (label, built, stepped) in &report {
        println!("{label}: construction {built:?}, 10 000 steps {stepped:?}");
        assert_eq!(
            built.retained_bytes, 0,
            "{label}: the models own no heap memory"
        );
        assert_eq!(
            stepped.allocations, 0,
            "{label}: allocations while stepping"
        );
    }
}

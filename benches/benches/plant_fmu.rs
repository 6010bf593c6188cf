//! AerialArmPlant through its C ABI, as a host drives it: the shared library loaded with
//! dlopen, then per 1 ms step fmi2SetReal of the 3 inputs, fmi2DoStep, fmi2GetReal of all
//! 27 Real outputs. The inputs replay the commands of a native closed-loop run of the same
//! study, and one untimed pass first checks that the FMU reproduces that run bit for bit, so
//! what is timed is the study itself (events, noise and samples at their instants).
//! Target: at most 1 µs per step. `cargo bench -p perf --bench plant_fmu`.

use std::hint::black_box;

use aerial_arm::plant::Plant;
use fmi_host::{Fmu, cdylib_path};
use fmu_plant::variables::DESCRIPTION;
use model_description::Causality;
use perf::closed_loop::{Recording, record};
use perf::host::{Exchange, real_vrs, reals, set_step_get, started};
use perf::study::{DURATION, STEP, STEPS, Study};
use perf::timing::{conclude, measure, report};

const TARGET: f64 = 1e-6;
const INPUTS: [&str; 3] = ["u_t", "u_r", "tau"];

/// The FMU's measured outputs after each step must be the native run's next measurement,
/// and its final true state the native one.
fn check_replay(fmu: &Fmu, study: &Study, x: &Exchange<'_>, rec: &Recording) {
    let meas_at = x
        .get
        .iter()
        .position(|&vr| vr == reals(&DESCRIPTION, &["x1_meas"])[0])
        .expect("x1_meas is an output");
    let truth_at = x
        .get
        .iter()
        .position(|&vr| vr == reals(&DESCRIPTION, &["x1"])[0])
        .expect("x1 is an output");
    let mut i = started(fmu, &DESCRIPTION, &study.plant_start_values(), DURATION);
    let mut out = vec![0.0; x.get.len()];
    for k in 0..STEPS {
        set_step_get(&mut i, x, &rec.u[k], k as f64 * STEP, STEP, &mut out);
        if k + 1 < STEPS {
            let meas = &out[meas_at..meas_at + 10];
            assert!(
                meas.iter()
                    .zip(&rec.meas[k + 1])
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "{}: the FMU's measurement at step {} differs from the native run",
                study.label(),
                k + 1
            );
        }
    }
    assert_eq!(
        &out[truth_at..truth_at + 10],
        &rec.final_truth,
        "{}",
        study.label()
    );
}

fn main() {
    let path =
        cdylib_path("fmu_plant_cdylib").expect("Cargo builds the plant's cdylib for this bench");
    let fmu = Fmu::load(&path).expect("load the plant FMU");
    println!(
        "AerialArmPlant through the C ABI ({}), 1 ms steps, 10 s studies",
        path.display()
    );
    let inputs = reals(&DESCRIPTION, &INPUTS);
    let outputs = real_vrs(&DESCRIPTION, Causality::Output);
    let x = Exchange {
        set: &inputs,
        get: &outputs,
    };
    let mut met = true;
    for study in Study::ALL {
        let rec = record(&study);
        check_replay(&fmu, &study, &x, &rec);
        let starts = study.plant_start_values();
        let summary = measure(3, 31, STEPS, |watch| {
            let mut i = started(&fmu, &DESCRIPTION, &starts, DURATION);
            let mut out = vec![0.0; outputs.len()];
            watch.start();
            for (k, u) in rec.u.iter().enumerate() {
                set_step_get(&mut i, &x, u, k as f64 * STEP, STEP, &mut out);
            }
            watch.stop();
            black_box(&out);
        });
        let label = format!("plant: set 3, step, get 27; {}", study.label());
        met &= report(&label, &summary, STEP, Some(TARGET));
        let config = study.plant_config();
        let native = measure(3, 31, STEPS, |watch| {
            let mut plant = Plant::new(config, 0.0).expect("valid config");
            let mut meas = [0.0; 10];
            watch.start();
            for (k, u) in rec.u.iter().enumerate() {
                plant.step(k as f64 * STEP, STEP, *u).expect("a finite run");
                meas = plant.measured();
            }
            watch.stop();
            black_box(meas);
        });
        report(
            "  the same in Rust: Plant::step + measured",
            &native,
            STEP,
            None,
        );
    }
    conclude("plant_fmu", met);
}

//! AerialArmController through its C ABI, as a host drives it: the shared library loaded
//! with dlopen, then per 1 ms step
//! * issue 3's cycle: fmi2SetReal of the 10 measured inputs, fmi2DoStep, fmi2GetReal of
//!   u_t, u_r, tau;
//! * the project master's order (`python/aerialarm/master.py`): set the 10 inputs, get the 6
//!   Real outputs (u and y_d, which depend on those inputs), then fmi2DoStep.
//!
//! The measurements replay a native closed-loop run of the same study; one untimed pass
//! first checks that the FMU's commands are that run's, bit for bit.
//! Target: at most 5 µs per step. `cargo bench -p perf --bench controller_fmu`.

use std::hint::black_box;

use fmi_host::{Fmu, cdylib_path};
use fmu_controller::variables::DESCRIPTION;
use model_description::Causality;
use perf::closed_loop::{Recording, record};
use perf::host::{Exchange, real_vrs, reals, set_get_step, set_step_get, started};
use perf::study::{DURATION, STEP, STEPS, Start, Study};
use perf::timing::{conclude, measure, report};

const TARGET: f64 = 5e-6;
use aerial_arm::control::MEASUREMENT_NAMES as MEASURED;
const COMMANDS: [&str; 3] = ["u_t", "u_r", "tau"];

/// The study's start values, with the first measurement as the inputs' initial values (the
/// native loop initializes the controller from it).
fn starts(study: &Study, rec: &Recording) -> Vec<(&'static str, Start)> {
    let mut v = study.controller_start_values();
    v.extend(
        MEASURED
            .iter()
            .zip(rec.meas[0])
            .map(|(&n, x)| (n, Start::Real(x))),
    );
    v
}

/// In the master's order the outputs read at t_k are the command the native loop applied,
/// to rounding: the FMU evaluates them at its own clock t_(k−1) + h, which can differ from
/// the native k·h by an ulp, and the replay is open loop (recorded measurements in), so
/// nothing amplifies that; 1e-9 relative is a million times the rounding and far below any
/// real difference of configuration or algorithm.
fn check_replay(fmu: &Fmu, study: &Study, x: &Exchange<'_>, rec: &Recording) {
    let mut i = started(fmu, &DESCRIPTION, &starts(study, rec), DURATION);
    let mut out = vec![0.0; x.get.len()];
    for k in 0..STEPS {
        set_get_step(&mut i, x, &rec.meas[k], k as f64 * STEP, STEP, &mut out);
        let agree = out[..3]
            .iter()
            .zip(&rec.u[k])
            .all(|(a, b)| (a - b).abs() <= 1e-9 * b.abs().max(1.0));
        assert!(
            agree,
            "{}: the FMU's command at step {k} is {:?}, the native run's {:?}",
            study.label(),
            &out[..3],
            rec.u[k]
        );
    }
}

type Cycle = fn(&mut fmi_host::Instance<'_>, &Exchange<'_>, &[f64], f64, f64, &mut [f64]);

fn main() {
    let path = cdylib_path("fmu_controller_cdylib").expect("Cargo builds the controller's cdylib");
    let fmu = Fmu::load(&path).expect("load the controller FMU");
    println!(
        "AerialArmController through the C ABI ({}), 1 ms steps, 10 s studies",
        path.display()
    );
    let inputs = reals(&DESCRIPTION, &MEASURED);
    let commands = reals(&DESCRIPTION, &COMMANDS);
    let outputs = real_vrs(&DESCRIPTION, Causality::Output);
    assert_eq!(
        outputs[..3],
        commands[..],
        "u_t, u_r, tau are the first outputs"
    );
    let issue_cycle = Exchange {
        set: &inputs,
        get: &commands,
    };
    let master_cycle = Exchange {
        set: &inputs,
        get: &outputs,
    };
    let cycles: [(&str, &Exchange<'_>, Cycle); 2] = [
        ("set 10, step, get 3", &issue_cycle, set_step_get),
        ("set 10, get 6, step", &master_cycle, set_get_step),
    ];
    let mut met = true;
    for study in Study::ALL {
        let rec = record(&study);
        check_replay(&fmu, &study, &master_cycle, &rec);
        let starts = starts(&study, &rec);
        for (name, x, cycle) in cycles {
            let summary = measure(3, 31, STEPS, |watch| {
                let mut i = started(&fmu, &DESCRIPTION, &starts, DURATION);
                let mut out = vec![0.0; x.get.len()];
                watch.start();
                for (k, meas) in rec.meas.iter().enumerate() {
                    cycle(&mut i, x, meas, k as f64 * STEP, STEP, &mut out);
                }
                watch.stop();
                black_box(&out);
            });
            let label = format!("controller: {name}; {}", study.label());
            met &= report(&label, &summary, STEP, Some(TARGET));
        }
    }
    conclude("controller_fmu", met);
}

//! AerialArmController's heap use through its C ABI: no allocation in any step of a whole
//! study (in both call orders a host may use), and an instance under 64 KiB. Its own binary,
//! with one test, because the allocation counters are process-wide.

use std::alloc::System;

use fmi_host::Fmu;
use fmu_controller::model::config_from;
use fmu_controller::variables::DESCRIPTION;
#[allow(unused_imports)] // the fmi2… functions, for in_process_api!
use fmu_controller_cdylib::*;
use model_description::Causality;
use perf::closed_loop::record;
use perf::counting_alloc::{INSTRUMENTED_SYSTEM, StatsAlloc};
use perf::heap_audit::audit;
use perf::host::{Exchange, real_vrs, reals, set_get_step, set_step_get, start_values};
use perf::study::{DURATION, STEP, Start, Study};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

const INSTANCE_LIMIT: isize = 64 * 1024;
use aerial_arm::control::MEASUREMENT_NAMES as MEASURED;

type Cycle = fn(&mut fmi_host::Instance<'_>, &Exchange<'_>, &[f64], f64, f64, &mut [f64]);

/// Run by `cargo test` as a plain program (`harness = false`): libtest's own threads
/// would allocate now and then while a region is measured (the counters are process-wide),
/// which made the check fail on a loaded machine.
fn main() {
    steps_allocate_nothing_and_an_instance_is_under_64_kib();
    println!("controller_fmu_heap: ok");
}

fn steps_allocate_nothing_and_an_instance_is_under_64_kib() {
    let fmu = Fmu::from_api(fmi_host::in_process_api!());
    let inputs = reals(&DESCRIPTION, &MEASURED);
    let outputs = real_vrs(&DESCRIPTION, Causality::Output);
    let x = Exchange {
        set: &inputs,
        get: &outputs,
    };
    let cycles: [(&str, Cycle); 2] = [
        ("set, step, get", set_step_get),
        ("set, get, step", set_get_step),
    ];
    let mut out = vec![0.0; outputs.len()];
    let mut failures = Vec::new();
    for study in Study::ALL {
        let mut starts = study.controller_start_values();
        // The start values are the study: the adaptor reads them as the native config.
        let config = config_from(&start_values(&DESCRIPTION, &starts)).expect("valid");
        assert_eq!(config, study.controller_config(), "{}", study.label());
        let rec = record(&study);
        starts.extend(
            MEASURED
                .iter()
                .zip(rec.meas[0])
                .map(|(&n, v)| (n, Start::Real(v))),
        );
        for (order, cycle) in cycles {
            let a = audit(GLOBAL, &fmu, &DESCRIPTION, &starts, DURATION, |i| {
                for (k, meas) in rec.meas.iter().enumerate() {
                    cycle(i, &x, meas, k as f64 * STEP, STEP, &mut out);
                }
            });
            let label = format!("{} ({order})", study.label());
            println!(
                "{label}: fmi2Instantiate keeps {} B, initialization {} B, 10 000 steps make \
                 {} allocations",
                a.instantiate.retained_bytes, a.initialize.retained_bytes, a.steps.allocations
            );
            if a.steps.allocations != 0 {
                failures.push(format!(
                    "{label}: {} allocations in the steps",
                    a.steps.allocations
                ));
            }
            if a.instance_bytes() >= INSTANCE_LIMIT {
                failures.push(format!(
                    "{label}: an instance holds {} B",
                    a.instance_bytes()
                ));
            }
            // The run really happened: the thrust is near hover (ms g ≈ 15 N), not zero.
            assert!(out[0] > 5.0 && out.iter().all(|v| v.is_finite()), "{out:?}");
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

//! AerialArmPlant's heap use through its C ABI: no allocation in any step of a whole study,
//! and an instance under 64 KiB. Its own binary, with one test, because the allocation
//! counters are process-wide.

use std::alloc::System;

use fmi_host::Fmu;
use fmu_plant::model::config_from;
use fmu_plant::variables::DESCRIPTION;
#[allow(unused_imports)] // the fmi2… functions, for in_process_api!
use fmu_plant_cdylib::*;
use model_description::Causality;
use perf::closed_loop::record;
use perf::counting_alloc::{INSTRUMENTED_SYSTEM, StatsAlloc};
use perf::heap_audit::audit;
use perf::host::{Exchange, real_vrs, reals, set_step_get, start_values};
use perf::study::{DURATION, STEP, Study};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

const INSTANCE_LIMIT: isize = 64 * 1024;

/// Run by `cargo test` as a plain program (`harness = false`): libtest's own threads
/// would allocate now and then while a region is measured (the counters are process-wide),
/// which made the check fail on a loaded machine.
fn main() {
    steps_allocate_nothing_and_an_instance_is_under_64_kib();
    println!("plant_fmu_heap: ok");
}

fn steps_allocate_nothing_and_an_instance_is_under_64_kib() {
    let fmu = Fmu::from_api(fmi_host::in_process_api!());
    let inputs = reals(&DESCRIPTION, &["u_t", "u_r", "tau"]);
    let outputs = real_vrs(&DESCRIPTION, Causality::Output);
    let x = Exchange {
        set: &inputs,
        get: &outputs,
    };
    let mut out = vec![0.0; outputs.len()];
    let mut failures = Vec::new();
    for study in Study::ALL {
        let starts = study.plant_start_values();
        // The start values are the study: the adaptor reads them as the native config.
        assert_eq!(
            config_from(&start_values(&DESCRIPTION, &starts)),
            study.plant_config(),
            "{}",
            study.label()
        );
        let rec = record(&study);
        let a = audit(GLOBAL, &fmu, &DESCRIPTION, &starts, DURATION, |i| {
            for (k, u) in rec.u.iter().enumerate() {
                set_step_get(i, &x, u, k as f64 * STEP, STEP, &mut out);
            }
        });
        println!(
            "{}: fmi2Instantiate keeps {} B, initialization {} B, 10 000 steps make {} \
             allocations",
            study.label(),
            a.instantiate.retained_bytes,
            a.initialize.retained_bytes,
            a.steps.allocations
        );
        failures.extend((a.steps.allocations != 0).then(|| {
            format!(
                "{}: {} allocations in the steps",
                study.label(),
                a.steps.allocations
            )
        }));
        failures.extend((a.instance_bytes() >= INSTANCE_LIMIT).then(|| {
            format!(
                "{}: an instance holds {} B",
                study.label(),
                a.instance_bytes()
            )
        }));
        // The run really happened: the plant moved (x1 travels metres in the grasp study).
        assert!(
            out.iter().all(|v| v.is_finite()) && out[0].abs() > 1.0,
            "{out:?}"
        );
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

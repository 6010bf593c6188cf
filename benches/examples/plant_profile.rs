//! One 10 s plant study, for instruction counts under callgrind (repeatable where wall time
//! on a shared machine is not):
//! `valgrind --tool=callgrind target/release/examples/plant_profile [native|fmu] [E]`.
//! `native` steps `aerial_arm::plant::Plant`; `fmu` goes through the shared library as the
//! bench does. The inputs replay the closed loop's commands; `E` selects Case-E.

use aerial_arm::plant::Plant;
use fmi_host::{Fmu, cdylib_path};
use fmu_plant::variables::DESCRIPTION;
use model_description::Causality;
use perf::closed_loop::record;
use perf::host::{Exchange, real_vrs, reals, set_step_get, started};
use perf::study::{DURATION, STEP, Study};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let study = Study::new(args.iter().any(|a| a == "E"), true);
    let rec = record(&study);
    let mut sum = 0.0;
    if args.iter().any(|a| a == "fmu") {
        let fmu = Fmu::load(cdylib_path("fmu_plant_cdylib").unwrap()).unwrap();
        let inputs = reals(&DESCRIPTION, &["u_t", "u_r", "tau"]);
        let outputs = real_vrs(&DESCRIPTION, Causality::Output);
        let x = Exchange {
            set: &inputs,
            get: &outputs,
        };
        let mut i = started(&fmu, &DESCRIPTION, &study.plant_start_values(), DURATION);
        let mut out = vec![0.0; outputs.len()];
        for (k, u) in rec.u.iter().enumerate() {
            set_step_get(&mut i, &x, u, k as f64 * STEP, STEP, &mut out);
            sum += out[0];
        }
    } else {
        let mut plant = Plant::new(study.plant_config(), 0.0).unwrap();
        for (k, u) in rec.u.iter().enumerate() {
            plant.step(k as f64 * STEP, STEP, *u).unwrap();
            sum += plant.measured()[0];
        }
    }
    println!("{} checksum {sum}", study.label());
}

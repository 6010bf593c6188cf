//! Layer overhead of one co-simulation cycle through the shared library: set 3 Reals,
//! fmi2DoStep, get 14 Reals. The test model's own work is one `exp`, so the time measured
//! is essentially the FMI layer's. A measurement, not a test:
//! `cargo run --release -p fmi_dummy_fmu_cdylib --example overhead`.

use fmi_dummy_fmu::first_order::{FirstOrder, vr};
use fmi_export::FmuModel;
use fmi_host::{Fmu, Status, cdylib_path};
use std::time::Instant;

fn main() {
    let fmu = Fmu::load(cdylib_path("fmi_dummy_fmu_cdylib").unwrap()).unwrap();
    let mut i = fmu
        .instantiate("bench", &FirstOrder::description().guid())
        .unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    let set = [vr::U.0, vr::TAU.0, vr::U.0];
    let get = [
        vr::Y.0,
        vr::Y_DIRECT.0,
        vr::U.0,
        vr::K.0,
        vr::TAU.0,
        vr::X0.0,
        vr::Y.0,
        vr::Y_DIRECT.0,
        vr::U.0,
        vr::K.0,
        vr::TAU.0,
        vr::X0.0,
        vr::Y.0,
        vr::Y_DIRECT.0,
    ];
    let mut out = [0.0; 14];
    let h = 1e-3;
    let cycles = 200_000;
    let mut best = f64::INFINITY;
    let mut t = 0.0;
    for _round in 0..5 {
        let start = Instant::now();
        for k in 0..cycles {
            let u = (k % 7) as f64;
            assert_eq!(i.set_real(&set, &[u, 0.5, u]), Status::Ok);
            assert_eq!(i.do_step(t, h), Status::Ok);
            assert_eq!(i.get_real(&get, &mut out), Status::Ok);
            t += h;
        }
        best = best.min(start.elapsed().as_secs_f64() / cycles as f64);
    }
    println!(
        "set 3 + fmi2DoStep + get 14: {:.0} ns per cycle (best of 5)",
        best * 1e9
    );
    assert!(out.iter().all(|x| x.is_finite()));
}

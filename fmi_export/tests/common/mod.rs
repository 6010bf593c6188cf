//! Shared by fmi_export's integration tests: the test model, exported with `export_fmu!`
//! into the test binary itself, and driven through those C functions by `fmi_host` (the
//! same code path as a host calling the FMU's shared library).
#![allow(dead_code)]

// The test model of `tests/fmi_dummy_fmu`, which exports nothing itself (its shared library
// is the thin crate `fmi_dummy_fmu_cdylib`), so it is exported here into the test binary.
pub use fmi_dummy_fmu::first_order;

pub use first_order::{FirstOrder, vr};
use fmi_export::FmuModel;
use fmi_host::{Fmu, Instance, Status};

fmi_export::export_fmu!(first_order::FirstOrder);

/// The in-process FMU.
pub fn fmu() -> Fmu {
    Fmu::from_api(fmi_host::in_process_api!())
}

pub fn guid() -> String {
    FirstOrder::description().guid()
}

/// A fresh instance (debug logging off).
pub fn instance<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    fmu.instantiate(name, &guid())
        .unwrap_or_else(|log| panic!("instantiate failed: {log:?}"))
}

/// An instance in StepComplete at t = 0, no stop time.
pub fn stepping<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    let mut i = instance(fmu, name);
    assert_eq!(i.initialize(0.0, None), Status::Ok, "{:?}", i.messages());
    i
}

/// Every Real, Integer and Boolean value, as bits, for bit-for-bit comparisons.
pub fn snapshot_bits(i: &mut Instance<'_>) -> (Vec<u64>, Vec<i32>, Vec<i32>) {
    let reals = i.reals(&[0, 1, 2, 3, 4, 5]);
    let mut ints = [0; 2];
    assert_eq!(i.get_integer(&[0, 1], &mut ints), Status::Ok);
    let mut bools = [0; 2];
    assert_eq!(i.get_boolean(&[0, 1], &mut bools), Status::Ok);
    (
        reals.iter().map(|x| x.to_bits()).collect(),
        ints.to_vec(),
        bools.to_vec(),
    )
}

/// Runs `n` steps of `h` from `t`, with input `u(k)`, returning the bits after each step.
pub fn run(
    i: &mut Instance<'_>,
    t0: f64,
    h: f64,
    n: usize,
    u: impl Fn(usize) -> f64,
) -> Vec<(Vec<u64>, Vec<i32>, Vec<i32>)> {
    let mut t = t0;
    (0..n)
        .map(|k| {
            assert_eq!(i.set_real(&[vr::U.0], &[u(k)]), Status::Ok);
            assert_eq!(i.do_step(t, h), Status::Ok, "{:?}", i.messages());
            t += h;
            snapshot_bits(i)
        })
        .collect()
}

/// A deterministic, non-trivial input signal within the declared range.
pub fn signal(k: usize) -> f64 {
    let k = k as f64;
    3.0 * (0.37 * k).sin() + 0.5 * (0.05 * k).cos()
}

/// The last error message logged, for assertions.
pub fn last_error(i: &Instance<'_>) -> String {
    i.messages()
        .iter()
        .rev()
        .find(|m| m.status == Status::Error)
        .map(|m| m.message.clone())
        .unwrap_or_default()
}

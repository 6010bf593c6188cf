//! One million 1 ms steps without the FMU's clock drifting from n·h.
//!
//! The host forms each communication point as `n · h` (no accumulated rounding on its
//! side); after step n the FMU's `fmi2LastSuccessfulTime` must be that point's end, i.e.
//! `(n-1)·h + h` rounded once, which is within 2 ulp of `n · h` (each of the two roundings
//! is at most half an ulp of a number ≤ n·h, plus the rounding of n·h itself). Any clock the
//! FMU kept by itself (a sum of its own steps) would drift by ~n ulp, i.e. by hundreds of
//! thousands of ulp at the end, and fail this at once.
//!
//! A second run uses the accumulating host (`t += h`): its clock drifts from n·h by design,
//! and the FMU must follow it bit for bit (the FMU's time is the host's time).
//!
//! The full million steps take a second or two in a release build; unoptimized they take
//! longer, so `cargo test` runs 20,000 of them and CI runs this binary once more with
//! `cargo test --release -p robustness --test time_drift`. `ROBUSTNESS_DRIFT_STEPS`
//! overrides the count.

use fmi_host::{Status, sys};
use robustness::host::{configure, instance};
use robustness::{CONTROLLER, Target, record};

const H: f64 = 1e-3;
/// Steps of the clock test in the release run, and unoptimized.
const DRIFT_STEPS: usize = 1_000_000;
const DRIFT_STEPS_DEBUG: usize = 20_000;
const CLOCK: &str = "clock: 1 ms steps without drift";

fn steps() -> usize {
    std::env::var("ROBUSTNESS_DRIFT_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(if cfg!(debug_assertions) {
            DRIFT_STEPS_DEBUG
        } else {
            DRIFT_STEPS
        })
}

fn ulp(x: f64) -> f64 {
    x.next_up() - x
}

/// The cheapest configuration: the controller holding its start pose (trajectory 0) with
/// its inputs at their start values.
fn cheap(t: &Target) -> fmi_host::Instance<'static> {
    let mut i = instance(t, "clock");
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    configure(&mut i, t, t.cheap_parameters);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert!(i.exit_initialization_mode().is_success());
    i
}

fn last_time(i: &mut fmi_host::Instance<'_>) -> f64 {
    let (s, t) = i.real_status(sys::fmi2StatusKind_fmi2LastSuccessfulTime);
    assert_eq!(s, Status::Ok);
    t
}

#[test]
fn a_million_steps_do_not_drift_from_n_h() {
    let n_steps = steps();
    let t = &CONTROLLER;
    let mut i = cheap(t);
    let mut worst: f64 = 0.0;
    for n in 1..=n_steps {
        let start = (n - 1) as f64 * H;
        assert!(
            i.do_step(start, H).is_success(),
            "step {n}: {:?}",
            i.messages()
        );
        let now = last_time(&mut i);
        let exact = n as f64 * H;
        let off = (now - exact).abs() / ulp(exact);
        worst = worst.max(off);
        assert!(
            off <= 2.0,
            "step {n}: FMU time {now} is {off} ulp from n·h = {exact}"
        );
        assert_eq!(
            now.to_bits(),
            (start + H).to_bits(),
            "step {n}: not the host's point + h"
        );
    }
    record::ran_many(CLOCK, t, n_steps, 0);
    println!("{n_steps} steps of {H} s: FMU time within {worst} ulp of n·h throughout");
}

#[test]
fn the_fmu_clock_follows_an_accumulating_host_bit_for_bit() {
    let n_steps = steps();
    let mut i = cheap(&CONTROLLER);
    let mut host = 0.0f64;
    for n in 1..=n_steps {
        assert!(
            i.do_step(host, H).is_success(),
            "step {n}: {:?}",
            i.messages()
        );
        host += H;
        assert_eq!(last_time(&mut i).to_bits(), host.to_bits(), "step {n}");
    }
    // The host's own sum drifted from n·h (that is the host's business, not the FMU's).
    let drift = (host - n_steps as f64 * H).abs();
    println!("accumulating host after {n_steps} steps: {drift:e} s from n·h");
}

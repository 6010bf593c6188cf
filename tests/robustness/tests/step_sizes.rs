//! The accepted near-misses of the time checks: a last step that ends within the relative
//! tolerance of the stop time, a communication point within the tolerance, variable step
//! sizes; and the refusals that depend on a stop time (a step past it), with recovery.

use fmi_export::times_agree;
use fmi_host::Status;
use robustness::cases::step_sizes::{final_ends_accepted, final_ends_refused, near_points};
use robustness::host::{configured, initialize, input_vrs, last_error, set_inputs, snapshot};
use robustness::{TARGETS, Target, record};

const STEP_SIZES: &str = "step sizes: accepted near-misses and stop-time checks";

/// Ten steps of `h` to a stop time of ten steps.
fn to_stop(t: &Target, last_end: impl Fn(f64) -> f64) -> (Status, String, Vec<u64>) {
    let stop = t.time(10);
    let mut i = configured(t, "stop");
    assert_eq!(i.setup_experiment(0.0, Some(stop)), Status::Ok);
    initialize(&mut i, t);
    let vrs = input_vrs(t);
    let mut now = 0.0;
    for k in 0..9 {
        assert_eq!(set_inputs(&mut i, t, &vrs, k), Status::Ok);
        assert!(i.do_step(now, t.step).is_success());
        now += t.step; // the accumulating host: 0.09 is reached as 0.09999999999999999 - h
    }
    assert_eq!(set_inputs(&mut i, t, &vrs, 9), Status::Ok);
    let end = last_end(stop);
    let s = i.do_step(now, end - now);
    let bits = snapshot(&mut i, t);
    (s, last_error(&i), bits)
}

#[test]
fn a_final_step_within_the_tolerance_of_the_stop_time_is_accepted() {
    for t in TARGETS {
        let stop = t.time(10);
        // The accumulating host lands on 0.09999999999999999 + 0.01, not on 0.1.
        for end in final_ends_accepted(stop) {
            record::case(STEP_SIZES, t, || {
                let (s, log, _) = to_stop(t, |_| end);
                assert!(s.is_success(), "{}: end {end:e}: {s:?} {log}", t.name);
            });
        }
        for end in final_ends_refused(stop, t.step) {
            record::case(STEP_SIZES, t, || {
                let (s, log, _) = to_stop(t, |_| end);
                assert_eq!(s, Status::Error, "{}: end {end:e}", t.name);
                assert!(log.contains("after stopTime"), "{}: {log}", t.name);
            });
        }
    }
}

#[test]
fn a_step_past_the_stop_time_is_refused_and_the_run_recovers() {
    for t in TARGETS {
        record::case(STEP_SIZES, t, || past_the_stop_time(t));
    }
}

fn past_the_stop_time(t: &'static Target) {
    let stop = t.time(4);
    let mut reference = configured(t, "reference");
    assert_eq!(reference.setup_experiment(0.0, Some(stop)), Status::Ok);
    initialize(&mut reference, t);
    let mut subject = configured(t, "subject");
    assert_eq!(subject.setup_experiment(0.0, Some(stop)), Status::Ok);
    initialize(&mut subject, t);
    let vrs = input_vrs(t);
    for k in 0..4 {
        for i in [&mut reference, &mut subject] {
            assert_eq!(set_inputs(i, t, &vrs, k), Status::Ok);
        }
        if k == 3 {
            let saved = subject.get_state().unwrap();
            assert_eq!(subject.do_step(t.time(k), 2.0 * t.step), Status::Error);
            assert!(last_error(&subject).contains("after stopTime"));
            assert_eq!(subject.set_state(&saved), Status::Ok);
            assert_eq!(subject.free_state(saved), Status::Ok);
        }
        for i in [&mut reference, &mut subject] {
            assert!(i.do_step(t.time(k), t.step).is_success());
        }
        assert_eq!(
            snapshot(&mut reference, t),
            snapshot(&mut subject, t),
            "{} step {k}",
            t.name
        );
    }
    // At the stop time, no further step.
    assert_eq!(subject.do_step(stop, t.step), Status::Error, "{}", t.name);
}

#[test]
fn communication_points_within_the_tolerance_and_variable_steps_are_accepted() {
    for t in TARGETS {
        let mut i = configured(t, "near");
        initialize(&mut i, t);
        let vrs = input_vrs(t);
        let mut now = 0.0;
        for (k, (offset, h)) in near_points(t.step).into_iter().enumerate() {
            record::case(STEP_SIZES, t, || {
                assert_eq!(set_inputs(&mut i, t, &vrs, k), Status::Ok);
                let at = now + offset;
                assert!(times_agree(at, now));
                let s = i.do_step(at, h);
                assert!(
                    s.is_success(),
                    "{}: offset {offset:e}, h {h:e}: {:?}",
                    t.name,
                    i.messages()
                );
                // The FMU's clock is the host's point plus the step: no drift of its own.
                now = at + h;
                let (s, time) = i.real_status(fmi_host::sys::fmi2StatusKind_fmi2LastSuccessfulTime);
                assert_eq!(
                    (s, time.to_bits()),
                    (Status::Ok, now.to_bits()),
                    "{}",
                    t.name
                );
            });
        }
    }
}

/// Finite step sizes far beyond a run's length, each under a deadline.
use robustness::cases::step_sizes::HUGE_STEPS;

fn huge_step(t: &'static Target, h: f64) -> Result<Status, String> {
    robustness::watchdog::within(std::time::Duration::from_secs(20), move || {
        let mut i = configured(t, "huge");
        initialize(&mut i, t);
        let s = i.do_step(0.0, h);
        if s == Status::Error {
            assert!(
                last_error(&i).starts_with("fmi2DoStep"),
                "{:?}",
                i.messages()
            );
        }
        s
    })
}

#[test]
fn huge_finite_steps_return() {
    for t in TARGETS {
        for h in HUGE_STEPS {
            let s = huge_step(t, h);
            let returned = matches!(s, Ok(Status::Ok | Status::Warning | Status::Error));
            record::ran("step sizes: huge finite steps return", t, returned);
            assert!(returned, "{}: h = {h:e}: {s:?}", t.name);
        }
    }
    // A long but feasible step (4,000 substeps of the plant) just works.
    for t in TARGETS {
        let mut i = configured(t, "long");
        initialize(&mut i, t);
        let s = i.do_step(0.0, 10.0);
        record::ran("step sizes: huge finite steps return", t, s.is_success());
        assert!(s.is_success(), "{}: {:?}", t.name, i.messages());
    }
}

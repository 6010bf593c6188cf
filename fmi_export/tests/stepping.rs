//! `fmi2DoStep`'s time checks, lazy outputs, model errors, panics and warnings.

mod common;

use common::{FirstOrder, first_order, fmu, instance, last_error, run, signal, stepping, vr};
use fmi_export::{TIME_REL_EPS, decode_state};
use fmi_host::{Status, sys};

#[test]
fn the_model_is_stepped_exactly() {
    // tau·dx/dt = k·u − x from x0 = 0 with u = 1: x(t) = k(1 − e^(−t/tau)). The model uses
    // the exact discretization, so after many steps only rounding separates the two
    // (1e-12 is ~10^4 ulps of x ≈ 2).
    let fmu = fmu();
    let mut i = stepping(&fmu, "exact");
    let (k, tau, h) = (2.0, 0.5, 0.01);
    run(&mut i, 0.0, h, 100, |_| 1.0);
    let y = i.reals(&[vr::Y.0])[0];
    let t: f64 = (0..100).fold(0.0, |t, _| t + h);
    assert!((y - k * (1.0 - (-t / tau).exp())).abs() < 1e-12, "y = {y}");
    let mut steps = [0];
    assert_eq!(i.get_integer(&[vr::STEPS.0], &mut steps), Status::Ok);
    assert_eq!(steps, [100]);
}

#[test]
fn a_step_must_start_at_the_current_time() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "time");
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    // Within the relative tolerance: the host's t wins.
    let t = 0.1 * (1.0 + 0.5 * TIME_REL_EPS);
    assert_eq!(i.do_step(t, 0.1), Status::Ok, "{:?}", i.messages());
    assert_eq!(
        i.real_status(sys::fmi2StatusKind_fmi2LastSuccessfulTime).1,
        t + 0.1
    );
    // A skipped step.
    assert_eq!(i.do_step(t + 0.2, 0.1), Status::Error);
    assert!(
        last_error(&i).contains("is not the FMU's current time"),
        "{}",
        last_error(&i)
    );
}

#[test]
fn step_size_and_time_must_be_finite_and_positive() {
    let fmu = fmu();
    for (t, h, message) in [
        (0.0, 0.0, "communicationStepSize 0 must be finite and > 0"),
        (
            0.0,
            -0.1,
            "communicationStepSize -0.1 must be finite and > 0",
        ),
        (
            0.0,
            f64::NAN,
            "communicationStepSize NaN must be finite and > 0",
        ),
        (
            0.0,
            f64::INFINITY,
            "communicationStepSize inf must be finite and > 0",
        ),
        (f64::NAN, 0.1, "currentCommunicationPoint NaN is not finite"),
    ] {
        let mut i = stepping(&fmu, "h");
        assert_eq!(i.do_step(t, h), Status::Error);
        assert_eq!(last_error(&i), format!("fmi2DoStep: {message}"));
    }
}

#[test]
fn the_last_step_may_end_at_stop_time_within_epsilon() {
    let fmu = fmu();
    let mut i = instance(&fmu, "stop");
    assert_eq!(i.initialize(0.0, Some(1.0)), Status::Ok);
    // Ten steps of 0.1 summed by the host end at 0.9999999999999999, not 1.
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(i.do_step(t, 0.1), Status::Ok);
        t += 0.1;
    }
    assert_ne!(t, 1.0);
    let mut i = instance(&fmu, "stop2");
    assert_eq!(i.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(
        i.do_step(0.0, 1.0 + 0.5 * TIME_REL_EPS),
        Status::Ok,
        "within epsilon"
    );
    let mut i = instance(&fmu, "stop3");
    assert_eq!(i.initialize(0.0, Some(1.0)), Status::Ok);
    assert_eq!(i.do_step(0.0, 1.0 + 10.0 * TIME_REL_EPS), Status::Error);
    assert!(
        last_error(&i).contains("after stopTime 1"),
        "{}",
        last_error(&i)
    );
    let mut i = instance(&fmu, "stop4");
    assert_eq!(
        i.setup_experiment(1.0, Some(0.5)),
        Status::Error,
        "stop before start"
    );
}

#[test]
fn time_follows_the_host_without_drift() {
    // The host computes t = k·h (no accumulation); after 10^4 steps the FMU's time is
    // exactly the host's last t + h, not a sum of 10^4 roundings.
    let fmu = fmu();
    let mut i = stepping(&fmu, "drift");
    let h = 1e-3;
    for k in 0..10_000 {
        assert_eq!(i.do_step(f64::from(k) * h, h), Status::Ok);
    }
    let (s, t) = i.real_status(sys::fmi2StatusKind_fmi2LastSuccessfulTime);
    assert_eq!(s, Status::Ok);
    assert_eq!(t.to_bits(), (9999.0 * h + h).to_bits());
}

#[test]
fn outputs_follow_inputs_lazily_between_steps() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "lazy");
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    let y = i.reals(&[vr::Y.0])[0];
    assert_eq!(i.set_real(&[vr::U.0], &[3.0]), Status::Ok);
    // y_direct = k·u + x reflects the new u at the same communication point; y does not.
    assert_eq!(i.reals(&[vr::Y_DIRECT.0, vr::Y.0]), [2.0 * 3.0 + y, y]);
}

#[test]
fn outputs_read_in_initialization_mode_are_consistent() {
    let fmu = fmu();
    let mut i = instance(&fmu, "init");
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[vr::X0.0, vr::U.0], &[1.5, 2.0]), Status::Ok);
    assert_eq!(i.reals(&[vr::Y.0, vr::Y_DIRECT.0]), [1.5, 2.0 * 2.0 + 1.5]);
    assert_eq!(i.set_real(&[vr::U.0], &[-1.0]), Status::Ok); // y_direct = k·u + x0
    assert_eq!(i.reals(&[vr::Y_DIRECT.0]), [-2.0 + 1.5]);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.reals(&[vr::Y.0, vr::Y_DIRECT.0]), [1.5, -2.0 + 1.5]);
}

#[test]
fn a_model_error_fails_the_step_with_the_models_message() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "model-error");
    assert_eq!(
        i.set_real(&[vr::U.0], &[first_order::REFUSED_INPUT]),
        Status::Ok
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert_eq!(
        last_error(&i),
        format!(
            "fmi2DoStep: model error in the step from t = 0: {}",
            first_order::REFUSED_MESSAGE
        )
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Error, "now in state Error");
}

#[test]
fn a_panic_in_the_model_becomes_an_error_and_the_run_can_be_restored() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "panic");
    run(&mut i, 0.0, 0.1, 3, signal);
    let saved = i.get_state().unwrap();
    let expected = run(&mut i, 0.3, 0.1, 3, signal);
    assert_eq!(i.set_state(&saved), Status::Ok);

    assert_eq!(
        i.set_real(&[vr::U.0], &[first_order::PANIC_INPUT]),
        Status::Ok
    );
    // The lazy update of y_direct panics first: in fmi2GetReal.
    assert_eq!(i.get_real(&[vr::Y_DIRECT.0], &mut [0.0]), Status::Error);
    let message = last_error(&i);
    assert!(
        message.starts_with("fmi2GetReal: panic: test model: magic input u = 13"),
        "{message}"
    );
    assert!(message.ends_with("the instance is now in state Error"));
    assert_eq!(i.set_state(&saved), Status::Ok);
    assert_eq!(
        i.set_real(&[vr::U.0], &[first_order::PANIC_INPUT]),
        Status::Ok
    );
    assert_eq!(i.do_step(0.3, 0.1), Status::Error);
    assert!(
        last_error(&i).starts_with("fmi2DoStep: panic: test model: magic input u = 13 in do_step")
    );

    assert_eq!(i.set_state(&saved), Status::Ok);
    assert_eq!(run(&mut i, 0.3, 0.1, 3, signal), expected);
}

#[test]
fn a_model_warning_makes_the_call_return_warning() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "warn");
    assert_eq!(i.set_real(&[vr::U.0], &[100.0]), Status::Ok);
    // x → k·u = 200 with tau = 0.5: |x| passes 50 within a second.
    let mut t = 0.0;
    let mut statuses = Vec::new();
    for _ in 0..20 {
        statuses.push(i.do_step(t, 0.1));
        t += 0.1;
    }
    assert_eq!(statuses[0], Status::Ok);
    assert_eq!(*statuses.last().unwrap(), Status::Warning);
    let warning = i
        .messages()
        .into_iter()
        .find(|m| m.status == Status::Warning)
        .expect("warning logged");
    assert_eq!(warning.category, "logStatusWarning");
    assert!(warning.message.contains("exceeds 50"));
    let s = i.get_state().unwrap();
    let bytes = i.serialize_state(&s).unwrap();
    let state = decode_state::<FirstOrder>(&bytes).unwrap().state();
    assert_eq!(
        state,
        fmi_export::State::StepComplete,
        "a warning is no error"
    );
}

//! Pointers, value references, types, settability and values, through the C functions.

mod common;

use common::{fmu, instance, last_error, stepping, vr};
use fmi_host::{Status, sys};
use std::ptr::{null, null_mut};

fn err(raw: sys::fmi2Status) -> bool {
    raw == sys::fmi2Status_fmi2Error
}

#[test]
fn a_null_component_is_an_error_for_every_function() {
    let fmu = fmu();
    let a = *fmu.api();
    let c = null_mut();
    let mut state: sys::fmi2FMUstate = null_mut();
    let (mut r, mut n, mut s, mut size) = (0.0, 0, 0u32, 0usize);
    let mut text: sys::fmi2String = null();
    // SAFETY: NULL component; every other pointer is valid or NULL with a zero count.
    unsafe {
        assert!(err(a.fmi2SetDebugLogging.unwrap()(c, 1, 0, null())));
        assert!(err(a.fmi2SetupExperiment.unwrap()(c, 0, 0.0, 0.0, 0, 0.0)));
        assert!(err(a.fmi2EnterInitializationMode.unwrap()(c)));
        assert!(err(a.fmi2ExitInitializationMode.unwrap()(c)));
        assert!(err(a.fmi2Terminate.unwrap()(c)));
        assert!(err(a.fmi2Reset.unwrap()(c)));
        assert!(err(a.fmi2GetReal.unwrap()(c, null(), 0, null_mut())));
        assert!(err(a.fmi2GetInteger.unwrap()(c, null(), 0, null_mut())));
        assert!(err(a.fmi2GetBoolean.unwrap()(c, null(), 0, null_mut())));
        assert!(err(a.fmi2GetString.unwrap()(c, null(), 0, null_mut())));
        assert!(err(a.fmi2SetReal.unwrap()(c, null(), 0, null())));
        assert!(err(a.fmi2SetInteger.unwrap()(c, null(), 0, null())));
        assert!(err(a.fmi2SetBoolean.unwrap()(c, null(), 0, null())));
        assert!(err(a.fmi2SetString.unwrap()(c, null(), 0, null())));
        assert!(err(a.fmi2GetFMUstate.unwrap()(c, &mut state)));
        assert!(err(a.fmi2SetFMUstate.unwrap()(c, state)));
        assert!(err(a.fmi2FreeFMUstate.unwrap()(c, &mut state)));
        assert!(err(a.fmi2SerializedFMUstateSize.unwrap()(
            c, state, &mut size
        )));
        assert!(err(a.fmi2SerializeFMUstate.unwrap()(
            c,
            state,
            null_mut(),
            0
        )));
        assert!(err(a.fmi2DeSerializeFMUstate.unwrap()(
            c,
            null(),
            0,
            &mut state
        )));
        assert!(err(a.fmi2GetDirectionalDerivative.unwrap()(
            c,
            null(),
            0,
            null(),
            0,
            null(),
            null_mut()
        )));
        assert!(err(a.fmi2SetRealInputDerivatives.unwrap()(
            c,
            null(),
            0,
            null(),
            null()
        )));
        assert!(err(a.fmi2GetRealOutputDerivatives.unwrap()(
            c,
            null(),
            0,
            null(),
            null_mut()
        )));
        assert!(err(a.fmi2DoStep.unwrap()(c, 0.0, 0.1, 0)));
        assert!(err(a.fmi2CancelStep.unwrap()(c)));
        assert!(err(a.fmi2GetStatus.unwrap()(c, 0, &mut s)));
        assert!(err(a.fmi2GetRealStatus.unwrap()(c, 2, &mut r)));
        assert!(err(a.fmi2GetIntegerStatus.unwrap()(c, 0, &mut n)));
        assert!(err(a.fmi2GetBooleanStatus.unwrap()(c, 3, &mut n)));
        assert!(err(a.fmi2GetStringStatus.unwrap()(c, 1, &mut text)));
        a.fmi2FreeInstance.unwrap()(c); // ignored, as the standard allows
    }
    assert!(state.is_null());
}

#[test]
fn null_arrays_with_a_count_are_errors_and_without_are_fine() {
    let fmu = fmu();
    let i = stepping(&fmu, "nulls");
    let a = *i.api();
    let c = i.raw();
    let v = [vr::U.0];
    // SAFETY: live component; pointers valid or NULL as stated.
    unsafe {
        assert_eq!(
            a.fmi2SetReal.unwrap()(c, null(), 0, null()),
            sys::fmi2Status_fmi2OK
        );
        assert_eq!(
            a.fmi2GetReal.unwrap()(c, null(), 0, null_mut()),
            sys::fmi2Status_fmi2OK
        );
        assert_eq!(
            a.fmi2GetInteger.unwrap()(c, null(), 0, null_mut()),
            sys::fmi2Status_fmi2OK
        );
        assert_eq!(
            a.fmi2SetBoolean.unwrap()(c, null(), 0, null()),
            sys::fmi2Status_fmi2OK
        );
        assert!(err(a.fmi2GetReal.unwrap()(c, v.as_ptr(), 1, null_mut())));
    }
    assert_eq!(last_error(&i), "fmi2GetReal: value is NULL");
    let i = stepping(&fmu, "nulls2");
    let c = i.raw();
    // SAFETY: as above.
    unsafe {
        assert!(err(a.fmi2SetReal.unwrap()(c, null(), 1, [1.0].as_ptr())));
    }
    assert_eq!(last_error(&i), "fmi2SetReal: vr is NULL");
    let i = stepping(&fmu, "nulls3");
    let c = i.raw();
    // SAFETY: as above.
    unsafe {
        assert!(err(a.fmi2GetRealStatus.unwrap()(c, 2, null_mut())));
    }
    assert_eq!(last_error(&i), "fmi2GetRealStatus: value is NULL");
    let i = stepping(&fmu, "nulls4");
    let names = [null()];
    // SAFETY: as above; the category array holds one NULL string.
    unsafe {
        assert!(err(a.fmi2SetDebugLogging.unwrap()(
            i.raw(),
            1,
            1,
            names.as_ptr()
        )));
    }
    assert_eq!(last_error(&i), "fmi2SetDebugLogging: categories[0] is NULL");
}

#[test]
fn unknown_value_references_name_the_call_and_the_vr() {
    let fmu = fmu();
    type Case = (
        &'static str,
        fn(&mut fmi_host::Instance<'_>) -> Status,
        &'static str,
    );
    let cases: [Case; 5] = [
        (
            "real",
            |i| i.get_real(&[6], &mut [0.0]),
            "fmi2GetReal: unknown value reference 6: this FMU's Real value references are 0..=5",
        ),
        (
            "int",
            |i| i.set_integer(&[2], &[0]),
            "fmi2SetInteger: unknown value reference 2: this FMU's Integer value references are 0..=1",
        ),
        (
            "bool",
            |i| i.get_boolean(&[7], &mut [0]),
            "fmi2GetBoolean: unknown value reference 7: this FMU's Boolean value references are 0..=1",
        ),
        (
            "huge",
            |i| i.set_real(&[u32::MAX], &[0.0]),
            "fmi2SetReal: unknown value reference 4294967295",
        ),
        (
            "string",
            |i| {
                let mut out = [std::ptr::null(); 1];
                // SAFETY: arrays of one element.
                Status::from_raw(unsafe {
                    i.api().fmi2GetString.unwrap()(i.raw(), [0].as_ptr(), 1, out.as_mut_ptr())
                })
            },
            "fmi2GetString: unknown value reference 0: this FMU has no String variables",
        ),
    ];
    for (name, f, message) in cases {
        let mut i = stepping(&fmu, name);
        assert_eq!(f(&mut i), Status::Error, "{name}");
        assert!(
            last_error(&i).starts_with(message),
            "{name}: {}",
            last_error(&i)
        );
    }
}

#[test]
fn only_settable_variables_can_be_set() {
    let fmu = fmu();
    // Outputs never.
    let mut i = instance(&fmu, "out");
    assert_eq!(i.set_real(&[vr::Y.0], &[1.0]), Status::Error);
    assert!(
        last_error(&i).contains("y (vr 1, causality Output"),
        "{}",
        last_error(&i)
    );
    // Fixed parameters before initialization ends, not after.
    let mut i = instance(&fmu, "fixed");
    assert_eq!(i.set_real(&[vr::K.0], &[3.0]), Status::Ok);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[vr::K.0], &[4.0]), Status::Ok);
    assert_eq!(i.set_integer(&[vr::MODE.0], &[1]), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.reals(&[vr::K.0]), [4.0]);
    assert_eq!(i.set_real(&[vr::K.0], &[5.0]), Status::Error);
    assert!(last_error(&i).contains(
        "k (vr 2, causality Parameter, variability Fixed) cannot be set in state StepComplete"
    ));
    // Tunable parameters and inputs also between steps.
    let mut i = stepping(&fmu, "tunable");
    assert_eq!(i.set_real(&[vr::TAU.0, vr::U.0], &[0.25, 1.0]), Status::Ok);
    assert_eq!(i.set_boolean(&[vr::FROZEN.0], &[true]), Status::Ok);
    assert_eq!(i.reals(&[vr::TAU.0, vr::U.0]), [0.25, 1.0]);
}

#[test]
fn a_refused_set_changes_nothing() {
    let fmu = fmu();
    let mut i = instance(&fmu, "atomic");
    assert_eq!(i.set_real(&[vr::U.0, vr::K.0], &[1.0, -1.0]), Status::Error);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    // u keeps its start value 0 although it came first in the refused call.
    assert_eq!(i.reals(&[vr::U.0, vr::K.0]), [0.0, 2.0]);
}

#[test]
fn reals_must_be_finite_and_within_bounds() {
    let fmu = fmu();
    let cases = [
        (
            vr::U.0,
            f64::NAN,
            "fmi2SetReal: u (vr 0) = NaN is not a finite number",
        ),
        (
            vr::U.0,
            f64::INFINITY,
            "fmi2SetReal: u (vr 0) = inf is not a finite number",
        ),
        (
            vr::U.0,
            f64::NEG_INFINITY,
            "fmi2SetReal: u (vr 0) = -inf is not a finite number",
        ),
        (
            vr::U.0,
            100.5,
            "fmi2SetReal: u (vr 0) = 100.5 is above its maximum 100",
        ),
        (
            vr::U.0,
            -101.0,
            "fmi2SetReal: u (vr 0) = -101 is below its minimum -100",
        ),
        (
            vr::TAU.0,
            0.0,
            "fmi2SetReal: tau (vr 3) = 0 is below its minimum 0.001",
        ),
    ];
    for (v, x, message) in cases {
        let mut i = stepping(&fmu, "bounds");
        assert_eq!(i.set_real(&[v], &[x]), Status::Error, "{x}");
        assert_eq!(last_error(&i), message);
    }
    let mut i = stepping(&fmu, "edges");
    assert_eq!(
        i.set_real(&[vr::U.0, vr::TAU.0], &[100.0, 1e-3]),
        Status::Ok,
        "bounds are inclusive"
    );
}

#[test]
fn integers_and_booleans_are_validated() {
    let fmu = fmu();
    let mut i = instance(&fmu, "int");
    assert_eq!(i.set_integer(&[vr::MODE.0], &[2]), Status::Error);
    assert_eq!(
        last_error(&i),
        "fmi2SetInteger: mode (vr 0) = 2 is above its maximum 1"
    );
    let mut i = stepping(&fmu, "bool");
    assert_eq!(i.set_boolean_raw(&[vr::FROZEN.0], &[2]), Status::Error);
    assert_eq!(
        last_error(&i),
        "fmi2SetBoolean: frozen (vr 0) = 2 is neither fmi2False (0) nor fmi2True (1)"
    );
    let mut i = stepping(&fmu, "bool-ok");
    assert_eq!(i.set_boolean_raw(&[vr::FROZEN.0], &[1]), Status::Ok);
    let mut out = [7];
    assert_eq!(i.get_boolean(&[vr::FROZEN.0], &mut out), Status::Ok);
    assert_eq!(out, [1]);
}

#[test]
fn unsupported_capabilities_say_which_flag() {
    let fmu = fmu();
    let i = stepping(&fmu, "caps");
    let (a, c) = (*i.api(), i.raw());
    // SAFETY: live component; zero counts with NULL arrays.
    let s = unsafe {
        a.fmi2GetDirectionalDerivative.unwrap()(c, null(), 0, null(), 0, null(), null_mut())
    };
    assert!(err(s));
    assert!(last_error(&i).contains("providesDirectionalDerivative=false"));
    let i = stepping(&fmu, "caps2");
    let c = i.raw();
    // SAFETY: as above.
    let s = unsafe { a.fmi2SetRealInputDerivatives.unwrap()(c, null(), 0, null(), null()) };
    assert!(err(s));
    assert!(last_error(&i).contains("canInterpolateInputs=false"));
    let i = stepping(&fmu, "caps3");
    // SAFETY: as above.
    let s =
        unsafe { a.fmi2GetRealOutputDerivatives.unwrap()(i.raw(), null(), 0, null(), null_mut()) };
    assert!(err(s));
    assert!(last_error(&i).contains("maxOutputDerivativeOrder=0"));
}

#[test]
fn status_queries_follow_the_standard() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "status");
    assert_eq!(i.do_step(0.0, 0.25), Status::Ok);
    assert_eq!(
        i.real_status(sys::fmi2StatusKind_fmi2LastSuccessfulTime),
        (Status::Ok, 0.25)
    );
    assert_eq!(
        i.boolean_status(sys::fmi2StatusKind_fmi2Terminated),
        (Status::Ok, 0)
    );
    assert_eq!(
        i.status(sys::fmi2StatusKind_fmi2DoStepStatus),
        Status::Discard
    );
    assert_eq!(i.status(99), Status::Discard);
    assert!(
        i.messages().iter().any(|m| m.status == Status::Discard
            && m.message.contains("fmi2DoStepStatus is not available"))
    );
    assert_eq!(
        i.do_step(0.25, 0.25),
        Status::Ok,
        "a Discard does not stop the run"
    );
}

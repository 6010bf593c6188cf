//! The state-machine table, checked through the exported C functions: every call in every
//! state either passes the check or is refused with "fmi2X is not allowed in state Y", and a
//! refusal puts the instance into state Error.

mod common;

use common::{FirstOrder, fmu, guid, instance, last_error, stepping, vr};
use fmi_export::fmu_state::{RunState, encode};
use fmi_export::state_machine::{Call, TABLE};
use fmi_export::{FmuModel, State, Values, decode_state};
use fmi_host::{Instance, Status, sys};

const T_CRAFTED: f64 = 0.5;

/// A serialized FMU state that puts an instance into `state` at t = 0.5. This reaches the
/// states no call sequence of a synchronous FMU enters (StepFailed, StepCanceled, Fatal).
fn crafted(state: State) -> Vec<u8> {
    let run = RunState {
        state,
        time: T_CRAFTED,
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
        outputs_stale: false,
    };
    let values = Values::from_start_values(FirstOrder::description());
    encode(&guid(), run, &values, &FirstOrder::new()).unwrap()
}

/// The state the instance is in, read back through a serialized FMU state.
fn state_of(i: &mut Instance<'_>) -> State {
    let s = i.get_state().expect("fmi2GetFMUstate");
    let bytes = i.serialize_state(&s).expect("serialize");
    i.free_state(s);
    decode_state::<FirstOrder>(&bytes).unwrap().state()
}

/// Calls `call` through its C function with arguments that are valid apart from the state.
fn invoke(
    i: &mut Instance<'_>,
    call: Call,
    target: &fmi_host::FmuState,
    spare: fmi_host::FmuState,
) -> Status {
    let api = *i.api();
    let c = i.raw();
    // SAFETY (raw calls): live component; NULL arrays only with a count of 0.
    unsafe {
        match call {
            Call::SetDebugLogging => i.set_debug_logging(false, &[]),
            Call::FreeInstance => unreachable!("checked separately"),
            Call::SetupExperiment => i.setup_experiment(0.0, None),
            Call::EnterInitializationMode => i.enter_initialization_mode(),
            Call::ExitInitializationMode => i.exit_initialization_mode(),
            Call::Terminate => i.terminate(),
            Call::Reset => i.reset(),
            Call::GetReal => i.get_real(&[vr::Y.0], &mut [0.0]),
            Call::GetInteger => i.get_integer(&[vr::STEPS.0], &mut [0]),
            Call::GetBoolean => i.get_boolean(&[vr::SATURATED.0], &mut [0]),
            Call::GetString => Status::from_raw(api.fmi2GetString.unwrap()(
                c,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
            )),
            Call::SetReal => i.set_real(&[vr::U.0], &[1.0]),
            Call::SetInteger => i.set_integer(&[], &[]),
            Call::SetBoolean => i.set_boolean(&[], &[]),
            Call::SetString => Status::from_raw(api.fmi2SetString.unwrap()(
                c,
                std::ptr::null(),
                0,
                std::ptr::null(),
            )),
            Call::GetFmuState => i.get_state().map(|_| Status::Ok).unwrap_or_else(|s| s),
            Call::SetFmuState => i.set_state(target),
            Call::FreeFmuState => i.free_state(spare),
            Call::SerializedFmuStateSize => {
                let mut size = 0;
                Status::from_raw(api.fmi2SerializedFMUstateSize.unwrap()(
                    c,
                    target.raw(),
                    &mut size,
                ))
            }
            Call::SerializeFmuState => {
                let mut buf = vec![0u8; 4096];
                let f = api.fmi2SerializeFMUstate.unwrap();
                Status::from_raw(f(c, target.raw(), buf.as_mut_ptr().cast(), buf.len()))
            }
            Call::DeSerializeFmuState => i
                .deserialize_state(&crafted(State::StepComplete))
                .map(|_| Status::Ok)
                .unwrap_or_else(|s| s),
            Call::GetDirectionalDerivative => {
                let f = api.fmi2GetDirectionalDerivative.unwrap();
                Status::from_raw(f(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                ))
            }
            Call::SetRealInputDerivatives => {
                let f = api.fmi2SetRealInputDerivatives.unwrap();
                Status::from_raw(f(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null(),
                ))
            }
            Call::GetRealOutputDerivatives => {
                let f = api.fmi2GetRealOutputDerivatives.unwrap();
                Status::from_raw(f(
                    c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                ))
            }
            Call::DoStep => i.do_step(T_CRAFTED, 0.01),
            Call::CancelStep => i.cancel_step(),
            Call::GetStatus => i.status(sys::fmi2StatusKind_fmi2DoStepStatus),
            Call::GetRealStatus => i.real_status(sys::fmi2StatusKind_fmi2LastSuccessfulTime).0,
            Call::GetIntegerStatus => {
                let mut v = 0;
                let f = api.fmi2GetIntegerStatus.unwrap();
                Status::from_raw(f(c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut v))
            }
            Call::GetBooleanStatus => i.boolean_status(sys::fmi2StatusKind_fmi2Terminated).0,
            Call::GetStringStatus => {
                let mut v: sys::fmi2String = std::ptr::null();
                let f = api.fmi2GetStringStatus.unwrap();
                Status::from_raw(f(c, sys::fmi2StatusKind_fmi2PendingStatus, &mut v))
            }
        }
    }
}

#[test]
fn every_call_in_every_state_follows_the_table() {
    let fmu = fmu();
    let mut checked = 0;
    for state in State::ALL {
        for &(call, name, _) in TABLE.iter().filter(|(c, _, _)| *c != Call::FreeInstance) {
            let mut i = instance(&fmu, "table");
            let target = i.deserialize_state(&crafted(state)).unwrap();
            let spare = i.deserialize_state(&crafted(State::StepComplete)).unwrap();
            assert_eq!(i.set_state(&target), Status::Ok, "{:?}", i.messages());
            i.take_messages();
            let status = invoke(&mut i, call, &target, spare);
            let refusal = format!("{name} is not allowed in state {state}");
            if call.is_allowed(state) {
                assert!(
                    !i.logged("is not allowed"),
                    "{name} in {state}: {:?}",
                    i.messages()
                );
            } else {
                assert_eq!(status, Status::Error, "{name} in {state}");
                assert_eq!(last_error(&i), refusal);
                if state != State::Fatal {
                    assert_eq!(state_of(&mut i), State::Error, "{name} in {state}");
                }
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 8 * 30);
}

#[test]
fn free_instance_works_in_error_and_fatal() {
    let fmu = fmu();
    for state in [State::Error, State::Fatal, State::Terminated] {
        let mut i = instance(&fmu, "free");
        let s = i.deserialize_state(&crafted(state)).unwrap();
        assert_eq!(i.set_state(&s), Status::Ok);
        drop(i); // fmi2FreeInstance; a crash or leak checker would catch misuse here
    }
}

#[test]
fn a_normal_run_passes_through_the_states() {
    let fmu = fmu();
    let mut i = instance(&fmu, "run");
    assert_eq!(state_of(&mut i), State::Instantiated);
    assert_eq!(i.setup_experiment(0.0, Some(1.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(state_of(&mut i), State::InitializationMode);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(state_of(&mut i), State::StepComplete);
    assert_eq!(i.do_step(0.0, 0.5), Status::Ok);
    assert_eq!(state_of(&mut i), State::StepComplete);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(state_of(&mut i), State::Terminated);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(state_of(&mut i), State::Instantiated);
    assert_eq!(
        i.initialize(0.0, None),
        Status::Ok,
        "usable again after reset"
    );
}

#[test]
fn after_an_error_only_recovery_works_and_reset_recovers() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "err");
    assert_eq!(i.do_step(0.0, -1.0), Status::Error);
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    assert_eq!(last_error(&i), "fmi2DoStep is not allowed in state Error");
    assert_eq!(i.set_real(&[vr::U.0], &[1.0]), Status::Error);
    assert_eq!(i.terminate(), Status::Error);
    assert!(
        i.get_real(&[vr::Y.0], &mut [0.0]).is_success(),
        "debug reads allowed"
    );
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
}

#[test]
fn cancel_step_is_never_allowed_in_a_synchronous_fmu() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "cancel");
    assert_eq!(i.cancel_step(), Status::Error);
    assert_eq!(
        last_error(&i),
        "fmi2CancelStep is not allowed in state StepComplete"
    );
}

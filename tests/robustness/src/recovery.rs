//! The recovery harness: the standard's answer to `fmi2Error` is to restore an FMU state
//! saved before the failing call (`fmi2SetFMUstate`), and the run must then continue exactly
//! as if the call had never been made.
//!
//! For one [`Case`]: a run is started as the reference run is; in the case's phase the host
//! saves the state, makes the bad call, checks the status, the logged message and that the
//! instance is now in state Error, restores the saved state and finishes the run. Every
//! value after every step is compared bit for bit with a reference instance that never saw
//! the call. A harmless case runs the same way without the restore.

use crate::cases::{Case, Expect, Phase};
use crate::host::{Bits, configured, initialize, last_error, run, state_of};
use crate::targets::Target;
use fmi_export::State;
use fmi_host::{Instance, Status};

/// The communication point at which StepComplete cases are called.
pub const FAULT_STEP: usize = 3;
/// Steps per run: enough after the fault to cross the grasp event (t_g = 0.045 s) and the
/// sensor sampling instants, so a lost bit of any part of the state shows.
pub const RUN_STEPS: usize = 8;

/// The reference run: every value after each of [`RUN_STEPS`] steps.
pub fn reference(t: &Target) -> Vec<Bits> {
    let mut i = configured(t, "reference");
    initialize(&mut i, t);
    run(&mut i, t, 0, RUN_STEPS)
}

fn fault(i: &mut Instance<'_>, t: &Target, case: &Case) -> Result<(), String> {
    let saved = i
        .get_state()
        .map_err(|s| format!("fmi2GetFMUstate: {s:?}"))?;
    i.take_messages();
    let status = (case.call)(i, t);
    let outcome = match &case.expect {
        Expect::Harmless if status.is_success() => Ok(()),
        Expect::Harmless => Err(format!(
            "expected success, got {status:?}: {:?}",
            i.messages()
        )),
        Expect::Error(_) if status != Status::Error => Err(format!(
            "expected fmi2Error, got {status:?}: {:?}",
            i.messages()
        )),
        Expect::Error(texts) => {
            let message = last_error(i);
            let missing: Vec<_> = texts
                .iter()
                .filter(|x| !message.contains(x.as_str()))
                .collect();
            let state = state_of(i).map(|r| r.state);
            if !missing.is_empty() {
                Err(format!("log \"{message}\" lacks {missing:?}"))
            } else if state != Some(State::Error) {
                Err(format!("after fmi2Error the state is {state:?}, not Error"))
            } else if i.set_state(&saved) != Status::Ok {
                Err(format!(
                    "fmi2SetFMUstate refused the saved state: {:?}",
                    i.messages()
                ))
            } else {
                Ok(())
            }
        }
    };
    assert_eq!(i.free_state(saved), Status::Ok);
    outcome
}

/// Runs `case` as described in the module docs; `Err` says what went wrong.
pub fn check(t: &Target, case: &Case, reference: &[Bits]) -> Result<(), String> {
    let mut i = configured(t, "subject");
    if case.phase == Phase::Instantiated {
        fault(&mut i, t, case)?;
    }
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    if case.phase == Phase::InitializationMode {
        fault(&mut i, t, case)?;
    }
    let s = i.exit_initialization_mode();
    if !s.is_success() {
        return Err(format!(
            "initialization after the case: {s:?} {:?}",
            i.messages()
        ));
    }
    let mut trace = run(&mut i, t, 0, FAULT_STEP);
    if case.phase == Phase::StepComplete {
        fault(&mut i, t, case)?;
    }
    trace.extend(run(&mut i, t, FAULT_STEP, RUN_STEPS - FAULT_STEP));
    match trace.iter().zip(reference).position(|(a, b)| a != b) {
        None => Ok(()),
        Some(k) => Err(format!("the run differs from the reference after step {k}")),
    }
}

/// What a run of an error case also shows: the restore after `fmi2Error` continued the
/// run bit for bit.
pub const RECOVERY: &str = "recovery: fmi2Error, restore, bit-identical run";

/// Runs every case of `cases` (category `category`), recording each with its outcome (and
/// each error case under [`RECOVERY`] too); panics listing all failures.
pub fn check_all(category: &str, t: &Target, cases: &[Case]) {
    let reference = reference(t);
    let mut failures = Vec::new();
    for c in cases {
        let result = check(t, c, &reference);
        crate::record::ran(category, t, result.is_ok());
        if matches!(c.expect, Expect::Error(_)) {
            crate::record::ran(RECOVERY, t, result.is_ok());
        }
        if let Err(e) = result {
            failures.push(format!("{}: {}: {e}", t.name, c.name));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

//! The call-sequence matrix: every FMI 2.0 Co-Simulation function in every state a
//! synchronous FMU has, for every FMU, through their C ABI, generated from the oracle table.
//! What the standard allows succeeds (or gives the documented answer: `fmi2Discard` for a
//! status a synchronous FMU cannot provide, `fmi2Error` naming the capability flag for the
//! three unsupported capabilities) and moves the state as the standard's diagram says; what
//! it forbids returns `fmi2Error`, logs a message naming the call and the state, and leaves
//! the instance in Error (or Fatal).

use fmi_host::Status;
use robustness::calls::{Fixture, Outcome, expected_outcome, invoke};
use robustness::host::{last_error, run, state_of, stepping};
use robustness::oracle::{self, INSTANCELESS, Mode};
use robustness::reach::reach;
use robustness::{TARGETS, Target};

fn check(t: &Target, mode: Mode, f: &'static str) -> Result<(), String> {
    let (mut i, now) = reach(t, mode, "matrix");
    let mut helper = stepping(t, "helper");
    run(&mut helper, t, 0, 1);
    let mut fx = Fixture::new(&mut helper, now);
    i.take_messages();
    if f == "fmi2FreeInstance" {
        drop(i); // fmi2FreeInstance: must not crash in any state (valgrind checks the rest)
        fx.release(&mut helper);
        return Ok(());
    }
    let status = invoke(f, &mut i, t, &mut fx, mode);
    let message = last_error(&i);
    let result = if INSTANCELESS.contains(&f) {
        (status == Status::Ok)
            .then_some(())
            .ok_or(format!("{status:?}"))
    } else if !oracle::expected_allowed(f, mode) {
        let state_after = if mode == Mode::Fatal {
            // GetFMUstate is refused in Fatal; a second refusal names the state instead.
            i.cancel_step();
            last_error(&i)
                .ends_with("in state Fatal")
                .then_some(Mode::Fatal)
        } else {
            state_of(&mut i).map(|r| Mode::from_layer(r.state))
        };
        let names = message.contains(f) && message.contains(&format!("state {mode:?}"));
        match (status, names, state_after) {
            (Status::Error, true, Some(m)) if m == oracle::after(f, mode, 3) => Ok(()),
            _ => Err(format!(
                "forbidden: {status:?}, log \"{message}\", then {state_after:?}"
            )),
        }
    } else {
        let state_after = state_of(&mut i).map(|r| Mode::from_layer(r.state));
        let expected_state = match f {
            "fmi2SetFMUstate" => Mode::StepComplete, // the state the handle recorded
            _ => oracle::after(f, mode, robustness::host::raw_status(status)),
        };
        let ok = match expected_outcome(f) {
            Outcome::Success => status.is_success() && message.is_empty(),
            Outcome::Discard => status == Status::Discard && message.is_empty(),
            Outcome::Unsupported => {
                status == Status::Error
                    && message.starts_with(f)
                    && !message.contains("not allowed")
            }
        };
        if ok && state_after == Some(expected_state) {
            Ok(())
        } else {
            Err(format!(
                "allowed: {status:?}, log \"{message}\", then {state_after:?}"
            ))
        }
    };
    // Handles go back through a live instance (the helper, in case `i` is in Fatal).
    fx.release(&mut helper);
    result.map_err(|e| format!("{}: {f} in {mode:?}: {e}", t.name))
}

#[test]
fn every_function_in_every_state_of_every_fmu() {
    let mut failures = Vec::new();
    let mut cases = 0;
    for t in TARGETS {
        for mode in Mode::synchronous() {
            for row in oracle::rows() {
                let result = check(t, mode, row.function);
                robustness::record::ran(
                    "call-sequence matrix (function × state, C ABI)",
                    t,
                    result.is_ok(),
                );
                if let Err(e) = result {
                    failures.push(e);
                }
                cases += 1;
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {cases} failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

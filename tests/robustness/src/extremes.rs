//! Finite values at the edges of what the declarations allow (the bounds themselves, the
//! largest and smallest doubles, subnormals, -0.0, the extreme Integers), for every input
//! and parameter. The Set accepts them; the FMU must then either run on with every output
//! finite, or fail with `fmi2Error` naming the call, after which restoring the state saved
//! before the Set continues the run like the reference. Never a crash, a hang, or a NaN
//! handed to the host as if it were a value.

use crate::cases::Phase;
use crate::cases::numbers::{phases, settable};
use crate::host::{Bits, configured, input_vrs, last_error, set_inputs};
use crate::recovery::{FAULT_STEP, RUN_STEPS};
use crate::targets::{Target, Value};
use fmi_host::{FmuState, Instance, Status};
use model_description::{Causality, VarType, Variable};

// Extremes that made AerialArmPlant loop (practically) forever, found by
// `tests/extremes.rs`: a sampling rate of 1e300 Hz scheduled 1e298 sample instants per step,
// an integration step of 2.2e-308 s asked for 4e305 substeps. The declarations now bound
// them (rate_* <= 1e5 Hz, integration_step in [1e-7, 1e-2] s), so every case runs.

/// The extreme values of `v` its declaration admits.
pub fn values(v: &Variable) -> Vec<Value> {
    let (min, max) = (
        v.min.unwrap_or(f64::NEG_INFINITY),
        v.max.unwrap_or(f64::INFINITY),
    );
    match v.ty {
        VarType::Real => [
            f64::MAX,
            -f64::MAX,
            1e300,
            -1e300,
            5e-324,
            -5e-324,
            f64::MIN_POSITIVE,
            -0.0,
            min,
            max,
        ]
        .into_iter()
        .filter(|x| x.is_finite() && (min..=max).contains(x))
        .map(Value::Real)
        .collect(),
        VarType::Integer => [i32::MIN, i32::MAX, min as i32, max as i32]
            .into_iter()
            .filter(|&n| (min..=max).contains(&f64::from(n)))
            .map(Value::Integer)
            .collect(),
        VarType::Boolean => vec![],
    }
}

/// Every (variable, phase, value) of a target.
pub fn cases(t: &Target) -> Vec<(&'static Variable, Phase, Value)> {
    let mut out = Vec::new();
    for v in settable(t) {
        for &phase in phases(v) {
            let mut seen = Vec::new();
            for x in values(v) {
                if !seen.contains(&x) {
                    seen.push(x);
                    out.push((v, phase, x));
                }
            }
        }
    }
    out
}

/// What happened to one case.
#[derive(Debug, PartialEq)]
pub enum Verdict {
    /// Ran to the end, every output finite.
    Ran,
    /// Refused by `call` with fmi2Error, and the restore recovered the run.
    Refused { call: &'static str },
}

fn set(i: &mut Instance<'_>, v: &Variable, x: Value) -> Status {
    match x {
        Value::Real(x) => i.set_real(&[v.vr], &[x]),
        Value::Integer(n) => i.set_integer(&[v.vr], &[n]),
        Value::Boolean(b) => i.set_boolean(&[v.vr], &[b]),
    }
}

fn finite_outputs(i: &mut Instance<'_>, t: &Target) -> Result<(), String> {
    for v in t
        .description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        if v.ty == VarType::Real {
            let x = i.reals(&[v.vr])[0];
            if !x.is_finite() {
                return Err(format!(
                    "output {} = {x} delivered with a success status",
                    v.name
                ));
            }
        }
    }
    Ok(())
}

/// Whether a call succeeded (`Ok(true)`), failed properly with `fmi2Error` and a message
/// naming it (`Ok(false)`), or did anything else (`Err`).
fn outcome(name: &str, s: Status, i: &Instance<'_>) -> Result<bool, String> {
    match s {
        Status::Ok | Status::Warning => Ok(true),
        Status::Error if last_error(i).starts_with(name) => Ok(false),
        other => Err(format!("{name}: {other:?} {:?}", i.messages())),
    }
}

/// Initializes and steps to the end, setting `x` from the fault step on in phase
/// StepComplete (saving the state first); `Ok(None)` if it ran through, `Ok(Some(call))` if
/// `call` failed properly.
fn drive(
    i: &mut Instance<'_>,
    t: &Target,
    v: &Variable,
    phase: Phase,
    x: Value,
    saved: &mut Option<FmuState>,
) -> Result<Option<&'static str>, String> {
    for (name, s) in [
        ("fmi2EnterInitializationMode", i.enter_initialization_mode()),
        ("fmi2ExitInitializationMode", i.exit_initialization_mode()),
    ] {
        if !outcome(name, s, i)? {
            return Ok(Some(name));
        }
    }
    let vrs = input_vrs(t);
    for k in 0..RUN_STEPS {
        assert_eq!(set_inputs(i, t, &vrs, k), Status::Ok);
        if phase == Phase::StepComplete && k >= FAULT_STEP {
            if k == FAULT_STEP {
                *saved = Some(i.get_state().expect("a state"));
            }
            if set(i, v, x) != Status::Ok {
                return Err(format!("the Set was refused: {:?}", i.messages()));
            }
        }
        if !outcome("fmi2DoStep", i.do_step(t.time(k), t.step), i)? {
            return Ok(Some("fmi2DoStep"));
        }
        finite_outputs(i, t)?;
    }
    Ok(None)
}

/// Runs one case; `Err` describes a failure of the FMU.
pub fn check(
    t: &Target,
    v: &'static Variable,
    phase: Phase,
    x: Value,
    reference: &[Bits],
) -> Result<Verdict, String> {
    let mut i = configured(t, "extreme");
    let mut saved = None;
    if phase == Phase::Instantiated {
        saved = Some(i.get_state().expect("a state"));
        if set(&mut i, v, x) != Status::Ok {
            return Err(format!("the Set was refused: {:?}", i.messages()));
        }
    }
    let Some(call) = drive(&mut i, t, v, phase, x, &mut saved)? else {
        if let Some(s) = saved {
            assert_eq!(i.free_state(s), Status::Ok);
        }
        return Ok(Verdict::Ran);
    };
    // Refused: restore the state saved before the Set and finish the run normally.
    let saved = saved.expect("a saved state");
    assert_eq!(i.set_state(&saved), Status::Ok, "{:?}", i.messages());
    assert_eq!(i.free_state(saved), Status::Ok);
    let resume = if phase == Phase::Instantiated {
        crate::host::initialize(&mut i, t);
        0
    } else {
        FAULT_STEP
    };
    let mut full = reference[..resume].to_vec();
    full.extend(crate::host::run(&mut i, t, resume, RUN_STEPS - resume));
    if full != reference {
        return Err("the run after the restore differs from the reference".into());
    }
    Ok(Verdict::Refused { call })
}

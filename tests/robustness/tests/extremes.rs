//! Finite extremes for every input and parameter of every FMU (see
//! `robustness::extremes`), each under a deadline: a case that does not return within it is
//! a hang of the FMU. Every case runs: the hangs this suite found are bounded by the
//! declarations now, and a new one fails here rather than being listed and skipped.

use robustness::TARGETS;
use robustness::extremes::{Verdict, cases, check};
use robustness::recovery::reference;
use robustness::watchdog::within;
use std::time::Duration;

/// Far above a normal case (a few milliseconds unoptimized), far below a CI timeout.
const DEADLINE: Duration = Duration::from_secs(20);

#[test]
fn extremes_run_finite_or_fail_cleanly_and_recover() {
    let mut failures = Vec::new();
    let mut tally = std::collections::BTreeMap::new();
    for t in TARGETS {
        let r = reference(t);
        for (v, phase, x) in cases(t) {
            let r = r.clone();
            let result =
                within(DEADLINE, move || check(t, v, phase, x, &r)).and_then(|inner| inner);
            robustness::record::ran(
                "numbers: finite extremes run or refused cleanly",
                t,
                result.is_ok(),
            );
            match result {
                Ok(verdict) => {
                    let key = match verdict {
                        Verdict::Ran => "ran, outputs finite".to_string(),
                        Verdict::Refused { call } => format!("refused by {call}, recovered"),
                    };
                    *tally.entry((t.name, key)).or_insert(0) += 1;
                }
                Err(e) => {
                    failures.push(format!("{}: {} = {x:?} in {phase:?}: {e}", t.name, v.name))
                }
            }
        }
    }
    println!("{tally:#?}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

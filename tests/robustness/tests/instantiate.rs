//! `fmi2Instantiate` misuse (see `robustness::instantiate`), plus: a refused instantiation
//! leaves a live instance of the same FMU untouched, and the logger receives `"%s"` formats.

use fmi_host::Status;
use robustness::TARGETS;
use robustness::host::{run, stepping};
use robustness::instantiate::cases;

#[test]
fn every_bad_argument_is_refused_with_a_message_and_good_uris_are_accepted() {
    let mut failures = Vec::new();
    for t in TARGETS {
        let mut bystander = stepping(t, "bystander");
        let before = run(&mut bystander, t, 0, 2);
        for case in cases(t) {
            let result = t.fmu().instantiate_with(&case.options);
            let verdict = match (&case.refusal, result) {
                (None, Ok(_)) => Ok(()),
                (None, Err(log)) => Err(format!("refused: {log:?}")),
                (Some(_), Ok(_)) => Err("accepted".to_string()),
                (Some(""), Err(log)) if log.is_empty() => Ok(()),
                (Some(""), Err(log)) => Err(format!("logged without a logger?! {log:?}")),
                (Some(why), Err(log)) => {
                    let named = log.iter().any(|m| {
                        m.status == Status::Error
                            && m.category == "logStatusError"
                            && m.format == "%s"
                            && m.message.starts_with("fmi2Instantiate: ")
                            && m.message.contains(why)
                    });
                    named
                        .then_some(())
                        .ok_or(format!("log lacks \"{why}\": {log:?}"))
                }
            };
            let category = match case.refusal {
                Some(_) => "instantiate: bad arguments refused",
                None => "instantiate: resource URIs accepted",
            };
            robustness::record::ran(category, t, verdict.is_ok());
            if let Err(e) = verdict {
                failures.push(format!("{}: {}: {e}", t.name, case.name));
            }
        }
        // The refusals did not disturb a live instance: it continues as a fresh one would.
        let mut fresh = stepping(t, "fresh");
        let expected = run(&mut fresh, t, 0, 4);
        let after = run(&mut bystander, t, 2, 2);
        assert_eq!([before, after].concat(), expected, "{}", t.name);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

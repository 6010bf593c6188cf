//! A NULL component in every function of every FMU: `fmi2Error`, no crash, and a live
//! instance of the same FMU is unaffected (nothing is logged to it, its run goes on).

use fmi_host::Status;
use robustness::TARGETS;
use robustness::host::{run, stepping};
use robustness::oracle::rows;

#[test]
fn a_null_component_is_an_error_in_every_function() {
    for t in TARGETS {
        let mut live = stepping(t, "live");
        let before = run(&mut live, t, 0, 1);
        let mut called = 0;
        for row in rows() {
            if let Some(s) = robustness::null_component::call(t.fmu().api(), row.function) {
                robustness::record::ran("NULL component, every function", t, s == Status::Error);
                assert_eq!(s, Status::Error, "{}: {}", t.name, row.function);
                called += 1;
            }
        }
        assert_eq!(
            called, 30,
            "every function but FreeInstance and the instance-less two"
        );
        assert!(
            live.messages().is_empty(),
            "{}: {:?}",
            t.name,
            live.messages()
        );
        let after = run(&mut live, t, 1, 1);
        let mut fresh = stepping(t, "fresh");
        assert_eq!(
            [before, after].concat(),
            run(&mut fresh, t, 0, 2),
            "{}",
            t.name
        );
    }
}

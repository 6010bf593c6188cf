//! The FMUs under test are the real ones: their libraries export exactly the FMI functions,
//! and accept the GUID this crate computes from the declarations it compiles in.

use fmi_host::Status;
use robustness::host::{instance, run, stepping};
use robustness::{TARGETS, record};

#[test]
fn every_library_exports_exactly_the_fmi_functions() {
    for t in TARGETS {
        record::case("exports: the FMI 2.0 functions only", t, || {
            fmu_test_kit::exports::only_the_fmi_functions(t.library)
        });
    }
}

#[test]
fn the_compiled_in_declarations_are_the_libraries_own() {
    for t in TARGETS {
        // Instantiation checks the GUID, a hash of the whole declaration.
        let i = instance(t, "guid");
        assert!(i.messages().is_empty(), "{}: {:?}", t.name, i.messages());
    }
}

#[test]
fn the_suite_runs_move_every_kind_of_output() {
    // The configured runs are not trivial: some output changes in every step, and the plant's
    // grasp event happens inside the runs the recovery harness makes.
    for t in TARGETS {
        let mut i = stepping(t, "moving");
        let trace = run(&mut i, t, 0, robustness::recovery::RUN_STEPS);
        for w in trace.windows(2) {
            assert_ne!(w[0], w[1], "{}: nothing changed in a step", t.name);
        }
        assert_eq!(i.terminate(), Status::Ok);
    }
}

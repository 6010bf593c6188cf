//! Every bad input of every category, for every FMU, through the recovery harness: the call
//! returns `fmi2Error` with a message that names it, the instance is in Error, and restoring
//! the state saved before the call continues the run bit for bit like a reference instance
//! that never saw it. Harmless cases (valid edge cases) must leave the run untouched.

use robustness::TARGETS;
use robustness::cases::categories;
use robustness::recovery::check_all;

/// Runs category `name` of [`categories`] on every FMU (each case recorded as it runs).
fn category(name: &str) {
    for t in TARGETS {
        let (_, cases) = categories(t)
            .into_iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("no category {name:?}"));
        assert!(!cases.is_empty(), "{}: {name}", t.name);
        check_all(&format!("{name} (with recovery)"), t, &cases);
    }
}

#[test]
fn pointers() {
    category("pointers (NULL, misaligned)");
}

#[test]
fn value_references() {
    category("value references and types");
}

#[test]
fn lengths() {
    category("lengths and buffer sizes");
}

#[test]
fn numbers() {
    category("numbers: inputs and parameters");
}

#[test]
fn step_sizes() {
    category("step sizes and communication points");
}

#[test]
fn state_bytes() {
    category("FMU-state byte strings");
}

#[test]
fn state_handles() {
    category("FMU-state handles (freed, foreign, bogus)");
}

#[test]
fn call_sequence() {
    category("call sequence (forbidden calls)");
}

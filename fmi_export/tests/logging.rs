//! What reaches the host's logger, and how fmi2SetDebugLogging changes it.

mod common;

use common::{first_order, fmu, guid, last_error, stepping, vr};
use fmi_host::{InstantiateOptions, Status};

#[test]
fn every_message_is_passed_as_an_argument_of_percent_s() {
    let fmu = fmu();
    let mut o = InstantiateOptions::new("percent%s%n", &guid());
    o.logging_on = true;
    let mut i = fmu.instantiate_with(&o).unwrap();
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(
        i.set_real(&[vr::U.0], &[first_order::REFUSED_INPUT]),
        Status::Ok
    );
    assert_eq!(i.do_step(0.0, 0.1), Status::Error);
    let log = i.messages();
    assert!(log.len() > 5, "{log:?}");
    for m in &log {
        assert_eq!(m.format, "%s", "{m:?}");
        assert_eq!(m.instance_name, "percent%s%n");
    }
    // printf directives in the message arrive verbatim (they were not interpreted).
    assert!(last_error(&i).ends_with(first_order::REFUSED_MESSAGE));
}

#[test]
fn errors_are_reported_without_debug_logging_and_debug_messages_are_not() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "quiet");
    assert!(i.messages().is_empty(), "{:?}", i.messages());
    assert_eq!(i.do_step(1.0, 0.1), Status::Error);
    let log = i.messages();
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].category, "logStatusError");
    assert_eq!(log[0].status, Status::Error);
}

#[test]
fn debug_logging_traces_calls_and_events() {
    let fmu = fmu();
    let mut i = common::instance(&fmu, "debug");
    assert_eq!(i.set_debug_logging(true, &[]), Status::Ok);
    assert_eq!(i.initialize(0.0, None), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    let log = i.take_messages();
    let has = |cat: &str, text: &str| {
        log.iter()
            .any(|m| m.category == cat && m.message.contains(text))
    };
    assert!(has("logCalls", "fmi2DoStep: t = 0, h = 0.1"), "{log:?}");
    assert!(has("logCalls", "fmi2ExitInitializationMode"));
    assert!(has("logEvents", "initialized at t = 0"));

    // Only the named debug category.
    assert_eq!(i.set_debug_logging(true, &["logEvents"]), Status::Ok);
    i.take_messages(); // the trace of fmi2SetDebugLogging itself, logged before it applied
    assert_eq!(i.do_step(0.1, 0.1), Status::Ok);
    assert!(i.take_messages().iter().all(|m| m.category != "logCalls"));

    // Off again: nothing for a successful call.
    assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
    i.take_messages();
    assert_eq!(i.do_step(0.2, 0.1), Status::Ok);
    assert!(i.take_messages().is_empty());
}

#[test]
fn errors_are_silent_only_when_their_category_is_disabled_explicitly() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "silent");
    assert_eq!(i.set_debug_logging(false, &["logStatusError"]), Status::Ok);
    assert_eq!(i.do_step(5.0, 0.1), Status::Error);
    assert!(i.messages().is_empty(), "{:?}", i.messages());
}

#[test]
fn an_unknown_category_is_an_error() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "unknown");
    assert_eq!(
        i.set_debug_logging(true, &["logCalls", "logEverything"]),
        Status::Error
    );
    let message = last_error(&i);
    assert!(
        message.contains("unknown log category \"logEverything\""),
        "{message}"
    );
    assert!(message.contains("logStatusError, logStatusWarning, logEvents, logCalls"));
}

#[test]
fn declared_categories_are_the_ones_honoured() {
    let fmu = fmu();
    let mut i = stepping(&fmu, "declared");
    for c in fmi_export::LOG_CATEGORIES {
        assert_eq!(
            i.set_debug_logging(true, &[c.name]),
            Status::Ok,
            "{}",
            c.name
        );
    }
}

#[test]
fn long_messages_arrive_whole() {
    // The host's C logger formats into a 512-byte buffer first; longer messages must still
    // arrive complete.
    let fmu = fmu();
    let mut i = stepping(&fmu, "long");
    let name = "x".repeat(2000);
    assert_eq!(i.set_debug_logging(true, &[&name]), Status::Error);
    assert!(last_error(&i).contains(&name));
}

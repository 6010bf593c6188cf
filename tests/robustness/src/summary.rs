//! What the suite covers, counted from the lists the tests run (and, for the scenario
//! tests, from the constants they use), as the Markdown table `docs/robustness.md` keeps.

use crate::cases;
use crate::oracle::{self, Mode};
use crate::targets::{TARGETS, Target};

/// Instances stepped in parallel per FMU (`tests/concurrency.rs`).
pub const CONCURRENT_THREADS: usize = 16;
/// Steps of each of them.
pub const CONCURRENT_STEPS: usize = 40;
/// Instantiate/free cycles per FMU (`tests/memory.rs`).
pub const MEMORY_CYCLES: usize = 10_000;
/// Steps of the clock test in the release run, and unoptimized (`tests/time_drift.rs`).
pub const DRIFT_STEPS: usize = 1_000_000;
pub const DRIFT_STEPS_DEBUG: usize = 20_000;
/// Round-trip scenarios per FMU in `tests/fmu_state.rs`: set twice, into another
/// instance, an overwritten handle, a serialized copy, a state of each of five phases, and
/// the fresh process.
pub const ROUND_TRIPS: usize = 10;

/// Call-sequence matrix cells: every function of the table, in every state of a synchronous
/// FMU, for both FMUs.
pub fn matrix_cases() -> usize {
    TARGETS.len() * matrix_cases_per_fmu()
}

fn matrix_cases_per_fmu() -> usize {
    Mode::synchronous().count() * oracle::rows().len()
}

/// Corruptions of a serialized state of `len` bytes: every shorter length, every bit flip.
pub fn state_corruptions(len: usize) -> usize {
    len + 8 * len
}

/// One row: a category, what it is, the count per FMU.
pub struct Row {
    pub category: String,
    pub counts: Vec<usize>,
}

fn row(category: &str, count: impl Fn(&'static Target) -> usize) -> Row {
    Row {
        category: category.to_string(),
        counts: TARGETS.iter().map(|t| count(t)).collect(),
    }
}

fn errors(list: &[cases::Case]) -> usize {
    list.iter()
        .filter(|c| matches!(c.expect, cases::Expect::Error(_)))
        .count()
}

/// Every row of the summary. Loads both FMUs (for the size of their states).
pub fn rows() -> Vec<Row> {
    let mut rows = vec![
        row("call-sequence matrix (function × state, C ABI)", |_| {
            matrix_cases_per_fmu()
        }),
        row("NULL component, every function", |_| {
            oracle::rows().len() - oracle::INSTANCELESS.len()
        }),
    ];
    // The case lists, per FMU, in category order.
    let lists: Vec<Vec<(&str, usize)>> = TARGETS
        .iter()
        .map(|t| {
            cases::categories(t)
                .into_iter()
                .map(|(n, l)| (n, l.len()))
                .collect()
        })
        .collect();
    for (k, (name, _)) in lists[0].iter().enumerate() {
        rows.push(Row {
            category: format!("{name} (with recovery)"),
            counts: lists.iter().map(|l| l[k].1).collect(),
        });
    }
    rows.push(row("instantiate: bad arguments refused", |t| {
        crate::instantiate::cases(t)
            .iter()
            .filter(|c| c.refusal.is_some())
            .count()
    }));
    rows.push(row("instantiate: resource URIs accepted", |t| {
        crate::instantiate::cases(t)
            .iter()
            .filter(|c| c.refusal.is_none())
            .count()
    }));
    rows.push(row(
        "numbers: finite extremes run or refused cleanly",
        |t| crate::extremes::cases(t).len(),
    ));
    rows.push(row(
        "step sizes: accepted near-misses and stop-time checks",
        |t| {
            cases::step_sizes::final_ends_accepted(1.0).len()
                + cases::step_sizes::final_ends_refused(1.0, t.step).len()
                + cases::step_sizes::near_points(t.step).len()
                + 1
        },
    ));
    rows.push(row(
        "FMU state: round trips (incl. a fresh process)",
        |_| ROUND_TRIPS,
    ));
    rows.push(row(
        "FMU state: every truncation and bit flip refused",
        |t| state_corruptions(crate::host::sample_state(t).len()),
    ));
    rows.push(row(
        "recovery: fmi2Error, restore, bit-identical run",
        |t| cases::categories(t).iter().map(|(_, l)| errors(l)).sum(),
    ));
    rows.push(row("concurrency: instances in parallel threads", |_| {
        CONCURRENT_THREADS
    }));
    rows.push(row("memory: instantiate/free cycles (RSS)", |_| {
        MEMORY_CYCLES
    }));
    // The memcheck run is the plant-controller closed loop (`src/closed_loop.rs`).
    rows.push(row("valgrind memcheck: FMUs in the closed-loop run", |t| {
        usize::from(std::ptr::eq(t, &crate::PLANT) || std::ptr::eq(t, &crate::CONTROLLER))
    }));
    rows.push(row(
        "random calls (proptest, state machine checked)",
        |_| crate::random::OPS * crate::random::SEQUENCES as usize,
    ));
    rows.push(row("fuzzed serialized states (both decoders)", |_| {
        crate::fuzz::iterations()
    }));
    // The clock test runs the cheapest FMU, the controller (`tests/time_drift.rs`).
    rows.push(row("clock: 1 ms steps without drift (release run)", |t| {
        if std::ptr::eq(t, &crate::CONTROLLER) {
            DRIFT_STEPS
        } else {
            0
        }
    }));
    rows
}

/// The table as Markdown.
pub fn table() -> String {
    let rows = rows();
    let mut out = String::from("| category |");
    for t in TARGETS {
        out.push_str(&format!(" {} |", t.name));
    }
    out.push_str(" total |\n|---|");
    for _ in TARGETS {
        out.push_str("---:|");
    }
    out.push_str("---:|\n");
    for r in &rows {
        out.push_str(&format!("| {} |", r.category));
        for c in &r.counts {
            out.push_str(&format!(" {c} |"));
        }
        out.push_str(&format!(" {} |\n", r.counts.iter().sum::<usize>()));
    }
    out
}

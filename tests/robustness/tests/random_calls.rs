//! Property-based random call sequences through the C ABI of every FMU (see
//! `robustness::random`): no crash, every status defined, the state machine's rules held
//! after every call. 2 × 100 sequences of 500 operations: 100,000 calls per CI run, more
//! with `PROPTEST_CASES`.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use robustness::random::{NULL_CALLS, Num, OPS, Op, SEQUENCES, Session, valid_functions};
use robustness::{TARGETS, Target};

fn num(good: impl Strategy<Value = f64> + 'static) -> impl Strategy<Value = Num> {
    prop_oneof![
        8 => good.prop_map(Num::Good),
        1 => Just(Num::Nan),
        1 => Just(Num::Inf),
        1 => Just(Num::NegInf),
        1 => Just(Num::Huge),
    ]
}

/// Like [`num`] without the huge value: a finite step of 1e300 s is valid but asks the plant
/// for 1e302 integrator substeps (a known hang, see `tests/step_sizes.rs`).
fn step_num(good: impl Strategy<Value = f64> + 'static) -> impl Strategy<Value = Num> {
    prop_oneof![
        8 => good.prop_map(Num::Good),
        1 => Just(Num::Nan),
        1 => Just(Num::Inf),
        1 => Just(Num::NegInf),
    ]
}

fn vr(count: usize) -> impl Strategy<Value = u32> {
    let n = count as u32;
    prop_oneof![6 => 0..n.max(1), 1 => Just(n), 1 => Just(u32::MAX)]
}

fn op(t: &Target) -> impl Strategy<Value = Op> {
    use model_description::VarType::{Boolean, Integer, Real};
    let d = t.description;
    let h = t.step;
    prop_oneof![
        12 => (0..valid_functions().len()).prop_map(Op::Valid),
        6 => (num(prop_oneof![4 => Just(0.0), 1 => Just(h), 1 => Just(-h), 1 => Just(1e-12)]),
              step_num(prop_oneof![4 => Just(h), 1 => Just(0.0), 1 => Just(-h), 1 => Just(1e-9)]))
            .prop_map(|(offset, h)| Op::DoStep { offset, h }),
        3 => (vr(d.count(Real)), num(-10.0..10.0)).prop_map(|(vr, value)| Op::SetReal { vr, value }),
        2 => vr(d.count(Real)).prop_map(|vr| Op::GetReal { vr }),
        1 => (vr(d.count(Integer)), any::<i32>()).prop_map(|(vr, value)| Op::SetInteger { vr, value }),
        1 => (vr(d.count(Boolean)), -1..3i32).prop_map(|(vr, value)| Op::SetBoolean { vr, value }),
        1 => vr(d.count(Boolean)).prop_map(|vr| Op::GetBoolean { vr }),
        1 => (num(-1.0..1.0), proptest::option::of(num(0.0..10.0)))
            .prop_map(|(start, stop)| Op::SetupExperiment { start, stop }),
        1 => (0..8usize).prop_map(|mode| Op::Restore { mode }),
        1 => any::<usize>().prop_map(|bit| Op::Corrupt { bit }),
        1 => (0..NULL_CALLS.len()).prop_map(Op::Null),
    ]
}

fn sequences() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(SEQUENCES)
}

fn check_target(t: &'static Target) -> usize {
    let config = Config {
        cases: sequences(),
        failure_persistence: None, // nothing written into the source tree
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let result = runner.run(&proptest::collection::vec(op(t), OPS), |ops| {
        let mut session = Session::new(t);
        for (k, op) in ops.iter().enumerate() {
            session
                .apply(op)
                .map_err(|e| TestCaseError::fail(format!("{}: op {k}: {e}", t.name)))?;
        }
        calls.fetch_add(session.calls, std::sync::atomic::Ordering::Relaxed);
        session.finish();
        Ok(())
    });
    let calls = calls.into_inner();
    let category = "random calls (proptest, state machine checked)";
    robustness::record::ran_many(category, t, calls, usize::from(result.is_err()));
    if let Err(e) = result {
        panic!("{e}");
    }
    calls
}

#[test]
fn random_call_sequences_keep_the_state_machine() {
    let mut total = 0;
    for t in TARGETS {
        let n = check_target(t);
        println!("{}: {n} random calls", t.name);
        total += n;
    }
    println!("{total} random calls in all");
    assert!(
        total >= TARGETS.len() * OPS * sequences() as usize,
        "{total}"
    );
}

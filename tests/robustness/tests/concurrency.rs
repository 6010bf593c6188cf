//! 16 instances of each FMU, each stepped in its own thread through the C ABI, every FMU
//! at once (16 threads per FMU on however many cores): every instance's every value after every step
//! is bit-identical to one instance run alone. Each thread also saves and restores its state
//! mid-run, so the state functions run concurrently too.

use fmi_host::Status;
use robustness::host::{run, stepping};
use robustness::{TARGETS, Target};

/// Instances stepped in parallel per FMU.
const THREADS: usize = 16;
/// Steps of each of them.
const STEPS: usize = 40;

fn alone(t: &Target) -> Vec<Vec<u64>> {
    let mut i = stepping(t, "alone");
    run(&mut i, t, 0, STEPS)
}

fn in_thread(t: &'static Target, n: usize) -> Vec<Vec<u64>> {
    let mut i = stepping(t, &format!("thread{n}"));
    let mut trace = run(&mut i, t, 0, STEPS / 2);
    let s = i.get_state().unwrap();
    let detour = run(&mut i, t, STEPS / 2, 3);
    assert_eq!(i.set_state(&s), Status::Ok);
    assert_eq!(i.free_state(s), Status::Ok);
    let rest = run(&mut i, t, STEPS / 2, STEPS / 2);
    assert_eq!(detour, rest[..3], "{} thread {n}: restore", t.name);
    trace.extend(rest);
    trace
}

#[test]
fn sixteen_instances_per_fmu_in_parallel_threads_match_one_alone() {
    let references: Vec<_> = TARGETS.iter().map(|t| alone(t)).collect();
    let barrier = std::sync::Barrier::new(THREADS * TARGETS.len());
    std::thread::scope(|s| {
        let handles: Vec<_> = TARGETS
            .iter()
            .enumerate()
            .flat_map(|(k, t)| (0..THREADS).map(move |n| (k, *t, n)))
            .map(|(k, t, n)| {
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait(); // all start together, to maximize the interleaving
                    (k, n, in_thread(t, n))
                })
            })
            .collect();
        let mut failures = Vec::new();
        for h in handles {
            let (k, n, trace) = h.join().unwrap();
            let same = trace == references[k];
            robustness::record::ran(
                "concurrency: instances in parallel threads",
                TARGETS[k],
                same,
            );
            if !same {
                failures.push(format!("{} thread {n}", TARGETS[k].name));
            }
        }
        assert!(
            failures.is_empty(),
            "differ from the lone instance: {}",
            failures.join(", ")
        );
    });
}

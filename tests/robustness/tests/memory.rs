//! 10,000 instantiate/free cycles per FMU without memory growth, measured as the resident
//! set size from /proc/self/statm. This binary holds this one test, so no other test's
//! allocations share the process.
//!
//! Each cycle does what a host does with an instance: instantiate, set up, set the
//! parameters, initialize, step, get a state, serialize it, free it, terminate, free; and one
//! refused instantiation (wrong GUID), so the failure path is measured as well.
//!
//! The bound: after a warm-up of 500 cycles (which lets the allocator reach its working
//! set), the RSS may grow by at most 2 MiB over 10,000 cycles. A leak of even one instance
//! per cycle is far above that (an instance holds its value vectors, variable table and
//! model, several kilobytes: 10,000 of them are tens of MiB), and so is a leak of 210 bytes
//! per cycle; what 2 MiB leaves room for is allocator bookkeeping, which does not grow with
//! the number of cycles.

use fmi_host::Status;
use robustness::host::{configured, initialize, run};
use robustness::{TARGETS, Target};

const CYCLES: usize = 10_000;
const WARM_UP: usize = 500;
const BOUND: u64 = 2 << 20;

/// The resident set size: `VmRSS` of /proc/self/status (the same figure as the second field
/// of /proc/self/statm, already in kB, so no page size is needed).
fn rss_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("Linux /proc");
    let line = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .expect("VmRSS");
    let kb: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    kb * 1024
}

fn cycle(t: &Target) {
    let mut i = configured(t, "cycle");
    initialize(&mut i, t);
    run(&mut i, t, 0, 1);
    let s = i.get_state().unwrap();
    let bytes = i.serialize_state(&s).unwrap();
    assert!(!bytes.is_empty());
    assert_eq!(i.free_state(s), Status::Ok);
    assert_eq!(i.terminate(), Status::Ok);
    drop(i);
    assert!(t.fmu().instantiate("refused", "{wrong}").is_err());
}

#[test]
fn ten_thousand_instantiate_free_cycles_do_not_grow_memory() {
    for t in TARGETS {
        for _ in 0..WARM_UP {
            cycle(t);
        }
        let before = rss_bytes();
        for _ in 0..CYCLES {
            cycle(t);
        }
        let after = rss_bytes();
        let growth = after.saturating_sub(before);
        robustness::record::ran_many(
            "memory: instantiate/free cycles (RSS)",
            t,
            CYCLES,
            if growth <= BOUND { 0 } else { CYCLES },
        );
        println!(
            "{}: RSS {before} -> {after} bytes over {CYCLES} cycles",
            t.name
        );
        assert!(
            growth <= BOUND,
            "{}: RSS grew by {growth} bytes over {CYCLES} cycles",
            t.name
        );
    }
    // The measurement can see a leak: FMU states that are never freed (the layer leaves
    // them to the host) make the RSS grow by their size each.
    let t = TARGETS[0];
    let mut i = configured(t, "leaker");
    initialize(&mut i, t);
    let before = rss_bytes();
    for _ in 0..CYCLES {
        let _leaked = i.get_state().unwrap(); // no destructor: never freed
    }
    let growth = rss_bytes().saturating_sub(before);
    assert!(
        growth > BOUND,
        "10,000 leaked states grew the RSS by only {growth} bytes"
    );
}

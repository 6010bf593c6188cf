//! Heap accounting for the tests: how many allocations a piece of code makes and how many
//! bytes it leaves allocated.
//!
//! A test binary installs the instrumented allocator with
//! `#[global_allocator] static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;` and
//! then brackets code with [`measure`]. The counters are process-wide, so each such test
//! binary is a plain program (`harness = false`, one thread: libtest's main thread
//! allocates while it waits) and never prints inside a measured region.

use std::alloc::System;

use stats_alloc::Region;
pub use stats_alloc::{INSTRUMENTED_SYSTEM, StatsAlloc};

/// What the bracketed code did to the heap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HeapDelta {
    /// Allocations and reallocations.
    pub allocations: usize,
    /// Bytes allocated and not freed (negative: more freed than allocated).
    pub retained_bytes: isize,
}

/// Runs `f` and reports its heap activity on `allocator` (the global one).
pub fn measure<T>(allocator: &'static StatsAlloc<System>, f: impl FnOnce() -> T) -> (T, HeapDelta) {
    let region = Region::new(allocator);
    let value = f();
    let s = region.change();
    let delta = HeapDelta {
        allocations: s.allocations + s.reallocations,
        retained_bytes: s.bytes_allocated as isize - s.bytes_deallocated as isize
            + s.bytes_reallocated,
    };
    (value, delta)
}

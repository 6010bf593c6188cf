//! The robustness suite: everything an FMI host can do wrong, done to every FMU of the
//! project ([`TARGETS`]) through its C ABI, i.e. its shared library loaded with dlopen by
//! `fmi_host`.
//!
//! The library holds the generic machinery and every list of cases; the test binaries in
//! `tests/` run them and record each case as it runs ([`record`]), and `coverage_summary`
//! prints the table of those records, so the summary is what ran, not what was listed.
//!
//! * [`targets`]: the FMUs, each with a configuration and input signal for its runs;
//! * [`host`]: instances, runs, bit-exact snapshots, reading the state-machine state;
//! * [`envelope`]: reading and re-sealing serialized FMU states (to reach every state and
//!   to craft corrupt ones);
//! * [`oracle`]: the standard's state-machine table, transcribed independently of the
//!   layer's own table and compared with it;
//! * [`calls`]: each FMI function called with valid arguments, by table row;
//! * [`cases`]: the bad-input lists per category;
//! * [`recovery`]: the "restore a saved state after fmi2Error" harness;
//! * [`fuzz`]: the mutation fuzzer of serialized states;
//! * [`closed_loop`]: plant and controller wired together (for valgrind);
//! * [`record`]: what each case that ran appends (category, FMU, outcome);
//! * [`summary`]: the records as a table per category and FMU.

pub mod calls;
pub mod cases;
pub mod closed_loop;
pub mod envelope;
pub mod extremes;
pub mod fuzz;
pub mod fuzz_seeds;
pub mod host;
pub mod instantiate;
pub mod null_component;
pub mod oracle;
pub mod random;
pub mod reach;
pub mod record;
pub mod recovery;
pub mod summary;
pub mod targets;
pub mod watchdog;

pub use targets::{BRIDGE, CONTROLLER, HOVER, PLANE_B, PLANT, PLANT_3D, QBMOVE, TARGETS, Target};

//! What every FMU's shared library must export: a host resolves the FMI 2.0 functions by
//! name, and any other global symbol (a dependency's helper, a Rust item) can collide with
//! another FMU's loaded into the same process.

/// The shared library Cargo builds for crate `library` (the `*_cdylib` package) exports
/// exactly the FMI 2.0 common and Co-Simulation functions.
pub fn only_the_fmi_functions(library: &str) {
    fmi_host::conformance::assert_exports_exactly_the_fmi_functions(library);
}

//! A small FMI 2.0 Co-Simulation host for this project's Rust tests and benchmarks.
//!
//! [`Fmu::load`] opens an FMU's shared library with `fmi_sys::fmi2::Fmi2Binding`;
//! [`Fmu::instantiate`] makes an [`Instance`] whose logger records every message per
//! instance ([`LogMessage`]); the instance methods wrap the FMI calls one to one and return
//! the [`Status`]. [`Instance::raw`] and [`Fmu::api`] give the raw C API for misuse tests
//! (NULL pointers, wrong states). [`Fmu::from_api`] with [`in_process_api!`] drives FMI
//! functions linked into the test binary itself, through the same code. [`exported_symbols`] lists what a shared library exports,
//! for the test "the FMU exports the FMI functions and nothing else".
//!
//! This crate calls C, so it has `unsafe`; it is test infrastructure, not part of an FMU.

mod api;
pub mod conformance;
mod instance;
mod library;
mod locate;
mod recorder;
mod status;
mod symbols;

pub use api::Api;
pub use instance::{FmuState, Instance};
pub use library::{Callbacks, Fmu, InstantiateOptions};
pub use locate::cdylib_path;
pub use recorder::LogMessage;
pub use status::Status;
pub use symbols::{FMI2_CS_FUNCTIONS, exported_symbols};

/// The raw C types and the binding, re-exported for misuse tests.
pub use fmi_sys::fmi2 as sys;

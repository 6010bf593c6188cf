//! The shared test kit: what every FMU model must satisfy ([`declaration`]) and its
//! shared library too ([`exports`], [`conformance`]), and what the
//! model crates' tests share ([`Recorder`], [`start_values`]), so that a new FMU's tests
//! are a few calls rather than a copy of another crate's scaffolding.

pub mod conformance;
pub mod controller_contract;
pub mod controller_initial;
pub mod declaration;
pub mod exports;
pub mod initial_dependencies;
mod recorder;

pub use recorder::Recorder;

use fmi_export::{FmuModel, Values};

/// Every variable of `M` at its declared start value, as `fmi2Instantiate` sets them.
pub fn start_values<M: FmuModel>() -> Values {
    Values::from_start_values(M::description())
}

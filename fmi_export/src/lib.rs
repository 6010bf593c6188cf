//! The generic FMI 2.0 Co-Simulation layer shared by every FMU of this project.
//!
//! A model is a safe Rust type implementing [`FmuModel`]; an FMU's model crate declares its
//! variables in a static table, and its thin cdylib crate writes
//! `fmi_export::export_fmu!(MyModel);` once (docs/adding-an-fmu.md). The
//! layer then provides every FMI 2.0 common and Co-Simulation function, and checks, for
//! every call: the state machine ([`state_machine::TABLE`]), pointers, value references and
//! types, settability per state, values (finite, within min/max), step times, that every
//! value a model computes is finite, and catches panics. Design notes live where the
//! decisions are made:
//!
//! * error policy: `instance/mod.rs` (every `fmi2Error` enters state `Error`);
//! * panic and NULL policy: [`ffi`];
//! * settability per state and value checks: `variables.rs`;
//! * logging policy: [`logging`];
//! * time tolerance: [`TIME_REL_EPS`];
//! * FMU-state envelope and what a restored state may hold: [`fmu_state`];
//! * FMU-state handles (a registry of live ones) and panics (logged, not printed): [`ffi`];
//! * resource URIs: [`resource_uri`].
//!
//! Capabilities: Co-Simulation only, synchronous, variable step size, FMU state get/set and
//! serialization; no directional derivatives, no input interpolation, no output derivatives
//! (those functions exist and return `fmi2Error` with a message).

pub mod ffi;
pub mod fmu_state;
mod info;
pub mod initial_dependencies;
mod instance;
pub mod logging;
mod model;
pub mod resource_uri;
pub mod state_machine;
mod status;
mod variables;

mod export;

pub use fmu_state::{Snapshot, StateError, decode_state};
pub use info::project_info;
pub use instance::{TIME_REL_EPS, times_agree};
pub use logging::LOG_CATEGORIES;
pub use model::{FmuModel, Log, ModelError, Severity, Values};
pub use state_machine::State;
pub use status::Status;

/// The C types, for the code [`export_fmu!`] emits in FMU crates.
#[doc(hidden)]
pub use fmi_sys;

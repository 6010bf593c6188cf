//! AerialArmController: the exact-linearization controller (`aerial_arm::control`) as an
//! FMI 2.0 Co-Simulation FMU. The control law is in `aerial_arm`; this crate declares the
//! variables and maps them to the controller.
//! The FMU's shared library is the thin crate `fmu_controller_cdylib` (`cdylib/`), so that any
//! number of models link into one test or bench binary without clashing `fmi2…` symbols.

pub mod model;
pub mod variables;

pub use model::ControllerFmu;

//! AerialArmHoverController: a near-hovering linear controller for the PVTOL with a rigid- or
//! elastic-joint arm, as an FMI 2.0 Co-Simulation FMU with exactly the controller interface
//! of AerialArmController (`docs/interface.md`), so either can drive the plant.
//!
//! The control law is `aerial_arm::hover` (linearization, Riccati equation, LQR); this crate
//! declares the variables and maps them to it. The FMU's shared library is the thin crate
//! `fmu_hover_controller_cdylib` (`cdylib/`), so that any number of models link into one
//! test or bench binary without clashing `fmi2…` symbols.

pub mod model;
pub mod variables;

pub use model::HoverFmu;

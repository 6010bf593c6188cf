//! AerialArmHoverController: a near-hovering linear controller for the PVTOL with a rigid- or
//! elastic-joint arm, as an FMI 2.0 Co-Simulation FMU with exactly the controller interface
//! of AerialArmController (`docs/interface.md`), so either can drive the plant.
//!
//! The math: [`linearize`] (the plant's equations about hover, exactly, by dual numbers),
//! [`riccati`] (the algebraic Riccati equation), [`lqr`] (Bryson-weighted gains),
//! [`controller`] (the control law around the shared reference and trajectory generator).

pub mod controller;
pub mod linearize;
pub mod lqr;
pub mod model;
pub mod riccati;
pub mod variables;

pub use model::HoverFmu;

fmi_export::export_fmu!(HoverFmu);

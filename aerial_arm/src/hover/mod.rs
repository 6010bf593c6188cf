//! The near-hover LQR (AerialArmHoverController's control law), beside the exact-linearizing
//! controller in [`crate::control`]: plain Rust, no FFI, so the FMU crate holds only its
//! declaration and adaptor.
//!
//! [`linearize`] (the plant's equations about hover, exactly, by dual numbers), [`riccati`]
//! (the algebraic Riccati equation), [`lqr`] (Bryson-weighted gains), [`controller`] (the
//! control law around the shared reference and trajectory generator).

pub mod controller;
pub mod linearize;
pub mod lqr;
pub mod riccati;

pub use controller::{HoverConfig, HoverController};

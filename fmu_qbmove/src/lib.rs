//! QbmoveVSA: the Qbmove variable-stiffness actuator (`aerial_arm::qbmove`) as an FMI 2.0
//! Co-Simulation FMU. The physics is in `aerial_arm`; this crate declares the variables and
//! maps them to the device.

pub mod model;
mod restored;
pub mod variables;

pub use model::QbmoveFmu;

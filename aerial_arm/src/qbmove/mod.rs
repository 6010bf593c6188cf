//! The Qbmove variable-stiffness actuator (VSA) of the report's experiment (Sec. III): two
//! PD position-controlled servo motors, each pulling the output shaft through its own
//! nonlinear elastic element, in an agonistic/antagonistic arrangement. Equilibrium and
//! stiffness are set independently by moving the two motors together or apart.
//!
//! Angles here are **relative to the device's housing**, which is bolted to the PVTOL: the
//! output-shaft angle is the relative joint angle q = θ12 − θ1 of `docs/model.md` (θ12 is
//! absolute), and the motor angles θ_i are measured on the same scale (output-side, after
//! the gearbox). The model and every parameter choice are in `docs/qbmove.md`.
//!
//! * [`spring`] — the manufacturer's sinh spring model, its stiffness, and the
//!   stiffness ↔ preset maps;
//! * [`params`] — the device's parameters with their published defaults;
//! * [`command`] — the three ways of commanding it and the firmware's map to motor
//!   references;
//! * [`bridge`] — the torque-to-position bridge: the controller's τ to the device's
//!   commands, by feedback linearization with the identified model;
//! * [`device`] — the motors' dynamics, integrated one communication step at a time, and
//!   the 500 Hz position measurements.

pub mod bridge;
pub mod command;
pub mod device;
pub mod params;
pub mod spring;

pub use bridge::{Bridge, BridgeParams, Shaft};
pub use command::Command;
pub use device::{EncoderNoise, Qbmove};
pub use params::QbmoveParams;
pub use spring::Springs;

#[cfg(test)]
mod bridge_tests;
#[cfg(test)]
mod tests;

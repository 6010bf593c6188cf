//! The near-hovering controller of the report's 3D check: Plane-B translation (y, through
//! roll) and yaw, while Plane-A (x1, z1, θ12 through thrust, pitch torque and τ) stays with
//! the planar exact-linearizing controller, unchanged.
//!
//! * [`model`]: the near-hover model it is designed on: the whole vehicle with its arm held
//!   as one rigid body rolling and yawing about its composite CoM;
//! * [`law`]: the feedback, a chain of four integrators for y (pole placement, scheduled on
//!   the measured thrust) and a PD for yaw.

pub mod law;
pub mod model;

pub use law::{PlaneBConfig, PlaneBController, PlaneBMeasurement};

#[cfg(test)]
mod tests;

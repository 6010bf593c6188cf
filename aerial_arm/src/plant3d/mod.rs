//! The 3D plant: a quadrotor rigid body (6 DoF, unit-quaternion attitude) carrying the
//! one-joint arm at its CoM, for the report's 3D check of the planar design ("Plane-A" is
//! the body x-z plane, in which the arm moves; "Plane-B" the body y-z plane).
//!
//! Conventions are model.md's, extended: world x forward, y right, z down; the joint axis
//! is body y, and a rotation about +y restricted to (x, z) is model.md's R(θ). Case-R and
//! Case-E, the grasp, the limits, the sensors and the integration step policy are the
//! planar plant's; `docs/model3d.md` has the equations and every out-of-plane choice.
//!
//! * [`config`]: the run (a planar `PlantConfig` plus the out-of-plane choices);
//! * [`quat`]: attitude algebra; [`state`]: the state and its Plane-A coordinates;
//! * [`dynamics`]: Kane's equations, energy and momenta; [`rkmk`]: the integrator;
//! * [`sensors`]: the planar sensor model applied to both planes; [`simulator`]: the run.

pub mod config;
pub mod dynamics;
pub mod quat;
pub mod rkmk;
pub mod sensors;
pub mod simulator;
pub mod state;

pub use config::{OutOfPlane, OutOfPlaneInitial, OutOfPlaneLimits, Plant3Config, apply_limits};
pub use simulator::Plant3;
pub use state::State3;

#[cfg(test)]
mod tests;

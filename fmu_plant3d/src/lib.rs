//! AerialArm3DPlant: the quadrotor carrying the one-joint arm (`aerial_arm::plant3d`) as an
//! FMI 2.0 Co-Simulation FMU. The physics is in `aerial_arm`; this crate declares the
//! variables and maps them to the plant. Its Plane-A outputs carry the planar plant's names,
//! so AerialArmController connects to it unchanged.

pub mod model;
pub mod variables;

pub use model::Plant3Fmu;

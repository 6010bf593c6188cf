//! PlaneBHoverController: the near-hovering controller of the report's 3D check
//! (`aerial_arm::plane_b`) as an FMI 2.0 Co-Simulation FMU. It reads AerialArm3DPlant's
//! measured out-of-plane outputs, its Plane-A pitch and link angle, and the thrust, and
//! commands the roll and yaw torques; Plane-A stays with AerialArmController.

pub mod model;
pub mod variables;

pub use model::PlaneBFmu;

//! Value references of PlaneBHoverController, dense within each FMI type; the inputs are a
//! block in the order of `aerial_arm::plane_b::PlaneBMeasurement`, the model parameters a
//! block in `MODEL_PARAMETER_NAMES` order.

// Reals: inputs (nine from Y1).
pub const Y1: u32 = 0;
// Reals: outputs.
pub const U_ROLL: u32 = 9;
pub const U_YAW: u32 = 10;
// Reals: model parameters (fourteen from G), out-of-plane inertias, design.
pub const G: u32 = 11;
pub const J1X: u32 = 25;
pub const J1Z: u32 = 26;
pub const J2A: u32 = 27;
pub const POLE_Y: u32 = 28;
pub const POLE_YAW: u32 = 29;
pub const Y1_REF: u32 = 30;
pub const YAW_REF: u32 = 31;

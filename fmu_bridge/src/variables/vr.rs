//! Value references of TorqueToPositionBridge, dense within each FMI type.

// Reals: inputs.
pub const TAU: u32 = 0;
pub const THETA12: u32 = 1;
pub const THETA1: u32 = 2;
pub const THETA12_DOT: u32 = 3;
pub const THETA1_DOT: u32 = 4;
// Reals: outputs.
pub const THETA_EQ: u32 = 5;
pub const STIFFNESS_REF: u32 = 6;
pub const THETA1M_MEAS: u32 = 7;
pub const THETA1M_DOT_MEAS: u32 = 8;
pub const TAU_MODEL: u32 = 9;
pub const EQUILIBRIUM: u32 = 10;
// Reals: parameters.
pub const KE: u32 = 11;
pub const C: u32 = 12;
pub const JM: u32 = 13;
pub const STIFFNESS_SETTING: u32 = 14;
pub const OMEGA_SERVO: u32 = 15;
pub const ZETA_SERVO: u32 = 16;
pub const THETA1M_0: u32 = 17;
pub const THETA1M_DOT_0: u32 = 18;
pub const INTEGRATION_STEP: u32 = 19;
// Reals: the reaction pass-through.
pub const U_R: u32 = 20;
pub const TAU_JOINT: u32 = 21;
pub const U_R_PLANT: u32 = 22;

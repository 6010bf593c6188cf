//! Value references of AerialArm3DPlant, dense within each FMI type. Blocks the adaptor
//! walks (Plane-A truth and measurement in the planar order x1, z1, θ1, θ12, θ1m, ẋ1, …,
//! θ̇1m; out-of-plane truth and measurement in the order y1, ẏ1, roll, yaw, roll rate, yaw
//! rate; the model parameters in `MODEL_PARAMETER_NAMES` order; the initial states) are
//! consecutive; a test checks it.

// Reals: inputs.
pub const U_T: u32 = 0;
pub const U_R: u32 = 1;
pub const TAU: u32 = 2;
pub const U_ROLL: u32 = 3;
pub const U_YAW: u32 = 4;
// Reals: Plane-A truth (ten from X1) and measurement (ten from X1_MEAS).
pub const X1: u32 = 5;
pub const X1_MEAS: u32 = 15;
// Reals: out-of-plane truth (six from Y1) and measurement (six from Y1_MEAS).
pub const Y1: u32 = 25;
pub const Y1_MEAS: u32 = 31;
// Reals: the full state beyond those: quaternion, body rates, joint and rotor.
pub const Q_W: u32 = 37;
pub const OMEGA_X: u32 = 41;
pub const ALPHA: u32 = 44;
pub const ALPHA_DOT: u32 = 45;
pub const BETA: u32 = 46;
pub const BETA_DOT: u32 = 47;
// Reals: end effector (xe, ye, ze, then rates) and the applied inputs (five from U_T_APPLIED).
pub const XE: u32 = 48;
pub const U_T_APPLIED: u32 = 54;
// Reals: model parameters (fourteen from G), out-of-plane inertias.
pub const G: u32 = 59;
pub const J1X: u32 = 73;
pub const J1Z: u32 = 74;
pub const J2A: u32 = 75;
// Reals: limits, grasp, sensors.
pub const U_T_MIN: u32 = 76;
pub const U_T_MAX: u32 = 77;
pub const U_R_MAX: u32 = 78;
pub const TAU_MAX: u32 = 79;
pub const U_ROLL_MAX: u32 = 80;
pub const U_YAW_MAX: u32 = 81;
pub const T_G: u32 = 82;
pub const M_O: u32 = 83;
pub const T_I: u32 = 84;
pub const RATE_POS: u32 = 85;
pub const RATE_ATT: u32 = 86;
pub const NOISE_POS: u32 = 87;
pub const NOISE_VEL: u32 = 88;
pub const NOISE_THETA1: u32 = 89;
pub const NOISE_THETA1_DOT: u32 = 90;
pub const NOISE_JOINT: u32 = 91;
pub const NOISE_JOINT_DOT: u32 = 92;
// Reals: initial states (ten Plane-A from X1_0, six out of plane from Y1_0), integrator.
pub const X1_0: u32 = 93;
pub const Y1_0: u32 = 103;
pub const INTEGRATION_STEP: u32 = 109;
// Reals: the external joint's inputs (as AerialArmPlant's).
pub const TAU_JOINT: u32 = 110;
pub const JOINT_STIFFNESS: u32 = 111;

// Booleans.
pub const ELASTIC_JOINT: u32 = 0;
pub const LIMITS_ENABLED: u32 = 1;
pub const GRASP_ENABLED: u32 = 2;
pub const NOISE_ENABLED: u32 = 3;
pub const SAMPLING_ENABLED: u32 = 4;
pub const GRASPED: u32 = 5;
pub const EXTERNAL_JOINT: u32 = 6;

// Integers.
pub const NOISE_SEED: u32 = 0;

//! Value references of AerialArmPlant, dense within each FMI type. Groups the adaptor walks
//! as blocks (the true state, the measured state, the initial state) are consecutive in the
//! order x1, z1, θ1, θ12, θ1m, ẋ1, ż1, θ̇1, θ̇12, θ̇1m; a test checks it.

// Reals: inputs.
pub const U_T: u32 = 0;
pub const U_R: u32 = 1;
pub const TAU: u32 = 2;
// Reals: true state (block of ten from X1).
pub const X1: u32 = 3;
pub const Z1: u32 = 4;
pub const THETA1: u32 = 5;
pub const THETA12: u32 = 6;
pub const THETA1M: u32 = 7;
pub const X1_DOT: u32 = 8;
pub const Z1_DOT: u32 = 9;
pub const THETA1_DOT: u32 = 10;
pub const THETA12_DOT: u32 = 11;
pub const THETA1M_DOT: u32 = 12;
// Reals: measured state (block of ten from X1_MEAS).
pub const X1_MEAS: u32 = 13;
pub const Z1_MEAS: u32 = 14;
pub const THETA1_MEAS: u32 = 15;
pub const THETA12_MEAS: u32 = 16;
pub const THETA1M_MEAS: u32 = 17;
pub const X1_DOT_MEAS: u32 = 18;
pub const Z1_DOT_MEAS: u32 = 19;
pub const THETA1_DOT_MEAS: u32 = 20;
pub const THETA12_DOT_MEAS: u32 = 21;
pub const THETA1M_DOT_MEAS: u32 = 22;
// Reals: end effector and applied inputs.
pub const XE: u32 = 23;
pub const ZE: u32 = 24;
pub const XE_DOT: u32 = 25;
pub const ZE_DOT: u32 = 26;
pub const U_T_APPLIED: u32 = 27;
pub const U_R_APPLIED: u32 = 28;
pub const TAU_APPLIED: u32 = 29;
// Reals: model parameters.
pub const G: u32 = 30;
pub const M1: u32 = 31;
pub const MM: u32 = 32;
pub const M2: u32 = 33;
pub const J1: u32 = 34;
pub const J2: u32 = 35;
pub const JM: u32 = 36;
pub const D2X: u32 = 37;
pub const D2Z: u32 = 38;
pub const DEX: u32 = 39;
pub const DEZ: u32 = 40;
pub const DGX: u32 = 41;
pub const DGZ: u32 = 42;
pub const KE: u32 = 43;
// Reals: actuator limits, grasp, sensors.
pub const U_T_MIN: u32 = 44;
pub const U_T_MAX: u32 = 45;
pub const U_R_MAX: u32 = 46;
pub const TAU_MAX: u32 = 47;
pub const T_G: u32 = 48;
pub const M_O: u32 = 49;
pub const T_I: u32 = 50;
pub const RATE_POS: u32 = 51;
pub const RATE_ATT: u32 = 52;
pub const NOISE_POS: u32 = 53;
pub const NOISE_VEL: u32 = 54;
pub const NOISE_THETA1: u32 = 55;
pub const NOISE_THETA1_DOT: u32 = 56;
pub const NOISE_JOINT: u32 = 57;
pub const NOISE_JOINT_DOT: u32 = 58;
// Reals: initial state (block of ten from X1_0), integrator.
pub const X1_0: u32 = 59;
pub const Z1_0: u32 = 60;
pub const THETA1_0: u32 = 61;
pub const THETA12_0: u32 = 62;
pub const THETA1M_0: u32 = 63;
pub const X1_DOT_0: u32 = 64;
pub const Z1_DOT_0: u32 = 65;
pub const THETA1_DOT_0: u32 = 66;
pub const THETA12_DOT_0: u32 = 67;
pub const THETA1M_DOT_0: u32 = 68;
pub const INTEGRATION_STEP: u32 = 69;
// Reals: the external joint's inputs.
pub const TAU_JOINT: u32 = 70;
pub const JOINT_STIFFNESS: u32 = 71;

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

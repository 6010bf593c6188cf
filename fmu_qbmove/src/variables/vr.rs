//! Value references of QbmoveVSA, dense within each FMI type.

// Reals: commands.
pub const MOTOR_REF_1: u32 = 0;
pub const MOTOR_REF_2: u32 = 1;
pub const THETA_EQ: u32 = 2;
pub const PRESET: u32 = 3;
pub const STIFFNESS_REF: u32 = 4;
// Reals: the plant's link and attitude (the shaft is θ12 − θ1).
pub const THETA12: u32 = 5;
pub const THETA1: u32 = 6;
pub const THETA12_DOT: u32 = 7;
pub const THETA1_DOT: u32 = 8;
// Reals: outputs.
pub const TAU_JOINT: u32 = 9;
pub const JOINT_STIFFNESS: u32 = 10;
pub const MOTOR_1_MEAS: u32 = 11;
pub const MOTOR_2_MEAS: u32 = 12;
pub const SHAFT_MEAS: u32 = 13;
pub const MOTOR_1: u32 = 14;
pub const MOTOR_2: u32 = 15;
pub const MOTOR_1_DOT: u32 = 16;
pub const MOTOR_2_DOT: u32 = 17;
pub const MOTOR_TORQUE_1: u32 = 18;
pub const MOTOR_TORQUE_2: u32 = 19;
pub const DEFLECTION: u32 = 20;
// Reals: parameters.
pub const SPRING_K1: u32 = 21;
pub const SPRING_K2: u32 = 22;
pub const SPRING_A1: u32 = 23;
pub const SPRING_A2: u32 = 24;
pub const MAX_DEF: u32 = 25;
pub const MOTOR_J: u32 = 26;
pub const MOTOR_D: u32 = 27;
pub const KP_MOTOR: u32 = 28;
pub const KD_MOTOR: u32 = 29;
pub const TAU_MAX_MOTOR: u32 = 30;
pub const PRESET_MAX: u32 = 31;
pub const RATE_MEAS: u32 = 32;
pub const INTEGRATION_STEP: u32 = 33;
// Reals: the encoders' rates.
pub const MOTOR_1_DOT_MEAS: u32 = 34;
pub const MOTOR_2_DOT_MEAS: u32 = 35;
pub const SHAFT_DOT_MEAS: u32 = 36;

// Integers.
pub const COMMAND_MODE: u32 = 0;
pub const NOISE_SEED: u32 = 1;

// Booleans.
pub const NOISE_ENABLED: u32 = 0;

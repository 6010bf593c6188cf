//! Value references of AerialArmController, dense within each FMI type. The measured state
//! is one block in the order x1, z1, θ1, θ12, θ1m, ẋ1, ż1, θ̇1, θ̇12, θ̇1m (the controller's
//! `meas` array), the references and the outputs are blocks too; a test checks it.

// Reals: measured-state inputs (block of ten from X1).
pub const X1: u32 = 0;
pub const Z1: u32 = 1;
pub const THETA1: u32 = 2;
pub const THETA12: u32 = 3;
pub const THETA1M: u32 = 4;
pub const X1_DOT: u32 = 5;
pub const Z1_DOT: u32 = 6;
pub const THETA1_DOT: u32 = 7;
pub const THETA12_DOT: u32 = 8;
pub const THETA1M_DOT: u32 = 9;
// Reals: reference inputs (block of three from X1_REF).
pub const X1_REF: u32 = 10;
pub const Z1_REF: u32 = 11;
pub const THETA12_REF: u32 = 12;
// Reals: outputs, plant inputs then desired outputs.
pub const U_T: u32 = 13;
pub const U_R: u32 = 14;
pub const TAU: u32 = 15;
pub const X1_D: u32 = 16;
pub const Z1_D: u32 = 17;
pub const THETA12_D: u32 = 18;
// Reals: the controller's model parameters.
pub const G: u32 = 19;
pub const M1: u32 = 20;
pub const MM: u32 = 21;
pub const M2: u32 = 22;
pub const J1: u32 = 23;
pub const J2: u32 = 24;
pub const JM: u32 = 25;
pub const D2X: u32 = 26;
pub const D2Z: u32 = 27;
pub const DEX: u32 = 28;
pub const DEZ: u32 = 29;
pub const DGX: u32 = 30;
pub const DGZ: u32 = 31;
pub const KE: u32 = 32;
// Reals: grasp knowledge, trajectories, gains.
pub const T_G: u32 = 33;
pub const M_O: u32 = 34;
pub const OSC_PERIOD: u32 = 35;
pub const OSC_AMPLITUDE: u32 = 36;
pub const OSC_RAMP: u32 = 37;
pub const X1_D0: u32 = 38;
pub const Z1_D0: u32 = 39;
pub const THETA12_D0: u32 = 40;
pub const GRASP_X_TRAVEL: u32 = 41;
pub const GRASP_Z_AMPLITUDE: u32 = 42;
pub const GRASP_THETA12_AMPLITUDE: u32 = 43;
pub const LC_POLE_X1: u32 = 44;
pub const LC_POLE_Z1: u32 = 45;
pub const LC_POLE_THETA12: u32 = 46;
pub const TG_POLE_X1: u32 = 47;
pub const TG_POLE_Z1: u32 = 48;
pub const TG_POLE_THETA12: u32 = 49;
pub const U_T_FLOOR: u32 = 50;
// Reals added after the first release (appended, so earlier references keep their numbers).
pub const GRASP_Z_AFTER: u32 = 51;
pub const OSC_PEAK_TIME: u32 = 52;

// Integers.
pub const TRAJECTORY: u32 = 0;

// Booleans.
pub const ELASTIC_JOINT: u32 = 0;
pub const KNOWN_OBJECT_MASS: u32 = 1;
pub const THRUST_FLOOR_ACTIVE: u32 = 2;
pub const ZOH_COMPENSATION: u32 = 3;

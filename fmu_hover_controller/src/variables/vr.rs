//! Value references of AerialArmHoverController, dense within each FMI type. The state
//! inputs, the references, the model parameters and the LQR weights are consecutive blocks
//! in the order the adaptor reads them; a test checks it against the declaration.

// Reals: the measured state (block of ten, the order of the plant's `*_meas` outputs).
pub const X1: u32 = 0;
// Reals: reference inputs (block of three, trajectory 3).
pub const X1_REF: u32 = 10;
// Reals: outputs.
pub const U_T: u32 = 13;
pub const U_R: u32 = 14;
pub const TAU: u32 = 15;
pub const X1_D: u32 = 16;
pub const Z1_D: u32 = 17;
pub const THETA12_D: u32 = 18;
// Reals: model parameters (block of fourteen: g, m1, mm, m2, J1, J2, Jm, d2x, d2z, dex,
// dez, dGx, dGz, ke).
pub const G: u32 = 19;
// Reals: grasp, oscillation, trajectory shape, TG.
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
pub const TG_POLE_X1: u32 = 44;
// Reals: LQR weights (ten state deviations, then three input deviations).
pub const LQR_MAX_STATE: u32 = 47;
pub const LQR_MAX_INPUT: u32 = 57;
// Reals added after the first release (appended, so earlier references keep their numbers).
pub const GRASP_Z_AFTER: u32 = 60;
pub const OSC_PEAK_TIME: u32 = 61;
/// How many Reals are declared.
pub const REALS: usize = 62;

// Booleans.
pub const ELASTIC_JOINT: u32 = 0;
pub const KNOWN_OBJECT_MASS: u32 = 1;

// Integers.
pub const TRAJECTORY: u32 = 0;

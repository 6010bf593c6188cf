//! What each initial output of the 3D plant is computed from at initialization: the
//! knowns its `InitialUnknowns` entries list, exactly those whose perturbation changes it
//! (bit for bit) from the bases of `tests/initial_dependencies.rs`, which checks them. Most
//! are structural (the initial state, the noise generator, the arm for the end effector, the
//! limits for the applied inputs) and those of the outputs the planar plant has too are that
//! plant's own; the attitude-derived outputs (quaternion, Euler angles, Plane-A pitch and
//! what is built on it) also list the Euler angles they are recomputed from, and where the
//! recomputation returns the very same bits whatever an angle, that angle is not listed.

use fmu_plant::variables::knowns::{ARM, JOINT, NOISE};
use model_description::Knowns;

pub use fmu_plant::variables::knowns::{
    TAU_APPLIED, THETA1M_DOT, THETA1M_DOT_MEAS, THETA12_DOT, THETA12_DOT_MEAS, U_R_APPLIED,
    U_T_APPLIED, X1, X1_DOT, X1_DOT_MEAS, X1_MEAS, Z1, Z1_DOT, Z1_DOT_MEAS, Z1_MEAS,
};

/// The ZYX angles the attitude is rebuilt from.
const ATTITUDE: &[&str] = &["roll_0", "theta1_0", "yaw_0"];
/// Their rates, with the attitude, for the body rates.
const ATTITUDE_RATES: &[&str] = &["roll_dot_0", "theta1_dot_0", "yaw_dot_0"];

pub const THETA1: Knowns = &[ATTITUDE];
pub const THETA12: Knowns = &[&["theta12_0", "yaw_0"]];
pub const THETA1M: Knowns = &[JOINT, &["theta12_0", "theta1m_0", "yaw_0"]];
pub const THETA1_DOT: Knowns = &[ATTITUDE, &["theta1_dot_0", "yaw_dot_0"]];
pub const THETA1_MEAS: Knowns = &[NOISE, &["noise_theta1", "theta1_0", "yaw_0"]];
pub const THETA12_MEAS: Knowns = &[NOISE, &["noise_joint", "theta12_0", "yaw_0"]];
pub const THETA1M_MEAS: Knowns = &[
    JOINT,
    NOISE,
    &["noise_joint", "theta12_0", "theta1m_0", "yaw_0"],
];
pub const THETA1_DOT_MEAS: Knowns = &[
    NOISE,
    ATTITUDE,
    &["noise_theta1_dot", "theta1_dot_0", "yaw_dot_0"],
];

pub const Y1: Knowns = &[&["y1_0"]];
pub const Y1_DOT: Knowns = &[&["y1_dot_0"]];
pub const ROLL: Knowns = &[ATTITUDE];
pub const YAW: Knowns = &[ATTITUDE];
pub const ROLL_DOT: Knowns = &[&["roll_dot_0"]];
pub const YAW_DOT: Knowns = &[&["yaw_0", "yaw_dot_0"]];
pub const Y1_MEAS: Knowns = &[NOISE, &["noise_pos", "y1_0"]];
pub const Y1_DOT_MEAS: Knowns = &[NOISE, &["noise_vel", "y1_dot_0"]];
pub const ROLL_MEAS: Knowns = &[NOISE, ATTITUDE, &["noise_theta1"]];
pub const YAW_MEAS: Knowns = &[NOISE, ATTITUDE, &["noise_theta1"]];
pub const ROLL_DOT_MEAS: Knowns = &[NOISE, &["noise_theta1_dot", "roll_dot_0"]];
pub const YAW_DOT_MEAS: Knowns = &[NOISE, &["noise_theta1_dot", "yaw_0", "yaw_dot_0"]];

pub const Q_W: Knowns = &[ATTITUDE];
pub const Q_X: Knowns = &[ATTITUDE];
pub const Q_Y: Knowns = &[ATTITUDE];
pub const Q_Z: Knowns = &[ATTITUDE];
pub const OMEGA_X: Knowns = &[&["roll_dot_0", "theta1_0", "yaw_dot_0"]];
pub const OMEGA_Y: Knowns = &[&["roll_0", "theta1_0", "theta1_dot_0", "yaw_dot_0"]];
pub const OMEGA_Z: Knowns = OMEGA_Y;
pub const ALPHA: Knowns = &[&["theta12_0", "theta1_0"]];
pub const ALPHA_DOT: Knowns = &[&["theta12_dot_0", "theta1_dot_0"]];
pub const BETA: Knowns = &[JOINT, &["theta12_0", "theta1_0", "theta1m_0"]];
pub const BETA_DOT: Knowns = &[JOINT, &["theta12_dot_0", "theta1_dot_0", "theta1m_dot_0"]];

pub const XE: Knowns = &[ARM, ATTITUDE, &["theta12_0", "x1_0"]];
pub const YE: Knowns = &[ARM, ATTITUDE, &["theta12_0", "y1_0"]];
pub const ZE: Knowns = &[ARM, &["roll_0", "theta12_0", "theta1_0", "z1_0"]];
pub const XE_DOT: Knowns = &[
    ARM,
    ATTITUDE,
    ATTITUDE_RATES,
    &["theta12_0", "theta12_dot_0", "x1_dot_0"],
];
pub const YE_DOT: Knowns = &[
    ARM,
    ATTITUDE,
    ATTITUDE_RATES,
    &["theta12_0", "theta12_dot_0", "y1_dot_0"],
];
pub const ZE_DOT: Knowns = &[
    ARM,
    ATTITUDE,
    ATTITUDE_RATES,
    &["theta12_0", "theta12_dot_0", "z1_dot_0"],
];

pub const U_ROLL_APPLIED: Knowns = &[&["limits_enabled", "u_roll", "u_roll_max"]];
pub const U_YAW_APPLIED: Knowns = &[&["limits_enabled", "u_yaw", "u_yaw_max"]];

pub const GRASPED: Knowns = &[&[]];

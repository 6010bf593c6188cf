//! What each initial output of the 3D plant is computed from at initialization: the
//! knowns its `InitialUnknowns` entries list, exactly those whose perturbation changes it
//! (bit for bit) from the bases of `tests/initial_dependencies.rs`, which checks them. Most
//! are structural (the initial state, the noise generator, the arm for the end effector, the
//! limits for the applied inputs); the attitude-derived outputs (quaternion, Euler angles,
//! Plane-A pitch and what is built on it) also list the Euler angles they are recomputed
//! from, and where the recomputation returns the very same bits whatever an angle, that
//! angle is not listed.

use model_description::Knowns;

pub const ALPHA: Knowns = &[&["theta12_0", "theta1_0"]];
pub const ALPHA_DOT: Knowns = &[&["theta12_dot_0", "theta1_dot_0"]];
pub const BETA: Knowns = &[&["elastic_joint", "theta12_0", "theta1_0", "theta1m_0"]];
pub const BETA_DOT: Knowns = &[&[
    "elastic_joint",
    "theta12_dot_0",
    "theta1_dot_0",
    "theta1m_dot_0",
]];
pub const GRASPED: Knowns = &[&[]];
pub const OMEGA_X: Knowns = &[&["roll_dot_0", "theta1_0", "yaw_dot_0"]];
pub const OMEGA_Y: Knowns = &[&["roll_0", "theta1_0", "theta1_dot_0", "yaw_dot_0"]];
pub const OMEGA_Z: Knowns = &[&["roll_0", "theta1_0", "theta1_dot_0", "yaw_dot_0"]];
pub const Q_W: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const Q_X: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const Q_Y: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const Q_Z: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const ROLL: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const ROLL_DOT: Knowns = &[&["roll_dot_0"]];
pub const ROLL_DOT_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1_dot",
    "roll_dot_0",
]];
pub const ROLL_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1",
    "roll_0",
    "theta1_0",
    "yaw_0",
]];
pub const TAU_APPLIED: Knowns = &[&["limits_enabled", "tau", "tau_max"]];
pub const THETA1: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const THETA12: Knowns = &[&["theta12_0", "yaw_0"]];
pub const THETA12_DOT: Knowns = &[&["theta12_dot_0"]];
pub const THETA12_DOT_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_joint_dot",
    "noise_seed",
    "theta12_dot_0",
]];
pub const THETA12_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_joint",
    "noise_seed",
    "theta12_0",
    "yaw_0",
]];
pub const THETA1_DOT: Knowns = &[&["roll_0", "theta1_0", "theta1_dot_0", "yaw_0", "yaw_dot_0"]];
pub const THETA1_DOT_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1_dot",
    "roll_0",
    "theta1_0",
    "theta1_dot_0",
    "yaw_0",
    "yaw_dot_0",
]];
pub const THETA1_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1",
    "theta1_0",
    "yaw_0",
]];
pub const THETA1M: Knowns = &[&["elastic_joint", "theta12_0", "theta1m_0", "yaw_0"]];
pub const THETA1M_DOT: Knowns = &[&["elastic_joint", "theta12_dot_0", "theta1m_dot_0"]];
pub const THETA1M_DOT_MEAS: Knowns = &[&[
    "elastic_joint",
    "noise_enabled",
    "noise_joint_dot",
    "noise_seed",
    "theta12_dot_0",
    "theta1m_dot_0",
]];
pub const THETA1M_MEAS: Knowns = &[&[
    "elastic_joint",
    "noise_enabled",
    "noise_joint",
    "noise_seed",
    "theta12_0",
    "theta1m_0",
    "yaw_0",
]];
pub const U_R_APPLIED: Knowns = &[&["limits_enabled", "u_r", "u_r_max"]];
pub const U_ROLL_APPLIED: Knowns = &[&["limits_enabled", "u_roll", "u_roll_max"]];
pub const U_T_APPLIED: Knowns = &[&["limits_enabled", "u_t", "u_t_max", "u_t_min"]];
pub const U_YAW_APPLIED: Knowns = &[&["limits_enabled", "u_yaw", "u_yaw_max"]];
pub const X1: Knowns = &[&["x1_0"]];
pub const X1_DOT: Knowns = &[&["x1_dot_0"]];
pub const X1_DOT_MEAS: Knowns = &[&["noise_enabled", "noise_seed", "noise_vel", "x1_dot_0"]];
pub const X1_MEAS: Knowns = &[&["noise_enabled", "noise_pos", "noise_seed", "x1_0"]];
pub const XE: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "theta12_0",
    "theta1_0",
    "x1_0",
    "yaw_0",
]];
pub const XE_DOT: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "roll_dot_0",
    "theta12_0",
    "theta12_dot_0",
    "theta1_0",
    "theta1_dot_0",
    "x1_dot_0",
    "yaw_0",
    "yaw_dot_0",
]];
pub const Y1: Knowns = &[&["y1_0"]];
pub const Y1_DOT: Knowns = &[&["y1_dot_0"]];
pub const Y1_DOT_MEAS: Knowns = &[&["noise_enabled", "noise_seed", "noise_vel", "y1_dot_0"]];
pub const Y1_MEAS: Knowns = &[&["noise_enabled", "noise_pos", "noise_seed", "y1_0"]];
pub const YAW: Knowns = &[&["roll_0", "theta1_0", "yaw_0"]];
pub const YAW_DOT: Knowns = &[&["yaw_0", "yaw_dot_0"]];
pub const YAW_DOT_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1_dot",
    "yaw_0",
    "yaw_dot_0",
]];
pub const YAW_MEAS: Knowns = &[&[
    "noise_enabled",
    "noise_seed",
    "noise_theta1",
    "roll_0",
    "theta1_0",
    "yaw_0",
]];
pub const YE: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "theta12_0",
    "theta1_0",
    "y1_0",
    "yaw_0",
]];
pub const YE_DOT: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "roll_dot_0",
    "theta12_0",
    "theta12_dot_0",
    "theta1_0",
    "theta1_dot_0",
    "y1_dot_0",
    "yaw_0",
    "yaw_dot_0",
]];
pub const Z1: Knowns = &[&["z1_0"]];
pub const Z1_DOT: Knowns = &[&["z1_dot_0"]];
pub const Z1_DOT_MEAS: Knowns = &[&["noise_enabled", "noise_seed", "noise_vel", "z1_dot_0"]];
pub const Z1_MEAS: Knowns = &[&["noise_enabled", "noise_pos", "noise_seed", "z1_0"]];
pub const ZE: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "theta12_0",
    "theta1_0",
    "z1_0",
]];
pub const ZE_DOT: Knowns = &[&[
    "d2x",
    "d2z",
    "dex",
    "dez",
    "roll_0",
    "roll_dot_0",
    "theta12_0",
    "theta12_dot_0",
    "theta1_0",
    "theta1_dot_0",
    "yaw_0",
    "yaw_dot_0",
    "z1_dot_0",
]];

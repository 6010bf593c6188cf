//! What each initial output of the plant is computed from at initialization: the groups of
//! knowns its `InitialUnknowns` entries list (checked against the model by perturbation in
//! `tests/initial_dependencies.rs`).
//!
//! At the start the true state is the initial state; in Case-R the motor coordinate is the
//! link's. A measured channel adds, when noise is on, the first draw of its generator (seed)
//! scaled by its 3-sigma level; the first sample is taken at the start whatever the rates.
//! The end effector adds the arm's geometry, which the grasp leaves as it is (d2 + de is
//! kept). The applied inputs are the commands through the limits. No model parameter (masses,
//! inertias, gravity, stiffness) enters any of them: they shape the motion, not the start.

use model_description::Knowns;

/// Noise on a measured channel, before its level.
pub const NOISE: &[&str] = &["noise_enabled", "noise_seed"];
/// The arm from the PVTOL's CoM to the end effector.
pub const ARM: &[&str] = &["d2x", "d2z", "dex", "dez"];
/// Case-R's θ1m is θ12, Case-E's its own coordinate.
pub const JOINT: &[&str] = &["elastic_joint"];

pub const X1: Knowns = &[&["x1_0"]];
pub const Z1: Knowns = &[&["z1_0"]];
pub const THETA1: Knowns = &[&["theta1_0"]];
pub const THETA12: Knowns = &[&["theta12_0"]];
pub const THETA1M: Knowns = &[JOINT, &["theta12_0", "theta1m_0"]];
pub const X1_DOT: Knowns = &[&["x1_dot_0"]];
pub const Z1_DOT: Knowns = &[&["z1_dot_0"]];
pub const THETA1_DOT: Knowns = &[&["theta1_dot_0"]];
pub const THETA12_DOT: Knowns = &[&["theta12_dot_0"]];
pub const THETA1M_DOT: Knowns = &[JOINT, &["theta12_dot_0", "theta1m_dot_0"]];

pub const X1_MEAS: Knowns = &[&["x1_0", "noise_pos"], NOISE];
pub const Z1_MEAS: Knowns = &[&["z1_0", "noise_pos"], NOISE];
pub const THETA1_MEAS: Knowns = &[&["theta1_0", "noise_theta1"], NOISE];
pub const THETA12_MEAS: Knowns = &[&["theta12_0", "noise_joint"], NOISE];
pub const THETA1M_MEAS: Knowns = &[JOINT, &["theta12_0", "theta1m_0", "noise_joint"], NOISE];
pub const X1_DOT_MEAS: Knowns = &[&["x1_dot_0", "noise_vel"], NOISE];
pub const Z1_DOT_MEAS: Knowns = &[&["z1_dot_0", "noise_vel"], NOISE];
pub const THETA1_DOT_MEAS: Knowns = &[&["theta1_dot_0", "noise_theta1_dot"], NOISE];
pub const THETA12_DOT_MEAS: Knowns = &[&["theta12_dot_0", "noise_joint_dot"], NOISE];
pub const THETA1M_DOT_MEAS: Knowns = &[
    JOINT,
    &["theta12_dot_0", "theta1m_dot_0", "noise_joint_dot"],
    NOISE,
];

pub const XE: Knowns = &[&["x1_0", "theta12_0"], ARM];
pub const ZE: Knowns = &[&["z1_0", "theta12_0"], ARM];
pub const XE_DOT: Knowns = &[&["x1_dot_0", "theta12_0", "theta12_dot_0"], ARM];
pub const ZE_DOT: Knowns = &[&["z1_dot_0", "theta12_0", "theta12_dot_0"], ARM];

pub const U_T_APPLIED: Knowns = &[&["u_t", "limits_enabled", "u_t_min", "u_t_max"]];
pub const U_R_APPLIED: Knowns = &[&["u_r", "limits_enabled", "u_r_max"]];
pub const TAU_APPLIED: Knowns = &[&["tau", "limits_enabled", "tau_max"]];

/// Grasped from the start if the grasp instant is not after it.
pub const GRASPED: Knowns = &[&["grasp_enabled", "t_g"]];

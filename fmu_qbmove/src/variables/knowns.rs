//! What each initial output of QbmoveVSA is computed from at initialization: the knowns its
//! `InitialUnknowns` entries list, exactly those whose perturbation changes it (bit for bit)
//! from the bases of `tests/initial_dependencies.rs`, which checks them. The motors start at
//! rest on their references, so their angles come from the command alone (through the
//! springs' stiffness-to-preset map in `command_mode` 2), their rates and PD torques from
//! nothing; the shaft's torque, stiffness and deflection add the shaft angle θ12 − θ1; the
//! encoders add their noise. No output reads `theta12_dot`, `theta1_dot` but the shaft's
//! rate encoder: the device FMU's initialization has no loop through the plant's rates.

use model_description::Knowns;

/// The motor references' common part: the command mode and what modes 1 and 2 read.
const COMMAND: &[&str] = &[
    "command_mode",
    "preset",
    "spring_a1",
    "spring_a2",
    "spring_k1",
    "spring_k2",
    "stiffness_ref",
    "theta_eq",
];
const SHAFT_ANGLE: &[&str] = &["theta1", "theta12"];
const NOISE: &[&str] = &["noise_enabled", "noise_seed"];

pub const TAU_JOINT: Knowns = &[
    COMMAND,
    &["max_def", "motor_ref_1", "motor_ref_2"],
    SHAFT_ANGLE,
];
pub const JOINT_STIFFNESS: Knowns = TAU_JOINT;
pub const DEFLECTION: Knowns = &[&[
    "command_mode",
    "motor_ref_1",
    "motor_ref_2",
    "theta1",
    "theta12",
    "theta_eq",
]];
pub const MOTOR_1: Knowns = &[COMMAND, &["motor_ref_1"]];
pub const MOTOR_2: Knowns = &[COMMAND, &["motor_ref_2"]];
pub const MOTOR_1_MEAS: Knowns = &[COMMAND, &["motor_ref_1"], NOISE];
pub const MOTOR_2_MEAS: Knowns = &[COMMAND, &["motor_ref_2"], NOISE];
pub const SHAFT_MEAS: Knowns = &[SHAFT_ANGLE, NOISE];
/// At rest: the rates and the PD torques are zero whatever the knowns.
pub const AT_REST: Knowns = &[&[]];
pub const MOTOR_DOT_MEAS: Knowns = &[NOISE];
pub const SHAFT_DOT_MEAS: Knowns = &[&["theta12_dot", "theta1_dot"], NOISE];

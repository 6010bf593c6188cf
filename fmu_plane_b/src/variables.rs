//! PlaneBHoverController's interface: every variable, once. Inputs are named like the 3D
//! plant's measured outputs they connect from (without `_meas`, as AerialArmController's
//! are), plus the thrust; the model parameters carry the plants' names and Table I
//! defaults, the out-of-plane inertias AerialArm3DPlant's names and choices.

pub mod vr;

use aerial_arm::params::{G_NOMINAL, J2_NOMINAL, JM_NOMINAL};
use aerial_arm::plane_b::PlaneBConfig;
use model_description::declare::{input, non_negative, output, param};
use model_description::{Knowns, ModelDescription, ModelInfo, Variable};

const NOMINAL: PlaneBConfig = PlaneBConfig::nominal(false);

/// The inputs each output reads directly (the lateral law does not read yaw, the yaw law
/// reads only yaw and the arm's geometry), and what each is computed from at initialization:
/// those inputs and the model parameters its law uses (checked by perturbation in
/// `tests/initial_dependencies.rs`).
const ROLL_INPUTS: &[&str] = &[
    "y1", "y1_dot", "roll", "roll_dot", "theta1", "theta12", "u_t",
];
const YAW_INPUTS: &[&str] = &["yaw", "yaw_dot", "theta1", "theta12"];
const ARM: &[&str] = &["m1", "mm", "m2", "J2", "J2a", "d2x", "d2z", "dex", "dez"];
const ROLL_KNOWNS: Knowns = &[ROLL_INPUTS, ARM, &["J1x", "pole_y", "y1_ref"]];
const YAW_KNOWNS: Knowns = &[YAW_INPUTS, ARM, &["J1z", "pole_yaw", "yaw_ref"]];

static VARIABLES: [Variable; 32] = [
    input(
        "y1",
        vr::Y1,
        "m",
        "Measured lateral position (connect y1_meas)",
    ),
    input(
        "y1_dot",
        vr::Y1 + 1,
        "m/s",
        "Measured lateral velocity (y1_dot_meas)",
    ),
    input("roll", vr::Y1 + 2, "rad", "Measured ZYX roll (roll_meas)"),
    input("yaw", vr::Y1 + 3, "rad", "Measured ZYX yaw (yaw_meas)"),
    input(
        "roll_dot",
        vr::Y1 + 4,
        "rad/s",
        "Measured roll rate (roll_dot_meas)",
    ),
    input(
        "yaw_dot",
        vr::Y1 + 5,
        "rad/s",
        "Measured yaw rate (yaw_dot_meas)",
    ),
    input(
        "theta1",
        vr::Y1 + 6,
        "rad",
        "Measured Plane-A pitch (theta1_meas)",
    ),
    input(
        "theta12",
        vr::Y1 + 7,
        "rad",
        "Measured absolute link angle (theta12_meas)",
    ),
    input(
        "u_t",
        vr::Y1 + 8,
        "N",
        "Thrust (AerialArmController's u_t or the plant's u_t_applied)",
    ),
    output("u_roll", vr::U_ROLL, "N.m", "Roll torque command")
        .depends_on(ROLL_INPUTS)
        .initial_depends_on(ROLL_KNOWNS),
    output("u_yaw", vr::U_YAW, "N.m", "Yaw torque command")
        .depends_on(YAW_INPUTS)
        .initial_depends_on(YAW_KNOWNS),
    param("g", vr::G, G_NOMINAL, "m/s2", "Gravity (model)"),
    non_negative("m1", vr::G + 1, 1.0, "kg", "PVTOL body mass (model)"),
    non_negative("mm", vr::G + 2, 0.2, "kg", "Motor stator mass (model)"),
    non_negative("m2", vr::G + 3, 0.3, "kg", "Link mass (model)"),
    non_negative(
        "J1",
        vr::G + 4,
        0.028,
        "kg.m2",
        "PVTOL pitch inertia (model)",
    ),
    non_negative(
        "J2",
        vr::G + 5,
        J2_NOMINAL,
        "kg.m2",
        "Link inertia about its CoM (model)",
    ),
    non_negative(
        "Jm",
        vr::G + 6,
        JM_NOMINAL,
        "kg.m2",
        "Reflected rotor inertia (model)",
    ),
    param(
        "d2x",
        vr::G + 7,
        0.0,
        "m",
        "Joint to link CoM, link frame, x (model)",
    ),
    param(
        "d2z",
        vr::G + 8,
        0.2,
        "m",
        "Joint to link CoM, link frame, z (model)",
    ),
    param(
        "dex",
        vr::G + 9,
        0.0,
        "m",
        "Link CoM to end effector, link frame, x (model)",
    ),
    param(
        "dez",
        vr::G + 10,
        0.2,
        "m",
        "Link CoM to end effector, link frame, z (model)",
    ),
    param(
        "dGx",
        vr::G + 11,
        0.01,
        "m",
        "CoM to thrust point, x (model; unused by this law)",
    ),
    param(
        "dGz",
        vr::G + 12,
        0.05,
        "m",
        "CoM to thrust point, z (model; unused by this law)",
    ),
    non_negative(
        "ke",
        vr::G + 13,
        8.0,
        "N.m/rad",
        "Joint stiffness (model; unused by this law)",
    ),
    non_negative(
        "J1x",
        vr::J1X,
        NOMINAL.out_of_plane.j1x,
        "kg.m2",
        "Roll inertia (model; AerialArm3DPlant's choice)",
    ),
    non_negative(
        "J1z",
        vr::J1Z,
        NOMINAL.out_of_plane.j1z,
        "kg.m2",
        "Yaw inertia (model; AerialArm3DPlant's choice)",
    ),
    non_negative(
        "J2a",
        vr::J2A,
        NOMINAL.out_of_plane.j2_axial,
        "kg.m2",
        "Link inertia about its own axis (model; AerialArm3DPlant's choice)",
    ),
    param(
        "pole_y",
        vr::POLE_Y,
        NOMINAL.pole_y,
        "rad/s",
        "Quadruple pole of the lateral error (negative)",
    ),
    param(
        "pole_yaw",
        vr::POLE_YAW,
        NOMINAL.pole_yaw,
        "rad/s",
        "Double pole of the yaw error (negative)",
    ),
    param(
        "y1_ref",
        vr::Y1_REF,
        0.0,
        "m",
        "Desired lateral position of the composite CoM",
    ),
    param("yaw_ref", vr::YAW_REF, 0.0, "rad", "Desired yaw"),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "PlaneBHoverController",
    model_identifier: "PlaneBHoverController",
    description: "Near-hover control of the 3D aerial manipulator's Plane-B translation \
                  (through roll) and yaw, alongside the planar controller on Plane-A",
    author: "AerialArm developers",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "",
    license: "MIT OR Apache-2.0",
    generation_tool: "aerial_arm fmi_export",
    default_start_time: 0.0,
    default_stop_time: 10.0,
    default_tolerance: 1e-6,
    default_step_size: 1e-3,
    log_categories: fmi_export::LOG_CATEGORIES,
};

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

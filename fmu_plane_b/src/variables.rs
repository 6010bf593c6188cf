//! PlaneBHoverController's interface: every variable, once. Inputs are named like the 3D
//! plant's measured outputs they connect from (without `_meas`, as AerialArmController's
//! are), plus the thrust; the model parameters carry the plants' names and Table I
//! defaults, the out-of-plane inertias AerialArm3DPlant's names and choices.

use aerial_arm::params::{MODEL_PARAMETER_NAMES, Params};
use aerial_arm::plane_b::PlaneBConfig;
use model_description::declare::{input, non_negative, output, param};
use model_description::{Knowns, ModelDescription, ModelInfo, Reals, variables};

const NOMINAL: PlaneBConfig = PlaneBConfig::nominal(false);
const M: Params = NOMINAL.model;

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

/// The inputs, in the order of `aerial_arm::plane_b::PlaneBMeasurement`'s fields.
pub const MEASUREMENT_NAMES: [&str; 9] = [
    "y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12", "u_t",
];

variables! {
    /// The table, in `ModelVariables` order.
    static VARIABLES;
    Y1: Real = input("y1", "m", "Measured lateral position (connect y1_meas)"),
    Y1_DOT: Real = input("y1_dot", "m/s", "Measured lateral velocity (y1_dot_meas)"),
    ROLL: Real = input("roll", "rad", "Measured ZYX roll (roll_meas)"),
    YAW: Real = input("yaw", "rad", "Measured ZYX yaw (yaw_meas)"),
    ROLL_DOT: Real = input("roll_dot", "rad/s", "Measured roll rate (roll_dot_meas)"),
    YAW_DOT: Real = input("yaw_dot", "rad/s", "Measured yaw rate (yaw_dot_meas)"),
    THETA1: Real = input("theta1", "rad", "Measured Plane-A pitch (theta1_meas)"),
    THETA12: Real = input("theta12", "rad", "Measured absolute link angle (theta12_meas)"),
    U_T: Real = input("u_t", "N", "Thrust (AerialArmController's u_t or the plant's u_t_applied)"),
    U_ROLL: Real = output("u_roll", "N.m", "Roll torque command")
        .depends_on(ROLL_INPUTS)
        .initial_depends_on(ROLL_KNOWNS),
    U_YAW: Real = output("u_yaw", "N.m", "Yaw torque command")
        .depends_on(YAW_INPUTS)
        .initial_depends_on(YAW_KNOWNS),
    G: Real = param("g", M.g, "m/s2", "Gravity (model)"),
    M1: Real = non_negative("m1", M.m1, "kg", "PVTOL body mass (model)"),
    MM: Real = non_negative("mm", M.mm, "kg", "Motor stator mass (model)"),
    M2: Real = non_negative("m2", M.m2, "kg", "Link mass (model)"),
    J1: Real = non_negative("J1", M.j1, "kg.m2", "PVTOL pitch inertia (model)"),
    J2: Real = non_negative("J2", M.j2, "kg.m2", "Link inertia about its CoM (model)"),
    JM: Real = non_negative("Jm", M.jm, "kg.m2", "Reflected rotor inertia (model)"),
    D2X: Real = param("d2x", M.d2x, "m", "Joint to link CoM, link frame, x (model)"),
    D2Z: Real = param("d2z", M.d2z, "m", "Joint to link CoM, link frame, z (model)"),
    DEX: Real = param("dex", M.dex, "m", "Link CoM to end effector, link frame, x (model)"),
    DEZ: Real = param("dez", M.dez, "m", "Link CoM to end effector, link frame, z (model)"),
    DGX: Real = param("dGx", M.dgx, "m", "CoM to thrust point, x (model; unused by this law)"),
    DGZ: Real = param("dGz", M.dgz, "m", "CoM to thrust point, z (model; unused by this law)"),
    KE: Real = non_negative("ke", M.ke, "N.m/rad", "Joint stiffness (model; unused by this law)"),
    J1X: Real = non_negative("J1x", NOMINAL.out_of_plane.j1x, "kg.m2", "Roll inertia (model; AerialArm3DPlant's choice)"),
    J1Z: Real = non_negative("J1z", NOMINAL.out_of_plane.j1z, "kg.m2", "Yaw inertia (model; AerialArm3DPlant's choice)"),
    J2A: Real = non_negative("J2a", NOMINAL.out_of_plane.j2_axial, "kg.m2", "Link inertia about its own axis (model; AerialArm3DPlant's choice)"),
    POLE_Y: Real = param("pole_y", NOMINAL.pole_y, "rad/s", "Quadruple pole of the lateral error (negative)"),
    POLE_YAW: Real = param("pole_yaw", NOMINAL.pole_yaw, "rad/s", "Double pole of the yaw error (negative)"),
    Y1_REF: Real = param("y1_ref", NOMINAL.y_ref, "m", "Desired lateral position of the composite CoM"),
    YAW_REF: Real = param("yaw_ref", NOMINAL.yaw_ref, "rad", "Desired yaw"),
}

/// The inputs, as `PlaneBMeasurement` takes them.
pub const MEASURED: Reals<9> = Reals::span(Y1, U_T).named(&VARIABLES, MEASUREMENT_NAMES);
/// The controller's model, in `Params::from_array` order.
pub const MODEL: Reals<14> = Reals::span(G, KE).named(&VARIABLES, MODEL_PARAMETER_NAMES);

pub static INFO: ModelInfo = fmi_export::project_info(
    "PlaneBHoverController",
    "Near-hover control of the 3D aerial manipulator's Plane-B translation (through roll) and \
     yaw, alongside the planar controller on Plane-A",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

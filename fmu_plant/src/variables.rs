//! AerialArmPlant's interface: every variable, once, in `ModelVariables` order. Names, units
//! and defaults are the contract of `docs/interface.md`; the entries AerialArm3DPlant
//! declares alike are [`crate::planar::entries`]'.

pub mod knowns;

use model_description::declare::{input, non_negative, output};
use model_description::{ModelDescription, ModelInfo, Reals, Variable, variables};

use crate::planar::{Planar, entries as planar};

variables! {
    static VARIABLES;
    U_T: Real = input("u_t", "N", "Thrust command"),
    U_R: Real = input("u_r", "N.m", "PVTOL torque command"),
    TAU: Real = planar::TAU,
    X1: Real = output("x1", "m", "PVTOL CoM position, forward").initial_depends_on(knowns::X1),
    Z1: Real = output("z1", "m", "PVTOL CoM position, down").initial_depends_on(knowns::Z1),
    THETA1: Real = output("theta1", "rad", "PVTOL attitude").initial_depends_on(knowns::THETA1),
    THETA12: Real = output("theta12", "rad", "Absolute link angle (0: hanging straight down)")
        .initial_depends_on(knowns::THETA12),
    THETA1M: Real = output(
        "theta1m",
        "rad",
        "Absolute motor angle (output side); equals theta12 in Case-R",
    )
    .initial_depends_on(knowns::THETA1M),
    X1_DOT: Real = output("x1_dot", "m/s", "PVTOL CoM velocity, forward")
        .initial_depends_on(knowns::X1_DOT),
    Z1_DOT: Real = output("z1_dot", "m/s", "PVTOL CoM velocity, down")
        .initial_depends_on(knowns::Z1_DOT),
    THETA1_DOT: Real = output("theta1_dot", "rad/s", "PVTOL angular rate")
        .initial_depends_on(knowns::THETA1_DOT),
    THETA12_DOT: Real = output("theta12_dot", "rad/s", "Link angular rate")
        .initial_depends_on(knowns::THETA12_DOT),
    THETA1M_DOT: Real = output(
        "theta1m_dot",
        "rad/s",
        "Motor angular rate; equals theta12_dot in Case-R",
    )
    .initial_depends_on(knowns::THETA1M_DOT),
    X1_MEAS: Real = planar::X1_MEAS.initial_depends_on(knowns::X1_MEAS),
    Z1_MEAS: Real = planar::Z1_MEAS.initial_depends_on(knowns::Z1_MEAS),
    THETA1_MEAS: Real = planar::THETA1_MEAS.initial_depends_on(knowns::THETA1_MEAS),
    THETA12_MEAS: Real = planar::THETA12_MEAS.initial_depends_on(knowns::THETA12_MEAS),
    THETA1M_MEAS: Real = planar::THETA1M_MEAS.initial_depends_on(knowns::THETA1M_MEAS),
    X1_DOT_MEAS: Real = planar::X1_DOT_MEAS.initial_depends_on(knowns::X1_DOT_MEAS),
    Z1_DOT_MEAS: Real = planar::Z1_DOT_MEAS.initial_depends_on(knowns::Z1_DOT_MEAS),
    THETA1_DOT_MEAS: Real = planar::THETA1_DOT_MEAS.initial_depends_on(knowns::THETA1_DOT_MEAS),
    THETA12_DOT_MEAS: Real =
        planar::THETA12_DOT_MEAS.initial_depends_on(knowns::THETA12_DOT_MEAS),
    THETA1M_DOT_MEAS: Real =
        planar::THETA1M_DOT_MEAS.initial_depends_on(knowns::THETA1M_DOT_MEAS),
    XE: Real = output("xe", "m", "End-effector position, forward").initial_depends_on(knowns::XE),
    ZE: Real = output("ze", "m", "End-effector position, down").initial_depends_on(knowns::ZE),
    XE_DOT: Real = output("xe_dot", "m/s", "End-effector velocity, forward")
        .initial_depends_on(knowns::XE_DOT),
    ZE_DOT: Real = output("ze_dot", "m/s", "End-effector velocity, down")
        .initial_depends_on(knowns::ZE_DOT),
    U_T_APPLIED: Real = planar::U_T_APPLIED.initial_depends_on(knowns::U_T_APPLIED),
    U_R_APPLIED: Real = output("u_r_applied", "N.m", "PVTOL torque after the actuator limits")
        .depends_on(&["u_r"])
        .initial_depends_on(knowns::U_R_APPLIED),
    TAU_APPLIED: Real = planar::TAU_APPLIED.initial_depends_on(knowns::TAU_APPLIED),
    G: Real = planar::G,
    M1: Real = planar::M1,
    MM: Real = planar::MM,
    M2: Real = planar::M2,
    J1: Real = planar::J1,
    J2: Real = planar::J2,
    JM: Real = planar::JM,
    D2X: Real = planar::D2X,
    D2Z: Real = planar::D2Z,
    DEX: Real = planar::DEX,
    DEZ: Real = planar::DEZ,
    DGX: Real = planar::DGX,
    DGZ: Real = planar::DGZ,
    KE: Real = planar::KE,
    U_T_MIN: Real = planar::U_T_MIN,
    U_T_MAX: Real = planar::U_T_MAX,
    U_R_MAX: Real = planar::U_R_MAX,
    TAU_MAX: Real = planar::TAU_MAX,
    T_G: Real = planar::T_G,
    M_O: Real = planar::M_O,
    T_I: Real = planar::T_I,
    RATE_POS: Real = planar::RATE_POS,
    RATE_ATT: Real = planar::RATE_ATT,
    NOISE_POS: Real = non_negative(
        "noise_pos",
        planar::NOISE.pos,
        "m",
        "3-sigma noise of x1 and z1 (Table II)",
    ),
    NOISE_VEL: Real = non_negative(
        "noise_vel",
        planar::NOISE.vel,
        "m/s",
        "3-sigma noise of x1_dot and z1_dot (Table II)",
    ),
    NOISE_THETA1: Real = non_negative(
        "noise_theta1",
        planar::NOISE.theta1,
        "rad",
        "3-sigma noise of theta1 (Table II)",
    ),
    NOISE_THETA1_DOT: Real = non_negative(
        "noise_theta1_dot",
        planar::NOISE.theta1_dot,
        "rad/s",
        "3-sigma noise of theta1_dot (Table II)",
    ),
    NOISE_JOINT: Real = planar::NOISE_JOINT,
    NOISE_JOINT_DOT: Real = planar::NOISE_JOINT_DOT,
    X1_0: Real = planar::X1_0,
    Z1_0: Real = planar::Z1_0,
    THETA1_0: Real = planar::THETA1_0,
    THETA12_0: Real = planar::THETA12_0,
    THETA1M_0: Real = planar::THETA1M_0,
    X1_DOT_0: Real = planar::X1_DOT_0,
    Z1_DOT_0: Real = planar::Z1_DOT_0,
    THETA1_DOT_0: Real = planar::THETA1_DOT_0,
    THETA12_DOT_0: Real = planar::THETA12_DOT_0,
    THETA1M_DOT_0: Real = planar::THETA1M_DOT_0,
    INTEGRATION_STEP: Real = planar::INTEGRATION_STEP,
    ELASTIC_JOINT: Boolean = planar::ELASTIC_JOINT,
    LIMITS_ENABLED: Boolean = planar::LIMITS_ENABLED,
    GRASP_ENABLED: Boolean = planar::GRASP_ENABLED,
    NOISE_ENABLED: Boolean = planar::NOISE_ENABLED,
    SAMPLING_ENABLED: Boolean = planar::SAMPLING_ENABLED,
    GRASPED: Boolean = planar::GRASPED.initial_depends_on(knowns::GRASPED),
    NOISE_SEED: Integer = Variable::integer_parameter("noise_seed", 0)
        .describe("Seed of the noise generator: same seed, same noise"),
    TAU_JOINT: Real = planar::TAU_JOINT,
    JOINT_STIFFNESS: Real = planar::JOINT_STIFFNESS,
    EXTERNAL_JOINT: Boolean = planar::EXTERNAL_JOINT,
}

/// The commands, then the same through the actuator limits (`Limits::apply`'s order).
pub const INPUTS: Reals<3> = Reals::span(U_T, TAU).named(&VARIABLES, ["u_t", "u_r", "tau"]);
pub const APPLIED: Reals<3> = Reals::span(U_T_APPLIED, TAU_APPLIED)
    .named(&VARIABLES, ["u_t_applied", "u_r_applied", "tau_applied"]);
/// The true state, then the measured one (`Plant::truth`, `Plant::measured`).
pub const STATE: Reals<10> = Reals::span(X1, THETA1M_DOT).named(&VARIABLES, planar::STATE_NAMES);
pub const MEASURED: Reals<10> =
    Reals::span(X1_MEAS, THETA1M_DOT_MEAS).named(&VARIABLES, planar::MEASURED_OUTPUT_NAMES);
/// The end effector's position, then its velocity.
pub const END_EFFECTOR: Reals<4> =
    Reals::span(XE, ZE_DOT).named(&VARIABLES, ["xe", "ze", "xe_dot", "ze_dot"]);

/// The planar plant's configuration in this table.
pub const PLANAR: Planar = crate::planar_handles!(VARIABLES);

pub static INFO: ModelInfo = fmi_export::project_info(
    "AerialArmPlant",
    "Planar VTOL with a rigid- or elastic-joint arm (Yuksel, Staub, Franchi 2016): \
     rigid-body physics, actuator limits, aerial grasp and sampled noisy sensors",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

//! TorqueToPositionBridge's interface: every variable, once. Wire the plant's measured
//! `theta12_meas`, `theta1_meas`, `theta12_dot_meas`, `theta1_dot_meas` to `theta12` …
//! `theta1_dot`, the controller's `tau` to `tau`, `theta_eq` and `stiffness_ref` to the
//! QbmoveVSA's inputs of those names, and `theta1m_meas`, `theta1m_dot_meas` to the
//! controller's.

mod knowns;
pub mod vr;

use aerial_arm::qbmove::bridge::{
    C_IDENTIFIED, JM_BELIEVED, KE_IDENTIFIED, OMEGA_SERVO, STIFFNESS_SETTING,
};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Variable};

static VARIABLES: [Variable; 23] = [
    input(
        "tau",
        vr::TAU,
        "N.m",
        "The controller's motor torque (Case-E)",
    ),
    input(
        "theta12",
        vr::THETA12,
        "rad",
        "Measured absolute link angle",
    ),
    input("theta1", vr::THETA1, "rad", "Measured PVTOL attitude"),
    input(
        "theta12_dot",
        vr::THETA12_DOT,
        "rad/s",
        "Measured link rate",
    ),
    input("theta1_dot", vr::THETA1_DOT, "rad/s", "Measured PVTOL rate"),
    output(
        "theta_eq",
        vr::THETA_EQ,
        "rad",
        "The Qbmove's equilibrium reference (relative), servo lag inverted",
    )
    .depends_on(&["tau", "theta12", "theta1", "theta12_dot", "theta1_dot"])
    .initial_depends_on(knowns::THETA_EQ),
    output(
        "stiffness_ref",
        vr::STIFFNESS_REF,
        "N.m/rad",
        "The Qbmove's stiffness command: stiffness_setting",
    )
    .initial_depends_on(knowns::STIFFNESS_REF),
    output(
        "theta1m_meas",
        vr::THETA1M_MEAS,
        "rad",
        "The believed rotor's angle (absolute), for the controller",
    )
    .initial_depends_on(knowns::THETA1M_MEAS),
    output(
        "theta1m_dot_meas",
        vr::THETA1M_DOT_MEAS,
        "rad/s",
        "The believed rotor's rate, for the controller",
    )
    .initial_depends_on(knowns::THETA1M_DOT_MEAS),
    output(
        "tau_model",
        vr::TAU_MODEL,
        "N.m",
        "The torque the believed model puts on the link, ke (theta1m - theta12)",
    )
    .depends_on(&["theta12"])
    .initial_depends_on(knowns::TAU_MODEL),
    output(
        "equilibrium",
        vr::EQUILIBRIUM,
        "rad",
        "The device equilibrium that realizes tau_model (before the servo inversion)",
    )
    .depends_on(&["theta1", "theta12_dot", "theta1_dot"])
    .initial_depends_on(knowns::EQUILIBRIUM),
    non_negative(
        "ke",
        vr::KE,
        KE_IDENTIFIED,
        "N.m/rad",
        "Identified joint stiffness (aerialarm identify), the controller's ke (must be positive)",
    ),
    non_negative(
        "c",
        vr::C,
        C_IDENTIFIED,
        "N.m.s/rad",
        "Identified joint damping, cancelled by the bridge",
    ),
    non_negative(
        "Jm",
        vr::JM,
        JM_BELIEVED,
        "kg.m2",
        "The believed rotor's inertia, the controller's Jm (Table I; must be positive)",
    ),
    non_negative(
        "stiffness_setting",
        vr::STIFFNESS_SETTING,
        STIFFNESS_SETTING,
        "N.m/rad",
        "The Qbmove's stiffness_ref under which ke was identified (must be positive)",
    ),
    non_negative(
        "omega_servo",
        vr::OMEGA_SERVO,
        OMEGA_SERVO,
        "rad/s",
        "Servo model natural frequency, sqrt(kp/J) of the device (must be positive)",
    ),
    Variable::real_parameter("zeta_servo", vr::ZETA_SERVO, 1.0)
        .min(0.0)
        .describe("Servo model damping ratio (dimensionless)"),
    param(
        "theta1m_0",
        vr::THETA1M_0,
        0.0,
        "rad",
        "Initial believed rotor angle (absolute)",
    ),
    param(
        "theta1m_dot_0",
        vr::THETA1M_DOT_0,
        0.0,
        "rad/s",
        "Initial believed rotor rate",
    ),
    param(
        "integration_step",
        vr::INTEGRATION_STEP,
        1e-4,
        "s",
        "Largest RK4 step of the believed rotor",
    )
    .min(1e-7)
    .max(1e-2),
    input("u_r", vr::U_R, "N.m", "The controller's PVTOL torque"),
    input(
        "tau_joint",
        vr::TAU_JOINT,
        "N.m",
        "The device's shaft torque (QbmoveVSA's tau_joint)",
    ),
    output(
        "u_r_plant",
        vr::U_R_PLANT,
        "N.m",
        "PVTOL torque for the plant: u_r - tau + tau_joint (the model's rotor reaction)",
    )
    .depends_on(&["u_r", "tau", "tau_joint"])
    .initial_depends_on(knowns::U_R_PLANT),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "TorqueToPositionBridge",
    model_identifier: "TorqueToPositionBridge",
    description: "The controller's Case-E motor torque to the Qbmove's equilibrium and \
                  stiffness commands, by feedback linearization with the identified joint \
                  model and a second-order servo model",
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

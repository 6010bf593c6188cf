//! TorqueToPositionBridge's interface: every variable, once, each with its typed handle. Wire
//! the plant's measured `theta12_meas`, `theta1_meas`, `theta12_dot_meas`, `theta1_dot_meas`
//! to `theta12` … `theta1_dot`, the controller's `tau` to `tau`, `theta_eq` and
//! `stiffness_ref` to the QbmoveVSA's inputs of those names, and `theta1m_meas`,
//! `theta1m_dot_meas` to the controller's.

mod knowns;

use aerial_arm::qbmove::bridge;
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Reals, Variable, variables};

variables! {
    /// The table, in `ModelVariables` order.
    static VARIABLES;
    // Inputs.
    TAU: Real = input("tau", "N.m", "The controller's motor torque (Case-E)"),
    THETA12: Real = input("theta12", "rad", "Measured absolute link angle"),
    THETA1: Real = input("theta1", "rad", "Measured PVTOL attitude"),
    THETA12_DOT: Real = input("theta12_dot", "rad/s", "Measured link rate"),
    THETA1_DOT: Real = input("theta1_dot", "rad/s", "Measured PVTOL rate"),
    // Outputs.
    THETA_EQ: Real = output(
        "theta_eq",
        "rad",
        "The Qbmove's equilibrium reference (relative), servo lag inverted",
    )
    .depends_on(&["tau", "theta12", "theta1", "theta12_dot", "theta1_dot"])
    .initial_depends_on(knowns::THETA_EQ),
    STIFFNESS_REF: Real = output("stiffness_ref", "N.m/rad", "The Qbmove's stiffness command: stiffness_setting")
        .initial_depends_on(knowns::STIFFNESS_REF),
    THETA1M_MEAS: Real = output("theta1m_meas", "rad", "The believed rotor's angle (absolute), for the controller")
        .initial_depends_on(knowns::THETA1M_MEAS),
    THETA1M_DOT_MEAS: Real = output("theta1m_dot_meas", "rad/s", "The believed rotor's rate, for the controller")
        .initial_depends_on(knowns::THETA1M_DOT_MEAS),
    TAU_MODEL: Real = output(
        "tau_model",
        "N.m",
        "The torque the believed model puts on the link, ke (theta1m - theta12)",
    )
    .depends_on(&["theta12"])
    .initial_depends_on(knowns::TAU_MODEL),
    EQUILIBRIUM: Real = output(
        "equilibrium",
        "rad",
        "The device equilibrium that realizes tau_model (before the servo inversion)",
    )
    .depends_on(&["theta1", "theta12_dot", "theta1_dot"])
    .initial_depends_on(knowns::EQUILIBRIUM),
    // Parameters.
    KE: Real = non_negative(
        "ke",
        bridge::KE_IDENTIFIED,
        "N.m/rad",
        "Identified joint stiffness (aerialarm identify), the controller's ke (must be positive)",
    ),
    C: Real = non_negative("c", bridge::C_IDENTIFIED, "N.m.s/rad", "Identified joint damping, cancelled by the bridge"),
    JM: Real = non_negative(
        "Jm",
        bridge::JM_BELIEVED,
        "kg.m2",
        "The believed rotor's inertia, the controller's Jm (Table I; must be positive)",
    ),
    STIFFNESS_SETTING: Real = non_negative(
        "stiffness_setting",
        bridge::STIFFNESS_SETTING,
        "N.m/rad",
        "The Qbmove's stiffness_ref under which ke was identified (must be positive)",
    ),
    OMEGA_SERVO: Real = non_negative(
        "omega_servo",
        bridge::OMEGA_SERVO,
        "rad/s",
        "Servo model natural frequency, sqrt(kp/J) of the device (must be positive)",
    ),
    ZETA_SERVO: Real = Variable::real_parameter("zeta_servo", bridge::ZETA_SERVO)
        .min(0.0)
        .describe("Servo model damping ratio (dimensionless)"),
    THETA1M_0: Real = param("theta1m_0", 0.0, "rad", "Initial believed rotor angle (absolute)"),
    THETA1M_DOT_0: Real = param("theta1m_dot_0", 0.0, "rad/s", "Initial believed rotor rate"),
    INTEGRATION_STEP: Real = param("integration_step", bridge::DEFAULT_BRIDGE_STEP, "s", "Largest RK4 step of the believed rotor")
        .min(1e-7)
        .max(1e-2),
    // The reaction pass-through.
    U_R: Real = input("u_r", "N.m", "The controller's PVTOL torque"),
    TAU_JOINT: Real = input("tau_joint", "N.m", "The device's shaft torque (QbmoveVSA's tau_joint)"),
    U_R_PLANT: Real = output(
        "u_r_plant",
        "N.m",
        "PVTOL torque for the plant: u_r - tau + tau_joint (the model's rotor reaction)",
    )
    .depends_on(&["u_r", "tau", "tau_joint"])
    .initial_depends_on(knowns::U_R_PLANT),
}

/// The measured link and attitude, as `Shaft` holds them.
pub const SHAFT: Reals<4> = Reals::span(THETA12, THETA1_DOT).named(
    &VARIABLES,
    ["theta12", "theta1", "theta12_dot", "theta1_dot"],
);

pub static INFO: ModelInfo = fmi_export::project_info(
    "TorqueToPositionBridge",
    "The controller's Case-E motor torque to the Qbmove's equilibrium and stiffness commands, \
     by feedback linearization with the identified joint model and a second-order servo model",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

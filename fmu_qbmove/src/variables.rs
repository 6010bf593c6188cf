//! QbmoveVSA's interface: every variable, once. Value references are dense per type and
//! named in [`vr`]. The shaft is the link's joint, so the device reads the plant's θ12 and θ1
//! (names as the plant's outputs, to wire one to one) and works on q = θ12 − θ1.

mod knowns;
pub mod vr;

use aerial_arm::qbmove::command::MOTOR_REF_MAX;
use aerial_arm::qbmove::params::{
    BM_QB, DEFAULT_QB_STEP, JM_QB, KD_QB, KP_QB, PRESET_MAX_QB, RATE_MEAS, TAU_MAX_QB,
};
use aerial_arm::qbmove::spring::{MAX_DEF_QB, SPRING_A_QB, SPRING_K_QB};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Variable};

/// The inputs the shaft's torque and stiffness depend on directly.
const SHAFT: &[&str] = &["theta12", "theta1"];

static VARIABLES: [Variable; 40] = [
    input(
        "motor_ref_1",
        vr::MOTOR_REF_1,
        "rad",
        "Motor 1 position reference (command_mode = 0)",
    )
    .min(-MOTOR_REF_MAX)
    .max(MOTOR_REF_MAX),
    input(
        "motor_ref_2",
        vr::MOTOR_REF_2,
        "rad",
        "Motor 2 position reference (command_mode = 0)",
    )
    .min(-MOTOR_REF_MAX)
    .max(MOTOR_REF_MAX),
    input(
        "theta_eq",
        vr::THETA_EQ,
        "rad",
        "Output-shaft equilibrium, relative to the housing (command_mode = 1, 2)",
    )
    .min(-MOTOR_REF_MAX)
    .max(MOTOR_REF_MAX),
    input(
        "preset",
        vr::PRESET,
        "rad",
        "Stiffness preset: motors at theta_eq +/- preset (command_mode = 1; at most preset_max)",
    )
    .min(0.0)
    .max(MAX_DEF_QB),
    Variable::real_input("stiffness_ref", vr::STIFFNESS_REF, 8.0)
        .unit("N.m/rad")
        .describe(
            "Stiffness at the equilibrium (command_mode = 2), within the range of presets 0 to \
             preset_max",
        )
        .min(0.0),
    input(
        "theta12",
        vr::THETA12,
        "rad",
        "Absolute link angle, from the plant (the shaft is theta12 - theta1)",
    ),
    input(
        "theta1",
        vr::THETA1,
        "rad",
        "PVTOL attitude, from the plant",
    ),
    input(
        "theta12_dot",
        vr::THETA12_DOT,
        "rad/s",
        "Link angular rate, from the plant",
    ),
    input(
        "theta1_dot",
        vr::THETA1_DOT,
        "rad/s",
        "PVTOL angular rate, from the plant",
    ),
    output(
        "tau_joint",
        vr::TAU_JOINT,
        "N.m",
        "Torque of the springs on the output shaft (on the link; the plant reacts it on the PVTOL)",
    )
    .depends_on(SHAFT)
    .initial_depends_on(knowns::TAU_JOINT),
    output(
        "joint_stiffness",
        vr::JOINT_STIFFNESS,
        "N.m/rad",
        "Stiffness -d tau_joint / d q at the shaft's angle",
    )
    .depends_on(SHAFT)
    .initial_depends_on(knowns::JOINT_STIFFNESS),
    output(
        "motor_1_meas",
        vr::MOTOR_1_MEAS,
        "rad",
        "Motor 1 encoder, sampled at rate_meas",
    )
    .initial_depends_on(knowns::MOTOR_1_MEAS),
    output(
        "motor_2_meas",
        vr::MOTOR_2_MEAS,
        "rad",
        "Motor 2 encoder, sampled at rate_meas",
    )
    .initial_depends_on(knowns::MOTOR_2_MEAS),
    output(
        "shaft_meas",
        vr::SHAFT_MEAS,
        "rad",
        "Output-shaft encoder (theta12 - theta1), sampled at rate_meas",
    )
    .initial_depends_on(knowns::SHAFT_MEAS),
    output("motor_1", vr::MOTOR_1, "rad", "Motor 1 angle (true)")
        .initial_depends_on(knowns::MOTOR_1),
    output("motor_2", vr::MOTOR_2, "rad", "Motor 2 angle (true)")
        .initial_depends_on(knowns::MOTOR_2),
    output(
        "motor_1_dot",
        vr::MOTOR_1_DOT,
        "rad/s",
        "Motor 1 rate (true)",
    )
    .initial_depends_on(knowns::AT_REST),
    output(
        "motor_2_dot",
        vr::MOTOR_2_DOT,
        "rad/s",
        "Motor 2 rate (true)",
    )
    .initial_depends_on(knowns::AT_REST),
    output(
        "motor_torque_1",
        vr::MOTOR_TORQUE_1,
        "N.m",
        "Motor 1 torque from its PD loop, after the limit",
    )
    .initial_depends_on(knowns::AT_REST),
    output(
        "motor_torque_2",
        vr::MOTOR_TORQUE_2,
        "N.m",
        "Motor 2 torque from its PD loop, after the limit",
    )
    .initial_depends_on(knowns::AT_REST),
    output(
        "deflection",
        vr::DEFLECTION,
        "rad",
        "Shaft angle minus the motors' mean: the deflection from the equilibrium",
    )
    .depends_on(SHAFT)
    .initial_depends_on(knowns::DEFLECTION),
    non_negative(
        "spring_k1",
        vr::SPRING_K1,
        SPRING_K_QB,
        "N.m",
        "Spring 1 torque scale k in -k sinh(a (q - theta_m)) (qbmove plugin; must be positive)",
    ),
    non_negative(
        "spring_k2",
        vr::SPRING_K2,
        SPRING_K_QB,
        "N.m",
        "Spring 2 torque scale (qbmove plugin; must be positive)",
    ),
    Variable::real_parameter("spring_a1", vr::SPRING_A1, SPRING_A_QB)
        .min(0.0)
        .describe(
            "Spring 1 hardening rate a [1/rad] (qbmove plugin; must be positive; unitless in the \
             declaration, which has no 1/rad unit)",
        ),
    Variable::real_parameter("spring_a2", vr::SPRING_A2, SPRING_A_QB)
        .min(0.0)
        .describe("Spring 2 hardening rate [1/rad] (qbmove plugin; must be positive)"),
    non_negative(
        "max_def",
        vr::MAX_DEF,
        MAX_DEF_QB,
        "rad",
        "Deflection of each spring at its stop (qbmove plugin; must be positive)",
    ),
    non_negative(
        "motor_J",
        vr::MOTOR_J,
        JM_QB,
        "kg.m2",
        "Motor inertia, output side (qbmove plugin; must be positive)",
    ),
    non_negative(
        "motor_D",
        vr::MOTOR_D,
        BM_QB,
        "N.m.s/rad",
        "Motor viscous friction (qbmove plugin)",
    ),
    non_negative(
        "kp_motor",
        vr::KP_MOTOR,
        KP_QB,
        "N.m/rad",
        "Motors' position-loop P gain (qbmove plugin; must be positive)",
    ),
    non_negative(
        "kd_motor",
        vr::KD_MOTOR,
        KD_QB,
        "N.m.s/rad",
        "Motors' position-loop D gain (ours: critically damped, 2 sqrt(kp J))",
    ),
    non_negative(
        "tau_max_motor",
        vr::TAU_MAX_MOTOR,
        TAU_MAX_QB,
        "N.m",
        "Motor torque limit, symmetric (qbmove plugin; must be positive)",
    ),
    non_negative(
        "preset_max",
        vr::PRESET_MAX,
        PRESET_MAX_QB,
        "rad",
        "Largest stiffness preset accepted (ours; must be in (0, max_def))",
    ),
    non_negative(
        "rate_meas",
        vr::RATE_MEAS,
        RATE_MEAS,
        "Hz",
        "Encoder sample rate (report: 500 Hz; must be positive)",
    )
    .max(1e5),
    param(
        "integration_step",
        vr::INTEGRATION_STEP,
        DEFAULT_QB_STEP,
        "s",
        "Largest internal RK4 step of the motors",
    )
    .min(1e-7)
    .max(1e-3),
    Variable::integer_parameter("command_mode", vr::COMMAND_MODE, 2).describe(
        "0: motor_ref_1/2; 1: theta_eq + preset (motors at theta_eq +/- preset, as the \
         firmware maps them); 2: theta_eq + stiffness_ref",
    ),
    output(
        "motor_1_dot_meas",
        vr::MOTOR_1_DOT_MEAS,
        "rad/s",
        "Motor 1 rate encoder, sampled at rate_meas",
    )
    .initial_depends_on(knowns::MOTOR_DOT_MEAS),
    output(
        "motor_2_dot_meas",
        vr::MOTOR_2_DOT_MEAS,
        "rad/s",
        "Motor 2 rate encoder, sampled at rate_meas",
    )
    .initial_depends_on(knowns::MOTOR_DOT_MEAS),
    output(
        "shaft_dot_meas",
        vr::SHAFT_DOT_MEAS,
        "rad/s",
        "Output-shaft rate (theta12_dot - theta1_dot), sampled at rate_meas",
    )
    .initial_depends_on(knowns::SHAFT_DOT_MEAS),
    Variable::boolean_parameter("noise_enabled", vr::NOISE_ENABLED, false).describe(
        "Add Gaussian noise to the *_meas outputs (Table II's encoder levels: 3-sigma \
         0.001 rad on the angles, 0.002 rad/s on the rates)",
    ),
    Variable::integer_parameter("noise_seed", vr::NOISE_SEED, 0)
        .describe("Seed of the encoders' noise: same seed, same noise"),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "QbmoveVSA",
    model_identifier: "QbmoveVSA",
    description: "Qbmove variable-stiffness actuator: two PD servo motors with torque limits and \
                  inertia, antagonistic sinh springs on the output shaft, 500 Hz encoders",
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

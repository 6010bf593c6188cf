//! QbmoveVSA's interface: every variable, once, each with its typed handle. The shaft is the
//! link's joint, so the device reads the plant's θ12 and θ1 (names as the plant's outputs, to
//! wire one to one) and works on q = θ12 − θ1.

mod knowns;

use aerial_arm::qbmove::QbmoveParams;
use aerial_arm::qbmove::command::{MOTOR_REF_MAX, STIFFNESS_REF_DEFAULT};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Reals, Variable, variables};

/// The published parameters (the plugin's, and ours where marked): the defaults.
const QB: QbmoveParams = QbmoveParams::qbmove();

/// The inputs the shaft's torque and stiffness depend on directly.
const SHAFT: &[&str] = &["theta12", "theta1"];

variables! {
    /// The table, in `ModelVariables` order.
    static VARIABLES;
    // Commands.
    MOTOR_REF_1: Real = input("motor_ref_1", "rad", "Motor 1 position reference (command_mode = 0)")
        .min(-MOTOR_REF_MAX)
        .max(MOTOR_REF_MAX),
    MOTOR_REF_2: Real = input("motor_ref_2", "rad", "Motor 2 position reference (command_mode = 0)")
        .min(-MOTOR_REF_MAX)
        .max(MOTOR_REF_MAX),
    THETA_EQ: Real = input(
        "theta_eq",
        "rad",
        "Output-shaft equilibrium, relative to the housing (command_mode = 1, 2)",
    )
    .min(-MOTOR_REF_MAX)
    .max(MOTOR_REF_MAX),
    PRESET: Real = input(
        "preset",
        "rad",
        "Stiffness preset: motors at theta_eq +/- preset (command_mode = 1; at most preset_max)",
    )
    .min(0.0)
    .max(QB.springs.max_def),
    STIFFNESS_REF: Real = Variable::real_input("stiffness_ref", STIFFNESS_REF_DEFAULT)
        .unit("N.m/rad")
        .describe(
            "Stiffness at the equilibrium (command_mode = 2), within the range of presets 0 to \
             preset_max",
        )
        .min(0.0),
    // The plant's link and attitude (the shaft is θ12 − θ1).
    THETA12: Real = input("theta12", "rad", "Absolute link angle, from the plant (the shaft is theta12 - theta1)"),
    THETA1: Real = input("theta1", "rad", "PVTOL attitude, from the plant"),
    THETA12_DOT: Real = input("theta12_dot", "rad/s", "Link angular rate, from the plant"),
    THETA1_DOT: Real = input("theta1_dot", "rad/s", "PVTOL angular rate, from the plant"),
    // Outputs.
    TAU_JOINT: Real = output(
        "tau_joint",
        "N.m",
        "Torque of the springs on the output shaft (on the link; the plant reacts it on the PVTOL)",
    )
    .depends_on(SHAFT)
    .initial_depends_on(knowns::TAU_JOINT),
    JOINT_STIFFNESS: Real = output("joint_stiffness", "N.m/rad", "Stiffness -d tau_joint / d q at the shaft's angle")
        .depends_on(SHAFT)
        .initial_depends_on(knowns::JOINT_STIFFNESS),
    MOTOR_1_MEAS: Real = output("motor_1_meas", "rad", "Motor 1 encoder, sampled at rate_meas")
        .initial_depends_on(knowns::MOTOR_1_MEAS),
    MOTOR_2_MEAS: Real = output("motor_2_meas", "rad", "Motor 2 encoder, sampled at rate_meas")
        .initial_depends_on(knowns::MOTOR_2_MEAS),
    SHAFT_MEAS: Real = output("shaft_meas", "rad", "Output-shaft encoder (theta12 - theta1), sampled at rate_meas")
        .initial_depends_on(knowns::SHAFT_MEAS),
    MOTOR_1: Real = output("motor_1", "rad", "Motor 1 angle (true)").initial_depends_on(knowns::MOTOR_1),
    MOTOR_2: Real = output("motor_2", "rad", "Motor 2 angle (true)").initial_depends_on(knowns::MOTOR_2),
    MOTOR_1_DOT: Real = output("motor_1_dot", "rad/s", "Motor 1 rate (true)").initial_depends_on(knowns::AT_REST),
    MOTOR_2_DOT: Real = output("motor_2_dot", "rad/s", "Motor 2 rate (true)").initial_depends_on(knowns::AT_REST),
    MOTOR_TORQUE_1: Real = output("motor_torque_1", "N.m", "Motor 1 torque from its PD loop, after the limit")
        .initial_depends_on(knowns::AT_REST),
    MOTOR_TORQUE_2: Real = output("motor_torque_2", "N.m", "Motor 2 torque from its PD loop, after the limit")
        .initial_depends_on(knowns::AT_REST),
    DEFLECTION: Real = output(
        "deflection",
        "rad",
        "Shaft angle minus the motors' mean: the deflection from the equilibrium",
    )
    .depends_on(SHAFT)
    .initial_depends_on(knowns::DEFLECTION),
    // Parameters.
    SPRING_K1: Real = non_negative(
        "spring_k1",
        QB.springs.k[0],
        "N.m",
        "Spring 1 torque scale k in -k sinh(a (q - theta_m)) (qbmove plugin; must be positive)",
    ),
    SPRING_K2: Real = non_negative("spring_k2", QB.springs.k[1], "N.m", "Spring 2 torque scale (qbmove plugin; must be positive)"),
    SPRING_A1: Real = Variable::real_parameter("spring_a1", QB.springs.a[0])
        .min(0.0)
        .describe(
            "Spring 1 hardening rate a [1/rad] (qbmove plugin; must be positive; unitless in the \
             declaration, which has no 1/rad unit)",
        ),
    SPRING_A2: Real = Variable::real_parameter("spring_a2", QB.springs.a[1])
        .min(0.0)
        .describe("Spring 2 hardening rate [1/rad] (qbmove plugin; must be positive)"),
    MAX_DEF: Real = non_negative(
        "max_def",
        QB.springs.max_def,
        "rad",
        "Deflection of each spring at its stop (qbmove plugin; must be positive)",
    ),
    MOTOR_J: Real = non_negative("motor_J", QB.jm, "kg.m2", "Motor inertia, output side (qbmove plugin; must be positive)"),
    MOTOR_D: Real = non_negative("motor_D", QB.bm, "N.m.s/rad", "Motor viscous friction (qbmove plugin)"),
    KP_MOTOR: Real = non_negative("kp_motor", QB.kp, "N.m/rad", "Motors' position-loop P gain (qbmove plugin; must be positive)"),
    KD_MOTOR: Real = non_negative(
        "kd_motor",
        QB.kd,
        "N.m.s/rad",
        "Motors' position-loop D gain (ours: critically damped, 2 sqrt(kp J))",
    ),
    TAU_MAX_MOTOR: Real = non_negative(
        "tau_max_motor",
        QB.tau_max,
        "N.m",
        "Motor torque limit, symmetric (qbmove plugin; must be positive)",
    ),
    PRESET_MAX: Real = non_negative(
        "preset_max",
        QB.preset_max,
        "rad",
        "Largest stiffness preset accepted (ours; must be in (0, max_def))",
    ),
    RATE_MEAS: Real = non_negative("rate_meas", QB.rate_meas, "Hz", "Encoder sample rate (report: 500 Hz; must be positive)")
        .max(1e5),
    INTEGRATION_STEP: Real = param("integration_step", QB.max_step, "s", "Largest internal RK4 step of the motors")
        .min(1e-7)
        .max(1e-3),
    COMMAND_MODE: Integer = Variable::integer_parameter("command_mode", 2).describe(
        "0: motor_ref_1/2; 1: theta_eq + preset (motors at theta_eq +/- preset, as the \
         firmware maps them); 2: theta_eq + stiffness_ref",
    ),
    // The encoders' rates.
    MOTOR_1_DOT_MEAS: Real = output("motor_1_dot_meas", "rad/s", "Motor 1 rate encoder, sampled at rate_meas")
        .initial_depends_on(knowns::MOTOR_DOT_MEAS),
    MOTOR_2_DOT_MEAS: Real = output("motor_2_dot_meas", "rad/s", "Motor 2 rate encoder, sampled at rate_meas")
        .initial_depends_on(knowns::MOTOR_DOT_MEAS),
    SHAFT_DOT_MEAS: Real = output(
        "shaft_dot_meas",
        "rad/s",
        "Output-shaft rate (theta12_dot - theta1_dot), sampled at rate_meas",
    )
    .initial_depends_on(knowns::SHAFT_DOT_MEAS),
    NOISE_ENABLED: Boolean = Variable::boolean_parameter("noise_enabled", false).describe(
        "Add Gaussian noise to the *_meas outputs (Table II's encoder levels: 3-sigma \
         0.001 rad on the angles, 0.002 rad/s on the rates)",
    ),
    NOISE_SEED: Integer = Variable::integer_parameter("noise_seed", 0)
        .describe("Seed of the encoders' noise: same seed, same noise"),
}

/// The motor references, as `Command::Motors` takes them.
pub const MOTOR_REFS: Reals<2> =
    Reals::span(MOTOR_REF_1, MOTOR_REF_2).named(&VARIABLES, ["motor_ref_1", "motor_ref_2"]);
/// The plant's angles and rates, the shaft's relative ones computed from them.
pub const PLANT_ANGLES: Reals<4> = Reals::span(THETA12, THETA1_DOT).named(
    &VARIABLES,
    ["theta12", "theta1", "theta12_dot", "theta1_dot"],
);
/// The angle encoders, in `Qbmove::measured` order (its rates are [`RATE_ENCODERS`]).
pub const ANGLE_ENCODERS: Reals<3> = Reals::span(MOTOR_1_MEAS, SHAFT_MEAS)
    .named(&VARIABLES, ["motor_1_meas", "motor_2_meas", "shaft_meas"]);
/// The rate encoders, declared after the parameters, in `Qbmove::measured` order.
pub const RATE_ENCODERS: Reals<3> = Reals::span(MOTOR_1_DOT_MEAS, SHAFT_DOT_MEAS).named(
    &VARIABLES,
    ["motor_1_dot_meas", "motor_2_dot_meas", "shaft_dot_meas"],
);
/// The true motor angles, rates and PD torques, as `Qbmove` returns them.
pub const MOTOR_ANGLES: Reals<2> =
    Reals::span(MOTOR_1, MOTOR_2).named(&VARIABLES, ["motor_1", "motor_2"]);
pub const MOTOR_RATES: Reals<2> =
    Reals::span(MOTOR_1_DOT, MOTOR_2_DOT).named(&VARIABLES, ["motor_1_dot", "motor_2_dot"]);
pub const MOTOR_TORQUES: Reals<2> = Reals::span(MOTOR_TORQUE_1, MOTOR_TORQUE_2)
    .named(&VARIABLES, ["motor_torque_1", "motor_torque_2"]);
/// The springs' parameters, as `Springs` holds them.
pub const SPRING_K: Reals<2> =
    Reals::span(SPRING_K1, SPRING_K2).named(&VARIABLES, ["spring_k1", "spring_k2"]);
pub const SPRING_A: Reals<2> =
    Reals::span(SPRING_A1, SPRING_A2).named(&VARIABLES, ["spring_a1", "spring_a2"]);

pub static INFO: ModelInfo = fmi_export::project_info(
    "QbmoveVSA",
    "Qbmove variable-stiffness actuator: two PD servo motors with torque limits and inertia, \
     antagonistic sinh springs on the output shaft, 500 Hz encoders",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

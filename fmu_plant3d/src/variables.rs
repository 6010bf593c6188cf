//! AerialArm3DPlant's interface: every variable, once, in `ModelVariables` order. The names
//! it shares with AerialArmPlant (inputs, the Plane-A outputs `x1` … `theta1m_dot` and their
//! `*_meas`, the end effector, the applied inputs, every parameter) are that FMU's, with the
//! same types, units and defaults (most are the very entries of `fmu_plant::planar::entries`;
//! a test compares the two tables), so AerialArmController connects to either unchanged.
//! Out-of-plane parameters are choices, marked in their descriptions
//! (`aerial_arm::plant3d::config` says why each).

mod knowns;

use aerial_arm::plant3d::{OutOfPlane, OutOfPlaneLimits};
use fmu_plant::planar::{Planar, entries as planar};
use model_description::declare::{input, non_negative, output, param};
use model_description::{Knowns, ModelDescription, ModelInfo, Reals, Variable, variables};

const OUT: OutOfPlane = OutOfPlane::nominal();
const OUT_LIMITS: OutOfPlaneLimits = OutOfPlaneLimits::nominal();

/// A quaternion component has no unit.
const fn quaternion(name: &'static str, what: &'static str, knowns: Knowns) -> Variable {
    Variable::real_output(name)
        .describe(what)
        .initial_depends_on(knowns)
}

variables! {
    static VARIABLES;
    U_T: Real = input("u_t", "N", "Thrust command (along body -z)"),
    U_R: Real = input("u_r", "N.m", "Torque command about body y (Plane-A pitch)"),
    TAU: Real = planar::TAU,
    U_ROLL: Real = input("u_roll", "N.m", "Torque command about body x (roll, Plane-B)"),
    U_YAW: Real = input("u_yaw", "N.m", "Torque command about body z (yaw)"),
    X1: Real = output("x1", "m", "PC1 position, world x (forward)").initial_depends_on(knowns::X1),
    Z1: Real = output("z1", "m", "PC1 position, world z (down)").initial_depends_on(knowns::Z1),
    THETA1: Real = output("theta1", "rad", "Plane-A attitude: ZYX pitch")
        .initial_depends_on(knowns::THETA1),
    THETA12: Real = output(
        "theta12",
        "rad",
        "Absolute link angle in Plane-A: pitch + joint angle (0: hanging down)",
    )
    .initial_depends_on(knowns::THETA12),
    THETA1M: Real = output(
        "theta1m",
        "rad",
        "Absolute motor angle in Plane-A: pitch + rotor angle; equals theta12 in Case-R",
    )
    .initial_depends_on(knowns::THETA1M),
    X1_DOT: Real = output("x1_dot", "m/s", "PC1 velocity, world x")
        .initial_depends_on(knowns::X1_DOT),
    Z1_DOT: Real = output("z1_dot", "m/s", "PC1 velocity, world z")
        .initial_depends_on(knowns::Z1_DOT),
    THETA1_DOT: Real = output("theta1_dot", "rad/s", "ZYX pitch rate")
        .initial_depends_on(knowns::THETA1_DOT),
    THETA12_DOT: Real = output("theta12_dot", "rad/s", "Rate of theta12")
        .initial_depends_on(knowns::THETA12_DOT),
    THETA1M_DOT: Real = output(
        "theta1m_dot",
        "rad/s",
        "Rate of theta1m; equals theta12_dot in Case-R",
    )
    .initial_depends_on(knowns::THETA1M_DOT),
    X1_MEAS: Real = planar::X1_MEAS.initial_depends_on(knowns::X1_MEAS),
    Z1_MEAS: Real = planar::Z1_MEAS.initial_depends_on(knowns::Z1_MEAS),
    THETA1_MEAS: Real = planar::THETA1_MEAS.initial_depends_on(knowns::THETA1_MEAS),
    THETA12_MEAS: Real = planar::THETA12_MEAS.initial_depends_on(knowns::THETA12_MEAS),
    THETA1M_MEAS: Real = planar::THETA1M_MEAS
        .describe("Measured theta1m (encoder: sampled at rate_att, noisy)")
        .initial_depends_on(knowns::THETA1M_MEAS),
    X1_DOT_MEAS: Real = planar::X1_DOT_MEAS.initial_depends_on(knowns::X1_DOT_MEAS),
    Z1_DOT_MEAS: Real = planar::Z1_DOT_MEAS.initial_depends_on(knowns::Z1_DOT_MEAS),
    THETA1_DOT_MEAS: Real = planar::THETA1_DOT_MEAS.initial_depends_on(knowns::THETA1_DOT_MEAS),
    THETA12_DOT_MEAS: Real =
        planar::THETA12_DOT_MEAS.initial_depends_on(knowns::THETA12_DOT_MEAS),
    THETA1M_DOT_MEAS: Real = planar::THETA1M_DOT_MEAS
        .describe("Measured theta1m_dot (sampled at rate_att, noisy)")
        .initial_depends_on(knowns::THETA1M_DOT_MEAS),
    Y1: Real = output("y1", "m", "PC1 position, world y (right)").initial_depends_on(knowns::Y1),
    Y1_DOT: Real = output("y1_dot", "m/s", "PC1 velocity, world y")
        .initial_depends_on(knowns::Y1_DOT),
    ROLL: Real = output("roll", "rad", "ZYX roll").initial_depends_on(knowns::ROLL),
    YAW: Real = output("yaw", "rad", "ZYX yaw").initial_depends_on(knowns::YAW),
    ROLL_DOT: Real = output("roll_dot", "rad/s", "ZYX roll rate")
        .initial_depends_on(knowns::ROLL_DOT),
    YAW_DOT: Real = output("yaw_dot", "rad/s", "ZYX yaw rate").initial_depends_on(knowns::YAW_DOT),
    Y1_MEAS: Real = output("y1_meas", "m", "Measured y1 (sampled at rate_pos, noise_pos)")
        .initial_depends_on(knowns::Y1_MEAS),
    Y1_DOT_MEAS: Real = output(
        "y1_dot_meas",
        "m/s",
        "Measured y1_dot (sampled at rate_pos, noise_vel)",
    )
    .initial_depends_on(knowns::Y1_DOT_MEAS),
    ROLL_MEAS: Real = output(
        "roll_meas",
        "rad",
        "Measured roll (sampled at rate_att, noise_theta1)",
    )
    .initial_depends_on(knowns::ROLL_MEAS),
    YAW_MEAS: Real = output("yaw_meas", "rad", "Measured yaw (sampled at rate_att, noise_theta1)")
        .initial_depends_on(knowns::YAW_MEAS),
    ROLL_DOT_MEAS: Real = output(
        "roll_dot_meas",
        "rad/s",
        "Measured roll_dot (sampled at rate_att, noise_theta1_dot)",
    )
    .initial_depends_on(knowns::ROLL_DOT_MEAS),
    YAW_DOT_MEAS: Real = output(
        "yaw_dot_meas",
        "rad/s",
        "Measured yaw_dot (sampled at rate_att, noise_theta1_dot)",
    )
    .initial_depends_on(knowns::YAW_DOT_MEAS),
    Q_W: Real = quaternion("q_w", "Attitude quaternion (body to world, Hamilton), w", knowns::Q_W),
    Q_X: Real = quaternion("q_x", "Attitude quaternion (body to world, Hamilton), x", knowns::Q_X),
    Q_Y: Real = quaternion("q_y", "Attitude quaternion (body to world, Hamilton), y", knowns::Q_Y),
    Q_Z: Real = quaternion("q_z", "Attitude quaternion (body to world, Hamilton), z", knowns::Q_Z),
    OMEGA_X: Real = output("omega_x", "rad/s", "Body angular velocity about body x")
        .initial_depends_on(knowns::OMEGA_X),
    OMEGA_Y: Real = output("omega_y", "rad/s", "Body angular velocity about body y")
        .initial_depends_on(knowns::OMEGA_Y),
    OMEGA_Z: Real = output("omega_z", "rad/s", "Body angular velocity about body z")
        .initial_depends_on(knowns::OMEGA_Z),
    ALPHA: Real = output("alpha", "rad", "Joint angle: link relative to the body, about body y")
        .initial_depends_on(knowns::ALPHA),
    ALPHA_DOT: Real = output("alpha_dot", "rad/s", "Joint rate")
        .initial_depends_on(knowns::ALPHA_DOT),
    BETA: Real = output(
        "beta",
        "rad",
        "Rotor angle (output side) relative to the body; equals alpha in Case-R",
    )
    .initial_depends_on(knowns::BETA),
    BETA_DOT: Real = output("beta_dot", "rad/s", "Rotor rate relative to the body")
        .initial_depends_on(knowns::BETA_DOT),
    XE: Real = output("xe", "m", "End-effector position, world x").initial_depends_on(knowns::XE),
    YE: Real = output("ye", "m", "End-effector position, world y").initial_depends_on(knowns::YE),
    ZE: Real = output("ze", "m", "End-effector position, world z").initial_depends_on(knowns::ZE),
    XE_DOT: Real = output("xe_dot", "m/s", "End-effector velocity, world x")
        .initial_depends_on(knowns::XE_DOT),
    YE_DOT: Real = output("ye_dot", "m/s", "End-effector velocity, world y")
        .initial_depends_on(knowns::YE_DOT),
    ZE_DOT: Real = output("ze_dot", "m/s", "End-effector velocity, world z")
        .initial_depends_on(knowns::ZE_DOT),
    U_T_APPLIED: Real = planar::U_T_APPLIED.initial_depends_on(knowns::U_T_APPLIED),
    U_R_APPLIED: Real = output("u_r_applied", "N.m", "Pitch torque after the actuator limits")
        .depends_on(&["u_r"])
        .initial_depends_on(knowns::U_R_APPLIED),
    TAU_APPLIED: Real = planar::TAU_APPLIED.initial_depends_on(knowns::TAU_APPLIED),
    U_ROLL_APPLIED: Real = output("u_roll_applied", "N.m", "Roll torque after the actuator limits")
        .depends_on(&["u_roll"])
        .initial_depends_on(knowns::U_ROLL_APPLIED),
    U_YAW_APPLIED: Real = output("u_yaw_applied", "N.m", "Yaw torque after the actuator limits")
        .depends_on(&["u_yaw"])
        .initial_depends_on(knowns::U_YAW_APPLIED),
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
    J1X: Real = non_negative(
        "J1x",
        OUT.j1x,
        "kg.m2",
        "Roll inertia about body x (must be positive); choice: J1, a quadrotor's symmetry",
    ),
    J1Z: Real = non_negative(
        "J1z",
        OUT.j1z,
        "kg.m2",
        "Yaw inertia about body z (must be positive); choice: 2 J1, a flat frame",
    ),
    J2A: Real = non_negative(
        "J2a",
        OUT.j2_axial,
        "kg.m2",
        "Link inertia about its own axis (joint to end effector); choice: 0, a thin rod \
         (J2 about both transverse axes)",
    ),
    U_T_MIN: Real = planar::U_T_MIN,
    U_T_MAX: Real = planar::U_T_MAX,
    U_R_MAX: Real = planar::U_R_MAX,
    TAU_MAX: Real = planar::TAU_MAX,
    U_ROLL_MAX: Real = non_negative(
        "u_roll_max",
        OUT_LIMITS.u_roll_max,
        "N.m",
        "Roll torque limit, symmetric; choice: u_r_max's 3 (no rotor mixer modelled)",
    ),
    U_YAW_MAX: Real = non_negative(
        "u_yaw_max",
        OUT_LIMITS.u_yaw_max,
        "N.m",
        "Yaw torque limit, symmetric; choice: 1 (rotor drag torque)",
    ),
    T_G: Real = planar::T_G,
    M_O: Real = planar::M_O,
    T_I: Real = planar::T_I,
    RATE_POS: Real = planar::RATE_POS,
    RATE_ATT: Real = planar::RATE_ATT,
    NOISE_POS: Real = non_negative(
        "noise_pos",
        planar::NOISE.pos,
        "m",
        "3-sigma noise of x1, z1 and y1 (Table II)",
    ),
    NOISE_VEL: Real = non_negative(
        "noise_vel",
        planar::NOISE.vel,
        "m/s",
        "3-sigma noise of x1_dot, z1_dot and y1_dot (Table II)",
    ),
    NOISE_THETA1: Real = non_negative(
        "noise_theta1",
        planar::NOISE.theta1,
        "rad",
        "3-sigma noise of theta1, roll and yaw (Table II)",
    ),
    NOISE_THETA1_DOT: Real = non_negative(
        "noise_theta1_dot",
        planar::NOISE.theta1_dot,
        "rad/s",
        "3-sigma noise of theta1_dot, roll_dot and yaw_dot (Table II)",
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
    Y1_0: Real = param("y1_0", 0.0, "m", "Initial y1"),
    ROLL_0: Real = param("roll_0", 0.0, "rad", "Initial roll"),
    YAW_0: Real = param("yaw_0", 0.0, "rad", "Initial yaw"),
    Y1_DOT_0: Real = param("y1_dot_0", 0.0, "m/s", "Initial y1_dot"),
    ROLL_DOT_0: Real = param("roll_dot_0", 0.0, "rad/s", "Initial roll_dot"),
    YAW_DOT_0: Real = param("yaw_dot_0", 0.0, "rad/s", "Initial yaw_dot"),
    INTEGRATION_STEP: Real = planar::INTEGRATION_STEP,
    ELASTIC_JOINT: Boolean = planar::ELASTIC_JOINT,
    LIMITS_ENABLED: Boolean = planar::LIMITS_ENABLED,
    GRASP_ENABLED: Boolean = planar::GRASP_ENABLED,
    NOISE_ENABLED: Boolean = planar::NOISE_ENABLED,
    SAMPLING_ENABLED: Boolean = planar::SAMPLING_ENABLED,
    GRASPED: Boolean = planar::GRASPED.initial_depends_on(knowns::GRASPED),
    NOISE_SEED: Integer = Variable::integer_parameter("noise_seed", 0).describe(
        "Seed of the noise generators: same seed, same noise (Plane-A: the planar plant's)",
    ),
    TAU_JOINT: Real = planar::TAU_JOINT,
    JOINT_STIFFNESS: Real = planar::JOINT_STIFFNESS,
    EXTERNAL_JOINT: Boolean = planar::EXTERNAL_JOINT,
}

/// [u_t, u_r, τ, u_roll, u_yaw] (`apply_limits`' order), then the same through the limits.
pub const INPUTS: Reals<5> =
    Reals::span(U_T, U_YAW).named(&VARIABLES, ["u_t", "u_r", "tau", "u_roll", "u_yaw"]);
pub const APPLIED: Reals<5> = Reals::span(U_T_APPLIED, U_YAW_APPLIED).named(
    &VARIABLES,
    [
        "u_t_applied",
        "u_r_applied",
        "tau_applied",
        "u_roll_applied",
        "u_yaw_applied",
    ],
);
/// Plane-A's true and measured state, under the planar plant's names and in its order.
pub const PLANE_A: Reals<10> = Reals::span(X1, THETA1M_DOT).named(&VARIABLES, planar::STATE_NAMES);
pub const PLANE_A_MEASURED: Reals<10> =
    Reals::span(X1_MEAS, THETA1M_DOT_MEAS).named(&VARIABLES, planar::MEASURED_OUTPUT_NAMES);
/// The out-of-plane coordinates, true and measured, in `Plant3::plane_b`'s order.
pub const PLANE_B: Reals<6> = Reals::span(Y1, YAW_DOT).named(
    &VARIABLES,
    ["y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot"],
);
pub const PLANE_B_MEASURED: Reals<6> = Reals::span(Y1_MEAS, YAW_DOT_MEAS).named(
    &VARIABLES,
    [
        "y1_meas",
        "y1_dot_meas",
        "roll_meas",
        "yaw_meas",
        "roll_dot_meas",
        "yaw_dot_meas",
    ],
);
/// The attitude quaternion [w, x, y, z] and the body rates.
pub const ATTITUDE: Reals<4> =
    Reals::span(Q_W, Q_Z).named(&VARIABLES, ["q_w", "q_x", "q_y", "q_z"]);
pub const BODY_RATES: Reals<3> =
    Reals::span(OMEGA_X, OMEGA_Z).named(&VARIABLES, ["omega_x", "omega_y", "omega_z"]);
/// Joint and rotor angles and rates: alpha, alpha_dot, beta, beta_dot.
pub const JOINT: Reals<4> =
    Reals::span(ALPHA, BETA_DOT).named(&VARIABLES, ["alpha", "alpha_dot", "beta", "beta_dot"]);
/// The end effector's position [x, y, z], then its velocity.
pub const END_EFFECTOR: Reals<6> =
    Reals::span(XE, ZE_DOT).named(&VARIABLES, ["xe", "ye", "ze", "xe_dot", "ye_dot", "ze_dot"]);
/// The out-of-plane initial state, in `OutOfPlaneInitial` field order.
pub const INITIAL_B: Reals<6> = Reals::span(Y1_0, YAW_DOT_0).named(
    &VARIABLES,
    [
        "y1_0",
        "roll_0",
        "yaw_0",
        "y1_dot_0",
        "roll_dot_0",
        "yaw_dot_0",
    ],
);

/// The planar plant's configuration in this table (read as AerialArmPlant reads its own).
pub const PLANAR: Planar = fmu_plant::planar_handles!(VARIABLES);

pub static INFO: ModelInfo = fmi_export::project_info(
    "AerialArm3DPlant",
    "Quadrotor with a rigid- or elastic-joint arm (after Yuksel, Staub, Franchi 2016): \
     6-DoF rigid-body physics, actuator limits, aerial grasp and sampled noisy sensors; \
     Plane-A outputs under the planar plant's names",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

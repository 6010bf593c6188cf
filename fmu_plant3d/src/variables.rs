//! AerialArm3DPlant's interface: every variable, once. The names it shares with
//! AerialArmPlant (inputs, the Plane-A outputs `x1` … `theta1m_dot` and their `*_meas`, the
//! end effector, the applied inputs, every parameter) are that FMU's, with the same types,
//! units and defaults (a test compares the two tables), so AerialArmController connects to
//! either unchanged. Out-of-plane parameters are choices, marked in their descriptions
//! (`aerial_arm::plant3d::config` says why each).

mod knowns;
pub mod vr;

use aerial_arm::params::{G_NOMINAL, J2_NOMINAL, JM_NOMINAL};
use aerial_arm::plant::{DEFAULT_MAX_STEP, MAX_MAX_STEP, MAX_SENSOR_RATE, MIN_MAX_STEP};
use aerial_arm::plant3d::{OutOfPlane, OutOfPlaneLimits};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Variable};

const OUT: OutOfPlane = OutOfPlane::nominal();
const OUT_LIMITS: OutOfPlaneLimits = OutOfPlaneLimits::nominal();

static VARIABLES: [Variable; 120] = [
    input("u_t", vr::U_T, "N", "Thrust command (along body -z)"),
    input(
        "u_r",
        vr::U_R,
        "N.m",
        "Torque command about body y (Plane-A pitch)",
    ),
    input(
        "tau",
        vr::TAU,
        "N.m",
        "Motor torque command (on the link in Case-R, on the rotor in Case-E)",
    ),
    input(
        "u_roll",
        vr::U_ROLL,
        "N.m",
        "Torque command about body x (roll, Plane-B)",
    ),
    input(
        "u_yaw",
        vr::U_YAW,
        "N.m",
        "Torque command about body z (yaw)",
    ),
    output("x1", vr::X1, "m", "PC1 position, world x (forward)").initial_depends_on(knowns::X1),
    output("z1", vr::X1 + 1, "m", "PC1 position, world z (down)").initial_depends_on(knowns::Z1),
    output("theta1", vr::X1 + 2, "rad", "Plane-A attitude: ZYX pitch")
        .initial_depends_on(knowns::THETA1),
    output(
        "theta12",
        vr::X1 + 3,
        "rad",
        "Absolute link angle in Plane-A: pitch + joint angle (0: hanging down)",
    )
    .initial_depends_on(knowns::THETA12),
    output(
        "theta1m",
        vr::X1 + 4,
        "rad",
        "Absolute motor angle in Plane-A: pitch + rotor angle; equals theta12 in Case-R",
    )
    .initial_depends_on(knowns::THETA1M),
    output("x1_dot", vr::X1 + 5, "m/s", "PC1 velocity, world x").initial_depends_on(knowns::X1_DOT),
    output("z1_dot", vr::X1 + 6, "m/s", "PC1 velocity, world z").initial_depends_on(knowns::Z1_DOT),
    output("theta1_dot", vr::X1 + 7, "rad/s", "ZYX pitch rate")
        .initial_depends_on(knowns::THETA1_DOT),
    output("theta12_dot", vr::X1 + 8, "rad/s", "Rate of theta12")
        .initial_depends_on(knowns::THETA12_DOT),
    output(
        "theta1m_dot",
        vr::X1 + 9,
        "rad/s",
        "Rate of theta1m; equals theta12_dot in Case-R",
    )
    .initial_depends_on(knowns::THETA1M_DOT),
    output(
        "x1_meas",
        vr::X1_MEAS,
        "m",
        "Measured x1 (camera: sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::X1_MEAS),
    output(
        "z1_meas",
        vr::X1_MEAS + 1,
        "m",
        "Measured z1 (camera: sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::Z1_MEAS),
    output(
        "theta1_meas",
        vr::X1_MEAS + 2,
        "rad",
        "Measured theta1 (IMU: sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1_MEAS),
    output(
        "theta12_meas",
        vr::X1_MEAS + 3,
        "rad",
        "Measured theta12 (encoder: sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA12_MEAS),
    output(
        "theta1m_meas",
        vr::X1_MEAS + 4,
        "rad",
        "Measured theta1m (encoder: sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1M_MEAS),
    output(
        "x1_dot_meas",
        vr::X1_MEAS + 5,
        "m/s",
        "Measured x1_dot (sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::X1_DOT_MEAS),
    output(
        "z1_dot_meas",
        vr::X1_MEAS + 6,
        "m/s",
        "Measured z1_dot (sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::Z1_DOT_MEAS),
    output(
        "theta1_dot_meas",
        vr::X1_MEAS + 7,
        "rad/s",
        "Measured theta1_dot (sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1_DOT_MEAS),
    output(
        "theta12_dot_meas",
        vr::X1_MEAS + 8,
        "rad/s",
        "Measured theta12_dot (sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA12_DOT_MEAS),
    output(
        "theta1m_dot_meas",
        vr::X1_MEAS + 9,
        "rad/s",
        "Measured theta1m_dot (sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1M_DOT_MEAS),
    output("y1", vr::Y1, "m", "PC1 position, world y (right)").initial_depends_on(knowns::Y1),
    output("y1_dot", vr::Y1 + 1, "m/s", "PC1 velocity, world y").initial_depends_on(knowns::Y1_DOT),
    output("roll", vr::Y1 + 2, "rad", "ZYX roll").initial_depends_on(knowns::ROLL),
    output("yaw", vr::Y1 + 3, "rad", "ZYX yaw").initial_depends_on(knowns::YAW),
    output("roll_dot", vr::Y1 + 4, "rad/s", "ZYX roll rate").initial_depends_on(knowns::ROLL_DOT),
    output("yaw_dot", vr::Y1 + 5, "rad/s", "ZYX yaw rate").initial_depends_on(knowns::YAW_DOT),
    output(
        "y1_meas",
        vr::Y1_MEAS,
        "m",
        "Measured y1 (sampled at rate_pos, noise_pos)",
    )
    .initial_depends_on(knowns::Y1_MEAS),
    output(
        "y1_dot_meas",
        vr::Y1_MEAS + 1,
        "m/s",
        "Measured y1_dot (sampled at rate_pos, noise_vel)",
    )
    .initial_depends_on(knowns::Y1_DOT_MEAS),
    output(
        "roll_meas",
        vr::Y1_MEAS + 2,
        "rad",
        "Measured roll (sampled at rate_att, noise_theta1)",
    )
    .initial_depends_on(knowns::ROLL_MEAS),
    output(
        "yaw_meas",
        vr::Y1_MEAS + 3,
        "rad",
        "Measured yaw (sampled at rate_att, noise_theta1)",
    )
    .initial_depends_on(knowns::YAW_MEAS),
    output(
        "roll_dot_meas",
        vr::Y1_MEAS + 4,
        "rad/s",
        "Measured roll_dot (sampled at rate_att, noise_theta1_dot)",
    )
    .initial_depends_on(knowns::ROLL_DOT_MEAS),
    output(
        "yaw_dot_meas",
        vr::Y1_MEAS + 5,
        "rad/s",
        "Measured yaw_dot (sampled at rate_att, noise_theta1_dot)",
    )
    .initial_depends_on(knowns::YAW_DOT_MEAS),
    Variable::real_output("q_w", vr::Q_W)
        .describe("Attitude quaternion (body to world, Hamilton), w")
        .initial_depends_on(knowns::Q_W),
    Variable::real_output("q_x", vr::Q_W + 1)
        .describe("Attitude quaternion (body to world, Hamilton), x")
        .initial_depends_on(knowns::Q_X),
    Variable::real_output("q_y", vr::Q_W + 2)
        .describe("Attitude quaternion (body to world, Hamilton), y")
        .initial_depends_on(knowns::Q_Y),
    Variable::real_output("q_z", vr::Q_W + 3)
        .describe("Attitude quaternion (body to world, Hamilton), z")
        .initial_depends_on(knowns::Q_Z),
    output(
        "omega_x",
        vr::OMEGA_X,
        "rad/s",
        "Body angular velocity about body x",
    )
    .initial_depends_on(knowns::OMEGA_X),
    output(
        "omega_y",
        vr::OMEGA_X + 1,
        "rad/s",
        "Body angular velocity about body y",
    )
    .initial_depends_on(knowns::OMEGA_Y),
    output(
        "omega_z",
        vr::OMEGA_X + 2,
        "rad/s",
        "Body angular velocity about body z",
    )
    .initial_depends_on(knowns::OMEGA_Z),
    output(
        "alpha",
        vr::ALPHA,
        "rad",
        "Joint angle: link relative to the body, about body y",
    )
    .initial_depends_on(knowns::ALPHA),
    output("alpha_dot", vr::ALPHA_DOT, "rad/s", "Joint rate").initial_depends_on(knowns::ALPHA_DOT),
    output(
        "beta",
        vr::BETA,
        "rad",
        "Rotor angle (output side) relative to the body; equals alpha in Case-R",
    )
    .initial_depends_on(knowns::BETA),
    output(
        "beta_dot",
        vr::BETA_DOT,
        "rad/s",
        "Rotor rate relative to the body",
    )
    .initial_depends_on(knowns::BETA_DOT),
    output("xe", vr::XE, "m", "End-effector position, world x").initial_depends_on(knowns::XE),
    output("ye", vr::XE + 1, "m", "End-effector position, world y").initial_depends_on(knowns::YE),
    output("ze", vr::XE + 2, "m", "End-effector position, world z").initial_depends_on(knowns::ZE),
    output(
        "xe_dot",
        vr::XE + 3,
        "m/s",
        "End-effector velocity, world x",
    )
    .initial_depends_on(knowns::XE_DOT),
    output(
        "ye_dot",
        vr::XE + 4,
        "m/s",
        "End-effector velocity, world y",
    )
    .initial_depends_on(knowns::YE_DOT),
    output(
        "ze_dot",
        vr::XE + 5,
        "m/s",
        "End-effector velocity, world z",
    )
    .initial_depends_on(knowns::ZE_DOT),
    output(
        "u_t_applied",
        vr::U_T_APPLIED,
        "N",
        "Thrust after the actuator limits",
    )
    .depends_on(&["u_t"])
    .initial_depends_on(knowns::U_T_APPLIED),
    output(
        "u_r_applied",
        vr::U_T_APPLIED + 1,
        "N.m",
        "Pitch torque after the actuator limits",
    )
    .depends_on(&["u_r"])
    .initial_depends_on(knowns::U_R_APPLIED),
    output(
        "tau_applied",
        vr::U_T_APPLIED + 2,
        "N.m",
        "Motor torque after the actuator limits",
    )
    .depends_on(&["tau"])
    .initial_depends_on(knowns::TAU_APPLIED),
    output(
        "u_roll_applied",
        vr::U_T_APPLIED + 3,
        "N.m",
        "Roll torque after the actuator limits",
    )
    .depends_on(&["u_roll"])
    .initial_depends_on(knowns::U_ROLL_APPLIED),
    output(
        "u_yaw_applied",
        vr::U_T_APPLIED + 4,
        "N.m",
        "Yaw torque after the actuator limits",
    )
    .depends_on(&["u_yaw"])
    .initial_depends_on(knowns::U_YAW_APPLIED),
    param(
        "g",
        vr::G,
        G_NOMINAL,
        "m/s2",
        "Gravity (along +z, down); the report prints none, 9.81 is assumed",
    ),
    non_negative(
        "m1",
        vr::G + 1,
        1.0,
        "kg",
        "PVTOL body mass (must be positive)",
    ),
    non_negative(
        "mm",
        vr::G + 2,
        0.2,
        "kg",
        "Motor stator mass, at the PVTOL CoM",
    ),
    non_negative("m2", vr::G + 3, 0.3, "kg", "Link mass (must be positive)"),
    non_negative(
        "J1",
        vr::G + 4,
        0.028,
        "kg.m2",
        "PVTOL inertia (must be positive)",
    ),
    non_negative(
        "J2",
        vr::G + 5,
        J2_NOMINAL,
        "kg.m2",
        "Link inertia about its CoM (must be positive)",
    ),
    non_negative(
        "Jm",
        vr::G + 6,
        JM_NOMINAL,
        "kg.m2",
        "Rotor inertia reflected through the gearbox, gr^2 mr rr^2 / 2 (must be positive)",
    ),
    param(
        "d2x",
        vr::G + 7,
        0.0,
        "m",
        "Joint to link CoM, link frame, x",
    ),
    param(
        "d2z",
        vr::G + 8,
        0.2,
        "m",
        "Joint to link CoM, link frame, z",
    ),
    param(
        "dex",
        vr::G + 9,
        0.0,
        "m",
        "Link CoM to end effector, link frame, x",
    ),
    param(
        "dez",
        vr::G + 10,
        0.2,
        "m",
        "Link CoM to end effector, link frame, z",
    ),
    param(
        "dGx",
        vr::G + 11,
        0.01,
        "m",
        "PVTOL CoM to thrust point, body frame, x (gives the torque dGx u_t)",
    ),
    param(
        "dGz",
        vr::G + 12,
        0.05,
        "m",
        "PVTOL CoM to thrust point, body frame, z (no effect in the plane)",
    ),
    non_negative(
        "ke",
        vr::G + 13,
        8.0,
        "N.m/rad",
        "Joint stiffness, Case-E only (must be positive there); the report uses 8, 30 and 50",
    ),
    non_negative(
        "J1x",
        vr::J1X,
        OUT.j1x,
        "kg.m2",
        "Roll inertia about body x (must be positive); choice: J1, a quadrotor's symmetry",
    ),
    non_negative(
        "J1z",
        vr::J1Z,
        OUT.j1z,
        "kg.m2",
        "Yaw inertia about body z (must be positive); choice: 2 J1, a flat frame",
    ),
    non_negative(
        "J2a",
        vr::J2A,
        OUT.j2_axial,
        "kg.m2",
        "Link inertia about its own axis (joint to end effector); choice: 0, a thin rod (J2 about both transverse axes)",
    ),
    param("u_t_min", vr::U_T_MIN, 0.0, "N", "Lower thrust limit"),
    param("u_t_max", vr::U_T_MAX, 128.0, "N", "Upper thrust limit"),
    non_negative(
        "u_r_max",
        vr::U_R_MAX,
        3.0,
        "N.m",
        "PVTOL torque limit, symmetric",
    ),
    non_negative(
        "tau_max",
        vr::TAU_MAX,
        5.0,
        "N.m",
        "Motor torque limit, symmetric",
    ),
    non_negative(
        "u_roll_max",
        vr::U_ROLL_MAX,
        OUT_LIMITS.u_roll_max,
        "N.m",
        "Roll torque limit, symmetric; choice: u_r_max's 3 (no rotor mixer modelled)",
    ),
    non_negative(
        "u_yaw_max",
        vr::U_YAW_MAX,
        OUT_LIMITS.u_yaw_max,
        "N.m",
        "Yaw torque limit, symmetric; choice: 1 (rotor drag torque)",
    ),
    param("t_g", vr::T_G, 2.67, "s", "Grasp instant"),
    non_negative(
        "m_o",
        vr::M_O,
        0.5,
        "kg",
        "Mass of the grasped object (at rest); 0 is a grasp of nothing",
    ),
    non_negative(
        "T_i",
        vr::T_I,
        0.01,
        "s",
        "Impact duration of the grasp (must be positive)",
    ),
    non_negative(
        "rate_pos",
        vr::RATE_POS,
        30.0,
        "Hz",
        "Sample rate of positions and linear velocities (must be positive with sampling)",
    )
    .max(MAX_SENSOR_RATE),
    non_negative(
        "rate_att",
        vr::RATE_ATT,
        500.0,
        "Hz",
        "Sample rate of angles and angular rates (must be positive with sampling)",
    )
    .max(MAX_SENSOR_RATE),
    non_negative(
        "noise_pos",
        vr::NOISE_POS,
        0.01,
        "m",
        "3-sigma noise of x1, z1 and y1 (Table II)",
    ),
    non_negative(
        "noise_vel",
        vr::NOISE_POS + 1,
        0.02,
        "m/s",
        "3-sigma noise of x1_dot, z1_dot and y1_dot (Table II)",
    ),
    non_negative(
        "noise_theta1",
        vr::NOISE_POS + 2,
        0.01,
        "rad",
        "3-sigma noise of theta1, roll and yaw (Table II)",
    ),
    non_negative(
        "noise_theta1_dot",
        vr::NOISE_POS + 3,
        0.02,
        "rad/s",
        "3-sigma noise of theta1_dot, roll_dot and yaw_dot (Table II)",
    ),
    non_negative(
        "noise_joint",
        vr::NOISE_POS + 4,
        0.001,
        "rad",
        "3-sigma noise of theta12 and theta1m (Table II)",
    ),
    non_negative(
        "noise_joint_dot",
        vr::NOISE_POS + 5,
        0.002,
        "rad/s",
        "3-sigma noise of theta12_dot and theta1m_dot (Table II)",
    ),
    param("x1_0", vr::X1_0, 0.0, "m", "Initial x1"),
    param("z1_0", vr::X1_0 + 1, 0.0, "m", "Initial z1"),
    param("theta1_0", vr::X1_0 + 2, 0.0, "rad", "Initial theta1"),
    param("theta12_0", vr::X1_0 + 3, 0.0, "rad", "Initial theta12"),
    param(
        "theta1m_0",
        vr::X1_0 + 4,
        0.0,
        "rad",
        "Initial theta1m (Case-E; ignored in Case-R, where it is theta12_0)",
    ),
    param("x1_dot_0", vr::X1_0 + 5, 0.0, "m/s", "Initial x1_dot"),
    param("z1_dot_0", vr::X1_0 + 6, 0.0, "m/s", "Initial z1_dot"),
    param(
        "theta1_dot_0",
        vr::X1_0 + 7,
        0.0,
        "rad/s",
        "Initial theta1_dot",
    ),
    param(
        "theta12_dot_0",
        vr::X1_0 + 8,
        0.0,
        "rad/s",
        "Initial theta12_dot",
    ),
    param(
        "theta1m_dot_0",
        vr::X1_0 + 9,
        0.0,
        "rad/s",
        "Initial theta1m_dot (Case-E; ignored in Case-R)",
    ),
    param("y1_0", vr::Y1_0, 0.0, "m", "Initial y1"),
    param("roll_0", vr::Y1_0 + 1, 0.0, "rad", "Initial roll"),
    param("yaw_0", vr::Y1_0 + 2, 0.0, "rad", "Initial yaw"),
    param("y1_dot_0", vr::Y1_0 + 3, 0.0, "m/s", "Initial y1_dot"),
    param("roll_dot_0", vr::Y1_0 + 4, 0.0, "rad/s", "Initial roll_dot"),
    param("yaw_dot_0", vr::Y1_0 + 5, 0.0, "rad/s", "Initial yaw_dot"),
    param(
        "integration_step",
        vr::INTEGRATION_STEP,
        DEFAULT_MAX_STEP,
        "s",
        "Largest internal RK4 step; the grid is fixed from t = 0",
    )
    .min(MIN_MAX_STEP)
    .max(MAX_MAX_STEP),
    Variable::boolean_parameter("elastic_joint", vr::ELASTIC_JOINT, false)
        .describe("false: rigid joint (Case-R); true: elastic joint (Case-E)"),
    Variable::boolean_parameter("limits_enabled", vr::LIMITS_ENABLED, true)
        .describe("Clamp the inputs to the actuator limits"),
    Variable::boolean_parameter("grasp_enabled", vr::GRASP_ENABLED, false)
        .describe("Grasp an object of mass m_o at the end effector at t_g"),
    Variable::boolean_parameter("noise_enabled", vr::NOISE_ENABLED, false)
        .describe("Add Gaussian noise to the *_meas outputs"),
    Variable::boolean_parameter("sampling_enabled", vr::SAMPLING_ENABLED, false)
        .describe("Sample and hold the *_meas outputs at rate_pos and rate_att"),
    Variable::boolean_output("grasped", vr::GRASPED)
        .describe("The object is held (true from t_g on)")
        .initial_depends_on(knowns::GRASPED),
    Variable::integer_parameter("noise_seed", vr::NOISE_SEED, 0).describe(
        "Seed of the noise generators: same seed, same noise (Plane-A: the planar plant's)",
    ),
    input(
        "tau_joint",
        vr::TAU_JOINT,
        "N.m",
        "Joint torque on the link from an external device, reacted on the PVTOL \
         (external_joint only; not limited by tau_max)",
    ),
    Variable::real_input("joint_stiffness", vr::JOINT_STIFFNESS, 0.0)
        .unit("N.m/rad")
        .min(0.0)
        .describe(
            "The device's stiffness at the step's start: tau_joint is extrapolated through it \
             over the step (external_joint only; 0 holds it)",
        ),
    Variable::boolean_parameter("external_joint", vr::EXTERNAL_JOINT, false).describe(
        "true: the joint torque is the tau_joint input (e.g. QbmoveVSA), tau is unused; \
         needs elastic_joint = false",
    ),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "AerialArm3DPlant",
    model_identifier: "AerialArm3DPlant",
    description: "Quadrotor with a rigid- or elastic-joint arm (after Yuksel, Staub, Franchi 2016): \
                  6-DoF rigid-body physics, actuator limits, aerial grasp and sampled noisy \
                  sensors; Plane-A outputs under the planar plant's names",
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

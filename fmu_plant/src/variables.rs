//! AerialArmPlant's interface: every variable, once. Names, units and defaults are the
//! contract of `docs/interface.md`; value references are dense per type and named
//! in [`vr`] so the adaptor indexes `values.reals[vr::U_T as usize]` with no lookup.

mod knowns;
pub mod vr;

use aerial_arm::params::{G_NOMINAL, JM_NOMINAL};
use aerial_arm::plant::{DEFAULT_MAX_STEP, MAX_MAX_STEP, MAX_SENSOR_RATE, MIN_MAX_STEP};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Variable};

static VARIABLES: [Variable; 80] = [
    input("u_t", vr::U_T, "N", "Thrust command"),
    input("u_r", vr::U_R, "N.m", "PVTOL torque command"),
    input(
        "tau",
        vr::TAU,
        "N.m",
        "Motor torque command (on the link in Case-R, on the rotor in Case-E)",
    ),
    output("x1", vr::X1, "m", "PVTOL CoM position, forward").initial_depends_on(knowns::X1),
    output("z1", vr::Z1, "m", "PVTOL CoM position, down").initial_depends_on(knowns::Z1),
    output("theta1", vr::THETA1, "rad", "PVTOL attitude").initial_depends_on(knowns::THETA1),
    output(
        "theta12",
        vr::THETA12,
        "rad",
        "Absolute link angle (0: hanging straight down)",
    )
    .initial_depends_on(knowns::THETA12),
    output(
        "theta1m",
        vr::THETA1M,
        "rad",
        "Absolute motor angle (output side); equals theta12 in Case-R",
    )
    .initial_depends_on(knowns::THETA1M),
    output("x1_dot", vr::X1_DOT, "m/s", "PVTOL CoM velocity, forward")
        .initial_depends_on(knowns::X1_DOT),
    output("z1_dot", vr::Z1_DOT, "m/s", "PVTOL CoM velocity, down")
        .initial_depends_on(knowns::Z1_DOT),
    output("theta1_dot", vr::THETA1_DOT, "rad/s", "PVTOL angular rate")
        .initial_depends_on(knowns::THETA1_DOT),
    output("theta12_dot", vr::THETA12_DOT, "rad/s", "Link angular rate")
        .initial_depends_on(knowns::THETA12_DOT),
    output(
        "theta1m_dot",
        vr::THETA1M_DOT,
        "rad/s",
        "Motor angular rate; equals theta12_dot in Case-R",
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
        vr::Z1_MEAS,
        "m",
        "Measured z1 (camera: sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::Z1_MEAS),
    output(
        "theta1_meas",
        vr::THETA1_MEAS,
        "rad",
        "Measured theta1 (IMU: sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1_MEAS),
    output(
        "theta12_meas",
        vr::THETA12_MEAS,
        "rad",
        "Measured theta12 (encoder: sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA12_MEAS),
    output(
        "theta1m_meas",
        vr::THETA1M_MEAS,
        "rad",
        "Measured theta1m (encoder: sampled at rate_att, noisy); equals theta12_meas in Case-R",
    )
    .initial_depends_on(knowns::THETA1M_MEAS),
    output(
        "x1_dot_meas",
        vr::X1_DOT_MEAS,
        "m/s",
        "Measured x1_dot (sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::X1_DOT_MEAS),
    output(
        "z1_dot_meas",
        vr::Z1_DOT_MEAS,
        "m/s",
        "Measured z1_dot (sampled at rate_pos, noisy)",
    )
    .initial_depends_on(knowns::Z1_DOT_MEAS),
    output(
        "theta1_dot_meas",
        vr::THETA1_DOT_MEAS,
        "rad/s",
        "Measured theta1_dot (sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA1_DOT_MEAS),
    output(
        "theta12_dot_meas",
        vr::THETA12_DOT_MEAS,
        "rad/s",
        "Measured theta12_dot (sampled at rate_att, noisy)",
    )
    .initial_depends_on(knowns::THETA12_DOT_MEAS),
    output(
        "theta1m_dot_meas",
        vr::THETA1M_DOT_MEAS,
        "rad/s",
        "Measured theta1m_dot (sampled at rate_att, noisy); equals theta12_dot_meas in Case-R",
    )
    .initial_depends_on(knowns::THETA1M_DOT_MEAS),
    output("xe", vr::XE, "m", "End-effector position, forward").initial_depends_on(knowns::XE),
    output("ze", vr::ZE, "m", "End-effector position, down").initial_depends_on(knowns::ZE),
    output(
        "xe_dot",
        vr::XE_DOT,
        "m/s",
        "End-effector velocity, forward",
    )
    .initial_depends_on(knowns::XE_DOT),
    output("ze_dot", vr::ZE_DOT, "m/s", "End-effector velocity, down")
        .initial_depends_on(knowns::ZE_DOT),
    output(
        "u_t_applied",
        vr::U_T_APPLIED,
        "N",
        "Thrust after the actuator limits",
    )
    .initial_depends_on(knowns::U_T_APPLIED)
    .depends_on(&["u_t"]),
    output(
        "u_r_applied",
        vr::U_R_APPLIED,
        "N.m",
        "PVTOL torque after the actuator limits",
    )
    .initial_depends_on(knowns::U_R_APPLIED)
    .depends_on(&["u_r"]),
    output(
        "tau_applied",
        vr::TAU_APPLIED,
        "N.m",
        "Motor torque after the actuator limits",
    )
    .initial_depends_on(knowns::TAU_APPLIED)
    .depends_on(&["tau"]),
    param(
        "g",
        vr::G,
        G_NOMINAL,
        "m/s2",
        "Gravity (along +z, down); the report prints none, 9.81 is assumed",
    ),
    non_negative(
        "m1",
        vr::M1,
        1.0,
        "kg",
        "PVTOL body mass (must be positive)",
    ),
    non_negative(
        "mm",
        vr::MM,
        0.2,
        "kg",
        "Motor stator mass, at the PVTOL CoM",
    ),
    non_negative("m2", vr::M2, 0.3, "kg", "Link mass (must be positive)"),
    non_negative(
        "J1",
        vr::J1,
        0.028,
        "kg.m2",
        "PVTOL inertia (must be positive)",
    ),
    non_negative(
        "J2",
        vr::J2,
        aerial_arm::params::J2_NOMINAL,
        "kg.m2",
        "Link inertia about its CoM (must be positive)",
    ),
    non_negative(
        "Jm",
        vr::JM,
        JM_NOMINAL,
        "kg.m2",
        "Rotor inertia reflected through the gearbox, gr^2 mr rr^2 / 2 (must be positive)",
    ),
    param("d2x", vr::D2X, 0.0, "m", "Joint to link CoM, link frame, x"),
    param("d2z", vr::D2Z, 0.2, "m", "Joint to link CoM, link frame, z"),
    param(
        "dex",
        vr::DEX,
        0.0,
        "m",
        "Link CoM to end effector, link frame, x",
    ),
    param(
        "dez",
        vr::DEZ,
        0.2,
        "m",
        "Link CoM to end effector, link frame, z",
    ),
    param(
        "dGx",
        vr::DGX,
        0.01,
        "m",
        "PVTOL CoM to thrust point, body frame, x (gives the torque dGx u_t)",
    ),
    param(
        "dGz",
        vr::DGZ,
        0.05,
        "m",
        "PVTOL CoM to thrust point, body frame, z (no effect in the plane)",
    ),
    non_negative(
        "ke",
        vr::KE,
        8.0,
        "N.m/rad",
        "Joint stiffness, Case-E only (must be positive there); the report uses 8, 30 and 50",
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
        "3-sigma noise of x1 and z1 (Table II)",
    ),
    non_negative(
        "noise_vel",
        vr::NOISE_VEL,
        0.02,
        "m/s",
        "3-sigma noise of x1_dot and z1_dot (Table II)",
    ),
    non_negative(
        "noise_theta1",
        vr::NOISE_THETA1,
        0.01,
        "rad",
        "3-sigma noise of theta1 (Table II)",
    ),
    non_negative(
        "noise_theta1_dot",
        vr::NOISE_THETA1_DOT,
        0.02,
        "rad/s",
        "3-sigma noise of theta1_dot (Table II)",
    ),
    non_negative(
        "noise_joint",
        vr::NOISE_JOINT,
        0.001,
        "rad",
        "3-sigma noise of theta12 and theta1m (Table II)",
    ),
    non_negative(
        "noise_joint_dot",
        vr::NOISE_JOINT_DOT,
        0.002,
        "rad/s",
        "3-sigma noise of theta12_dot and theta1m_dot (Table II)",
    ),
    param("x1_0", vr::X1_0, 0.0, "m", "Initial x1"),
    param("z1_0", vr::Z1_0, 0.0, "m", "Initial z1"),
    param("theta1_0", vr::THETA1_0, 0.0, "rad", "Initial theta1"),
    param("theta12_0", vr::THETA12_0, 0.0, "rad", "Initial theta12"),
    param(
        "theta1m_0",
        vr::THETA1M_0,
        0.0,
        "rad",
        "Initial theta1m (Case-E; ignored in Case-R, where it is theta12_0)",
    ),
    param("x1_dot_0", vr::X1_DOT_0, 0.0, "m/s", "Initial x1_dot"),
    param("z1_dot_0", vr::Z1_DOT_0, 0.0, "m/s", "Initial z1_dot"),
    param(
        "theta1_dot_0",
        vr::THETA1_DOT_0,
        0.0,
        "rad/s",
        "Initial theta1_dot",
    ),
    param(
        "theta12_dot_0",
        vr::THETA12_DOT_0,
        0.0,
        "rad/s",
        "Initial theta12_dot",
    ),
    param(
        "theta1m_dot_0",
        vr::THETA1M_DOT_0,
        0.0,
        "rad/s",
        "Initial theta1m_dot (Case-E; ignored in Case-R)",
    ),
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
        .initial_depends_on(knowns::GRASPED)
        .describe("The object is held (true from t_g on)"),
    Variable::integer_parameter("noise_seed", vr::NOISE_SEED, 0)
        .describe("Seed of the noise generator: same seed, same noise"),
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
    model_name: "AerialArmPlant",
    model_identifier: "AerialArmPlant",
    description: "Planar VTOL with a rigid- or elastic-joint arm (Yuksel, Staub, Franchi 2016): \
                  rigid-body physics, actuator limits, aerial grasp and sampled noisy sensors",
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

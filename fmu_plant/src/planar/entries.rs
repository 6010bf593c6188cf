//! The variable entries both plant FMUs declare alike: each plant's `variables!` list takes
//! them (adding its own `initial_depends_on` where it has one), so a name, unit, default or
//! description of the planar plant is written once. Defaults are the model's own constants
//! (Table I and II in `aerial_arm`), not copies of them.

use aerial_arm::params::Params;
use aerial_arm::plant::{
    DEFAULT_MAX_STEP, Grasp, Limits, MAX_MAX_STEP, MAX_SENSOR_RATE, MIN_MAX_STEP, NoiseLevels,
    REPORT_RATE_ATT, REPORT_RATE_POS,
};
use model_description::Variable;
use model_description::declare::{input, non_negative, output, param};

/// Table I, Case-R (the case only switches `elastic_joint`, which is its own entry).
const P: Params = Params::nominal(false);
const LIMITS: Limits = Limits::table_one();
const GRASP: Grasp = Grasp::table_one();
/// Table II; the plants' noise entries that differ in their description take theirs here.
pub const NOISE: NoiseLevels = NoiseLevels::table_two();

/// The state outputs carry the names of the controller's measured-state inputs, the
/// measured outputs those names with `_meas`: both in `aerial_arm::control`'s order.
pub use aerial_arm::control::{MEASURED_OUTPUT_NAMES, MEASUREMENT_NAMES as STATE_NAMES};

pub const TAU: Variable = input(
    "tau",
    "N.m",
    "Motor torque command (on the link in Case-R, on the rotor in Case-E)",
);

pub const X1_MEAS: Variable = output(
    "x1_meas",
    "m",
    "Measured x1 (camera: sampled at rate_pos, noisy)",
);
pub const Z1_MEAS: Variable = output(
    "z1_meas",
    "m",
    "Measured z1 (camera: sampled at rate_pos, noisy)",
);
pub const THETA1_MEAS: Variable = output(
    "theta1_meas",
    "rad",
    "Measured theta1 (IMU: sampled at rate_att, noisy)",
);
pub const THETA12_MEAS: Variable = output(
    "theta12_meas",
    "rad",
    "Measured theta12 (encoder: sampled at rate_att, noisy)",
);
pub const THETA1M_MEAS: Variable = output(
    "theta1m_meas",
    "rad",
    "Measured theta1m (encoder: sampled at rate_att, noisy); equals theta12_meas in Case-R",
);
pub const X1_DOT_MEAS: Variable = output(
    "x1_dot_meas",
    "m/s",
    "Measured x1_dot (sampled at rate_pos, noisy)",
);
pub const Z1_DOT_MEAS: Variable = output(
    "z1_dot_meas",
    "m/s",
    "Measured z1_dot (sampled at rate_pos, noisy)",
);
pub const THETA1_DOT_MEAS: Variable = output(
    "theta1_dot_meas",
    "rad/s",
    "Measured theta1_dot (sampled at rate_att, noisy)",
);
pub const THETA12_DOT_MEAS: Variable = output(
    "theta12_dot_meas",
    "rad/s",
    "Measured theta12_dot (sampled at rate_att, noisy)",
);
pub const THETA1M_DOT_MEAS: Variable = output(
    "theta1m_dot_meas",
    "rad/s",
    "Measured theta1m_dot (sampled at rate_att, noisy); equals theta12_dot_meas in Case-R",
);
pub const U_T_APPLIED: Variable =
    output("u_t_applied", "N", "Thrust after the actuator limits").depends_on(&["u_t"]);
pub const TAU_APPLIED: Variable = output(
    "tau_applied",
    "N.m",
    "Motor torque after the actuator limits",
)
.depends_on(&["tau"]);

pub const G: Variable = param(
    "g",
    P.g,
    "m/s2",
    "Gravity (along +z, down); the report prints none, 9.81 is assumed",
);
pub const M1: Variable = non_negative("m1", P.m1, "kg", "PVTOL body mass (must be positive)");
pub const MM: Variable = non_negative("mm", P.mm, "kg", "Motor stator mass, at the PVTOL CoM");
pub const M2: Variable = non_negative("m2", P.m2, "kg", "Link mass (must be positive)");
pub const J1: Variable = non_negative("J1", P.j1, "kg.m2", "PVTOL inertia (must be positive)");
pub const J2: Variable = non_negative(
    "J2",
    P.j2,
    "kg.m2",
    "Link inertia about its CoM (must be positive)",
);
pub const JM: Variable = non_negative(
    "Jm",
    P.jm,
    "kg.m2",
    "Rotor inertia reflected through the gearbox, gr^2 mr rr^2 / 2 (must be positive)",
);
pub const D2X: Variable = param("d2x", P.d2x, "m", "Joint to link CoM, link frame, x");
pub const D2Z: Variable = param("d2z", P.d2z, "m", "Joint to link CoM, link frame, z");
pub const DEX: Variable = param("dex", P.dex, "m", "Link CoM to end effector, link frame, x");
pub const DEZ: Variable = param("dez", P.dez, "m", "Link CoM to end effector, link frame, z");
pub const DGX: Variable = param(
    "dGx",
    P.dgx,
    "m",
    "PVTOL CoM to thrust point, body frame, x (gives the torque dGx u_t)",
);
pub const DGZ: Variable = param(
    "dGz",
    P.dgz,
    "m",
    "PVTOL CoM to thrust point, body frame, z (no effect in the plane)",
);
pub const KE: Variable = non_negative(
    "ke",
    P.ke,
    "N.m/rad",
    "Joint stiffness, Case-E only (must be positive there); the report uses 8, 30 and 50",
);

pub const U_T_MIN: Variable = param("u_t_min", LIMITS.u_t_min, "N", "Lower thrust limit");
pub const U_T_MAX: Variable = param("u_t_max", LIMITS.u_t_max, "N", "Upper thrust limit");
pub const U_R_MAX: Variable = non_negative(
    "u_r_max",
    LIMITS.u_r_max,
    "N.m",
    "PVTOL torque limit, symmetric",
);
pub const TAU_MAX: Variable = non_negative(
    "tau_max",
    LIMITS.tau_max,
    "N.m",
    "Motor torque limit, symmetric",
);
/// The limits in `Limits` field order.
pub const LIMIT_NAMES: [&str; 4] = [U_T_MIN.name, U_T_MAX.name, U_R_MAX.name, TAU_MAX.name];

pub const T_G: Variable = param("t_g", GRASP.t_g, "s", "Grasp instant");
pub const M_O: Variable = non_negative(
    "m_o",
    GRASP.m_o,
    "kg",
    "Mass of the grasped object (at rest); 0 is a grasp of nothing",
);
pub const T_I: Variable = non_negative(
    "T_i",
    GRASP.t_i,
    "s",
    "Impact duration of the grasp (must be positive)",
);
/// The grasp in `Grasp` field order.
pub const GRASP_NAMES: [&str; 3] = [T_G.name, M_O.name, T_I.name];

pub const RATE_POS: Variable = non_negative(
    "rate_pos",
    REPORT_RATE_POS,
    "Hz",
    "Sample rate of positions and linear velocities (must be positive with sampling)",
)
.max(MAX_SENSOR_RATE);
pub const RATE_ATT: Variable = non_negative(
    "rate_att",
    REPORT_RATE_ATT,
    "Hz",
    "Sample rate of angles and angular rates (must be positive with sampling)",
)
.max(MAX_SENSOR_RATE);
pub const RATE_NAMES: [&str; 2] = [RATE_POS.name, RATE_ATT.name];

pub const NOISE_JOINT: Variable = non_negative(
    "noise_joint",
    NOISE.joint,
    "rad",
    "3-sigma noise of theta12 and theta1m (Table II)",
);
pub const NOISE_JOINT_DOT: Variable = non_negative(
    "noise_joint_dot",
    NOISE.joint_dot,
    "rad/s",
    "3-sigma noise of theta12_dot and theta1m_dot (Table II)",
);
/// The noise levels in `NoiseLevels` field order.
pub const NOISE_NAMES: [&str; 6] = [
    "noise_pos",
    "noise_vel",
    "noise_theta1",
    "noise_theta1_dot",
    NOISE_JOINT.name,
    NOISE_JOINT_DOT.name,
];

pub const X1_0: Variable = param("x1_0", 0.0, "m", "Initial x1");
pub const Z1_0: Variable = param("z1_0", 0.0, "m", "Initial z1");
pub const THETA1_0: Variable = param("theta1_0", 0.0, "rad", "Initial theta1");
pub const THETA12_0: Variable = param("theta12_0", 0.0, "rad", "Initial theta12");
pub const THETA1M_0: Variable = param(
    "theta1m_0",
    0.0,
    "rad",
    "Initial theta1m (Case-E; ignored in Case-R, where it is theta12_0)",
);
pub const X1_DOT_0: Variable = param("x1_dot_0", 0.0, "m/s", "Initial x1_dot");
pub const Z1_DOT_0: Variable = param("z1_dot_0", 0.0, "m/s", "Initial z1_dot");
pub const THETA1_DOT_0: Variable = param("theta1_dot_0", 0.0, "rad/s", "Initial theta1_dot");
pub const THETA12_DOT_0: Variable = param("theta12_dot_0", 0.0, "rad/s", "Initial theta12_dot");
pub const THETA1M_DOT_0: Variable = param(
    "theta1m_dot_0",
    0.0,
    "rad/s",
    "Initial theta1m_dot (Case-E; ignored in Case-R)",
);
/// The initial state's names, q then q̇.
pub const INITIAL_NAMES: [&str; 10] = [
    X1_0.name,
    Z1_0.name,
    THETA1_0.name,
    THETA12_0.name,
    THETA1M_0.name,
    X1_DOT_0.name,
    Z1_DOT_0.name,
    THETA1_DOT_0.name,
    THETA12_DOT_0.name,
    THETA1M_DOT_0.name,
];

pub const INTEGRATION_STEP: Variable = param(
    "integration_step",
    DEFAULT_MAX_STEP,
    "s",
    "Largest internal RK4 step; the grid is fixed from t = 0",
)
.min(MIN_MAX_STEP)
.max(MAX_MAX_STEP);

pub const ELASTIC_JOINT: Variable = Variable::boolean_parameter("elastic_joint", P.elastic_joint)
    .describe("false: rigid joint (Case-R); true: elastic joint (Case-E)");
pub const LIMITS_ENABLED: Variable = Variable::boolean_parameter("limits_enabled", LIMITS.enabled)
    .describe("Clamp the inputs to the actuator limits");
pub const GRASP_ENABLED: Variable = Variable::boolean_parameter("grasp_enabled", false)
    .describe("Grasp an object of mass m_o at the end effector at t_g");
pub const NOISE_ENABLED: Variable = Variable::boolean_parameter("noise_enabled", false)
    .describe("Add Gaussian noise to the *_meas outputs");
pub const SAMPLING_ENABLED: Variable = Variable::boolean_parameter("sampling_enabled", false)
    .describe("Sample and hold the *_meas outputs at rate_pos and rate_att");
pub const GRASPED: Variable =
    Variable::boolean_output("grasped").describe("The object is held (true from t_g on)");

pub const TAU_JOINT: Variable = input(
    "tau_joint",
    "N.m",
    "Joint torque on the link from an external device, reacted on the PVTOL \
     (external_joint only; not limited by tau_max)",
);
pub const JOINT_STIFFNESS: Variable = Variable::real_input("joint_stiffness", 0.0)
    .unit("N.m/rad")
    .min(0.0)
    .describe(
        "The device's stiffness at the step's start: tau_joint is extrapolated through it \
         over the step (external_joint only; 0 holds it)",
    );
pub const EXTERNAL_JOINT: Variable = Variable::boolean_parameter("external_joint", false).describe(
    "true: the joint torque is the tau_joint input (e.g. QbmoveVSA), tau is unused; \
         needs elastic_joint = false",
);

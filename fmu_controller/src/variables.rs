//! AerialArmController's interface: every variable, once. Names, units and defaults are the
//! contract of `docs/interface.md`; the model parameters mirror the plant's (same
//! names, Table I defaults) because they are the controller's belief about that plant.

mod knowns;
pub mod vr;

use aerial_arm::control::config::{
    ControllerConfig, DEFAULT_LC_POLES, DEFAULT_TG_POLES, DEFAULT_U_T_FLOOR,
};
use aerial_arm::params::{G_NOMINAL, JM_NOMINAL};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Variable};

/// The defaults of the trajectory parameters: the report's scenarios (`control::reference`).
const NOMINAL: ControllerConfig = ControllerConfig::nominal(false);

/// Every input the control law reads at the same instant: u_r (and τ in Case-E) depend on
/// all of them directly; the references only matter with `trajectory` = 3, but the
/// declaration is static.
const ALL_INPUTS: &[&str] = &[
    "x1",
    "z1",
    "theta1",
    "theta12",
    "theta1m",
    "x1_dot",
    "z1_dot",
    "theta1_dot",
    "theta12_dot",
    "theta1m_dot",
    "x1_ref",
    "z1_ref",
    "theta12_ref",
];

static VARIABLES: [Variable; 58] = [
    input(
        "x1",
        vr::X1,
        "m",
        "Measured PVTOL CoM position, forward (wire x1_meas)",
    ),
    input(
        "z1",
        vr::Z1,
        "m",
        "Measured PVTOL CoM position, down (wire z1_meas)",
    ),
    input("theta1", vr::THETA1, "rad", "Measured PVTOL attitude"),
    input(
        "theta12",
        vr::THETA12,
        "rad",
        "Measured absolute link angle",
    ),
    input(
        "theta1m",
        vr::THETA1M,
        "rad",
        "Measured absolute motor angle (Case-E; ignored in Case-R)",
    ),
    input(
        "x1_dot",
        vr::X1_DOT,
        "m/s",
        "Measured PVTOL velocity, forward",
    ),
    input("z1_dot", vr::Z1_DOT, "m/s", "Measured PVTOL velocity, down"),
    input(
        "theta1_dot",
        vr::THETA1_DOT,
        "rad/s",
        "Measured PVTOL angular rate",
    ),
    input(
        "theta12_dot",
        vr::THETA12_DOT,
        "rad/s",
        "Measured link angular rate",
    ),
    input(
        "theta1m_dot",
        vr::THETA1M_DOT,
        "rad/s",
        "Measured motor angular rate (Case-E; ignored in Case-R)",
    ),
    input(
        "x1_ref",
        vr::X1_REF,
        "m",
        "Reference for x1 (trajectory = 3)",
    ),
    input(
        "z1_ref",
        vr::Z1_REF,
        "m",
        "Reference for z1 (trajectory = 3)",
    ),
    input(
        "theta12_ref",
        vr::THETA12_REF,
        "rad",
        "Reference for theta12 (trajectory = 3)",
    ),
    output(
        "u_t",
        vr::U_T,
        "N",
        "Thrust command: a controller state (two integrators), no direct feedthrough",
    )
    .initial_depends_on(knowns::U_T),
    output("u_r", vr::U_R, "N.m", "PVTOL torque command")
        .initial_depends_on(knowns::U_R)
        .depends_on(ALL_INPUTS),
    output(
        "tau",
        vr::TAU,
        "N.m",
        "Motor torque command (a controller state in Case-R, direct in Case-E)",
    )
    .initial_depends_on(knowns::TAU)
    .depends_on(ALL_INPUTS),
    output("x1_d", vr::X1_D, "m", "Desired x1 (TG output)").initial_depends_on(knowns::X1_D),
    output("z1_d", vr::Z1_D, "m", "Desired z1 (TG output)").initial_depends_on(knowns::Z1_D),
    output(
        "theta12_d",
        vr::THETA12_D,
        "rad",
        "Desired theta12 (TG output)",
    )
    .initial_depends_on(knowns::THETA12_D),
    param(
        "g",
        vr::G,
        G_NOMINAL,
        "m/s2",
        "Model: gravity (along +z, down)",
    ),
    non_negative(
        "m1",
        vr::M1,
        1.0,
        "kg",
        "Model: PVTOL body mass (must be positive)",
    ),
    non_negative(
        "mm",
        vr::MM,
        0.2,
        "kg",
        "Model: motor stator mass, at the PVTOL CoM",
    ),
    non_negative(
        "m2",
        vr::M2,
        0.3,
        "kg",
        "Model: link mass (must be positive)",
    ),
    non_negative(
        "J1",
        vr::J1,
        0.028,
        "kg.m2",
        "Model: PVTOL inertia (must be positive)",
    ),
    non_negative(
        "J2",
        vr::J2,
        aerial_arm::params::J2_NOMINAL,
        "kg.m2",
        "Model: link inertia about its CoM (must be positive)",
    ),
    non_negative(
        "Jm",
        vr::JM,
        JM_NOMINAL,
        "kg.m2",
        "Model: rotor inertia reflected through the gearbox (must be positive)",
    ),
    param(
        "d2x",
        vr::D2X,
        0.0,
        "m",
        "Model: joint to link CoM, link frame, x",
    ),
    param(
        "d2z",
        vr::D2Z,
        0.2,
        "m",
        "Model: joint to link CoM, link frame, z",
    ),
    param(
        "dex",
        vr::DEX,
        0.0,
        "m",
        "Model: link CoM to end effector, link frame, x",
    ),
    param(
        "dez",
        vr::DEZ,
        0.2,
        "m",
        "Model: link CoM to end effector, link frame, z",
    ),
    param(
        "dGx",
        vr::DGX,
        0.01,
        "m",
        "Model: PVTOL CoM to thrust point, x",
    ),
    param(
        "dGz",
        vr::DGZ,
        0.05,
        "m",
        "Model: PVTOL CoM to thrust point, z (no planar effect)",
    ),
    non_negative(
        "ke",
        vr::KE,
        8.0,
        "N.m/rad",
        "Model: joint stiffness, Case-E only (must be positive there)",
    ),
    param(
        "t_g",
        vr::T_G,
        NOMINAL.t_g,
        "s",
        "Grasp instant: model switch (known_object_mass) and timing of trajectory 1",
    ),
    non_negative(
        "m_o",
        vr::M_O,
        NOMINAL.m_o,
        "kg",
        "Object mass assumed when known_object_mass",
    ),
    non_negative(
        "osc_period",
        vr::OSC_PERIOD,
        NOMINAL.oscillation.period,
        "s",
        "Trajectory 2: period of the theta12 sinusoid (must be positive)",
    ),
    param(
        "osc_amplitude",
        vr::OSC_AMPLITUDE,
        NOMINAL.oscillation.amplitude,
        "rad",
        "Trajectory 2: amplitude of the desired theta12 after the ramp",
    ),
    param(
        "osc_peak_time",
        vr::OSC_PEAK_TIME,
        NOMINAL.oscillation.peak_time,
        "s",
        "Trajectory 2: theta12_d = theta12_d0 + a(t) cos(2 pi (t - osc_peak_time) / \
         osc_period); the default is where the report's Figs. 5-6 have a peak",
    ),
    non_negative(
        "osc_ramp",
        vr::OSC_RAMP,
        NOMINAL.oscillation.ramp,
        "s",
        "Trajectory 2: the amplitude grows linearly from 0 over this time from t = 0",
    ),
    param(
        "x1_d0",
        vr::X1_D0,
        0.0,
        "m",
        "Desired start x1 (offset of trajectory 1)",
    ),
    param(
        "z1_d0",
        vr::Z1_D0,
        0.0,
        "m",
        "Desired start z1 (offset of trajectory 1)",
    ),
    param(
        "theta12_d0",
        vr::THETA12_D0,
        0.0,
        "rad",
        "Desired start theta12 (offset of trajectories 1 and 2)",
    ),
    param(
        "grasp_x_travel",
        vr::GRASP_X_TRAVEL,
        NOMINAL.grasp_shape.x_travel,
        "m",
        "Trajectory 1: x1 step at t = 0, shaped by the report's TG (pole -1.886 rad/s)",
    ),
    param(
        "grasp_z_amplitude",
        vr::GRASP_Z_AMPLITUDE,
        NOMINAL.grasp_shape.z_amplitude,
        "m",
        "Trajectory 1: z1 plateau (down) from t = 0 to t_g, shaped by a TG pole -5 rad/s",
    ),
    param(
        "grasp_theta12_amplitude",
        vr::GRASP_THETA12_AMPLITUDE,
        NOMINAL.grasp_shape.theta12_amplitude,
        "rad",
        "Trajectory 1: theta12 plateau from t = 0 (TG pole -5 rad/s), held through t_g",
    ),
    param(
        "grasp_z_after",
        vr::GRASP_Z_AFTER,
        NOMINAL.grasp_shape.z_after,
        "m",
        "Trajectory 1: z1 plateau from t_g on (negative: up), shaped by a TG pole -5 rad/s",
    ),
    param(
        "lc_pole_x1",
        vr::LC_POLE_X1,
        DEFAULT_LC_POLES[0],
        "1/s",
        LC_X1,
    ),
    param(
        "lc_pole_z1",
        vr::LC_POLE_Z1,
        DEFAULT_LC_POLES[1],
        "1/s",
        LC_Z1,
    ),
    param(
        "lc_pole_theta12",
        vr::LC_POLE_THETA12,
        DEFAULT_LC_POLES[2],
        "1/s",
        LC_THETA12,
    ),
    param(
        "tg_pole_x1",
        vr::TG_POLE_X1,
        DEFAULT_TG_POLES[0],
        "1/s",
        TG_X1,
    ),
    param(
        "tg_pole_z1",
        vr::TG_POLE_Z1,
        DEFAULT_TG_POLES[1],
        "1/s",
        TG_Z1,
    ),
    param(
        "tg_pole_theta12",
        vr::TG_POLE_THETA12,
        DEFAULT_TG_POLES[2],
        "1/s",
        TG_THETA12,
    ),
    non_negative(
        "u_t_floor",
        vr::U_T_FLOOR,
        DEFAULT_U_T_FLOOR,
        "N",
        "Below this |u_t| the decoupling matrix is regularized (must be positive)",
    ),
    Variable::integer_parameter("trajectory", vr::TRAJECTORY, 0)
        .min(0.0)
        .max(3.0)
        .describe(
            "0 hold the desired start pose, 1 aerial grasp, 2 link oscillation, 3 follow *_ref",
        ),
    Variable::boolean_parameter("elastic_joint", vr::ELASTIC_JOINT, false)
        .describe("Model: false rigid joint (Case-R), true elastic joint (Case-E)"),
    Variable::boolean_parameter("known_object_mass", vr::KNOWN_OBJECT_MASS, false)
        .describe("Switch the model to the post-grasp parameters (m_o) at t_g"),
    Variable::boolean_output("thrust_floor_active", vr::THRUST_FLOOR_ACTIVE)
        .initial_depends_on(knowns::THRUST_FLOOR_ACTIVE)
        .describe("|u_t| < u_t_floor: the linearization is regularized, not exact"),
    Variable::boolean_parameter("zoh_compensation", vr::ZOH_COMPENSATION, true).describe(
        "Output each plant input's mean over the coming step (taken as long as the last one) \
         and advance the controller's integrators along the extrapolated law, so that a \
         plant holding the inputs sees the continuous law to second order in the step; \
         false: the law's values at t (first order)",
    ),
];

// Pole descriptions (poles are locations s in the complex plane, hence 1/s).
const LC_X1: &str = "LC pole (multiplicity 4) of the x1 error dynamics; must be negative";
const LC_Z1: &str = "LC pole (multiplicity 4) of the z1 error dynamics; must be negative";
const LC_THETA12: &str = "LC pole (multiplicity 4) of the theta12 error dynamics; must be negative";
const TG_X1: &str = "TG pole (multiplicity 4) of the x1 reference filter; must be negative";
const TG_Z1: &str = "TG pole (multiplicity 4) of the z1 reference filter; must be negative";
const TG_THETA12: &str =
    "TG pole (multiplicity 4) of the theta12 reference filter; must be negative";

pub static INFO: ModelInfo = ModelInfo {
    model_name: "AerialArmController",
    model_identifier: "AerialArmController",
    description: "Exact linearization by dynamic feedback of a planar VTOL with a rigid- or \
                  elastic-joint arm (Yuksel, Staub, Franchi 2016): HOD, TG, LC and DFL of \
                  the report's Fig. 1",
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

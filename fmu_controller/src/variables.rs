//! AerialArmController's interface: every variable, once. Names, units and defaults are the
//! contract of `docs/interface.md`; the model parameters mirror the plant's (same
//! names, Table I defaults) because they are the controller's belief about that plant.

mod knowns;

use aerial_arm::control::config::{ControllerConfig, LC_POLE_NAMES, TG_POLE_NAMES};
use aerial_arm::control::zoh::COMPENSATION_BY_DEFAULT;
use aerial_arm::control::{MEASUREMENT_NAMES, REFERENCE_NAMES};
use aerial_arm::params::{MODEL_PARAMETER_NAMES, Params};
use model_description::declare::{input, non_negative, output, param};
use model_description::{ModelDescription, ModelInfo, Reals, Variable, variables};

/// Every default: Table I's model, the report's scenarios (`control::reference`), the
/// documented poles and floor.
const NOMINAL: ControllerConfig = ControllerConfig::nominal(false);
const M: Params = NOMINAL.model;

/// Every input the control law reads at the same instant: u_r (and τ in Case-E) depend on
/// all of them directly; the references only matter with `trajectory` = 3, but the
/// declaration is static.
const ALL_INPUTS: &[&str] = &aerial_arm::control::CONTROLLER_INPUT_NAMES;

variables! {
    /// The table, in `ModelVariables` order.
    static VARIABLES;
    X1: Real = input("x1", "m", "Measured PVTOL CoM position, forward (wire x1_meas)"),
    Z1: Real = input("z1", "m", "Measured PVTOL CoM position, down (wire z1_meas)"),
    THETA1: Real = input("theta1", "rad", "Measured PVTOL attitude"),
    THETA12: Real = input("theta12", "rad", "Measured absolute link angle"),
    THETA1M: Real = input("theta1m", "rad", "Measured absolute motor angle (Case-E; ignored in Case-R)"),
    X1_DOT: Real = input("x1_dot", "m/s", "Measured PVTOL velocity, forward"),
    Z1_DOT: Real = input("z1_dot", "m/s", "Measured PVTOL velocity, down"),
    THETA1_DOT: Real = input("theta1_dot", "rad/s", "Measured PVTOL angular rate"),
    THETA12_DOT: Real = input("theta12_dot", "rad/s", "Measured link angular rate"),
    THETA1M_DOT: Real = input("theta1m_dot", "rad/s", "Measured motor angular rate (Case-E; ignored in Case-R)"),
    X1_REF: Real = input("x1_ref", "m", "Reference for x1 (trajectory = 3)"),
    Z1_REF: Real = input("z1_ref", "m", "Reference for z1 (trajectory = 3)"),
    THETA12_REF: Real = input("theta12_ref", "rad", "Reference for theta12 (trajectory = 3)"),
    U_T: Real = output("u_t", "N", "Thrust command: a controller state (two integrators), no direct feedthrough")
        .initial_depends_on(knowns::U_T),
    U_R: Real = output("u_r", "N.m", "PVTOL torque command")
        .initial_depends_on(knowns::U_R)
        .depends_on(ALL_INPUTS),
    TAU: Real = output("tau", "N.m", "Motor torque command (a controller state in Case-R, direct in Case-E)")
        .initial_depends_on(knowns::TAU)
        .depends_on(ALL_INPUTS),
    X1_D: Real = output("x1_d", "m", "Desired x1 (TG output)").initial_depends_on(knowns::X1_D),
    Z1_D: Real = output("z1_d", "m", "Desired z1 (TG output)").initial_depends_on(knowns::Z1_D),
    THETA12_D: Real = output("theta12_d", "rad", "Desired theta12 (TG output)")
        .initial_depends_on(knowns::THETA12_D),
    G: Real = param("g", M.g, "m/s2", "Model: gravity (along +z, down)"),
    M1: Real = non_negative("m1", M.m1, "kg", "Model: PVTOL body mass (must be positive)"),
    MM: Real = non_negative("mm", M.mm, "kg", "Model: motor stator mass, at the PVTOL CoM"),
    M2: Real = non_negative("m2", M.m2, "kg", "Model: link mass (must be positive)"),
    J1: Real = non_negative("J1", M.j1, "kg.m2", "Model: PVTOL inertia (must be positive)"),
    J2: Real = non_negative("J2", M.j2, "kg.m2", "Model: link inertia about its CoM (must be positive)"),
    JM: Real = non_negative("Jm", M.jm, "kg.m2", "Model: rotor inertia reflected through the gearbox (must be positive)"),
    D2X: Real = param("d2x", M.d2x, "m", "Model: joint to link CoM, link frame, x"),
    D2Z: Real = param("d2z", M.d2z, "m", "Model: joint to link CoM, link frame, z"),
    DEX: Real = param("dex", M.dex, "m", "Model: link CoM to end effector, link frame, x"),
    DEZ: Real = param("dez", M.dez, "m", "Model: link CoM to end effector, link frame, z"),
    DGX: Real = param("dGx", M.dgx, "m", "Model: PVTOL CoM to thrust point, x"),
    DGZ: Real = param("dGz", M.dgz, "m", "Model: PVTOL CoM to thrust point, z (no planar effect)"),
    KE: Real = non_negative("ke", M.ke, "N.m/rad", "Model: joint stiffness, Case-E only (must be positive there)"),
    T_G: Real = param("t_g", NOMINAL.t_g, "s", "Grasp instant: model switch (known_object_mass) and timing of trajectory 1"),
    M_O: Real = non_negative("m_o", NOMINAL.m_o, "kg", "Object mass assumed when known_object_mass"),
    OSC_PERIOD: Real = non_negative("osc_period", NOMINAL.oscillation.period, "s", "Trajectory 2: period of the theta12 sinusoid (must be positive)"),
    OSC_AMPLITUDE: Real = param("osc_amplitude", NOMINAL.oscillation.amplitude, "rad", "Trajectory 2: amplitude of the desired theta12 after the ramp"),
    OSC_RAMP: Real = non_negative("osc_ramp", NOMINAL.oscillation.ramp, "s", "Trajectory 2: the amplitude grows linearly from 0 over this time from t = 0"),
    X1_D0: Real = param("x1_d0", NOMINAL.desired_start[0], "m", "Desired start x1 (offset of trajectory 1)"),
    Z1_D0: Real = param("z1_d0", NOMINAL.desired_start[1], "m", "Desired start z1 (offset of trajectory 1)"),
    THETA12_D0: Real = param("theta12_d0", NOMINAL.desired_start[2], "rad", "Desired start theta12 (offset of trajectories 1 and 2)"),
    GRASP_X_TRAVEL: Real = param("grasp_x_travel", NOMINAL.grasp_shape.x_travel, "m", "Trajectory 1: x1 step at t = 0, shaped by the report's TG (pole -1.886 rad/s)"),
    GRASP_Z_AMPLITUDE: Real = param("grasp_z_amplitude", NOMINAL.grasp_shape.z_amplitude, "m", "Trajectory 1: z1 plateau (down) from t = 0 to t_g, shaped by a TG pole -5 rad/s"),
    GRASP_THETA12_AMPLITUDE: Real = param("grasp_theta12_amplitude", NOMINAL.grasp_shape.theta12_amplitude, "rad", "Trajectory 1: theta12 plateau from t = 0 (TG pole -5 rad/s), held through t_g"),
    LC_POLE_X1: Real = param("lc_pole_x1", NOMINAL.lc_poles[0], "1/s", LC_X1),
    LC_POLE_Z1: Real = param("lc_pole_z1", NOMINAL.lc_poles[1], "1/s", LC_Z1),
    LC_POLE_THETA12: Real = param("lc_pole_theta12", NOMINAL.lc_poles[2], "1/s", LC_THETA12),
    TG_POLE_X1: Real = param("tg_pole_x1", NOMINAL.tg_poles[0], "1/s", TG_X1),
    TG_POLE_Z1: Real = param("tg_pole_z1", NOMINAL.tg_poles[1], "1/s", TG_Z1),
    TG_POLE_THETA12: Real = param("tg_pole_theta12", NOMINAL.tg_poles[2], "1/s", TG_THETA12),
    U_T_FLOOR: Real = non_negative("u_t_floor", NOMINAL.u_t_floor, "N", "Below this |u_t| the decoupling matrix is regularized (must be positive)"),
    // Added after the first release: at the end of the Reals, so that the others keep
    // their value references (51 and 52 as released).
    GRASP_Z_AFTER: Real = param("grasp_z_after", NOMINAL.grasp_shape.z_after, "m", "Trajectory 1: z1 plateau from t_g on (negative: up), shaped by a TG pole -5 rad/s"),
    OSC_PEAK_TIME: Real = param("osc_peak_time", NOMINAL.oscillation.peak_time, "s", "Trajectory 2: theta12_d = theta12_d0 + a(t) cos(2 pi (t - osc_peak_time) / \
         osc_period); the default is where the report's Figs. 5-6 have a peak"),
    TRAJECTORY: Integer = Variable::integer_parameter("trajectory", NOMINAL.trajectory as i32)
        .min(0.0)
        .max(3.0)
        .describe("0 hold the desired start pose, 1 aerial grasp, 2 link oscillation, 3 follow *_ref"),
    ELASTIC_JOINT: Boolean = Variable::boolean_parameter("elastic_joint", M.elastic_joint)
        .describe("Model: false rigid joint (Case-R), true elastic joint (Case-E)"),
    KNOWN_OBJECT_MASS: Boolean = Variable::boolean_parameter("known_object_mass", NOMINAL.known_object_mass)
        .describe("Switch the model to the post-grasp parameters (m_o) at t_g"),
    THRUST_FLOOR_ACTIVE: Boolean = Variable::boolean_output("thrust_floor_active")
        .initial_depends_on(knowns::THRUST_FLOOR_ACTIVE)
        .describe("|u_t| < u_t_floor: the linearization is regularized, not exact"),
    ZOH_COMPENSATION: Boolean = Variable::boolean_parameter("zoh_compensation", COMPENSATION_BY_DEFAULT).describe(
        "Output each plant input's mean over the coming step (taken as long as the last one) \
         and advance the controller's integrators along the extrapolated law, so that a \
         plant holding the inputs sees the continuous law to second order in the step; \
         false: the law's values at t (first order)",
    ),
}

/// The measured state, as the controller's `meas` arrays hold it.
pub const MEASURED: Reals<10> = Reals::span(X1, THETA1M_DOT).named(&VARIABLES, MEASUREMENT_NAMES);
/// The references of trajectory 3, as the `refs` arrays hold them.
pub const REFERENCES: Reals<3> =
    Reals::span(X1_REF, THETA12_REF).named(&VARIABLES, REFERENCE_NAMES);
/// The plant inputs, then the desired flat outputs (as `ControlOutputs` holds them).
pub const COMMANDS: Reals<3> = Reals::span(U_T, TAU);
pub const DESIRED: Reals<3> = Reals::span(X1_D, THETA12_D);
/// The controller's model, in `Params::from_array` order.
pub const MODEL: Reals<14> = Reals::span(G, KE).named(&VARIABLES, MODEL_PARAMETER_NAMES);
pub const DESIRED_START: Reals<3> = Reals::span(X1_D0, THETA12_D0);
pub const LC_POLES: Reals<3> =
    Reals::span(LC_POLE_X1, LC_POLE_THETA12).named(&VARIABLES, LC_POLE_NAMES);
pub const TG_POLES: Reals<3> =
    Reals::span(TG_POLE_X1, TG_POLE_THETA12).named(&VARIABLES, TG_POLE_NAMES);

// Pole descriptions (poles are locations s in the complex plane, hence 1/s).
const LC_X1: &str = "LC pole (multiplicity 4) of the x1 error dynamics; must be negative";
const LC_Z1: &str = "LC pole (multiplicity 4) of the z1 error dynamics; must be negative";
const LC_THETA12: &str = "LC pole (multiplicity 4) of the theta12 error dynamics; must be negative";
const TG_X1: &str = "TG pole (multiplicity 4) of the x1 reference filter; must be negative";
const TG_Z1: &str = "TG pole (multiplicity 4) of the z1 reference filter; must be negative";
const TG_THETA12: &str =
    "TG pole (multiplicity 4) of the theta12 reference filter; must be negative";

pub static INFO: ModelInfo = fmi_export::project_info(
    "AerialArmController",
    "Exact linearization by dynamic feedback of a planar VTOL with a rigid- or elastic-joint \
     arm (Yuksel, Staub, Franchi 2016): HOD, TG, LC and DFL of the report's Fig. 1",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

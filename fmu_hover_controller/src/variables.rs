//! AerialArmHoverController's interface: the controller contract of
//! `docs/interface.md` (the same inputs, outputs and shared parameters as
//! AerialArmController, with the same names, units and defaults), plus its own LQR weights.

mod knowns;

use aerial_arm::control::ControllerConfig;
use aerial_arm::hover::lqr::{INPUT_WEIGHT_NAMES, STATE_WEIGHT_NAMES};
use aerial_arm::params::MODEL_PARAMETER_NAMES;
use model_description::declare::param;
use model_description::{ModelDescription, ModelInfo, Reals, Variable, variables};

use aerial_arm::hover::lqr::DEFAULT_WEIGHTS;

/// The ten measured-state inputs, in the order of the plant's `*_meas` outputs.
pub use aerial_arm::control::MEASUREMENT_NAMES as STATE;

const fn state_input(i: usize, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_input(STATE[i], 0.0)
        .unit(unit)
        .describe(what)
}

/// u = u*(θ12_d) − K (x − x_d) reads every state input at the same instant.
const fn command(name: &'static str, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_output(name)
        .unit(unit)
        .describe(what)
        .depends_on(&STATE)
        .initial_depends_on(knowns::COMMAND)
}

const fn desired(name: &'static str, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_output(name).unit(unit).describe(what)
}

const NOMINAL: ControllerConfig = ControllerConfig::nominal(false);

const W: aerial_arm::hover::lqr::Weights = DEFAULT_WEIGHTS;
const M: aerial_arm::params::Params = NOMINAL.model;

variables! {
    /// The table, in `ModelVariables` order.
    static VARIABLES;
    X1: Real = state_input(0, "m", "Measured x1 (wire from the plant's x1_meas)"),
    Z1: Real = state_input(1, "m", "Measured z1 (wire from z1_meas)"),
    THETA1: Real = state_input(2, "rad", "Measured theta1 (wire from theta1_meas)"),
    THETA12: Real = state_input(3, "rad", "Measured theta12 (wire from theta12_meas)"),
    THETA1M: Real = state_input(4, "rad", "Measured theta1m (wire from theta1m_meas; unused in Case-R)"),
    X1_DOT: Real = state_input(5, "m/s", "Measured x1_dot (wire from x1_dot_meas)"),
    Z1_DOT: Real = state_input(6, "m/s", "Measured z1_dot (wire from z1_dot_meas)"),
    THETA1_DOT: Real = state_input(7, "rad/s", "Measured theta1_dot (wire from theta1_dot_meas)"),
    THETA12_DOT: Real = state_input(8, "rad/s", "Measured theta12_dot (wire from theta12_dot_meas)"),
    THETA1M_DOT: Real = state_input(
            9,
            "rad/s",
            "Measured theta1m_dot (wire from theta1m_dot_meas; unused in Case-R)",
        ),
    X1_REF: Real = Variable::real_input("x1_ref", 0.0)
            .unit("m")
            .describe("Reference x1, followed through the TG when trajectory = 3"),
    Z1_REF: Real = Variable::real_input("z1_ref", 0.0)
            .unit("m")
            .describe("Reference z1, followed through the TG when trajectory = 3"),
    THETA12_REF: Real = Variable::real_input("theta12_ref", 0.0)
            .unit("rad")
            .describe("Reference theta12, followed through the TG when trajectory = 3"),
    U_T: Real = command("u_t", "N", "Thrust command (wire to the plant's u_t)"),
    U_R: Real = command("u_r", "N.m", "PVTOL torque command (wire to u_r)"),
    TAU: Real = command("tau", "N.m", "Motor torque command (wire to tau)"),
    X1_D: Real = desired("x1_d", "m", "Desired x1 (TG output)").initial_depends_on(knowns::X1_D),
    Z1_D: Real = desired("z1_d", "m", "Desired z1 (TG output)").initial_depends_on(knowns::Z1_D),
    THETA12_D: Real = desired("theta12_d", "rad", "Desired theta12 (TG output)").initial_depends_on(knowns::THETA12_D),
    G: Real = param("g", M.g, "m/s2", "Gravity (the controller's model)"),
    M1: Real = param("m1", M.m1, "kg", "PVTOL body mass (the controller's model)"),
    MM: Real = param("mm", M.mm, "kg", "Motor stator mass (the controller's model)"),
    M2: Real = param("m2", M.m2, "kg", "Link mass (the controller's model)"),
    J1: Real = param("J1", M.j1, "kg.m2", "PVTOL inertia (the controller's model)"),
    J2: Real = param("J2", M.j2, "kg.m2", "Link inertia about its CoM (the controller's model)"),
    JM: Real = param("Jm", M.jm, "kg.m2", "Reflected rotor inertia (the controller's model)"),
    D2X: Real = param("d2x", M.d2x, "m", "Joint to link CoM, x (the controller's model)"),
    D2Z: Real = param("d2z", M.d2z, "m", "Joint to link CoM, z (the controller's model)"),
    DEX: Real = param("dex", M.dex, "m", "Link CoM to end effector, x (the controller's model)"),
    DEZ: Real = param("dez", M.dez, "m", "Link CoM to end effector, z (the controller's model)"),
    DGX: Real = param("dGx", M.dgx, "m", "CoM to thrust point, x (the controller's model)"),
    DGZ: Real = param("dGz", M.dgz, "m", "CoM to thrust point, z (no planar effect)"),
    KE: Real = param("ke", M.ke, "N.m/rad", "Joint stiffness, Case-E (the controller's model)"),
    T_G: Real = param("t_g", NOMINAL.t_g, "s", "Grasp instant: model switch (when known_object_mass) and timing of trajectory 1"),
    M_O: Real = param("m_o", NOMINAL.m_o, "kg", "Object mass assumed from t_g when known_object_mass"),
    OSC_PERIOD: Real = param("osc_period", NOMINAL.oscillation.period, "s", "Period of the trajectory-2 link oscillation"),
    OSC_AMPLITUDE: Real = param("osc_amplitude", NOMINAL.oscillation.amplitude, "rad", "Amplitude of the desired theta12 oscillation after the ramp"),
    OSC_RAMP: Real = param("osc_ramp", NOMINAL.oscillation.ramp, "s", "The oscillation amplitude ramps up from 0 over this time"),
    X1_D0: Real = param("x1_d0", 0.0, "m", "Desired start x1 (held by trajectory 0; offset of trajectory 1)"),
    Z1_D0: Real = param("z1_d0", 0.0, "m", "Desired start z1"),
    THETA12_D0: Real = param("theta12_d0", 0.0, "rad", "Desired start theta12; the LQR is designed about hover at this link angle"),
    GRASP_X_TRAVEL: Real = param("grasp_x_travel", NOMINAL.grasp_shape.x_travel, "m", "Trajectory 1: x1 step at t = 0 (the report's TG, pole -1.886 rad/s)"),
    GRASP_Z_AMPLITUDE: Real = param("grasp_z_amplitude", NOMINAL.grasp_shape.z_amplitude, "m", "Trajectory 1: z1 plateau (down) from t = 0 to t_g"),
    GRASP_THETA12_AMPLITUDE: Real = param("grasp_theta12_amplitude", NOMINAL.grasp_shape.theta12_amplitude, "rad", "Trajectory 1: theta12 plateau from t = 0, held through t_g"),
    TG_POLE_X1: Real = param("tg_pole_x1", NOMINAL.tg_poles[0], "rad/s", "TG pole for x1 (multiplicity four, negative)"),
    TG_POLE_Z1: Real = param("tg_pole_z1", NOMINAL.tg_poles[1], "rad/s", "TG pole for z1 (multiplicity four, negative)"),
    TG_POLE_THETA12: Real = param("tg_pole_theta12", NOMINAL.tg_poles[2], "rad/s", "TG pole for theta12 (multiplicity four, negative)"),
    LQR_MAX_X1: Real = param("lqr_max_x1", W.state[0], "m", "LQR: acceptable x1 deviation (weight 1/value^2)"),
    LQR_MAX_Z1: Real = param("lqr_max_z1", W.state[1], "m", "LQR: acceptable z1 deviation"),
    LQR_MAX_THETA1: Real = param("lqr_max_theta1", W.state[2], "rad", "LQR: acceptable theta1 deviation"),
    LQR_MAX_THETA12: Real = param("lqr_max_theta12", W.state[3], "rad", "LQR: acceptable theta12 deviation"),
    LQR_MAX_THETA1M: Real = param("lqr_max_theta1m", W.state[4], "rad", "LQR: acceptable theta1m deviation (Case-E)"),
    LQR_MAX_X1_DOT: Real = param("lqr_max_x1_dot", W.state[5], "m/s", "LQR: acceptable x1_dot deviation"),
    LQR_MAX_Z1_DOT: Real = param("lqr_max_z1_dot", W.state[6], "m/s", "LQR: acceptable z1_dot deviation"),
    LQR_MAX_THETA1_DOT: Real = param("lqr_max_theta1_dot", W.state[7], "rad/s", "LQR: acceptable theta1_dot deviation"),
    LQR_MAX_THETA12_DOT: Real = param("lqr_max_theta12_dot", W.state[8], "rad/s", "LQR: acceptable theta12_dot deviation"),
    LQR_MAX_THETA1M_DOT: Real = param("lqr_max_theta1m_dot", W.state[9], "rad/s", "LQR: acceptable theta1m_dot deviation (Case-E)"),
    LQR_MAX_U_T: Real = param("lqr_max_u_t", W.input[0], "N", "LQR: acceptable thrust deviation from hover (weight 1/value^2)"),
    LQR_MAX_U_R: Real = param("lqr_max_u_r", W.input[1], "N.m", "LQR: acceptable u_r deviation"),
    LQR_MAX_TAU: Real = param("lqr_max_tau", W.input[2], "N.m", "LQR: acceptable tau deviation"),
    // Added after the first release: at the end of the Reals, so that the others
    // keep their value references.
    GRASP_Z_AFTER: Real = param("grasp_z_after", NOMINAL.grasp_shape.z_after, "m", "Trajectory 1: z1 plateau from t_g on (negative: up)"),
    OSC_PEAK_TIME: Real = param("osc_peak_time", NOMINAL.oscillation.peak_time, "s", "Trajectory 2: an instant of a theta12_d maximum (default: the report's Figs. 5-6)"),
    ELASTIC_JOINT: Boolean = Variable::boolean_parameter("elastic_joint", false)
            .describe("false: rigid joint (Case-R); true: elastic joint (Case-E)"),
    KNOWN_OBJECT_MASS: Boolean = Variable::boolean_parameter("known_object_mass", false)
            .describe("Switch to the gains designed for the model with the object (m_o) at t_g"),
    TRAJECTORY: Integer = Variable::integer_parameter("trajectory", 0).describe(
            "0 hold the start pose, 1 aerial grasp, 2 link oscillation, 3 follow x1_ref, z1_ref, theta12_ref",
        ),
}

/// The measured state, in the order of the plant's `*_meas` outputs.
pub const MEASURED: Reals<10> = Reals::span(X1, THETA1M_DOT).named(&VARIABLES, STATE);
/// The references of trajectory 3.
pub const REFERENCES: Reals<3> = Reals::span(X1_REF, THETA12_REF);
/// The commands, then the desired flat outputs (as `HoverOutputs` holds them).
pub const COMMANDS: Reals<3> = Reals::span(U_T, TAU);
pub const DESIRED: Reals<3> = Reals::span(X1_D, THETA12_D);
/// The controller's model, in `Params::from_array` order.
pub const MODEL: Reals<14> = Reals::span(G, KE).named(&VARIABLES, MODEL_PARAMETER_NAMES);
pub const DESIRED_START: Reals<3> = Reals::span(X1_D0, THETA12_D0);
pub const TG_POLES: Reals<3> = Reals::span(TG_POLE_X1, TG_POLE_THETA12);
pub const LQR_STATE: Reals<10> =
    Reals::span(LQR_MAX_X1, LQR_MAX_THETA1M_DOT).named(&VARIABLES, STATE_WEIGHT_NAMES);
pub const LQR_INPUT: Reals<3> =
    Reals::span(LQR_MAX_U_T, LQR_MAX_TAU).named(&VARIABLES, INPUT_WEIGHT_NAMES);

pub static INFO: ModelInfo = fmi_export::project_info(
    "AerialArmHoverController",
    "Near-hover LQR for the planar VTOL with a rigid- or elastic-joint arm, with the \
     controller interface of AerialArmController: a drop-in replacement and a baseline for \
     exact linearization",
    env!("CARGO_PKG_VERSION"),
);

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

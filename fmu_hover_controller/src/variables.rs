//! AerialArmHoverController's interface: the controller contract of
//! `docs/interface.md` (the same inputs, outputs and shared parameters as
//! AerialArmController, with the same names, units and defaults), plus its own LQR weights.

mod knowns;
pub mod vr;

use aerial_arm::control::ControllerConfig;
use model_description::declare::param;
use model_description::{ModelDescription, ModelInfo, Variable};

use aerial_arm::hover::lqr::DEFAULT_WEIGHTS;

/// The ten measured-state inputs, in the order of the plant's `*_meas` outputs.
pub const STATE: [&str; 10] = [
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
];

const fn state_input(i: usize, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_input(STATE[i], vr::X1 + i as u32, 0.0)
        .unit(unit)
        .describe(what)
}

/// u = u*(θ12_d) − K (x − x_d) reads every state input at the same instant.
const fn command(name: &'static str, vr: u32, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_output(name, vr)
        .unit(unit)
        .describe(what)
        .depends_on(&STATE)
        .initial_depends_on(knowns::COMMAND)
}

const fn desired(name: &'static str, vr: u32, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_output(name, vr).unit(unit).describe(what)
}

const NOMINAL: ControllerConfig = ControllerConfig::nominal(false);

const W: aerial_arm::hover::lqr::Weights = DEFAULT_WEIGHTS;
const M: aerial_arm::params::Params = NOMINAL.model;

static VARIABLES: &[Variable] = &[
    state_input(0, "m", "Measured x1 (wire from the plant's x1_meas)"),
    state_input(1, "m", "Measured z1 (wire from z1_meas)"),
    state_input(2, "rad", "Measured theta1 (wire from theta1_meas)"),
    state_input(3, "rad", "Measured theta12 (wire from theta12_meas)"),
    state_input(4, "rad", "Measured theta1m (wire from theta1m_meas; unused in Case-R)"),
    state_input(5, "m/s", "Measured x1_dot (wire from x1_dot_meas)"),
    state_input(6, "m/s", "Measured z1_dot (wire from z1_dot_meas)"),
    state_input(7, "rad/s", "Measured theta1_dot (wire from theta1_dot_meas)"),
    state_input(8, "rad/s", "Measured theta12_dot (wire from theta12_dot_meas)"),
    state_input(
        9,
        "rad/s",
        "Measured theta1m_dot (wire from theta1m_dot_meas; unused in Case-R)",
    ),
    Variable::real_input("x1_ref", vr::X1_REF, 0.0)
        .unit("m")
        .describe("Reference x1, followed through the TG when trajectory = 3"),
    Variable::real_input("z1_ref", vr::X1_REF + 1, 0.0)
        .unit("m")
        .describe("Reference z1, followed through the TG when trajectory = 3"),
    Variable::real_input("theta12_ref", vr::X1_REF + 2, 0.0)
        .unit("rad")
        .describe("Reference theta12, followed through the TG when trajectory = 3"),
    command("u_t", vr::U_T, "N", "Thrust command (wire to the plant's u_t)"),
    command("u_r", vr::U_R, "N.m", "PVTOL torque command (wire to u_r)"),
    command("tau", vr::TAU, "N.m", "Motor torque command (wire to tau)"),
    desired("x1_d", vr::X1_D, "m", "Desired x1 (TG output)").initial_depends_on(knowns::X1_D),
    desired("z1_d", vr::Z1_D, "m", "Desired z1 (TG output)").initial_depends_on(knowns::Z1_D),
    desired("theta12_d", vr::THETA12_D, "rad", "Desired theta12 (TG output)").initial_depends_on(knowns::THETA12_D),
    param("g", vr::G, M.g, "m/s2", "Gravity (the controller's model)"),
    param("m1", vr::G + 1, M.m1, "kg", "PVTOL body mass (the controller's model)"),
    param("mm", vr::G + 2, M.mm, "kg", "Motor stator mass (the controller's model)"),
    param("m2", vr::G + 3, M.m2, "kg", "Link mass (the controller's model)"),
    param("J1", vr::G + 4, M.j1, "kg.m2", "PVTOL inertia (the controller's model)"),
    param("J2", vr::G + 5, M.j2, "kg.m2", "Link inertia about its CoM (the controller's model)"),
    param("Jm", vr::G + 6, M.jm, "kg.m2", "Reflected rotor inertia (the controller's model)"),
    param("d2x", vr::G + 7, M.d2x, "m", "Joint to link CoM, x (the controller's model)"),
    param("d2z", vr::G + 8, M.d2z, "m", "Joint to link CoM, z (the controller's model)"),
    param("dex", vr::G + 9, M.dex, "m", "Link CoM to end effector, x (the controller's model)"),
    param("dez", vr::G + 10, M.dez, "m", "Link CoM to end effector, z (the controller's model)"),
    param("dGx", vr::G + 11, M.dgx, "m", "CoM to thrust point, x (the controller's model)"),
    param("dGz", vr::G + 12, M.dgz, "m", "CoM to thrust point, z (no planar effect)"),
    param("ke", vr::G + 13, M.ke, "N.m/rad", "Joint stiffness, Case-E (the controller's model)"),
    param("t_g", vr::T_G, NOMINAL.t_g, "s", "Grasp instant: model switch (when known_object_mass) and timing of trajectory 1"),
    param("m_o", vr::M_O, NOMINAL.m_o, "kg", "Object mass assumed from t_g when known_object_mass"),
    param("osc_period", vr::OSC_PERIOD, NOMINAL.oscillation.period, "s", "Period of the trajectory-2 link oscillation"),
    param("osc_amplitude", vr::OSC_AMPLITUDE, NOMINAL.oscillation.amplitude, "rad", "Amplitude of the desired theta12 oscillation after the ramp"),
    param("osc_ramp", vr::OSC_RAMP, NOMINAL.oscillation.ramp, "s", "The oscillation amplitude ramps up from 0 over this time"),
    param("x1_d0", vr::X1_D0, 0.0, "m", "Desired start x1 (held by trajectory 0; offset of trajectory 1)"),
    param("z1_d0", vr::Z1_D0, 0.0, "m", "Desired start z1"),
    param("theta12_d0", vr::THETA12_D0, 0.0, "rad", "Desired start theta12; the LQR is designed about hover at this link angle"),
    param("grasp_x_travel", vr::GRASP_X_TRAVEL, NOMINAL.grasp_shape.x_travel, "m", "Trajectory 1: x1 step at t = 0 (the report's TG, pole -1.886 rad/s)"),
    param("grasp_z_amplitude", vr::GRASP_Z_AMPLITUDE, NOMINAL.grasp_shape.z_amplitude, "m", "Trajectory 1: z1 plateau (down) from t = 0 to t_g"),
    param("grasp_theta12_amplitude", vr::GRASP_THETA12_AMPLITUDE, NOMINAL.grasp_shape.theta12_amplitude, "rad", "Trajectory 1: theta12 plateau from t = 0, held through t_g"),
    param("grasp_z_after", vr::GRASP_Z_AFTER, NOMINAL.grasp_shape.z_after, "m", "Trajectory 1: z1 plateau from t_g on (negative: up)"),
    param("osc_peak_time", vr::OSC_PEAK_TIME, NOMINAL.oscillation.peak_time, "s", "Trajectory 2: an instant of a theta12_d maximum (default: the report's Figs. 5-6)"),
    param("tg_pole_x1", vr::TG_POLE_X1, NOMINAL.tg_poles[0], "rad/s", "TG pole for x1 (multiplicity four, negative)"),
    param("tg_pole_z1", vr::TG_POLE_X1 + 1, NOMINAL.tg_poles[1], "rad/s", "TG pole for z1 (multiplicity four, negative)"),
    param("tg_pole_theta12", vr::TG_POLE_X1 + 2, NOMINAL.tg_poles[2], "rad/s", "TG pole for theta12 (multiplicity four, negative)"),
    param("lqr_max_x1", vr::LQR_MAX_STATE, W.state[0], "m", "LQR: acceptable x1 deviation (weight 1/value^2)"),
    param("lqr_max_z1", vr::LQR_MAX_STATE + 1, W.state[1], "m", "LQR: acceptable z1 deviation"),
    param("lqr_max_theta1", vr::LQR_MAX_STATE + 2, W.state[2], "rad", "LQR: acceptable theta1 deviation"),
    param("lqr_max_theta12", vr::LQR_MAX_STATE + 3, W.state[3], "rad", "LQR: acceptable theta12 deviation"),
    param("lqr_max_theta1m", vr::LQR_MAX_STATE + 4, W.state[4], "rad", "LQR: acceptable theta1m deviation (Case-E)"),
    param("lqr_max_x1_dot", vr::LQR_MAX_STATE + 5, W.state[5], "m/s", "LQR: acceptable x1_dot deviation"),
    param("lqr_max_z1_dot", vr::LQR_MAX_STATE + 6, W.state[6], "m/s", "LQR: acceptable z1_dot deviation"),
    param("lqr_max_theta1_dot", vr::LQR_MAX_STATE + 7, W.state[7], "rad/s", "LQR: acceptable theta1_dot deviation"),
    param("lqr_max_theta12_dot", vr::LQR_MAX_STATE + 8, W.state[8], "rad/s", "LQR: acceptable theta12_dot deviation"),
    param("lqr_max_theta1m_dot", vr::LQR_MAX_STATE + 9, W.state[9], "rad/s", "LQR: acceptable theta1m_dot deviation (Case-E)"),
    param("lqr_max_u_t", vr::LQR_MAX_INPUT, W.input[0], "N", "LQR: acceptable thrust deviation from hover (weight 1/value^2)"),
    param("lqr_max_u_r", vr::LQR_MAX_INPUT + 1, W.input[1], "N.m", "LQR: acceptable u_r deviation"),
    param("lqr_max_tau", vr::LQR_MAX_INPUT + 2, W.input[2], "N.m", "LQR: acceptable tau deviation"),
    Variable::boolean_parameter("elastic_joint", vr::ELASTIC_JOINT, false)
        .describe("false: rigid joint (Case-R); true: elastic joint (Case-E)"),
    Variable::boolean_parameter("known_object_mass", vr::KNOWN_OBJECT_MASS, false)
        .describe("Switch to the gains designed for the model with the object (m_o) at t_g"),
    Variable::integer_parameter("trajectory", vr::TRAJECTORY, 0).describe(
        "0 hold the start pose, 1 aerial grasp, 2 link oscillation, 3 follow x1_ref, z1_ref, theta12_ref",
    ),
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "AerialArmHoverController",
    model_identifier: "AerialArmHoverController",
    description: "Near-hover LQR for the planar VTOL with a rigid- or elastic-joint arm, with \
                  the controller interface of AerialArmController: a drop-in replacement and \
                  a baseline for exact linearization",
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
    variables: VARIABLES,
};

//! The FMUs under test: every FMU of the project. Each comes with the configuration and the input signal of the
//! suite's runs: every optional feature switched on (so a saved and restored FMU state must
//! carry all of it: noise generators, sample-and-hold, a grasp event early in the run) and
//! inputs that keep every variable moving, so a bit lost anywhere shows in the comparison.

use fmi_host::Fmu;
use model_description::ModelDescription;
use std::sync::OnceLock;

/// A value for a parameter, typed like the variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

pub struct Target {
    /// The model name (also the instance-name prefix and the label in reports).
    pub name: &'static str,
    /// The FMU crate, whose `lib<library>.so` is loaded.
    pub library: &'static str,
    pub description: &'static ModelDescription,
    /// The communication step of the suite's runs [s].
    pub step: f64,
    /// Parameters set in Instantiated before every run, by name.
    pub parameters: &'static [(&'static str, Value)],
    /// The inputs the signal drives, by name.
    pub inputs: &'static [&'static str],
    /// The value of input `i` at communication point `k`.
    pub signal: fn(k: usize, i: usize) -> f64,
    /// Parameters for the cheapest run (the one-million-step clock test).
    pub cheap_parameters: &'static [(&'static str, Value)],
    fmu: &'static OnceLock<Fmu>,
}

/// Hover thrust of the nominal plant: (m1 + mm + m2) g = 1.5 kg · 9.81 m/s².
const HOVER_THRUST: f64 = 1.5 * 9.81;

fn plant_signal(k: usize, i: usize) -> f64 {
    let k = k as f64;
    match i {
        0 => HOVER_THRUST + 2.0 * (0.31 * k).sin(),
        1 => 0.05 * (0.7 * k + 1.0).sin(),
        _ => 0.2 * (0.5 * k).sin(),
    }
}

/// A plant's inputs past the planar three (out-of-plane torques, the external joint's):
/// small, so that the short runs stay near hover.
fn plant3d_signal(k: usize, i: usize) -> f64 {
    match i {
        0..=2 => plant_signal(k, i),
        _ => 0.01 * (0.3 * k as f64 + i as f64).sin(),
    }
}

/// A measured state near hover and slowly moving references: what a controller sees.
fn controller_signal(k: usize, i: usize) -> f64 {
    let k = k as f64;
    let phase = i as f64;
    let amplitude = match i {
        0..=4 => 0.02, // positions and angles
        5..=9 => 0.05, // rates
        _ => 0.1,      // references
    };
    amplitude * (0.2 * k + phase).sin()
}

use Value::{Boolean, Integer, Real};

static PLANT_FMU: OnceLock<Fmu> = OnceLock::new();
static CONTROLLER_FMU: OnceLock<Fmu> = OnceLock::new();
static HOVER_FMU: OnceLock<Fmu> = OnceLock::new();
static PLANT_3D_FMU: OnceLock<Fmu> = OnceLock::new();
static PLANE_B_FMU: OnceLock<Fmu> = OnceLock::new();
static QBMOVE_FMU: OnceLock<Fmu> = OnceLock::new();
static BRIDGE_FMU: OnceLock<Fmu> = OnceLock::new();

/// Every optional feature of a plant on (the planar one and the 3D one share them).
const PLANT_PARAMETERS: &[(&str, Value)] = &[
    ("elastic_joint", Boolean(true)),
    ("limits_enabled", Boolean(true)),
    ("grasp_enabled", Boolean(true)),
    ("noise_enabled", Boolean(true)),
    ("sampling_enabled", Boolean(true)),
    ("noise_seed", Integer(-12345)),
    // The grasp in the fifth step, so short runs cross the event.
    ("t_g", Real(0.045)),
    ("integration_step", Real(0.0025)),
];

pub static PLANT: Target = Target {
    name: "AerialArmPlant",
    library: "fmu_plant_cdylib",
    description: &fmu_plant::variables::DESCRIPTION,
    step: 0.01,
    parameters: PLANT_PARAMETERS,
    inputs: &["u_t", "u_r", "tau"],
    signal: plant_signal,
    cheap_parameters: &[("integration_step", Real(0.001))],
    fmu: &PLANT_FMU,
};

/// The configuration of both controllers' runs: the grasp early, so short runs cross it.
const CONTROLLER_PARAMETERS: &[(&str, Value)] = &[
    ("elastic_joint", Boolean(true)),
    ("known_object_mass", Boolean(true)),
    ("trajectory", Integer(1)),
    ("t_g", Real(0.045)),
];

/// The controller interface's inputs: the measured state, then the references.
const CONTROLLER_INPUTS: &[&str] = &aerial_arm::control::CONTROLLER_INPUT_NAMES;

pub static CONTROLLER: Target = Target {
    name: "AerialArmController",
    library: "fmu_controller_cdylib",
    description: &fmu_controller::variables::DESCRIPTION,
    step: 0.01,
    parameters: CONTROLLER_PARAMETERS,
    inputs: CONTROLLER_INPUTS,
    signal: controller_signal,
    cheap_parameters: &[],
    fmu: &CONTROLLER_FMU,
};

/// The near-hover LQR: the controller interface, so the controller's configuration and
/// signal.
pub static HOVER: Target = Target {
    name: "AerialArmHoverController",
    library: "fmu_hover_controller_cdylib",
    description: &fmu_hover_controller::variables::DESCRIPTION,
    step: 0.01,
    parameters: CONTROLLER_PARAMETERS,
    inputs: CONTROLLER_INPUTS,
    signal: controller_signal,
    cheap_parameters: &[],
    fmu: &HOVER_FMU,
};

/// The 3D plant: the planar plant's features and signal, plus small out-of-plane torques.
pub static PLANT_3D: Target = Target {
    name: "AerialArm3DPlant",
    library: "fmu_plant3d_cdylib",
    description: &fmu_plant3d::variables::DESCRIPTION,
    step: 0.01,
    parameters: PLANT_PARAMETERS,
    inputs: &["u_t", "u_r", "tau", "u_roll", "u_yaw"],
    signal: plant3d_signal,
    cheap_parameters: &[("integration_step", Real(0.001))],
    fmu: &PLANT_3D_FMU,
};

/// The out-of-plane controller sees the 3D plant's lateral state near hover and the thrust.
fn plane_b_signal(k: usize, i: usize) -> f64 {
    match i {
        8 => HOVER_THRUST + (0.31 * k as f64).sin(),
        _ => controller_signal(k, i % 10),
    }
}

pub static PLANE_B: Target = Target {
    name: "PlaneBHoverController",
    library: "fmu_plane_b_cdylib",
    description: &fmu_plane_b::variables::DESCRIPTION,
    step: 0.01,
    parameters: &[],
    inputs: &[
        "y1", "y1_dot", "roll", "yaw", "roll_dot", "yaw_dot", "theta1", "theta12", "u_t",
    ],
    signal: plane_b_signal,
    cheap_parameters: &[],
    fmu: &PLANE_B_FMU,
};

/// The actuator's commands inside their bounds (positions within ±π, the preset within
/// 0..0.8 rad, a positive stiffness), and the arm it drives moving near rest.
fn qbmove_signal(k: usize, i: usize) -> f64 {
    let s = (0.2 * k as f64 + i as f64).sin();
    match i {
        0..=2 => 0.3 * s,
        3 => 0.4 + 0.2 * s,
        // stiffness_ref about the default 8, inside the device's range (up to 9.3 N.m/rad).
        4 => 8.0 + 1.0 * s,
        _ => 0.05 * s,
    }
}

/// Noise on, and the stiffness command mode (the default) that reads theta_eq and
/// stiffness_ref.
pub static QBMOVE: Target = Target {
    name: "QbmoveVSA",
    library: "fmu_qbmove_cdylib",
    description: &fmu_qbmove::variables::DESCRIPTION,
    step: 0.01,
    parameters: &[
        ("command_mode", Integer(2)),
        ("noise_enabled", Boolean(true)),
        ("noise_seed", Integer(-12345)),
    ],
    inputs: &[
        "motor_ref_1",
        "motor_ref_2",
        "theta_eq",
        "preset",
        "stiffness_ref",
        "theta12",
        "theta1",
        "theta12_dot",
        "theta1_dot",
    ],
    signal: qbmove_signal,
    cheap_parameters: &[],
    fmu: &QBMOVE_FMU,
};

/// Torques and the arm's measured state, small and moving.
fn bridge_signal(k: usize, i: usize) -> f64 {
    0.05 * (0.2 * k as f64 + i as f64).sin()
}

pub static BRIDGE: Target = Target {
    name: "TorqueToPositionBridge",
    library: "fmu_bridge_cdylib",
    description: &fmu_bridge::variables::DESCRIPTION,
    step: 0.01,
    parameters: &[],
    inputs: &[
        "tau",
        "theta12",
        "theta1",
        "theta12_dot",
        "theta1_dot",
        "u_r",
        "tau_joint",
    ],
    signal: bridge_signal,
    cheap_parameters: &[],
    fmu: &BRIDGE_FMU,
};

/// Every FMU of the project, in report order: a new FMU is one `Target` and one entry here.
pub static TARGETS: [&Target; TARGET_COUNT] = [
    &PLANT,
    &CONTROLLER,
    &HOVER,
    &PLANT_3D,
    &PLANE_B,
    &QBMOVE,
    &BRIDGE,
];

/// How many FMUs the suite runs (the length of [`TARGETS`], for per-FMU tables).
pub const TARGET_COUNT: usize = 7;

impl Target {
    /// The FMU's shared library, loaded once per process.
    pub fn fmu(&self) -> &'static Fmu {
        self.fmu.get_or_init(|| {
            let path = fmi_host::cdylib_path(self.library)
                .unwrap_or_else(|e| panic!("{}: {e}", self.name));
            Fmu::load(path).unwrap_or_else(|e| panic!("{}: {e}", self.name))
        })
    }

    pub fn guid(&self) -> String {
        self.description.guid()
    }

    /// Another FMU (for "a state or GUID of another FMU" cases): the plant's is the
    /// controller, every controller's the plant.
    pub fn other(&self) -> &'static Target {
        if std::ptr::eq(self, &PLANT) {
            &CONTROLLER
        } else {
            &PLANT
        }
    }

    /// The communication point `k` as a host that multiplies computes it: `k · h`.
    pub fn time(&self, k: usize) -> f64 {
        k as f64 * self.step
    }
}

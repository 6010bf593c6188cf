//! What each initial output of the hover controller is computed from at initialization: the
//! groups of knowns its `InitialUnknowns` entries list (checked against the model by
//! perturbation in `tests/initial_dependencies.rs`).
//!
//! At the start the trajectory generator sits at the desired start pose with zero rates, so
//! the desired outputs are that pose. The commands u = u*(θ12_d) − K (x − x_d) read the
//! measured state against that pose; u* and the gain K come from the model (with the object
//! when a known grasp is at the start) and the LQR weights. The law uses no derivative of
//! the desired motion beyond the rates, so neither the trajectory nor its shape, the
//! references or the TG poles enter at t = 0.

use model_description::Knowns;

use super::STATE;

const MODEL: &[&str] = &[
    "elastic_joint",
    "g",
    "m1",
    "mm",
    "m2",
    "J1",
    "J2",
    "Jm",
    "d2x",
    "d2z",
    "dex",
    "dez",
    "dGx",
    "ke",
];
const GRASP_KNOWLEDGE: &[&str] = &["t_g", "m_o", "known_object_mass"];
const START_POSE: &[&str] = &["x1_d0", "z1_d0", "theta12_d0"];

pub const COMMAND: Knowns = &[
    &STATE,
    MODEL,
    GRASP_KNOWLEDGE,
    START_POSE,
    &aerial_arm::hover::lqr::STATE_WEIGHT_NAMES,
    &aerial_arm::hover::lqr::INPUT_WEIGHT_NAMES,
];
pub const X1_D: Knowns = &[&["x1_d0"]];
pub const Z1_D: Knowns = &[&["z1_d0"]];
pub const THETA12_D: Knowns = &[&["theta12_d0"]];

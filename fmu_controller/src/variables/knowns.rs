//! What each initial output of the controller is computed from at initialization: the groups
//! of knowns its `InitialUnknowns` entries list (checked against the model by perturbation in
//! `tests/initial_dependencies.rs`).
//!
//! At the start the trajectory generator sits at the desired start pose, so the desired flat
//! outputs are that pose and nothing else. The commands are the law evaluated there: the
//! measured state and the references against the trajectory's start (its shape matters
//! through the reference the generator is fed at t = 0; the oscillation's amplitude is still
//! zero then and its other parameters do not enter), the controller's model (the grasp
//! knowledge too, since a grasp instant at the start means the post-grasp model) and its
//! gains. The thrust at the start is a controller state set from the model and the measured
//! attitude and link: it depends on fewer knowns than the torques. `dGz` has no effect in the
//! plane and `zoh_compensation` acts from the first step on, so neither appears.

use model_description::Knowns;

const MEASURED: &[&str] = &aerial_arm::control::MEASUREMENT_NAMES;
const REFERENCES: &[&str] = &aerial_arm::control::REFERENCE_NAMES;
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
const TRAJECTORY: &[&str] = &[
    "trajectory",
    "x1_d0",
    "z1_d0",
    "theta12_d0",
    "grasp_x_travel",
    "grasp_z_amplitude",
    "grasp_theta12_amplitude",
];
const GAINS: &[&str] = &[
    "lc_pole_x1",
    "lc_pole_z1",
    "lc_pole_theta12",
    "tg_pole_x1",
    "tg_pole_z1",
    "tg_pole_theta12",
];

/// The thrust state: the model's masses and link geometry (and the spring in Case-E) against
/// the measured attitude and link motion.
pub const U_T: Knowns = &[
    &[
        "elastic_joint",
        "g",
        "m1",
        "mm",
        "m2",
        "J2",
        "d2x",
        "d2z",
        "dex",
        "dez",
        "ke",
    ],
    GRASP_KNOWLEDGE,
    &["theta1", "theta12", "theta1m", "theta12_dot"],
];
/// The PVTOL torque also feels the thrust's regularization near zero thrust.
pub const U_R: Knowns = &[
    MEASURED,
    REFERENCES,
    MODEL,
    GRASP_KNOWLEDGE,
    TRAJECTORY,
    GAINS,
    &["u_t_floor"],
];
pub const TAU: Knowns = &[
    MEASURED,
    REFERENCES,
    MODEL,
    GRASP_KNOWLEDGE,
    TRAJECTORY,
    GAINS,
];
pub const X1_D: Knowns = &[&["x1_d0"]];
pub const Z1_D: Knowns = &[&["z1_d0"]];
pub const THETA12_D: Knowns = &[&["theta12_d0"]];
/// Whether the thrust is under the floor: the floor, and the thrust the rigid-body part of
/// the model asks for (the spring of Case-E does not enter the comparison).
pub const THRUST_FLOOR_ACTIVE: Knowns = &[
    &[
        "u_t_floor",
        "g",
        "m1",
        "mm",
        "m2",
        "d2x",
        "d2z",
        "dex",
        "dez",
    ],
    GRASP_KNOWLEDGE,
    &["theta1", "theta12", "theta12_dot"],
];

//! What each initial output of TorqueToPositionBridge is computed from at initialization:
//! the knowns its `InitialUnknowns` entries list, exactly those whose perturbation changes it
//! (bit for bit) from the bases of `tests/initial_dependencies.rs`, which checks them. The
//! believed rotor starts at `theta1m_0`, `theta1m_dot_0`; the commands add the inputs they
//! depend on directly (`depends_on`) and the identified model and servo parameters they are
//! computed with.

use model_description::Knowns;

const ROTOR: &[&str] = &["theta1m_0", "theta1m_dot_0"];

pub const THETA_EQ: Knowns = &[
    ROTOR,
    &["Jm", "c", "ke", "omega_servo", "zeta_servo"],
    &["tau", "theta1", "theta12", "theta12_dot", "theta1_dot"],
];
pub const STIFFNESS_REF: Knowns = &[&["stiffness_setting"]];
pub const THETA1M_MEAS: Knowns = &[&["theta1m_0"]];
pub const THETA1M_DOT_MEAS: Knowns = &[&["theta1m_dot_0"]];
pub const TAU_MODEL: Knowns = &[&["ke", "theta12", "theta1m_0"]];
pub const EQUILIBRIUM: Knowns = &[&[
    "c",
    "ke",
    "theta1",
    "theta12_dot",
    "theta1_dot",
    "theta1m_0",
]];
pub const U_R_PLANT: Knowns = &[&["tau", "tau_joint", "u_r"]];

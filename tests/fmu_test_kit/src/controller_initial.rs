//! The initial-dependency check of a controller of the contract (`docs/interface.md`): the
//! bases every such controller is perturbed from (the check is
//! [`crate::initial_dependencies::are_observed`]). The bases turn the switches every contract
//! controller hides a dependency behind: the trajectories that move the desired outputs,
//! both joints, and a grasp at the start with the object's mass known (trajectory 0 allows
//! it), all from a measured state off the desired one. A controller adds the bases of its
//! own switches.

use fmi_export::initial_dependencies::{base, set};
use fmi_export::{FmuModel, Values};
use model_description::{ModelDescription, Start};

/// A measured state off the desired start pose, every coordinate distinct, and references.
pub const OFF_POSE: [(&str, f64); 13] = [
    ("x1", 0.1),
    ("z1", -0.05),
    ("theta1", 0.02),
    ("theta12", 0.3),
    ("theta1m", 0.32),
    ("x1_dot", 0.2),
    ("z1_dot", -0.1),
    ("theta1_dot", 0.05),
    ("theta12_dot", 0.4),
    ("theta1m_dot", 0.45),
    ("x1_ref", 1.0),
    ("z1_ref", -0.5),
    ("theta12_ref", 0.2),
];

/// Sets the contract's Real variables `pairs` by name (the contract is names, the same in
/// every controller).
pub fn reals(md: &ModelDescription, v: &mut Values, pairs: &[(&str, f64)]) {
    for &(name, x) in pairs {
        set(md, v, name, Start::Real(x));
    }
}

/// Sets the contract's Boolean parameters `pairs` by name.
pub fn flags(md: &ModelDescription, v: &mut Values, pairs: &[(&str, bool)]) {
    for &(name, b) in pairs {
        set(md, v, name, Start::Boolean(b));
    }
}

/// Sets the contract's `trajectory`.
pub fn trajectory(md: &ModelDescription, v: &mut Values, code: i32) {
    set(md, v, "trajectory", Start::Integer(code));
}

/// [`OFF_POSE`] on `M`'s start values, with `setup` applied after it.
pub fn off_pose<M: FmuModel>(setup: impl FnOnce(&ModelDescription, &mut Values)) -> Values {
    base::<M>(|md, v| {
        reals(md, v, &OFF_POSE);
        setup(md, v);
    })
}

/// The bases of the contract's switches.
pub fn contract_bases<M: FmuModel>() -> Vec<Values> {
    let grasp_known = [("known_object_mass", true), ("elastic_joint", true)];
    vec![
        base::<M>(|_, _| {}),
        off_pose::<M>(|md, v| {
            trajectory(md, v, 1);
            flags(md, v, &grasp_known);
        }),
        off_pose::<M>(|md, v| trajectory(md, v, 1)),
        // Holding the pose with the object caught at the start: the post-grasp model.
        off_pose::<M>(|md, v| {
            reals(md, v, &[("t_g", 0.0)]);
            flags(md, v, &grasp_known);
        }),
        off_pose::<M>(|md, v| {
            trajectory(md, v, 2);
            flags(md, v, &[("elastic_joint", true)]);
        }),
    ]
}

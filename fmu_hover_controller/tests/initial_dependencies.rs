//! The hover controller's `InitialUnknowns` dependencies are the knowns its initial outputs
//! are computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! The bases between them turn every switch a dependency hides behind: each trajectory,
//! both joints, a grasp at the start with the object's mass known (trajectory 0 allows it),
//! a measured state off the desired one, and a desired start pose off hover at θ12 = 0.

use fmi_export::Values;
use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_hover_controller::HoverFmu;
use model_description::{ModelDescription, Start};

fn reals(md: &ModelDescription, v: &mut Values, pairs: &[(&str, f64)]) {
    for &(name, x) in pairs {
        set(md, v, name, Start::Real(x));
    }
}

fn flags(md: &ModelDescription, v: &mut Values, pairs: &[(&str, bool)]) {
    for &(name, b) in pairs {
        set(md, v, name, Start::Boolean(b));
    }
}

fn trajectory(md: &ModelDescription, v: &mut Values, code: i32) {
    set(md, v, "trajectory", Start::Integer(code));
}

/// A measured state off the desired start pose, every coordinate distinct, and references.
const OFF_POSE: [(&str, f64); 13] = [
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

fn bases() -> Vec<Values> {
    vec![
        base::<HoverFmu>(|_, _| {}),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 1);
            flags(
                md,
                v,
                &[("known_object_mass", true), ("elastic_joint", true)],
            );
        }),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 1);
        }),
        // Holding the pose with the object caught at the start: the post-grasp design.
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            reals(md, v, &[("t_g", 0.0)]);
            flags(
                md,
                v,
                &[("known_object_mass", true), ("elastic_joint", true)],
            );
        }),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            reals(md, v, &[("t_g", 0.0)]);
            flags(md, v, &[("known_object_mass", true)]);
        }),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 2);
            flags(md, v, &[("elastic_joint", true)]);
        }),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 3);
        }),
        base::<HoverFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            reals(
                md,
                v,
                &[("x1_d0", 0.5), ("z1_d0", -0.3), ("theta12_d0", 0.4)],
            );
            flags(md, v, &[("elastic_joint", true)]);
        }),
    ]
}

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    if std::env::var_os("SHOW_OBSERVED").is_some() {
        for b in bases() {
            for (u, ks) in observe::<HoverFmu>(&b) {
                eprintln!("{u}: {ks:?}");
            }
            eprintln!("--");
        }
    }
    if let Err(problems) = check::<HoverFmu>(&bases()) {
        panic!("{problems:#?}");
    }
}

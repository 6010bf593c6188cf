//! The plant's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! The bases between them turn every switch a dependency hides behind: rigid and elastic
//! joint (θ1m is θ12 in Case-R), noise off and on, sampling on, a grasp pending, at the start
//! and before it, commands inside and outside the actuator limits, an initial state off the
//! origin with θ1m_0 ≠ θ12_0, the joint torque from an external device.

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_plant::PlantFmu;
use model_description::{ModelDescription, Start};

fn reals(md: &ModelDescription, v: &mut fmi_export::Values, pairs: &[(&str, f64)]) {
    for &(name, x) in pairs {
        set(md, v, name, Start::Real(x));
    }
}

fn flags(md: &ModelDescription, v: &mut fmi_export::Values, pairs: &[(&str, bool)]) {
    for &(name, b) in pairs {
        set(md, v, name, Start::Boolean(b));
    }
}

/// An initial state away from the origin, every coordinate distinct.
const OFF_ORIGIN: [(&str, f64); 10] = [
    ("x1_0", 1.0),
    ("z1_0", -2.0),
    ("theta1_0", 0.1),
    ("theta12_0", 0.3),
    ("theta1m_0", 0.35),
    ("x1_dot_0", 0.5),
    ("z1_dot_0", -0.2),
    ("theta1_dot_0", 0.05),
    ("theta12_dot_0", 0.7),
    ("theta1m_dot_0", 0.8),
];

fn bases() -> Vec<fmi_export::Values> {
    vec![
        base::<PlantFmu>(|_, _| {}),
        base::<PlantFmu>(|md, v| {
            reals(md, v, &OFF_ORIGIN);
            reals(md, v, &[("u_t", 200.0), ("u_r", -4.0), ("tau", 6.0)]);
            flags(
                md,
                v,
                &[
                    ("elastic_joint", true),
                    ("noise_enabled", true),
                    ("sampling_enabled", true),
                    ("grasp_enabled", true),
                ],
            );
        }),
        base::<PlantFmu>(|md, v| {
            reals(md, v, &OFF_ORIGIN);
            reals(
                md,
                v,
                &[("u_t", 20.0), ("u_r", 1.0), ("tau", 1.0), ("t_g", 0.0)],
            );
            flags(md, v, &[("noise_enabled", true), ("grasp_enabled", true)]);
        }),
        base::<PlantFmu>(|md, v| {
            reals(md, v, &OFF_ORIGIN);
            reals(md, v, &[("t_g", -1.0)]);
            flags(md, v, &[("elastic_joint", true), ("grasp_enabled", true)]);
        }),
        // The joint torque from an external device (Case-R only), noise on.
        base::<PlantFmu>(|md, v| {
            reals(md, v, &OFF_ORIGIN);
            reals(
                md,
                v,
                &[("tau", 1.0), ("tau_joint", 0.5), ("joint_stiffness", 3.0)],
            );
            flags(md, v, &[("external_joint", true), ("noise_enabled", true)]);
        }),
    ]
}

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    if std::env::var_os("SHOW_OBSERVED").is_some() {
        for b in bases() {
            for (u, ks) in observe::<PlantFmu>(&b) {
                eprintln!("{u}: {ks:?}");
            }
            eprintln!("--");
        }
    }
    if let Err(problems) = check::<PlantFmu>(&bases()) {
        panic!("{problems:#?}");
    }
}

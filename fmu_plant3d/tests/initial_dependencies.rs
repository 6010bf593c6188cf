//! The 3D plant's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`),
//! from bases that turn every switch a dependency can hide behind: both joints, noise and
//! sampling on, a grasp pending, commands beyond the limits, an initial state off the origin
//! in every coordinate (roll and yaw included, where the Plane-A pitch is recomputed from the
//! attitude).

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_plant3d::Plant3Fmu;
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

const OFF_ORIGIN: [(&str, f64); 16] = [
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
    ("y1_0", 0.4),
    ("roll_0", 0.2),
    ("yaw_0", -0.3),
    ("y1_dot_0", 0.1),
    ("roll_dot_0", 0.3),
    ("yaw_dot_0", -0.4),
];

fn bases() -> Vec<fmi_export::Values> {
    let all_on = |md: &ModelDescription, v: &mut fmi_export::Values| {
        reals(md, v, &OFF_ORIGIN);
        reals(
            md,
            v,
            &[
                ("u_t", 200.0),
                ("u_r", -4.0),
                ("tau", 6.0),
                ("u_roll", 4.0),
                ("u_yaw", -2.0),
            ],
        );
        flags(
            md,
            v,
            &[
                ("noise_enabled", true),
                ("sampling_enabled", true),
                ("grasp_enabled", true),
            ],
        );
    };
    vec![
        base::<Plant3Fmu>(|_, _| {}),
        base::<Plant3Fmu>(|md, v| {
            all_on(md, v);
            flags(md, v, &[("elastic_joint", true)]);
        }),
        base::<Plant3Fmu>(all_on),
        base::<Plant3Fmu>(|md, v| {
            reals(md, v, &OFF_ORIGIN);
            flags(md, v, &[("elastic_joint", true), ("limits_enabled", false)]);
            reals(md, v, &[("u_t", 1.0), ("u_roll", 0.5), ("u_yaw", 0.2)]);
        }),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    if std::env::var("PRINT_OBSERVED").is_ok() {
        let mut seen = std::collections::BTreeMap::new();
        for b in bases() {
            for (u, ks) in observe::<Plant3Fmu>(&b) {
                seen.entry(u)
                    .or_insert_with(std::collections::BTreeSet::new)
                    .extend(ks);
            }
        }
        for (u, ks) in seen {
            println!("{u}: {ks:?}");
        }
    }
    if let Err(problems) = check::<Plant3Fmu>(&bases()) {
        panic!("{}", problems.join("\n"));
    }
}

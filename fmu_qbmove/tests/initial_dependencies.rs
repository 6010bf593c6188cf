//! QbmoveVSA's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`),
//! from bases that turn every switch a dependency can hide behind: each command mode, the
//! shaft off the equilibrium and moving (a spring on its stop in one), noise on.

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmu_qbmove::QbmoveFmu;
use model_description::{ModelDescription, Start};

fn reals(md: &ModelDescription, v: &mut fmi_export::Values, pairs: &[(&str, f64)]) {
    for &(name, x) in pairs {
        set(md, v, name, Start::Real(x));
    }
}

/// The link and the housing off the origin and moving, every command input off zero.
const MOVING: [(&str, f64); 9] = [
    ("theta12", 0.3),
    ("theta1", 0.1),
    ("theta12_dot", 0.7),
    ("theta1_dot", -0.2),
    ("theta_eq", 0.15),
    ("preset", 0.4),
    ("stiffness_ref", 5.0),
    ("motor_ref_1", 0.5),
    ("motor_ref_2", -0.2),
];

fn bases() -> Vec<fmi_export::Values> {
    let mode = |md: &ModelDescription, v: &mut fmi_export::Values, m: i32| {
        set(md, v, "command_mode", Start::Integer(m));
    };
    let noisy = |md: &ModelDescription, v: &mut fmi_export::Values| {
        set(md, v, "noise_enabled", Start::Boolean(true));
        set(md, v, "noise_seed", Start::Integer(3));
    };
    vec![
        base::<QbmoveFmu>(|_, _| {}),
        base::<QbmoveFmu>(|md, v| {
            reals(md, v, &MOVING);
            noisy(md, v);
        }),
        base::<QbmoveFmu>(|md, v| {
            reals(md, v, &MOVING);
            mode(md, v, 1);
            noisy(md, v);
        }),
        base::<QbmoveFmu>(|md, v| {
            reals(md, v, &MOVING);
            mode(md, v, 0);
            noisy(md, v);
        }),
        // Motor 1 0.85 rad ahead of the shaft: spring 1 past its 0.8 rad stop and within
        // the perturbed 0.88, so that the stop's position shows in torque and stiffness.
        base::<QbmoveFmu>(|md, v| {
            reals(md, v, &MOVING);
            reals(md, v, &[("motor_ref_1", 1.05)]);
            mode(md, v, 0);
        }),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    if std::env::var("PRINT_OBSERVED").is_ok() {
        let mut seen = std::collections::BTreeMap::new();
        for b in bases() {
            for (u, ks) in observe::<QbmoveFmu>(&b) {
                seen.entry(u)
                    .or_insert_with(std::collections::BTreeSet::new)
                    .extend(ks);
            }
        }
        for (u, ks) in seen {
            println!("{u}: {ks:?}");
        }
    }
    if let Err(problems) = check::<QbmoveFmu>(&bases()) {
        panic!("{}", problems.join("\n"));
    }
}

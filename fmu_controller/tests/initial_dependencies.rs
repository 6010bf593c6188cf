//! The controller's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! The bases between them turn every switch a dependency hides behind: each trajectory,
//! both joints, a grasp at the start with the object's mass known (trajectory 0 allows it),
//! a measured state off the desired one, zero gravity, and thrusts just under the floor
//! below which the linearization is regularized.

use fmi_export::initial_dependencies::{base, check, observe, set};
use fmi_export::{FmuModel, Values};
use fmu_controller::ControllerFmu;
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
        base::<ControllerFmu>(|_, _| {}),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 1);
            flags(
                md,
                v,
                &[("known_object_mass", true), ("elastic_joint", true)],
            );
        }),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 1);
        }),
        // Holding the pose with the object caught at the start: the post-grasp model.
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            reals(md, v, &[("t_g", 0.0)]);
            flags(
                md,
                v,
                &[("known_object_mass", true), ("elastic_joint", true)],
            );
        }),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 2);
            flags(md, v, &[("elastic_joint", true)]);
        }),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 2);
        }),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &OFF_POSE);
            trajectory(md, v, 3);
            flags(
                md,
                v,
                &[("elastic_joint", true), ("zoh_compensation", false)],
            );
        }),
        base::<ControllerFmu>(|md, v| {
            reals(md, v, &[("g", 0.0)]);
        }),
    ]
    .into_iter()
    // The thrust at its floor, where a small change of anything the thrust is computed from
    // switches the regularization on or off: at rest, off the pose in both joints, and with
    // the object's mass in the model from the start.
    .chain(near_floor(|_, _| {}))
    .chain(near_floor(|md, v| reals(md, v, &OFF_POSE)))
    .chain(near_floor(|md, v| {
        reals(md, v, &OFF_POSE);
        flags(md, v, &[("elastic_joint", true)]);
    }))
    .chain(near_floor(|md, v| {
        reals(md, v, &OFF_POSE);
        reals(md, v, &[("t_g", 0.0)]);
        flags(md, v, &[("known_object_mass", true)]);
    }))
    .collect()
}

/// Whether the thrust floor is active after initializing at `values`.
fn floor_active(values: &Values) -> bool {
    let md = ControllerFmu::description();
    let mut values = values.clone();
    ControllerFmu::new()
        .initialize(&mut values, 0.0, &mut Silent)
        .unwrap();
    values.booleans[md.by_name("thrust_floor_active").unwrap().vr as usize]
}

/// `setup` with the gravity bisected (the hover thrust is ms g) to 1e-12 m/s² on either side
/// of the switch: the last value at which the floor is active and the first at which it is
/// not (a Boolean perturbation crosses the switch from one side only).
fn near_floor(setup: impl Fn(&ModelDescription, &mut Values)) -> [Values; 2] {
    let with_g = |g: f64| {
        base::<ControllerFmu>(|md, v| {
            setup(md, v);
            reals(md, v, &[("g", g)]);
        })
    };
    let (mut active, mut inactive) = (0.0, 9.81);
    assert!(floor_active(&with_g(active)) && !floor_active(&with_g(inactive)));
    while inactive - active > 1e-12 {
        let mid = 0.5 * (active + inactive);
        if floor_active(&with_g(mid)) {
            active = mid;
        } else {
            inactive = mid;
        }
    }
    [with_g(active), with_g(inactive)]
}

struct Silent;

impl fmi_export::Log for Silent {
    fn log(&mut self, _: fmi_export::Severity, _: &str) {}
}

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    if std::env::var_os("SHOW_OBSERVED").is_some() {
        for b in bases() {
            for (u, ks) in observe::<ControllerFmu>(&b) {
                eprintln!("{u}: {ks:?}");
            }
            eprintln!("--");
        }
    }
    if let Err(problems) = check::<ControllerFmu>(&bases()) {
        panic!("{problems:#?}");
    }
}

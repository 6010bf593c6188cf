//! The controller's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! Besides the contract's bases (`fmu_test_kit::controller_initial`), the bases of this
//! controller's own switches: the oscillation in Case-R, the references followed without
//! the hold compensation, zero gravity, and thrusts just under the floor below which the
//! linearization is regularized.

use fmi_export::initial_dependencies::base;
use fmi_export::{FmuModel, Values};
use fmu_controller::ControllerFmu;
use fmu_controller::variables::*;
use fmu_test_kit::Recorder;
use fmu_test_kit::controller_initial::{OFF_POSE, contract_bases, off_pose, reals};
use fmu_test_kit::initial_dependencies::are_observed;
use model_description::ModelDescription;

fn bases() -> Vec<Values> {
    contract_bases::<ControllerFmu>()
        .into_iter()
        .chain([
            off_pose::<ControllerFmu>(|_, v| v[TRAJECTORY] = 2),
            off_pose::<ControllerFmu>(|_, v| {
                v[TRAJECTORY] = 3;
                v[ELASTIC_JOINT] = true;
                v[ZOH_COMPENSATION] = false;
            }),
            base::<ControllerFmu>(|_, v| v[G] = 0.0),
        ])
        // The thrust at its floor, where a small change of anything the thrust is computed
        // from switches the regularization on or off: at rest, off the pose in both joints,
        // and with the object's mass in the model from the start.
        .chain(near_floor(|_, _| {}))
        .chain(near_floor(|md, v| reals(md, v, &OFF_POSE)))
        .chain(near_floor(|md, v| {
            reals(md, v, &OFF_POSE);
            v[ELASTIC_JOINT] = true;
        }))
        .chain(near_floor(|md, v| {
            reals(md, v, &OFF_POSE);
            v[T_G] = 0.0;
            v[KNOWN_OBJECT_MASS] = true;
        }))
        .collect()
}

/// Whether the thrust floor is active after initializing at `values`.
fn floor_active(values: &Values) -> bool {
    let mut values = values.clone();
    ControllerFmu::new()
        .initialize(&mut values, 0.0, &mut Recorder::default())
        .unwrap();
    values[THRUST_FLOOR_ACTIVE]
}

/// `setup` with the gravity bisected (the hover thrust is ms g) to 1e-12 m/s² on either side
/// of the switch: the last value at which the floor is active and the first at which it is
/// not (a Boolean perturbation crosses the switch from one side only).
fn near_floor(setup: impl Fn(&ModelDescription, &mut Values)) -> [Values; 2] {
    let with_g = |g: f64| {
        base::<ControllerFmu>(|md, v| {
            setup(md, v);
            v[G] = g;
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

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    are_observed::<ControllerFmu>(&bases());
}

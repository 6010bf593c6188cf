//! The plant's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! The bases between them turn every switch a dependency hides behind: rigid and elastic
//! joint (θ1m is θ12 in Case-R), noise off and on, sampling on, a grasp pending, at the start
//! and before it, commands inside and outside the actuator limits, an initial state off the
//! origin with θ1m_0 ≠ θ12_0, the joint torque from an external device.

use fmi_export::Values;
use fmi_export::initial_dependencies::base;
use fmu_plant::PlantFmu;
use fmu_plant::variables::*;
use fmu_test_kit::initial_dependencies::are_observed;

/// An initial state away from the origin, every coordinate distinct, θ1m_0 ≠ θ12_0.
const OFF_ORIGIN: [f64; 10] = [1.0, -2.0, 0.1, 0.3, 0.35, 0.5, -0.2, 0.05, 0.7, 0.8];

/// The start values with the initial state [`OFF_ORIGIN`], then `setup`.
fn off_origin(setup: impl FnOnce(&mut Values)) -> Values {
    base::<PlantFmu>(|_, v| {
        v[PLANAR.initial] = OFF_ORIGIN;
        setup(v);
    })
}

fn bases() -> Vec<Values> {
    vec![
        base::<PlantFmu>(|_, _| {}),
        off_origin(|v| {
            v[INPUTS] = [200.0, -4.0, 6.0];
            v[ELASTIC_JOINT] = true;
            v[NOISE_ENABLED] = true;
            v[SAMPLING_ENABLED] = true;
            v[GRASP_ENABLED] = true;
        }),
        off_origin(|v| {
            v[INPUTS] = [20.0, 1.0, 1.0];
            v[T_G] = 0.0;
            v[NOISE_ENABLED] = true;
            v[GRASP_ENABLED] = true;
        }),
        off_origin(|v| {
            v[T_G] = -1.0;
            v[ELASTIC_JOINT] = true;
            v[GRASP_ENABLED] = true;
        }),
        // The joint torque from an external device (Case-R only), noise on.
        off_origin(|v| {
            v[TAU] = 1.0;
            v[TAU_JOINT] = 0.5;
            v[JOINT_STIFFNESS] = 3.0;
            v[EXTERNAL_JOINT] = true;
            v[NOISE_ENABLED] = true;
        }),
    ]
}

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    are_observed::<PlantFmu>(&bases());
}

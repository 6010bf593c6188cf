//! The 3D plant's `InitialUnknowns` dependencies are the knowns its initial outputs are
//! computed from, observed by perturbing each known alone (`fmi_export::initial_dependencies`),
//! from bases that turn every switch a dependency can hide behind: both joints, noise and
//! sampling on, a grasp pending, commands beyond the limits, an initial state off the origin
//! in every coordinate (roll and yaw included, where the Plane-A pitch is recomputed from the
//! attitude).

use fmi_export::Values;
use fmi_export::initial_dependencies::base;
use fmu_plant3d::Plant3Fmu;
use fmu_plant3d::variables::*;
use fmu_test_kit::initial_dependencies::are_observed;

/// Plane-A's initial state (x1_0 … theta1m_dot_0) and the out-of-plane one (y1_0, roll_0,
/// yaw_0, then their rates), every coordinate distinct and off the origin.
const OFF_ORIGIN_A: [f64; 10] = [1.0, -2.0, 0.1, 0.3, 0.35, 0.5, -0.2, 0.05, 0.7, 0.8];
const OFF_ORIGIN_B: [f64; 6] = [0.4, 0.2, -0.3, 0.1, 0.3, -0.4];

fn off_origin(v: &mut Values) {
    v[PLANAR.initial] = OFF_ORIGIN_A;
    v[INITIAL_B] = OFF_ORIGIN_B;
}

fn all_on(v: &mut Values) {
    off_origin(v);
    v[INPUTS] = [200.0, -4.0, 6.0, 4.0, -2.0];
    v[NOISE_ENABLED] = true;
    v[SAMPLING_ENABLED] = true;
    v[GRASP_ENABLED] = true;
}

fn bases() -> Vec<Values> {
    vec![
        base::<Plant3Fmu>(|_, _| {}),
        base::<Plant3Fmu>(|_, v| {
            all_on(v);
            v[ELASTIC_JOINT] = true;
        }),
        base::<Plant3Fmu>(|_, v| all_on(v)),
        base::<Plant3Fmu>(|_, v| {
            off_origin(v);
            v[ELASTIC_JOINT] = true;
            v[LIMITS_ENABLED] = false;
            v[U_T] = 1.0;
            v[U_ROLL] = 0.5;
            v[U_YAW] = 0.2;
        }),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    are_observed::<Plant3Fmu>(&bases());
}

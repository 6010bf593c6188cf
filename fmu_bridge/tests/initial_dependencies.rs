//! TorqueToPositionBridge's `InitialUnknowns` dependencies are the knowns its initial
//! outputs are computed from, observed by perturbing each known alone
//! (`fmi_export::initial_dependencies`), from bases with every input off zero and the
//! believed rotor off the link and moving, so that no product with a zero hides a
//! dependency.

use fmi_export::Values;
use fmi_export::initial_dependencies::base;
use fmu_bridge::BridgeFmu;
use fmu_bridge::variables::*;
use fmu_test_kit::initial_dependencies::are_observed;

fn bases() -> Vec<Values> {
    vec![
        base::<BridgeFmu>(|_, _| {}),
        base::<BridgeFmu>(|_, v| {
            v[TAU] = 0.8;
            v[SHAFT] = [0.3, 0.1, 0.7, -0.2];
            for (handle, x) in [
                (U_R, -0.5),
                (TAU_JOINT, 0.6),
                (THETA1M_0, 0.35),
                (THETA1M_DOT_0, 0.9),
                (C, 0.01),
            ] {
                v[handle] = x;
            }
        }),
    ]
}

#[test]
fn declared_initial_dependencies_are_the_observed_ones() {
    are_observed::<BridgeFmu>(&bases());
}

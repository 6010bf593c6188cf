//! The hover controller's `InitialUnknowns` dependencies are the knowns its initial outputs
//! are computed from, observed by perturbing each known alone (see
//! `fmi_export::initial_dependencies`).
//!
//! Besides the contract's bases (`fmu_test_kit::controller_initial`), the bases of this
//! controller's own switches: the post-grasp design in Case-R, the references followed, and
//! a desired start pose off hover at θ12 = 0 (the pose the LQR is designed about).

use fmi_export::Values;
use fmu_hover_controller::HoverFmu;
use fmu_hover_controller::variables::*;
use fmu_test_kit::controller_initial::{contract_bases, off_pose};
use fmu_test_kit::initial_dependencies::are_observed;

fn bases() -> Vec<Values> {
    contract_bases::<HoverFmu>()
        .into_iter()
        .chain([
            off_pose::<HoverFmu>(|_, v| {
                v[T_G] = 0.0;
                v[KNOWN_OBJECT_MASS] = true;
            }),
            off_pose::<HoverFmu>(|_, v| v[TRAJECTORY] = 3),
            off_pose::<HoverFmu>(|_, v| {
                v[DESIRED_START] = [0.5, -0.3, 0.4];
                v[ELASTIC_JOINT] = true;
            }),
        ])
        .collect()
}

#[test]
fn initial_dependencies_are_what_the_initial_outputs_are_computed_from() {
    are_observed::<HoverFmu>(&bases());
}

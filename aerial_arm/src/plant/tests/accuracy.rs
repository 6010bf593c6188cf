//! The integration step: convergence figures behind `DEFAULT_MAX_STEP` (its cost is
//! `benches/benches/plant_step.rs`).

use super::{max_diff, plant, run};
use crate::dynamics::hover_inputs;
use crate::plant::{DEFAULT_MAX_STEP, PlantConfig};

/// A stiff-joint (ke = 50) 10 s open-loop run at hover thrust with the joint swinging hard
/// (0.3 rad deflection, 2 rad/s): the fastest mode the nominal system has, excited.
fn final_state(max_step: f64) -> [f64; 10] {
    let mut config = PlantConfig::nominal(true);
    config.params.ke = 50.0;
    config.initial = ([0.0, 0.0, 0.0, 0.3, 0.0], [0.0, 0.0, 0.0, 2.0, 0.0]);
    config.max_step = max_step;
    let (u, _) = hover_inputs(&config.params, 0.0);
    let mut p = plant(config);
    run(&mut p, 1e-3, 10_000, u);
    p.truth()
}

#[test]
fn default_step_is_converged() {
    let reference = final_state(DEFAULT_MAX_STEP / 8.0);
    let default = final_state(DEFAULT_MAX_STEP);
    let coarse = final_state(4.0 * DEFAULT_MAX_STEP);
    let e_default = max_diff(&default, &reference);
    let e_coarse = max_diff(&coarse, &reference);
    println!("10 s, ke = 50: error {e_default:.2e} at 0.25 ms, {e_coarse:.2e} at 1 ms");
    // Fourth order: quadrupling the step multiplies the error by ~4⁴ = 256.
    assert!(
        e_coarse / e_default > 100.0,
        "order {}",
        e_coarse / e_default
    );
    // RK4's phase error per step on a mode ω is (ω h)⁵ / 120; over 10 s at ω = 62 rad/s and
    // h = 0.25 ms that is 3e-7 rad, times the 11 rad/s amplitude of θ̇12: 3e-6.
    assert!(e_default < 1e-5, "{e_default}");
}

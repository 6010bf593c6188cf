//! What is left of the sampled-data error once the controller compensates the hold is the
//! constant hold's own: a plant given the same step means as ramps tracks a thousand times
//! better. The case is the hardest one measured: a 0.7 rad link swing (3.5 × the report's
//! 0.2 rad, the default) about θ12 = 0.4 rad, which needs the largest attitude torques.

use super::sampled::{RampRk4, SampledPlant, SimpleRk4, run};
use crate::control::{ControllerConfig, Trajectory};
use crate::dynamics::{THETA1M, hover_inputs};
use crate::params::Params;

const H: f64 = 1e-4;

/// The bare model at rest in hover with the link hanging.
fn hanging(elastic: bool) -> SimpleRk4 {
    let params = Params::nominal(elastic);
    let mut x = [0.0; 10];
    x[THETA1M] = hover_inputs(&params, 0.0).1;
    SimpleRk4 {
        params,
        x,
        max_step: H,
    }
}

/// Largest |e| over the last second of an 8 s swing about θ12 = 0.4 rad.
fn residual(elastic: bool, plant: &mut impl SampledPlant) -> f64 {
    let mut cfg = ControllerConfig::nominal(elastic);
    cfg.trajectory = Trajectory::Oscillation;
    cfg.desired_start = [0.0, 0.0, 0.4];
    cfg.oscillation.amplitude = 0.7;
    let rec = run(cfg, plant, H, 8.0, |_| [0.0; 3]);
    assert!(rec.failed.is_none(), "{:?}", rec.failed);
    (0..3)
        .map(|i| rec.max_error(i, 7.0, 8.0))
        .fold(0.0, f64::max)
}

/// Held: second order, ≈ 2e-6 at 0.1 ms (measured 1.8e-6 Case-R, 2.4e-6 Case-E), the
/// (h²/12)·(input-driven acceleration) offset of `control::zoh`; the bound 4e-6 keeps a
/// margin over it. Ramps with the same means: third order, measured 3e-9 and 9e-9; a
/// residual above 5e-8 would mean the means themselves were wrong at O(h²).
#[test]
fn offset_oscillation_residual_is_the_constant_holds() {
    for elastic in [false, true] {
        let held = residual(elastic, &mut hanging(elastic));
        let mut ramp = RampRk4 {
            plant: hanging(elastic),
            previous: None,
        };
        let ramped = residual(elastic, &mut ramp);
        println!(
            "offset oscillation at 0.1 ms, elastic={elastic}: held {held:.2e}, ramped {ramped:.2e}"
        );
        assert!(held < 4e-6, "{held}");
        assert!(ramped < 5e-8, "{ramped}");
        assert!(ramped < held / 100.0, "{ramped} vs {held}");
    }
}

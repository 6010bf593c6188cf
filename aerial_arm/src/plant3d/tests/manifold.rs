//! The attitude integrator: it stays on the unit sphere and keeps RK4's fourth order on a
//! genuinely three-dimensional rotation (where dexp⁻¹ is not the identity).

use super::{max_diff, plant, run};
use crate::plant3d::{OutOfPlaneInitial, Plant3, Plant3Config};

/// A free, tumbling system: g = 0, no input, spin about all three axes with the link and
/// the rotor moving; the attitude's rate changes direction all the time.
fn tumbling(max_step: f64) -> Plant3 {
    let mut c = Plant3Config::nominal(true);
    c.planar.params.g = 0.0;
    c.planar.max_step = max_step;
    c.planar.initial = ([0.0; 5], [0.0, 0.0, 2.0, 6.0, -3.0]);
    c.initial = OutOfPlaneInitial {
        roll_dot: 3.0,
        yaw_dot: -4.0,
        ..OutOfPlaneInitial::default()
    };
    plant(c)
}

fn final_state(max_step: f64) -> Vec<f64> {
    let mut p = tumbling(max_step);
    run(&mut p, 1e-2, 100, |_| [0.0; 5]);
    let s = p.state();
    s.att
        .0
        .iter()
        .chain(&s.omega)
        .chain(&s.joint)
        .copied()
        .collect()
}

#[test]
fn attitude_stays_unit_and_the_step_is_fourth_order() {
    let mut p = tumbling(2.5e-4);
    let mut worst = 0.0_f64;
    for _ in 0..1000 {
        run(&mut p, 1e-3, 1, |_| [0.0; 5]);
        let n: f64 = p.state().att.0.iter().map(|c| c * c).sum();
        worst = worst.max((n.sqrt() - 1.0).abs());
    }
    // Renormalized every step: only the last rounding remains.
    assert!(worst < 1e-15, "unit norm off by {worst}");

    let reference = final_state(1e-2 / 64.0);
    let coarse = max_diff(&final_state(1e-2 / 4.0), &reference);
    let fine = max_diff(&final_state(1e-2 / 8.0), &reference);
    let ratio = coarse / fine;
    println!("RKMK errors at h = 2.5 ms and 1.25 ms: {coarse:.3e}, {fine:.3e}, ratio {ratio:.2}");
    // Fourth order halves the step and divides the error by 16; the reference's own error is
    // 8⁴ = 4096 times below `fine`. Second order (a wrong sign in dexp⁻¹) would give 4.
    assert!((13.0..19.0).contains(&ratio), "ratio {ratio}");
}

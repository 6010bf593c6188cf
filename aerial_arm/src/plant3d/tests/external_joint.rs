//! The 3D plant's external-joint mode against the planar plant's: with a held torque (no
//! stiffness) both integrate the same ODE with the same substeps, so they agree to rounding
//! as in `planar.rs`; with the stiffness extrapolation the 3D plant updates the torque once
//! per substep (at its midpoint) instead of at every RK4 stage, a second-order difference
//! in the substep.

use super::max_diff;
use crate::plant::{Plant, PlantConfig};
use crate::plant3d::{Plant3, Plant3Config};

fn config() -> PlantConfig {
    let mut c = PlantConfig::nominal(false);
    c.limits.enabled = false;
    c.initial = ([0.1, -0.2, 0.1, 0.3, 0.3], [0.5, -0.3, 0.2, 2.0, 2.0]);
    c
}

fn both() -> (Plant, Plant3) {
    let flat = Plant::with_external_joint(config(), 0.0).unwrap();
    let full = Plant3::with_external_joint(Plant3Config::from_planar(config()), 0.0).unwrap();
    (flat, full)
}

#[test]
fn reproduces_the_planar_external_joint() {
    let k = 8.0;
    for (stiffness, bound) in [(0.0, 1e-9), (k, 1e-4)] {
        let (mut flat, mut full) = both();
        let h = 1e-3;
        let mut worst = 0.0_f64;
        for n in 0..2000 {
            let t = n as f64 * h;
            let q = flat.q();
            // Hover thrust, a spring on the relative angle as the device's torque.
            let tau = -k * (q[3] - q[2]);
            let u = [14.715, tau - 0.147, tau];
            flat.step_joint(t, h, u, stiffness).unwrap();
            full.step_joint(t, h, [u[0], u[1], u[2], 0.0, 0.0], stiffness)
                .unwrap();
            worst = worst.max(max_diff(&flat.truth()[..4], &full.plane_a()[..4]));
        }
        // Held (σ = 0): rounding only, as planar.rs. Extrapolated: the midpoint torque of a
        // substep differs from the stages' by σ q̈ Δ² / 8 ≈ 8 · 30 · 6e-8 / 8 ≈ 2e-6 N m, a
        // relative 1e-5 of the joint torque; over 2 s (≈ 10 periods of the 32 rad/s mode)
        // that is a phase drift of ~1e-4 of the 0.2 rad swing: measured 7e-5 rad.
        println!("σ = {stiffness}: planar vs 3D {worst:.2e}");
        assert!(worst < bound, "σ = {stiffness}: {worst}");
    }
    let err =
        Plant3::with_external_joint(Plant3Config::from_planar(PlantConfig::nominal(true)), 0.0)
            .unwrap_err();
    assert!(err.starts_with("elastic_joint"), "{err}");
}

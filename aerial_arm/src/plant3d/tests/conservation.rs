//! With g = 0 and no input the 3D plant is a free mechanical system: energy, total linear
//! momentum and total angular momentum (about the world origin) are invariants. The state
//! moves in every coordinate, so each out-of-plane term is exercised.

use super::{norm, plant, run};
use crate::plant3d::dynamics::{angular_momentum, energy, linear_momentum};
use crate::plant3d::{OutOfPlaneInitial, Plant3Config};

fn free(elastic: bool, ke: f64) -> Plant3Config {
    let mut c = Plant3Config::nominal(elastic);
    c.planar.params.g = 0.0;
    c.planar.params.ke = ke;
    c.planar.initial = ([0.1, -0.2, 0.3, 0.7, 0.9], [0.5, -0.3, 1.0, 2.0, -1.5]);
    c.out_of_plane.j2_axial = 1e-4;
    c.initial = OutOfPlaneInitial {
        y: 0.4,
        roll: -0.2,
        yaw: 0.5,
        y_dot: 0.3,
        roll_dot: 0.8,
        yaw_dot: 2.0,
    };
    c
}

#[test]
fn energy_and_momenta_are_conserved_without_gravity_and_input() {
    for (elastic, ke) in [(false, 8.0), (true, 8.0), (true, 50.0)] {
        let config = free(elastic, ke);
        let mut p = plant(config);
        let (params, o) = (*p.params(), config.out_of_plane);
        let e0 = energy(&params, &o, p.state());
        let l0 = linear_momentum(&params, &o, p.state());
        let h0 = angular_momentum(&params, &o, p.state());
        let (mut e_drift, mut l_drift, mut h_drift) = (0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..1000 {
            run(&mut p, 1e-3, 10, |_| [0.0; 5]);
            let s = p.state();
            let e = energy(&params, &o, s);
            let l = linear_momentum(&params, &o, s);
            let h = angular_momentum(&params, &o, s);
            e_drift = e_drift.max(((e - e0) / e0).abs());
            l_drift =
                l_drift.max(norm(&std::array::from_fn::<f64, 3, _>(|i| l[i] - l0[i])) / norm(&l0));
            h_drift =
                h_drift.max(norm(&std::array::from_fn::<f64, 3, _>(|i| h[i] - h0[i])) / norm(&h0));
        }
        println!(
            "elastic={elastic} ke={ke}: over 10 s, energy drift {e_drift:.2e}, linear momentum \
             {l_drift:.2e}, angular momentum {h_drift:.2e}"
        );
        // The planar bound carries over: RK4 loses a relative (ω h)⁶ / 72 of the energy per
        // step on its fastest mode, 2e-13 at ke = 50 (ω ≈ 62 rad/s, h = 0.25 ms), 1e-8 over
        // 40 000 steps; the body's rotations (a few rad/s) are far slower. The momenta are
        // not linear in the state (R(q) and R_y(α) enter), so they too drift at truncation
        // level, bounded alike; a wrong gyroscopic or coupling term would drift at O(1).
        assert!(e_drift < 1e-8, "energy {e_drift}");
        assert!(l_drift < 1e-8, "linear momentum {l_drift}");
        assert!(h_drift < 1e-8, "angular momentum {h_drift}");
    }
}

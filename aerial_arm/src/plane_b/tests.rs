//! The 3D system in plain Rust: the 3D plant, the planar exact-linearizing controller
//! (unchanged, fed the Plane-A measurements) and the Plane-B controller, against the planar
//! run of the same scenario.

use super::{PlaneBConfig, PlaneBController, PlaneBMeasurement};
use crate::control::{Controller, ControllerConfig, Trajectory};
use crate::plant::{Grasp, Plant, PlantConfig};
use crate::plant3d::{OutOfPlaneInitial, Plant3, Plant3Config};

/// Worst Plane-A difference to the planar run, the worst roll and yaw, and the final |y|,
/// |yaw| of a 3D run.
struct Outcome {
    plane_a_gap: [f64; 3],
    roll_max: f64,
    yaw_max: f64,
    y_end: f64,
    yaw_end: f64,
}

fn fly(elastic: bool, trajectory: Trajectory, b: OutOfPlaneInitial, t_end: f64) -> Outcome {
    let mut planar = PlantConfig::nominal(elastic);
    let grasp = trajectory == Trajectory::Grasp;
    planar.grasp = grasp.then(Grasp::table_one);
    let mut cfg = ControllerConfig::nominal(elastic);
    cfg.trajectory = trajectory;
    cfg.known_object_mass = true;
    // The planar study's setting (scenarios/grasp_case_e.toml): the Case-E grasp with the
    // limits off and x1 at −8 rad/s (with the limits a ke = 8 grasp diverges, planar or not).
    if grasp && elastic {
        planar.limits.enabled = false;
        cfg.lc_poles[0] = -8.0;
    }
    let mut flat = Plant::new(planar, 0.0).unwrap();
    let mut full = Plant3::new(
        Plant3Config {
            initial: b,
            ..Plant3Config::from_planar(planar)
        },
        0.0,
    )
    .unwrap();
    let mut c_flat = Controller::new(cfg).unwrap();
    let mut c_full = Controller::new(cfg).unwrap();
    let plane_b = PlaneBController::new(PlaneBConfig::nominal(elastic)).unwrap();
    c_flat.initialize(0.0, &flat.measured(), &[0.0; 3]).unwrap();
    c_full
        .initialize(0.0, &full.measured().0, &[0.0; 3])
        .unwrap();
    let h = 1e-3;
    let mut out = Outcome {
        plane_a_gap: [0.0; 3],
        roll_max: 0.0,
        yaw_max: 0.0,
        y_end: 0.0,
        yaw_end: 0.0,
    };
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let m_flat = flat.measured();
        let (m_a, m_b) = full.measured();
        let u_flat = c_flat.outputs(t, &m_flat, &[0.0; 3]).unwrap().u;
        let u_a = c_full.outputs(t, &m_a, &[0.0; 3]).unwrap().u;
        let [u_roll, u_yaw] = plane_b.outputs(&PlaneBMeasurement {
            y: m_b[0],
            y_dot: m_b[1],
            roll: m_b[2],
            yaw: m_b[3],
            roll_dot: m_b[4],
            yaw_dot: m_b[5],
            theta1: m_a[2],
            theta12: m_a[3],
            u_t: u_a[0],
        });
        c_flat.step(t, h, &m_flat, &[0.0; 3]).unwrap();
        c_full.step(t, h, &m_a, &[0.0; 3]).unwrap();
        flat.step(t, h, u_flat).unwrap();
        full.step(t, h, [u_a[0], u_a[1], u_a[2], u_roll, u_yaw])
            .unwrap();
        let (a, f) = (full.plane_a(), flat.truth());
        for (gap, i) in out.plane_a_gap.iter_mut().zip([0, 1, 3]) {
            *gap = gap.max((a[i] - f[i]).abs());
        }
        let b = full.plane_b();
        out.roll_max = out.roll_max.max(b[2].abs());
        out.yaw_max = out.yaw_max.max(b[3].abs());
        out.y_end = b[0].abs();
        out.yaw_end = b[3].abs();
    }
    out
}

#[test]
fn plane_b_converges_and_plane_a_stays_within_the_coupling_bound_of_the_planar_run() {
    let disturbance = OutOfPlaneInitial {
        y: 0.5,
        yaw_dot: 0.5,
        ..OutOfPlaneInitial::default()
    };
    // The grasp, both cases (the oscillations run through the FMUs: tests/test_study3d.py).
    for (elastic, trajectory) in [(false, Trajectory::Grasp), (true, Trajectory::Grasp)] {
        let o = fly(elastic, trajectory, disturbance, 8.0);
        println!(
            "elastic={elastic} {trajectory:?}: Plane-A gap to planar (x1, z1, θ12) = {:.2e}, \
             {:.2e}, {:.2e}; roll ≤ {:.3}, yaw ≤ {:.3}; at 8 s |y| = {:.2e}, |yaw| = {:.2e}",
            o.plane_a_gap[0],
            o.plane_a_gap[1],
            o.plane_a_gap[2],
            o.roll_max,
            o.yaw_max,
            o.y_end,
            o.yaw_end
        );
        // Plane-B: a quadruple pole at −3 rad/s leaves e^{−3t}(1 + 3t + …) of the 0.5 m
        // offset at 8 s, ~1e-7 m in the linear model; 1 mm allows for the coupling.
        assert!(o.y_end < 1e-3, "y {}", o.y_end);
        assert!(o.yaw_end < 1e-3, "yaw {}", o.yaw_end);
        // Plane-A: the out-of-plane motion reaches Plane-A at second order in roll and yaw
        // (the thrust's tilt out of Plane-A loses u_t (1 − cos φ cos ψ) ≤ g (φ² + ψ²)/2 of
        // acceleration per unit mass, and yaw turns the thrust's x-component out of the
        // world x-z plane alike), and the planar loop answers an unmodelled acceleration
        // a with at most 6 a / λ² (its static gain k2/k0, model.md's sag) on the output
        // whose poles are at −λ; with λ = 5 (x1, the slowest) and a peaking factor of 3:
        let a = 9.81 * (o.roll_max.powi(2) + o.yaw_max.powi(2)) / 2.0;
        let bound = 3.0 * 6.0 * a / 25.0;
        for gap in o.plane_a_gap {
            assert!(gap < bound, "gap {gap} vs bound {bound}");
        }
    }
}

#[test]
fn without_a_disturbance_the_3d_system_is_the_planar_one() {
    let o = fly(true, Trajectory::Grasp, OutOfPlaneInitial::default(), 4.0);
    // The Plane-B controller commands exactly zero on exactly zero measurements.
    assert!(
        o.plane_a_gap.iter().all(|g| *g < 1e-9),
        "{:?}",
        o.plane_a_gap
    );
    assert_eq!((o.roll_max, o.yaw_max), (0.0, 0.0));
}

//! With Plane-B and yaw at rest and no out-of-plane input the 3D plant is the planar plant:
//! its Plane-A coordinates must follow the planar `Plant`'s trajectory step for step.
//!
//! Why 1e-9 is a fair bound and not a loose one: both integrate the same ODE with the same
//! substeps and the same RK4 weights, and in planar motion the attitude's exponential
//! coordinates reduce to θ1's increments exactly (`rkmk.rs`), so the two differ only by
//! rounding (a different but equivalent evaluation of the same accelerations, ~1e-16
//! relative per evaluation), accumulated over ~10⁴ steps and amplified by the dynamics'
//! sensitivity; a modelling or integration difference of the smallest kind (one O(h⁵)
//! truncation term) would already show at ~1e-8 over these runs.

use super::{max_diff, plant, run};
use crate::control::{Controller, ControllerConfig, Trajectory};
use crate::plant::{Grasp, Plant, PlantConfig};
use crate::plant3d::Plant3Config;

fn planar_config(elastic: bool) -> PlantConfig {
    let mut c = PlantConfig::nominal(elastic);
    c.limits.enabled = false;
    c.grasp = Some(Grasp {
        t_g: 1.0,
        ..Grasp::table_one()
    });
    c.initial = ([0.1, -0.2, 0.3, 0.7, 0.9], [0.5, -0.3, 0.2, 2.0, -1.5]);
    c
}

#[test]
fn open_loop_reproduces_the_planar_plant_in_both_cases_through_the_grasp() {
    for elastic in [false, true] {
        let config = planar_config(elastic);
        let mut flat = Plant::new(config, 0.0).unwrap();
        let mut full = plant(Plant3Config::from_planar(config));
        // u_r balances τ and the thrust offset up to a small swing, so that the pitch stays
        // inside (−π/2, π/2), where ZYX pitch is the planar θ1 (beyond, the same attitude
        // reads as roll = yaw = π).
        let u = |t: f64| {
            let (u_t, tau) = (15.0 + (3.0 * t).sin(), 0.3 * (5.0 * t).sin());
            [u_t, tau - 0.01 * u_t + 0.01 * (2.0 * t).cos(), tau]
        };
        let h = 1e-3;
        let mut worst = 0.0_f64;
        for k in 0..3000 {
            let t = k as f64 * h;
            let [a, b, c] = u(t);
            flat.step(t, h, [a, b, c]).unwrap();
            run(&mut full, h, 1, |_| [a, b, c, 0.0, 0.0]);
            worst = worst.max(max_diff(&flat.truth(), &full.plane_a()));
            assert_eq!(flat.grasped(), full.grasped());
        }
        let pe = full.end_effector();
        let fe = flat.end_effector();
        let b = full.plane_b();
        println!("elastic={elastic}: planar vs 3D max difference {worst:.2e}, out of plane {b:?}");
        assert!(worst < 1e-9, "elastic={elastic}: {worst}");
        assert!(max_diff(&[pe[0], pe[2]], &fe) < 1e-9 && pe[1] == 0.0);
        // Nothing out of plane moves: every out-of-plane term is an exact zero product.
        assert!(b.iter().all(|x| *x == 0.0), "{b:?}");
    }
}

#[test]
fn noise_and_sampling_on_measure_what_the_planar_plant_measures() {
    for elastic in [false, true] {
        let mut config = planar_config(elastic);
        config.sensors.noise_enabled = true;
        config.sensors.sampling_enabled = true;
        config.sensors.seed = 42;
        config.limits.enabled = true;
        let mut flat = Plant::new(config, 0.0).unwrap();
        let mut full = plant(Plant3Config::from_planar(config));
        let h = 1e-3;
        let (mut worst, mut pitch, mut clamped) = (0.0_f64, 0.0_f64, false);
        for k in 0..1500 {
            let t = k as f64 * h;
            // Fast bursts beyond the limits (τ past ±5, u_r past ±3) that average out, so
            // both clamps act while the pitch stays well inside ±π/2.
            let burst = (40.0 * t).sin();
            let u = [16.0, 3.5 * burst - 0.16, 5.5 * burst];
            flat.step(t, h, u).unwrap();
            full.step(t, h, [u[0], u[1], u[2], 0.0, 0.0]).unwrap();
            worst = worst.max(max_diff(&flat.measured(), &full.measured().0));
            pitch = pitch.max(flat.truth()[2].abs());
            clamped |= flat.applied()[1].abs() == 3.0 || flat.applied()[2].abs() == 5.0;
            assert_eq!(flat.applied(), [0, 1, 2].map(|i| full.applied()[i]));
        }
        // The same generator and instants: the noise is the same, so only the truth's
        // rounding-level difference remains.
        println!("elastic={elastic}: measured max difference {worst:.2e}, |pitch| <= {pitch}");
        assert!(clamped && pitch < 1.0);
        assert!(worst < 1e-9, "elastic={elastic}: {worst}");
        // Out of plane the truth is zero, the measurement is the noise alone: not zero.
        assert!(full.measured().1.iter().any(|x| *x != 0.0));
    }
}

#[test]
fn closed_loop_with_the_planar_controller_reproduces_the_planar_run() {
    for elastic in [false, true] {
        let mut config = PlantConfig::nominal(elastic);
        config.limits.enabled = false;
        config.grasp = Some(Grasp::table_one());
        let mut cfg = ControllerConfig::nominal(elastic);
        cfg.trajectory = Trajectory::Grasp;
        cfg.known_object_mass = true;
        let mut flat = Plant::new(config, 0.0).unwrap();
        let mut full = plant(Plant3Config::from_planar(config));
        let mut c_flat = Controller::new(cfg).unwrap();
        let mut c_full = Controller::new(cfg).unwrap();
        c_flat.initialize(0.0, &flat.measured(), &[0.0; 3]).unwrap();
        c_full
            .initialize(0.0, &full.measured().0, &[0.0; 3])
            .unwrap();
        let h = 1e-3;
        let mut worst = 0.0_f64;
        for k in 0..5000 {
            let t = k as f64 * h;
            let (m_flat, m_full) = (flat.measured(), full.measured().0);
            let u_flat = c_flat.outputs(t, &m_flat, &[0.0; 3]).unwrap().u;
            let u_full = c_full.outputs(t, &m_full, &[0.0; 3]).unwrap().u;
            c_flat.step(t, h, &m_flat, &[0.0; 3]).unwrap();
            c_full.step(t, h, &m_full, &[0.0; 3]).unwrap();
            flat.step(t, h, u_flat).unwrap();
            full.step(t, h, [u_full[0], u_full[1], u_full[2], 0.0, 0.0])
                .unwrap();
            worst = worst.max(max_diff(&flat.truth(), &full.plane_a()));
        }
        println!(
            "elastic={elastic}: closed-loop planar vs 3D max difference {worst:.2e}, x1 = {}",
            full.plane_a()[0]
        );
        // The loop is exponentially stable, so rounding differences stay at rounding level.
        assert!(worst < 1e-9, "elastic={elastic}: {worst}");
        assert!(full.plane_a()[0] > 9.0, "the grasp trajectory was flown");
    }
}

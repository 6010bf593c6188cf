//! The controller as a sampled-data block (public `outputs`/`step` API, inputs held over each
//! step) around the bare model and around the real plant with its grasp impact.

use super::sampled::{Record, SimpleRk4, run, run_zoh};
use super::sim::error_ode_solution;
use crate::control::{ControllerConfig, Trajectory};
use crate::dynamics::{THETA1M, THETA12, hover_inputs};
use crate::params::Params;
use crate::plant::{Grasp, Plant, PlantConfig};

/// At rest in hover at (x1, z1, θ12), the Case-E motor angle where the spring holds the link.
fn at_rest(p: &Params, x1: f64, z1: f64, theta12: f64) -> [f64; 10] {
    let (_, theta1m) = hover_inputs(p, theta12);
    let mut s = [0.0; 10];
    s[0] = x1;
    s[1] = z1;
    s[THETA12] = theta12;
    s[THETA1M] = theta1m;
    s
}

/// Worst |e − e_ode| over t ∈ [from, until) relative to the largest initial error. Starting
/// at rest in hover with the TG at rest, e(0) is the pose offset and ė = ë = e⁽³⁾ = 0.
fn ode_agreement(cfg: &ControllerConfig, rec: &Record, from: f64, until: f64) -> f64 {
    let e0 = rec.e[0];
    let scale = e0.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    let mut worst: f64 = 0.0;
    let window = |t: &f64| *t >= from && *t < until;
    for (t, e) in rec.t.iter().zip(&rec.e).filter(|(t, _)| window(t)) {
        for i in 0..3 {
            let designed = error_ode_solution(-cfg.lc_poles[i], [e0[i], 0.0, 0.0, 0.0], *t);
            worst = worst.max((e[i] - designed).abs() / scale);
        }
    }
    worst
}

/// The requirement at a 0.1 ms communication step, trajectories 0, 2 and 3, with
/// the default zero-order-hold compensation (`control::zoh`). The compensated loop differs
/// from the continuous one by O(h²): on the initial transient (λ ≤ 10 rad/s) measured
/// 3e-7 of |e0|, after trajectory 3's reference step (the TG at 20 rad/s) 4e-6, both far
/// within the 1 % asked. At rest afterwards nothing is held wrongly and e → 0; on the
/// oscillation the residual is the constant hold's (h²/12)·θ̈12 ≈ 3.5e-7 rad (see
/// `oscillation_residual_is_second_order_with_compensation`), below the 1e-6 asked.
#[test]
fn sampled_loop_follows_the_error_ode_and_converges() {
    let h = 1e-4;
    for elastic in [false, true] {
        let p = Params::nominal(elastic);
        for trajectory in [
            Trajectory::Hold,
            Trajectory::Oscillation,
            Trajectory::External,
        ] {
            let mut cfg = ControllerConfig::nominal(elastic);
            cfg.trajectory = trajectory;
            cfg.desired_start = [0.3, -0.2, 0.4];
            // The oscillation swings the link about the hanging position, from 0.3 rad off
            // (about 0.4 rad the same swing needs a far larger attitude torque and leaves
            // 2e-6: see `hold_shape.rs`).
            let theta12_start = if trajectory == Trajectory::Oscillation {
                cfg.desired_start[2] = 0.0;
                -0.3
            } else {
                0.0
            };
            // Trajectory 3: the reference sits at the desired start, then steps at 4 s, once
            // the initial transient is over. The error ODE does not see the reference, so
            // e(0) alone sets the designed response over the whole run.
            let refs = |t: f64| {
                if t < 4.0 {
                    [0.3, -0.2, 0.4]
                } else {
                    [1.0, -0.5, 0.1]
                }
            };
            let mut plant = SimpleRk4 {
                params: p,
                x: at_rest(&p, 0.0, 0.0, theta12_start),
                max_step: h,
            };
            let t_end = if trajectory == Trajectory::External {
                12.0
            } else {
                8.0
            };
            let rec = run(cfg, &mut plant, h, t_end, refs);
            assert!(rec.failed.is_none(), "{:?}", rec.failed);
            let agreement = ode_agreement(&cfg, &rec, 0.0, t_end);
            let last = (0..3)
                .map(|i| rec.max_error(i, t_end - 0.5, t_end))
                .fold(0.0, f64::max);
            println!(
                "sampled h = 0.1 ms, {trajectory:?}, elastic={elastic}: worst |e − e_ode|/|e0| \
                 = {agreement:.2e}, |e| over the last 0.5 s = {last:.2e}"
            );
            assert!(agreement < 0.01, "{agreement}");
            assert!(last < 1e-6, "{last}");
        }
    }
}

/// Largest |e_i| over the last second of a 6 s oscillation run from rest (the amplitude has
/// ramped up by 3 s and the start transient has decayed), per output.
fn oscillation_residual(elastic: bool, zoh: bool, h: f64) -> [f64; 3] {
    let p = Params::nominal(elastic);
    let mut cfg = ControllerConfig::nominal(elastic);
    cfg.trajectory = Trajectory::Oscillation;
    let mut plant = SimpleRk4 {
        params: p,
        x: at_rest(&p, 0.0, 0.0, 0.0),
        max_step: h.min(1e-4),
    };
    let rec = run_zoh(cfg, zoh, &mut plant, h, 6.0, |_| [0.0; 3]);
    assert!(rec.failed.is_none(), "{:?}", rec.failed);
    std::array::from_fn(|i| rec.max_error(i, 5.0, 6.0))
}

fn triple(e: [f64; 3]) -> String {
    format!("({:.2e}, {:.2e}, {:.2e})", e[0], e[1], e[2])
}

fn largest(e: [f64; 3]) -> f64 {
    e.into_iter().fold(0.0, f64::max)
}

/// Without compensation the residual on the fast link oscillation is a pure sampling effect
/// of first order: holding ū over h lags it by h/2 on the 24.6 rad/s motion (rectified
/// through the attitude in Case-R). Halving h must halve it; the continuous-time loop
/// (`closed_loop.rs`) has none.
#[test]
fn oscillation_residual_is_first_order_without_compensation() {
    for elastic in [false, true] {
        let (coarse, fine) = (
            largest(oscillation_residual(elastic, false, 2e-4)),
            largest(oscillation_residual(elastic, false, 1e-4)),
        );
        println!(
            "oscillation, no compensation, elastic={elastic}: residual |e| {coarse:.2e} at \
             0.2 ms, {fine:.2e} at 0.1 ms"
        );
        // First order: ratio 2 up to the O(h²) terms (a few % at these steps).
        let ratio = coarse / fine;
        assert!((1.8..2.2).contains(&ratio), "ratio {ratio}");
    }
}

/// With the compensation the residual is second order: halving h divides it by 4 (up to
/// the O(h³) terms, ~ωh ≈ 0.5 % here). In Case-R the θ12 residual is the constant hold's
/// limit, (h²/12)·|θ̈12| with |θ̈12| = a ω² for the default desired amplitude a after the
/// ramp (see `control::zoh`): within a few % of it, the rest being the higher orders and the
/// coupling. At 0.1 ms everything is below the 1e-6; at the scenarios' 1 ms the
/// residual is still far below the uncompensated one (measured ~350× in Case-R, ~24× in
/// Case-E; 10× asserted).
#[test]
fn oscillation_residual_is_second_order_with_compensation() {
    let omega = 2.0 * std::f64::consts::PI / 0.255;
    for elastic in [false, true] {
        let (coarse, fine) = (
            oscillation_residual(elastic, true, 2e-4),
            oscillation_residual(elastic, true, 1e-4),
        );
        let ratio = largest(coarse) / largest(fine);
        println!(
            "oscillation, compensated, elastic={elastic}: residual (x1, z1, θ12) {} \
             at 0.2 ms, {} at 0.1 ms, ratio {ratio:.2}",
            triple(coarse),
            triple(fine)
        );
        assert!((3.8..4.2).contains(&ratio), "ratio {ratio}");
        assert!(largest(fine) < 1e-6, "{fine:?}");
        if !elastic {
            let a = ControllerConfig::nominal(false).oscillation.amplitude;
            let limit = 1e-8 / 12.0 * a * omega * omega;
            assert!(
                (fine[2] / limit - 1.0).abs() < 0.05,
                "{} vs {limit}",
                fine[2]
            );
        }
        let (held, compensated) = (
            largest(oscillation_residual(elastic, false, 1e-3)),
            largest(oscillation_residual(elastic, true, 1e-3)),
        );
        println!("  at 1 ms: {held:.2e} without, {compensated:.2e} with compensation");
        assert!(compensated < held / 10.0, "{compensated} vs {held}");
    }
}

/// Worst |e − e_ode| / |e0| after a step of the `*_ref` inputs at 4 s (trajectory 3).
fn after_reference_step(elastic: bool, zoh: bool, h: f64) -> f64 {
    let p = Params::nominal(elastic);
    let mut cfg = ControllerConfig::nominal(elastic);
    cfg.trajectory = Trajectory::External;
    cfg.desired_start = [0.3, -0.2, 0.4];
    let refs = |t: f64| {
        if t < 4.0 {
            [0.3, -0.2, 0.4]
        } else {
            [1.0, -0.5, 0.1]
        }
    };
    let mut plant = SimpleRk4 {
        params: p,
        x: at_rest(&p, 0.0, 0.0, 0.0),
        max_step: h,
    };
    let rec = run_zoh(cfg, zoh, &mut plant, h, 8.0, refs);
    assert!(rec.failed.is_none(), "{:?}", rec.failed);
    ode_agreement(&cfg, &rec, 4.0, 8.0)
}

/// A step of the reference inputs makes the law's ū jump at a grid point; extrapolating
/// across it would deliver the jump h/2 early, a first-order error (2.6e-3 of |e0| at
/// 0.1 ms, as large as without compensation). The controller discounts the jump
/// (`Controller::extrapolation`): second order, measured 3.5e-6 (Case-R) and 2.0e-6
/// (Case-E) of |e0| at 0.1 ms.
#[test]
fn reference_steps_are_not_extrapolated() {
    for elastic in [false, true] {
        let (coarse, fine) = (
            after_reference_step(elastic, true, 2e-4),
            after_reference_step(elastic, true, 1e-4),
        );
        let held = after_reference_step(elastic, false, 1e-4);
        println!(
            "after the reference step, elastic={elastic}: |e − e_ode|/|e0| {coarse:.2e} at \
             0.2 ms, {fine:.2e} at 0.1 ms ({held:.2e} without compensation)"
        );
        let ratio = coarse / fine;
        assert!((3.6..4.4).contains(&ratio), "ratio {ratio}");
        assert!(fine < 1e-5 && fine < held / 100.0, "{fine} vs {held}");
    }
}

/// Report Sec. II-A with the real plant (impact at t_g), 1 ms control step, ideal sensors, no
/// actuator limits: knowing the object mass must reduce the post-grasp error.
///
/// Case-R: every output tracks better. Case-E: with the object unknown the loop is unstable
/// after the grasp. Why: the θ12 channel acts through the joint spring on the link inertia
/// mL, which the 0.5 kg object raises from 0.016 to 0.108 kg m² (free-floating: 0.014 to
/// 0.074); the plant's gain from ū to θ12⁽⁴⁾ is then κ ≈ 0.18 of the model's, and
/// s⁴ + κ(k3 s³ + k2 s² + k1 s + k0) with the quadruple-pole gains is Hurwitz only for
/// κ > 1/5 (Routh: 96κ³ > 16κ² + 16κ³). In Case-R the rotor inertia dominates mB and κ ≈ 0.88.
#[test]
fn known_object_mass_tracks_better_after_the_grasp() {
    let h = 1e-3;
    for elastic in [false, true] {
        let mut plant_cfg = PlantConfig::nominal(elastic);
        plant_cfg.grasp = Some(Grasp::table_one());
        plant_cfg.limits.enabled = false;
        if elastic {
            plant_cfg.params.ke = 30.0;
        }
        let mut records = Vec::new();
        for known in [false, true] {
            let mut cfg = ControllerConfig::nominal(elastic);
            cfg.model = plant_cfg.params;
            cfg.trajectory = Trajectory::Grasp;
            cfg.known_object_mass = known;
            let mut plant = Plant::new(plant_cfg, 0.0).unwrap();
            records.push(run(cfg, &mut plant, h, 8.0, |_| [0.0; 3]));
        }
        let t_g = Grasp::table_one().t_g;
        let errors = |rec: &Record| -> [f64; 3] {
            std::array::from_fn(|i| rec.max_error(i, t_g + 0.5, 8.0))
        };
        let (unknown, known) = (&records[0], &records[1]);
        assert!(known.failed.is_none(), "{:?}", known.failed);
        println!(
            "grasp elastic={elastic}: max |e| after t_g + 0.5 s, unknown mass {:?} (diverged: {}), known mass {:?}",
            errors(unknown),
            unknown.failed.is_some(),
            errors(known)
        );
        if elastic {
            assert!(
                unknown.failed.is_some(),
                "Case-E with the object unknown was expected to diverge"
            );
            // Known mass: the link's swing settles; bounds well above the measured 0.57 m,
            // 0.04 m, 0.22 rad but far below a divergence.
            let e = errors(known);
            assert!(e[0] < 1.0 && e[1] < 0.1 && e[2] < 0.5, "{e:?}");
        } else {
            assert!(unknown.failed.is_none(), "{:?}", unknown.failed);
            let (eu, ek) = (errors(unknown), errors(known));
            for i in 0..3 {
                assert!(ek[i] < eu[i], "output {i}: known {ek:?} vs unknown {eu:?}");
            }
        }
    }
}

//! The references r(t) that drive the TG, one per trajectory, and the TG state a run starts
//! from. The TG is (μ/(s + μ))⁴ per output, μ the configured `tg_pole_*`.
//!
//! Trajectory 1, the report's aerial grasp (Figs. 3–4), is read off the figures as the
//! report's own fourth-order TG driven by steps and plateaus (model.md, "The report's
//! scenarios"):
//! * x1: a step of `grasp_x_travel` = 10 m at t = 0 through a repeated pole λx = 1.886 rad/s.
//!   That alone reproduces Fig. 3's x1 insets: x1_d(t_g = 2.67) = 7.40 m at 2.6 m/s,
//!   8.1 m at 2.95 s, 9.84 m at 5 s; it is fastest (4.2 m/s) at 3/λx ≈ 1.6 s, not at t_g.
//! * z1: a plateau `grasp_z_amplitude` = 0.36 m down from t = 0, reached by t_g, then from
//!   t_g a plateau `grasp_z_after` = −0.4 m (up), both through λz = 5 rad/s: at t_g the
//!   PVTOL is at its lowest and begins to rise (the report's text), 0.36 m there and 0.27 m
//!   at 3.05 s (Fig. 4's z1 inset: 0.24–0.36 m over 2.65–3.05 s), the extremes ±0.4 m are
//!   Fig. 3's z1 axis.
//! * θ12: a plateau `grasp_theta12_amplitude` = 0.5 rad from t = 0 through λθ = 5 rad/s,
//!   at 0.5 rad from about 2 s on: "at its maximum orientation" at t_g, Figs. 3–4's θ12
//!   insets (0.4–0.5, 0.45–0.55 rad after t_g). A faster θ12 filter would swing the link
//!   up at the start harder than the ±5 N.m motor allows (Case-R: Jm θ̈).
//!
//! So that the desired outputs are exactly that profile whatever this controller's own TG
//! poles, r is the profile y passed through the inverse of the TG:
//! r = y + 4 ẏ/μ + 6 ÿ/μ² + 4 y⁽³⁾/μ³ + y⁽⁴⁾/μ⁴, and the TG starts on y's jet at t0. (y⁽⁴⁾
//! jumps at the steps; the TG integrates r, so y_d stays C³.)
//!
//! Trajectory 2, the link oscillation (Figs. 5–6): θ12_d = θ12_d0 + a(t) cos(ω (t − t_p)),
//! ω = 2π/`osc_period`, t_p = `osc_peak_time`, a(t) = `osc_amplitude` · min(1,
//! t/`osc_ramp`); r is fed with the inverse gain and phase of the TG at ω, so that θ12_d
//! has that amplitude and phase.
//! x1, z1 are held at the start pose.

use std::f64::consts::PI;

use super::config::{ControllerConfig, Trajectory};
use super::tg::TgState;

/// The report's TG poles [rad/s] for trajectory 1 (x1, z1, θ12), each of multiplicity four;
/// why each value: the module documentation.
pub const GRASP_TG_POLES: [f64; 3] = [-1.886, -5.0, -5.0];

/// `osc_peak_time` [s]: an instant at which the desired θ12 is at a maximum, read from
/// Figs. 5–6 at the report's period 0.255 s: θ12 maxima in 4.46–4.51 s (Fig. 5) and
/// 4.44–4.54 s (Fig. 6); θ̇12 maxima, a quarter period earlier, in 3.64–3.68 s (Fig. 5),
/// 3.6–3.7 and 4.65–4.69 s (Fig. 6); Case-R's torque peaks (θ12 at its minimum, θ̈12 at
/// its maximum) half a period off, in 4.09–4.12 s (Fig. 5). Their mean: 4.486 s. Anchoring
/// the phase at an instant rather than at t = 0 keeps the peaks there at any period.
pub const OSC_PEAK_TIME: f64 = 4.486;

/// The report's oscillation period [s] (its free-swing identification on Table I's arm).
pub const OSC_PERIOD: f64 = 0.255;

/// A step counts as taken from this much before its instant on (the controller's and the
/// plant's tolerance for t_g), so that a communication grid reaching t_g up to rounding
/// sees y⁽⁴⁾ jump at that grid point, as the plant's model switch does.
const TIME_SNAP: f64 = 1e-9;

/// [y, ẏ, ÿ, y⁽³⁾, y⁽⁴⁾] of a unit step at t = 0 through (λ/(s + λ))⁴, from rest.
/// With u = λt: y = 1 − e^{−u}(1 + u + u²/2 + u³/6), ẏ = λ e^{−u} u³/6 and each further
/// derivative one more λ d/du.
#[inline]
fn step_jet(t: f64, lambda: f64) -> [f64; 5] {
    if t < -TIME_SNAP {
        return [0.0; 5];
    }
    let u = lambda * t.max(0.0);
    let e = (-u).exp();
    let (u2, u3) = (u * u, u * u * u);
    let l2 = lambda * lambda;
    [
        1.0 - e * (1.0 + u + u2 / 2.0 + u3 / 6.0),
        lambda * e * u3 / 6.0,
        l2 * e * (u2 / 2.0 - u3 / 6.0),
        l2 * lambda * e * (u - u2 + u3 / 6.0),
        l2 * l2 * e * (1.0 - 3.0 * u + 1.5 * u2 - u3 / 6.0),
    ]
}

/// Σ weight · (step at `at` through λ): [y, ẏ, ÿ, y⁽³⁾, y⁽⁴⁾] at t.
fn steps_jet(t: f64, lambda: f64, steps: &[(f64, f64)]) -> [f64; 5] {
    let mut jet = [0.0; 5];
    for &(at, weight) in steps {
        for (acc, v) in jet.iter_mut().zip(step_jet(t - at, lambda)) {
            *acc += weight * v;
        }
    }
    jet
}

/// Trajectory 1's desired outputs and their first four derivatives at `t`.
pub fn grasp_profile(cfg: &ControllerConfig, t: f64) -> [[f64; 5]; 3] {
    let shape = &cfg.grasp_shape;
    let lambda = GRASP_TG_POLES.map(|p| -p);
    let x = steps_jet(t, lambda[0], &[(0.0, shape.x_travel)]);
    let z = steps_jet(
        t,
        lambda[1],
        &[
            (0.0, shape.z_amplitude),
            (cfg.t_g, shape.z_after - shape.z_amplitude),
        ],
    );
    let theta12 = steps_jet(t, lambda[2], &[(0.0, shape.theta12_amplitude)]);
    let mut jets = [x, z, theta12];
    for (jet, start) in jets.iter_mut().zip(cfg.desired_start) {
        jet[0] += start;
    }
    jets
}

/// The TG state a run starting at `t0` begins with: trajectory 1 on its profile's jet (at
/// rest at the desired start for t0 ≤ 0), the others at rest at the desired start.
pub fn initial_tg_state(cfg: &ControllerConfig, t0: f64) -> TgState {
    match cfg.trajectory {
        Trajectory::Grasp => grasp_profile(cfg, t0).map(|j| [j[0], j[1], j[2], j[3]]),
        _ => cfg.desired_start.map(|y| [y, 0.0, 0.0, 0.0]),
    }
}

/// r(t) for the configured trajectory; `refs` are the `*_ref` inputs (trajectory 3).
#[inline]
pub fn reference(cfg: &ControllerConfig, t: f64, refs: &[f64; 3]) -> [f64; 3] {
    let d0 = cfg.desired_start;
    match cfg.trajectory {
        Trajectory::Hold => d0,
        Trajectory::External => *refs,
        Trajectory::Grasp => {
            let jets = grasp_profile(cfg, t);
            std::array::from_fn(|i| {
                let mu = -cfg.tg_poles[i];
                let j = &jets[i];
                j[0] + (4.0 * j[1] + (6.0 * j[2] + (4.0 * j[3] + j[4] / mu) / mu) / mu) / mu
            })
        }
        Trajectory::Oscillation => {
            let osc = &cfg.oscillation;
            let omega = 2.0 * PI / osc.period;
            let lambda = -cfg.tg_poles[2];
            let ratio = lambda * lambda / (lambda * lambda + omega * omega);
            let gain = ratio * ratio;
            let lag = 4.0 * (omega / lambda).atan();
            let ramp = if t <= 0.0 {
                0.0
            } else if t >= osc.ramp {
                1.0
            } else {
                t / osc.ramp
            };
            let phase = omega * (t - osc.peak_time) + lag;
            let theta12 = d0[2] + osc.amplitude * ramp / gain * phase.cos();
            [d0[0], d0[1], theta12]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::gains::quadruple_pole;
    use super::super::tg;
    use super::*;

    #[test]
    fn step_jet_derivatives_agree_with_finite_differences() {
        let (lambda, h) = (1.886, 1e-5);
        for t in [0.3, 1.59, 2.67, 6.0] {
            let (lo, hi) = (step_jet(t - h, lambda), step_jet(t + h, lambda));
            let jet = step_jet(t, lambda);
            for k in 0..4 {
                let fd = (hi[k] - lo[k]) / (2.0 * h);
                // Central differences: error ~ h² y⁽ᵏ⁺³⁾/6 ≈ 1e-10 · λ⁵, plus rounding
                // 1e-16 / h.
                assert!((fd - jet[k + 1]).abs() < 1e-8, "t = {t}, k = {k}");
            }
        }
        assert_eq!(step_jet(-0.1, lambda), [0.0; 5]);
        assert_eq!(step_jet(-1e-12, lambda), step_jet(0.0, lambda));
        assert_eq!(step_jet(0.0, lambda)[..4], [0.0; 4]);
    }

    #[test]
    fn grasp_profile_is_the_reports_reading_of_fig_3() {
        let mut cfg = ControllerConfig::nominal(false);
        cfg.trajectory = Trajectory::Grasp;
        let at = |t: f64| grasp_profile(&cfg, t);
        // x1: 7.40 m and 2.6 m/s at t_g, 9.84 m at 5 s, fastest 4.2 m/s at 3/λ (model.md).
        let g = at(cfg.t_g);
        assert!((g[0][0] - 7.40).abs() < 0.005, "{}", g[0][0]);
        assert!((g[0][1] - 2.61).abs() < 0.01, "{}", g[0][1]);
        assert!((at(5.0)[0][0] - 9.84).abs() < 0.005);
        let t_fast = 3.0 / 1.886;
        assert!((at(t_fast)[0][1] - 4.2).abs() < 0.05);
        assert!(
            at(t_fast)[0][2].abs() < 1e-12,
            "zero acceleration at the fastest point"
        );
        // z1 at its lowest at t_g, at rest, then rising (−z): 0.36 m, then 0.27 m at 3.05 s.
        // (λz t_g = 13.4: the dive is within 0.1 % of its plateau, its rate 1 mm/s.)
        assert!((g[1][0] - 0.36).abs() < 1e-3 && g[1][1].abs() < 2e-3);
        assert!(at(cfg.t_g + 0.05)[1][1] < 0.0);
        assert!((at(3.05)[1][0] - 0.265).abs() < 0.01, "{}", at(3.05)[1][0]);
        assert!((at(20.0)[1][0] + 0.4).abs() < 1e-9);
        // θ12 on its 0.5 rad plateau at t_g (the same 0.1 % and 2 mrad/s as z1).
        assert!((g[2][0] - 0.5).abs() < 1e-3 && g[2][1].abs() < 3e-3);
        assert_eq!(initial_tg_state(&cfg, 0.0), [[0.0; 4]; 3]);
    }

    #[test]
    fn the_tg_driven_by_the_grasp_reference_outputs_the_profile() {
        // Whatever this controller's TG poles, the inverse filter in r makes y_d = profile.
        for poles in [[-5.0, -5.0, -20.0], [-3.0, -12.0, -8.0]] {
            let mut cfg = ControllerConfig::nominal(true);
            cfg.trajectory = Trajectory::Grasp;
            cfg.tg_poles = poles;
            let c = poles.map(quadruple_pole);
            let lambda_max = poles.iter().fold(0.0f64, |m, p| m.max(-p));
            let mut x = initial_tg_state(&cfg, 0.0);
            let h = 1e-3;
            let mut worst: f64 = 0.0;
            for k in 0..6000 {
                let t = k as f64 * h;
                tg::advance(&c, lambda_max, &mut x, t, h, |s| {
                    reference(&cfg, s, &[0.0; 3])
                });
                let want = grasp_profile(&cfg, t + h);
                for i in 0..3 {
                    worst = worst.max((x[i][0] - want[i][0]).abs());
                }
            }
            // Exact but for the step at t_g: RK4 samples r at the ends of the step that
            // reaches it, so one step integrates the y⁽⁴⁾ jump Δ = 0.76 m · 5⁴ over h/6:
            // y⁽³⁾ off by Δ h / 6 ≈ 0.08 m/s³, which the TG (μ ≥ 5) turns into at most
            // ~0.08/μ³ ≈ 6e-4 m of y_d (measured 1.4e-4); far below any tracking error.
            assert!(worst < 6e-4, "poles {poles:?}: {worst}");
        }
    }

    #[test]
    fn oscillation_peaks_where_the_reports_figures_do() {
        let mut cfg = ControllerConfig::nominal(true);
        cfg.trajectory = Trajectory::Oscillation;
        let osc = cfg.oscillation;
        let omega = 2.0 * PI / osc.period;
        assert!((osc.amplitude - 0.2).abs() < 1e-12 && (osc.period - 0.255).abs() < 1e-12);
        assert_eq!(osc.peak_time, OSC_PEAK_TIME);
        // r leads θ12_d by the TG's phase at ω: r(t_p − lag/ω) is r's own maximum.
        let lambda = -cfg.tg_poles[2];
        let lag = 4.0 * (omega / lambda).atan();
        let r = |t: f64| reference(&cfg, t, &[0.0; 3])[2];
        let t_r = OSC_PEAK_TIME - lag / omega;
        let h = 1e-6;
        assert!(r(t_r) > r(t_r - h) && r(t_r) > r(t_r + h));
    }
}

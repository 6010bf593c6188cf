//! Sampled-data (zero-order-hold) compensation: what to output at a communication point t so
//! that a plant holding it over [t, t + h] receives what the continuous-time law would have
//! delivered over that step, and how to advance the controller's integrators meanwhile.
//!
//! # Why
//!
//! The law is continuous: u_t, u̇_t (and in Case-R τ, τ̇) are integrator states that move
//! within a step, and u_r (and in Case-E τ) are functions of the state that move with it. A
//! co-simulation plant holds each input constant over the step. Holding the value at t
//! instead of the step's mean delays every input by h/2, so y⁽⁴⁾ ≈ v(t − h/2) instead of v:
//! on a persistent motion (the 24.6 rad/s link oscillation of trajectory 2) that leaves a
//! tracking error proportional to h. Inside the controller the same happens to the
//! integrators if ū is held over the step (u̇_t then lags ∫ü_t by h/2), so compensating the
//! outputs alone still leaves a first-order error.
//!
//! # What
//!
//! Over the coming step ū is extrapolated by the quadratic through its values at the last
//! three communication points, ū(t + σ) ≈ ū(t) + d1 σ + d2 σ² (error O(h³)). Then
//! * the integrators advance exactly under that quadratic;
//! * a direct output (u_r; Case-E τ) is the quadratic's mean over the step, which for equal
//!   steps is the third-order Adams–Bashforth combination (23 ū(t) − 16 ū(t − h) +
//!   5 ū(t − 2h)) / 12;
//! * an integrator output (u_t; Case-R τ) is its mean over the step, x + ẋ h/2 + ẍ h²/6 +
//!   x⁽³⁾ h³/24, with ẍ and x⁽³⁾ as the earlier points predict them, not ū(t), so that it keeps
//!   no direct feedthrough (error O(h⁴) in the mean).
//!
//! The velocities the plant gains and the controller's states are then right to O(h⁴) per
//! step. What no constant hold can fix is the position gained within the step: with the
//! mean, ∫(h − σ)(u − mean) dσ = −u̇ h³/12 per step, which sums to a bounded offset of the
//! grid positions, (h²/12) times the input-driven acceleration. That is the residual left,
//! O(h²): about 3.5e-7 rad on the Case-R θ12 oscillation (|θ̈12| ≈ 425 rad/s²) at h = 0.1 ms.
//!
//! # Limits
//!
//! The coming step is unknown when the host reads the outputs (FMI: set inputs, get outputs,
//! then `fmi2DoStep(t, h)`); the last step is used, exact for fixed-step masters. If the host
//! changes the step, the mean is off by ẋ (h − ĥ)/2, the order of no compensation. With one
//! earlier point only the extrapolation is linear (second-order Adams–Bashforth, 3/2 and
//! −1/2), with none (the first point after initialization, or after the communication time
//! jumped: a restored state, a re-initialization) there is none and the output is the value
//! at t: if ū moves fast right at the start (a reference step through the TG at t0), that
//! one held step dominates the error (7e-5 of |e0| at 0.1 ms instead of 1e-5), still O(h²).
//! Across the model switch at t_g, a known discontinuity of ū, nothing is extrapolated; a
//! step of the `*_ref` inputs (trajectory 3) is discounted from the history, see
//! [`History::extrapolation`].
//! The price is high-frequency gain: a jump J of ū (a new noisy sample) reaches the plant as
//! 23/12 J, 7/12 J, then J over three steps — the impulse delivered, Σ u h, is the same,
//! only advanced by h/2.

use serde::{Deserialize, Serialize};

/// Whether a controller compensates the hold unless told otherwise: on, because with
/// continuous measurements (the plant's default sensors) it is what makes a sampled loop
/// follow the designed error dynamics; the report's studies, with sensors sampled at 30 Hz
/// and 500 Hz, switch it off (`docs/reproduction.md`, "Tuning kept").
pub const COMPENSATION_BY_DEFAULT: bool = true;

/// A communication point the controller stepped from: what it computed there and the step
/// it took.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    pub t: f64,
    pub h: f64,
    /// The DFL's new inputs at `t`.
    pub ubar: [f64; 3],
    /// Whether the controller's model at `t` was the post-grasp one.
    pub post_grasp: bool,
    /// The `*_ref` inputs at `t` (trajectory 3), whose jumps the extrapolation discounts.
    pub refs: [f64; 3],
}

/// Relative tolerance on "t is where a step ended": a grid k·h and a sum of steps differ by
/// rounding only.
const CONTINUES_TOLERANCE: f64 = 1e-6;

impl Point {
    #[inline]
    fn ends_at(&self, t: f64) -> bool {
        (t - self.t - self.h).abs() <= CONTINUES_TOLERANCE * self.h
    }
}

/// The last two points, newest first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct History {
    last: Option<Point>,
    before: Option<Point>,
}

/// ū over the coming step, ū(t + σ) ≈ ū(t) + d1 σ + d2 σ², per component, and what the
/// history alone predicts for ū(t) and ū̇(t) (for the outputs without direct feedthrough).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extrapolation {
    /// The step the history was taken at: the best guess of the coming one.
    pub h: f64,
    pub d1: [f64; 3],
    pub d2: [f64; 3],
    pub predicted: [f64; 3],
    pub predicted_rate: [f64; 3],
}

impl History {
    pub fn push(&mut self, point: Point) {
        self.before = self.last.replace(point);
    }

    /// The extrapolation from the points that lead to `t` without a gap (a restored or
    /// reinitialized run) and without the model switch; `None` without such a last point.
    ///
    /// `jump(refs)` is the step ū took because the `*_ref` inputs changed from `refs` to
    /// their value at `t` (zero if they did not): a reference input is held by the master
    /// and jumps at the grid points, so the law's ū jumps there too, and extrapolating the
    /// jump would deliver it h/2 early, a first-order error. The earlier points are shifted
    /// by it, so that only the smooth part of ū is extrapolated. (The predictions for the
    /// outputs without feedthrough cannot see a jump at t; they err by O(J h²) in the mean.)
    #[inline]
    pub fn extrapolation(
        &self,
        t: f64,
        ubar: &[f64; 3],
        post_grasp: bool,
        jump: impl Fn(&[f64; 3]) -> [f64; 3],
    ) -> Option<Extrapolation> {
        let last = self.last.filter(|l| l.ends_at(t))?;
        let before = self
            .before
            .filter(|b| b.ends_at(last.t) && b.post_grasp == last.post_grasp);
        let mut x = Extrapolation {
            h: last.h,
            d1: [0.0; 3],
            d2: [0.0; 3],
            predicted: last.ubar,
            predicted_rate: [0.0; 3],
        };
        let rebased = |p: &Point| -> [f64; 3] {
            let shift = jump(&p.refs);
            std::array::from_fn(|i| p.ubar[i] + shift[i])
        };
        let last_ubar = rebased(&last);
        // The rebased slope over the step before the last one, for the curvature.
        let mut f12: Option<[f64; 3]> = None;
        if let Some(b) = before {
            let before_ubar = rebased(&b);
            f12 = Some(std::array::from_fn(|i| {
                (last_ubar[i] - before_ubar[i]) / b.h
            }));
            for i in 0..3 {
                // Not rebased: the prediction is of ū as the history saw it.
                x.predicted_rate[i] = (last.ubar[i] - b.ubar[i]) / b.h;
                x.predicted[i] += x.predicted_rate[i] * last.h;
            }
        }
        if last.post_grasp != post_grasp {
            return Some(x);
        }
        // Newton's divided differences: f01 over the last step, f012 over the last two.
        for (i, u) in ubar.iter().enumerate() {
            let f01 = (u - last_ubar[i]) / last.h;
            let f012 = match (f12, before) {
                (Some(f12), Some(b)) => (f01 - f12[i]) / (last.h + b.h),
                _ => 0.0,
            };
            x.d1[i] = f01 + f012 * last.h;
            x.d2[i] = f012;
        }
        Some(x)
    }
}

/// Advance a double integrator (x, ẋ) by h under ẍ(σ) = a + d1 σ + d2 σ².
#[inline(always)]
pub fn advance_double_integrator(x: &mut f64, x_dot: &mut f64, a: f64, d1: f64, d2: f64, h: f64) {
    let h2 = h * h;
    *x += h * *x_dot + h2 * (a / 2.0 + h * (d1 / 6.0 + h * d2 / 12.0));
    *x_dot += h * (a + h * (d1 / 2.0 + h * d2 / 3.0));
}

/// The mean over the coming step h of a double integrator at (x, ẋ) with ẍ(σ) ≈ a + b σ.
#[inline(always)]
pub fn integrator_mean(x: f64, x_dot: f64, a: f64, b: f64, h: f64) -> f64 {
    x + h * (x_dot / 2.0 + h * (a / 6.0 + h * b / 24.0))
}

/// The mean over the coming step h of a direct output u(σ) ≈ u + d1 σ + d2 σ².
#[inline(always)]
pub fn direct_mean(u: f64, d1: f64, d2: f64, h: f64) -> f64 {
    u + h * (d1 / 2.0 + h * d2 / 3.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A quadratic ū(t) = c0 + c1 t + c2 t² per component: what the extrapolation must
    /// reproduce exactly from three samples.
    fn quadratic(t: f64) -> [f64; 3] {
        [
            1.0 + 2.0 * t - 30.0 * t * t,
            -0.5 + 40.0 * t + 700.0 * t * t,
            3.0,
        ]
    }

    fn point(t: f64, h: f64, post_grasp: bool) -> Point {
        Point {
            t,
            h,
            ubar: quadratic(t),
            post_grasp,
            refs: [0.0; 3],
        }
    }

    fn no_jump(_: &[f64; 3]) -> [f64; 3] {
        [0.0; 3]
    }

    // Values here are O(1) to O(10) and the divided differences divide rounding by h² ≈ 1e-6:
    // 1e-8 relative is ample and still far below any wrong coefficient (order 1).
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-8 * b.abs().max(1.0)
    }

    #[test]
    fn three_points_extrapolate_a_quadratic_exactly_even_with_unequal_steps() {
        let (t2, h2, h1) = (0.3, 1.3e-3, 0.8e-3);
        let (t1, t) = (t2 + h2, t2 + h2 + h1);
        let mut history = History::default();
        history.push(point(t2, h2, false));
        history.push(point(t1, h1, false));
        let x = history
            .extrapolation(t, &quadratic(t), false, no_jump)
            .unwrap();
        assert_eq!(x.h, h1);
        // d/dt (c0 + c1 t + c2 t²) = c1 + 2 c2 t; the σ² coefficient is c2.
        let (c1, c2) = ([2.0, 40.0, 0.0], [-30.0, 700.0, 0.0]);
        for i in 0..3 {
            assert!(close(x.d1[i], c1[i] + 2.0 * c2[i] * t), "{x:?}");
            assert!(close(x.d2[i], c2[i]), "{x:?}");
            // The history alone predicts ū(t) linearly from t2, t1: off by c2 h1 (h1 + h2).
            let expected = quadratic(t)[i] - c2[i] * h1 * (h1 + h2);
            assert!(close(x.predicted[i], expected), "{x:?}");
            let rate = (quadratic(t1)[i] - quadratic(t2)[i]) / h2;
            assert!(close(x.predicted_rate[i], rate), "{x:?}");
        }
    }

    #[test]
    fn with_equal_steps_the_direct_mean_is_the_adams_bashforth_combination() {
        let h = 1e-3;
        let mut history = History::default();
        history.push(point(0.0, h, false));
        history.push(point(h, h, false));
        let ubar = [0.7, -2.0, 5.0];
        let x = history
            .extrapolation(2.0 * h, &ubar, false, no_jump)
            .unwrap();
        for (i, u) in ubar.into_iter().enumerate() {
            let mean = direct_mean(u, x.d1[i], x.d2[i], h);
            let ab3 = (23.0 * u - 16.0 * quadratic(h)[i] + 5.0 * quadratic(0.0)[i]) / 12.0;
            assert!(close(mean, ab3), "{mean} vs {ab3}");
        }
    }

    #[test]
    fn fewer_points_a_gap_or_the_model_switch_degrade_gracefully() {
        let h = 1e-3;
        let ubar = quadratic(2.0 * h);
        let mut history = History::default();
        assert!(history.extrapolation(0.0, &ubar, false, no_jump).is_none());
        history.push(point(h, h, false));
        // One point: the secant, no curvature.
        let x = history
            .extrapolation(2.0 * h, &ubar, false, no_jump)
            .unwrap();
        for (i, u) in ubar.into_iter().enumerate() {
            assert!(close(x.d1[i], (u - quadratic(h)[i]) / h));
            assert_eq!((x.d2[i], x.predicted_rate[i]), (0.0, 0.0));
        }
        // Not where the last step ended (a restored or re-initialized run): nothing.
        assert!(
            history
                .extrapolation(3.0 * h, &ubar, false, no_jump)
                .is_none()
        );
        assert!(history.extrapolation(h, &ubar, false, no_jump).is_none());
        // Across the switch: no slope, but the prediction from before it.
        history.push(point(2.0 * h, h, false));
        let x = history
            .extrapolation(3.0 * h, &[9.0; 3], true, no_jump)
            .unwrap();
        assert_eq!((x.d1, x.d2), ([0.0; 3], [0.0; 3]));
        assert!(close(
            x.predicted[1],
            2.0 * quadratic(2.0 * h)[1] - quadratic(h)[1]
        ));
        // The point before the switch is not used after it.
        history.push(point(3.0 * h, h, true));
        let x = history
            .extrapolation(4.0 * h, &quadratic(4.0 * h), true, no_jump)
            .unwrap();
        assert_eq!((x.d2, x.predicted_rate), ([0.0; 3], [0.0; 3]));
    }

    #[test]
    fn a_jump_of_the_reference_inputs_is_not_extrapolated() {
        // ū is the quadratic plus J from t on, because the refs changed at t: shifted by J,
        // the earlier points give the quadratic's own slope and curvature.
        let h = 1e-3;
        let (t, jump) = (2.0 * h, [0.4, -3.0, 0.0]);
        let mut history = History::default();
        history.push(point(0.0, h, false));
        history.push(point(h, h, false));
        let ubar: [f64; 3] = std::array::from_fn(|i| quadratic(t)[i] + jump[i]);
        let refs_before = [0.0; 3];
        let shift = |refs: &[f64; 3]| if *refs == refs_before { jump } else { [0.0; 3] };
        let x = history.extrapolation(t, &ubar, false, shift).unwrap();
        let (c1, c2) = ([2.0, 40.0, 0.0], [-30.0, 700.0, 0.0]);
        for i in 0..3 {
            assert!(close(x.d1[i], c1[i] + 2.0 * c2[i] * t), "{x:?}");
            assert!(close(x.d2[i], c2[i]), "{x:?}");
        }
        // Without the shift the jump would dominate the slope: J / h.
        let naive = history.extrapolation(t, &ubar, false, no_jump).unwrap();
        assert!((naive.d1[1] - x.d1[1]).abs() > 0.9 * 3.0 / h);
    }

    /// Under ẍ = a + d1 σ + d2 σ² the integrator is the quartic; its mean over the step with
    /// ẍ ≈ a + bσ omits only the d2 term. Rounding of O(1) values: 1e-15.
    #[test]
    fn double_integrator_follows_the_quartic_and_its_mean() {
        let (x0, v0, a, d1, d2, h) = (1.5, -0.7, 2.0, 30.0, -400.0, 0.01);
        let (mut x, mut v) = (x0, v0);
        advance_double_integrator(&mut x, &mut v, a, d1, d2, h);
        let quartic = x0 + v0 * h + a * h * h / 2.0 + d1 * h.powi(3) / 6.0 + d2 * h.powi(4) / 12.0;
        let rate = v0 + a * h + d1 * h * h / 2.0 + d2 * h.powi(3) / 3.0;
        assert!((x - quartic).abs() < 1e-15 && (v - rate).abs() < 1e-15);
        // ∫₀ʰ (x0 + v0 σ + a σ²/2 + b σ³/6) dσ / h.
        let mean = integrator_mean(x0, v0, a, d1, h);
        let exact = x0 + v0 * h / 2.0 + a * h * h / 6.0 + d1 * h.powi(3) / 24.0;
        assert!((mean - exact).abs() < 1e-15);
        // ∫₀ʰ (u + d1 σ + d2 σ²) dσ / h.
        assert!((direct_mean(2.0, 4.0, 6.0, 0.5) - (2.0 + 1.0 + 0.5)).abs() < 1e-15);
    }
}

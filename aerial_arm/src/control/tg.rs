//! TG, the trajectory generator of the report's Fig. 1: per output the linear filter
//! y_d⁽⁴⁾ = λ⁴ (r − y_d) − 4λ³ ẏ_d − 6λ² ÿ_d − 4λ y_d⁽³⁾, i.e. y_d = (λ/(s + λ))⁴ r, whose
//! state (y_d, ẏ_d, ÿ_d, y_d⁽³⁾) and y_d⁽⁴⁾ are exactly the desired derivatives the LC needs.
//!
//! Over a step the filter is integrated by classical RK4 with r evaluated at the substep
//! times, with substeps no longer than 0.05/λ: the per-substep relative error of RK4 on this
//! linear system is (λh)⁵/120 ≈ 3e-9, far below anything the loop can see, and the cost
//! (one substep per 1 ms step at λ ≤ 50 rad/s) is negligible.

/// (y_d, ẏ_d, ÿ_d, y_d⁽³⁾) for each of (x1, z1, θ12).
pub type TgState = [[f64; 4]; 3];

/// The longest RK4 substep, in units of 1/λ.
const MAX_LAMBDA_H: f64 = 0.05;

/// y_d⁽⁴⁾ for one output with filter coefficients `c` = [c0, c1, c2, c3] (see `gains`).
#[inline(always)]
pub fn fourth_derivative(c: &[f64; 4], x: &[f64; 4], r: f64) -> f64 {
    c[0] * (r - x[0]) - c[1] * x[1] - c[2] * x[2] - c[3] * x[3]
}

/// d/dt of the TG state for the reference values `r`.
#[inline]
pub fn rates(c: &[[f64; 4]; 3], x: &TgState, r: &[f64; 3]) -> TgState {
    std::array::from_fn(|i| {
        [
            x[i][1],
            x[i][2],
            x[i][3],
            fourth_derivative(&c[i], &x[i], r[i]),
        ]
    })
}

/// Advance the TG state from `t` by `h`, with `r(t)` the reference.
/// How many RK4 substeps `advance` takes for a step of `h` (before rounding up).
pub fn substeps(h: f64, lambda_max: f64) -> f64 {
    h * lambda_max / MAX_LAMBDA_H
}

/// A step needing more substeps than this is refused rather than run for hours.
pub const MAX_SUBSTEPS: f64 = 1e8;

/// `Err` with the message both controllers return when a step of `h` would need more than
/// [`MAX_SUBSTEPS`] substeps (fast TG poles, a long step).
pub fn check_substeps(h: f64, lambda_max: f64) -> Result<(), String> {
    let substeps = substeps(h, lambda_max);
    if substeps > MAX_SUBSTEPS {
        return Err(format!(
            "a communication step of h = {h} s needs {substeps:.3e} trajectory-generator \
             substeps; at most {MAX_SUBSTEPS:e} are allowed per call (use shorter steps)"
        ));
    }
    Ok(())
}

pub fn advance(
    c: &[[f64; 4]; 3],
    lambda_max: f64,
    x: &mut TgState,
    t: f64,
    h: f64,
    r: impl Fn(f64) -> [f64; 3],
) {
    let n = (substeps(h, lambda_max).ceil() as usize).max(1);
    let dt = h / n as f64;
    let along = |x: &TgState, k: &TgState, s: f64| -> TgState {
        std::array::from_fn(|i| std::array::from_fn(|j| x[i][j] + s * k[i][j]))
    };
    for step in 0..n {
        let t0 = t + step as f64 * dt;
        let r_mid = r(t0 + 0.5 * dt);
        let k1 = rates(c, x, &r(t0));
        let k2 = rates(c, &along(x, &k1, 0.5 * dt), &r_mid);
        let k3 = rates(c, &along(x, &k2, 0.5 * dt), &r_mid);
        let k4 = rates(c, &along(x, &k3, dt), &r(t0 + dt));
        for i in 0..3 {
            for j in 0..4 {
                x[i][j] += dt / 6.0 * (k1[i][j] + 2.0 * k2[i][j] + 2.0 * k3[i][j] + k4[i][j]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::gains::quadruple_pole;
    use super::*;

    #[test]
    fn step_response_matches_the_closed_form_of_the_quadruple_lag() {
        // y(t) = 1 − e^{−λt} (1 + λt + (λt)²/2 + (λt)³/6) for a unit step from rest.
        let lambda = 7.0;
        let c = [quadruple_pole(-lambda); 3];
        let mut x = [[0.0; 4]; 3];
        let h = 1e-3;
        for k in 0..1000 {
            advance(&c, lambda, &mut x, k as f64 * h, h, |_| [1.0; 3]);
        }
        let lt = lambda * 1.0;
        let exact = 1.0 - (-lt).exp() * (1.0 + lt + lt * lt / 2.0 + lt * lt * lt / 6.0);
        // RK4 at λh = 0.007: global error ~ (λh)⁴ ≈ 2e-9.
        assert!((x[0][0] - exact).abs() < 1e-9, "{} vs {exact}", x[0][0]);
        // And ẏ = λ (λt)³/6 e^{−λt}.
        let rate = lambda * lt * lt * lt / 6.0 * (-lt).exp();
        assert!((x[0][1] - rate).abs() < 1e-8);
    }
}

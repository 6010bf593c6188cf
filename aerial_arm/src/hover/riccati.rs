//! The continuous-time algebraic Riccati equation AᵀP + PA − P B R⁻¹ Bᵀ P + Q = 0, by the
//! matrix sign function of its Hamiltonian (Roberts 1971; Byers' determinant scaling).
//!
//! Why this method: it needs only inverses and one least-squares solve, all in nalgebra, and
//! unlike Newton–Kleinman it needs no initial stabilizing gain (the hover is only marginally
//! stable: x1 and z1 are free double integrators). The matrices are at most 10×10, so the
//! ~10–30 quadratically convergent iterations on the 20×20 Hamiltonian cost microseconds,
//! once per run at initialization.

use nalgebra::DMatrix;

/// Relative change of the sign iterate below which it has converged.
const SIGN_TOLERANCE: f64 = 1e-13;
const MAX_ITERATIONS: usize = 100;

/// The stabilizing solution P (symmetric, positive semi-definite) for stabilizable (A, B),
/// detectable (Q, A), Q ≥ 0 and R > 0.
pub fn care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, String> {
    let n = a.nrows();
    let r_inv = r
        .clone()
        .try_inverse()
        .ok_or("the input weight R is singular")?;
    let g = b * r_inv * b.transpose();
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g));
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));

    let mut z = h;
    let size = (2 * n) as f64;
    let mut converged = false;
    for _ in 0..MAX_ITERATIONS {
        let lu = z.clone().lu();
        // Scaling by |det Z|^(−1/2n) speeds the first iterations up; computed through the
        // logarithm so a 20×20 determinant cannot overflow.
        let log_det: f64 = lu.u().diagonal().iter().map(|d| d.abs().ln()).sum();
        let inverse = lu.try_inverse().ok_or(
            "the Hamiltonian has an eigenvalue on the imaginary axis: (A, B) is not \
             stabilizable or (Q, A) not detectable",
        )?;
        let c = (-log_det / size).exp();
        let c = if c.is_finite() && c > 0.0 { c } else { 1.0 };
        let next = (&z * c + inverse / c) * 0.5;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if change < SIGN_TOLERANCE {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err("the matrix-sign iteration for the Riccati equation did not converge".into());
    }
    // The stable invariant subspace span [I; P] is the null space of sign(H) + I:
    // [W12; W22 + I] P = −[W11 + I; W21].
    let w = z;
    let eye = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n))
        .copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n))
        .copy_from(&(w.view((n, n), (n, n)) + &eye));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n))
        .copy_from(&(-(w.view((0, 0), (n, n)) + &eye)));
    rhs.view_mut((n, 0), (n, n))
        .copy_from(&(-w.view((n, 0), (n, n))));
    let p = lhs.svd(true, true).solve(&rhs, 1e-14)?;
    let p = (&p + p.transpose()) * 0.5;
    let residual = a.transpose() * &p + &p * a - &p * &g * &p + q;
    let scale = q.norm().max(1.0);
    if residual.norm() > 1e-6 * scale || residual.norm().is_nan() {
        return Err(format!(
            "the Riccati solution is inaccurate (relative residual {:.2e})",
            residual.norm() / scale
        ));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_integrator_has_the_closed_form_solution() {
        // ẍ = u, Q = diag(q1, q2), R = r: P = [[√(q1 q2 + 2 q1 √(q1 r))…]] in closed form:
        // p12 = √(q1 r), p22 = √(r (q2 + 2 p12)), p11 = p12 p22 / r.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let (q1, q2, r) = (4.0, 1.0, 0.25);
        let q = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![q1, q2]));
        let rm = DMatrix::from_element(1, 1, r);
        let p = care(&a, &b, &q, &rm).unwrap();
        let p12 = (q1 * r).sqrt();
        let p22 = (r * (q2 + 2.0 * p12)).sqrt();
        let p11 = p12 * p22 / r;
        let expected = DMatrix::from_row_slice(2, 2, &[p11, p12, p12, p22]);
        assert!((&p - &expected).amax() < 1e-10, "{p}\n{expected}");
    }

    #[test]
    fn an_unstabilizable_pair_is_refused() {
        // ẋ = x (unstable), no input reaches it.
        let a = DMatrix::from_element(1, 1, 1.0);
        let b = DMatrix::from_element(1, 1, 0.0);
        let q = DMatrix::from_element(1, 1, 1.0);
        let r = DMatrix::from_element(1, 1, 1.0);
        assert!(care(&a, &b, &q, &r).is_err());
    }
}

//! The equations of motion linearized about a hover equilibrium, exactly.
//!
//! The Jacobians come from the plant's own `crate::dynamics::accelerations` evaluated on
//! first-order jets (dual numbers), one seeded direction at a time: no hand-derived
//! linearization to drift out of step with the model, and no finite-difference error.
//!
//! The regulated state is x = (q_c, q̇_c) with q_c = (x1, z1, θ1, θ12) in Case-R and
//! (x1, z1, θ1, θ12, θ1m) in Case-E: in Case-R the motor angle is the link angle, so keeping
//! it would add an uncontrollable copy of θ12.

use crate::control::Jet;
use crate::dynamics::{accelerations, hover_inputs};
use crate::params::Params;
use crate::scalar::Scalar;
use nalgebra::DMatrix;

/// A hover equilibrium: θ1 = 0, the link at θ12, at rest, with the inputs that hold it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equilibrium {
    pub q: [f64; 5],
    pub u: [f64; 3],
}

/// Hover at the origin with the link at `theta12` (translation does not enter the dynamics).
pub fn equilibrium(p: &Params, theta12: f64) -> Equilibrium {
    let (u, theta1m) = hover_inputs(p, theta12);
    Equilibrium {
        q: [0.0, 0.0, 0.0, theta12, theta1m],
        u,
    }
}

/// The generalized coordinates the LQR state is made of, as indices into q.
pub fn coordinates(p: &Params) -> Vec<usize> {
    if p.elastic_joint {
        vec![0, 1, 2, 3, 4]
    } else {
        vec![0, 1, 2, 3]
    }
}

/// ẋ ≈ A δx + B δu about an equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    /// The q index of each of the first `coords.len()` states (the rest are their rates).
    pub coords: Vec<usize>,
}

/// Which argument of `accelerations` a jet seeds.
#[derive(Clone, Copy)]
enum Seed {
    Q(usize),
    Qd(usize),
    U(usize),
}

/// ∂q̈/∂(the seeded argument) at the equilibrium.
fn column(p: &Params, eq: &Equilibrium, seed: Seed) -> [f64; 5] {
    let dual = |value: f64, seeded: bool| Jet::<2>([value, if seeded { 1.0 } else { 0.0 }]);
    let q: [Jet<2>; 5] =
        std::array::from_fn(|i| dual(eq.q[i], matches!(seed, Seed::Q(j) if j == i)));
    let qd: [Jet<2>; 5] = std::array::from_fn(|i| dual(0.0, matches!(seed, Seed::Qd(j) if j == i)));
    let u: [Jet<2>; 3] =
        std::array::from_fn(|i| dual(eq.u[i], matches!(seed, Seed::U(j) if j == i)));
    let f = [Jet::<2>::constant(0.0); 2];
    accelerations(p, &q, &qd, &u, &f).map(|a| a.0[1])
}

pub fn linearize(p: &Params, eq: &Equilibrium) -> Linearization {
    let coords = coordinates(p);
    let m = coords.len();
    let n = 2 * m;
    let mut a = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, 3);
    for i in 0..m {
        a[(i, m + i)] = 1.0;
    }
    for (j, &qj) in coords.iter().enumerate() {
        let dq = column(p, eq, Seed::Q(qj));
        let dqd = column(p, eq, Seed::Qd(qj));
        for (i, &qi) in coords.iter().enumerate() {
            a[(m + i, j)] = dq[qi];
            a[(m + i, m + j)] = dqd[qi];
        }
    }
    for k in 0..3 {
        let du = column(p, eq, Seed::U(k));
        for (i, &qi) in coords.iter().enumerate() {
            b[(m + i, k)] = du[qi];
        }
    }
    Linearization { a, b, coords }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of the f64 model: truncation O(δ²) ≈ 1e-10 relative at δ = 1e-5,
    /// rounding O(ε/δ) ≈ 1e-11; agreement to 1e-7 therefore checks every entry.
    fn finite_difference(p: &Params, eq: &Equilibrium) -> (DMatrix<f64>, DMatrix<f64>) {
        let coords = coordinates(p);
        let m = coords.len();
        let d = 1e-5;
        let acc = |q: [f64; 5], qd: [f64; 5], u: [f64; 3]| accelerations(p, &q, &qd, &u, &[0.0; 2]);
        let mut a = DMatrix::zeros(2 * m, 2 * m);
        let mut b = DMatrix::zeros(2 * m, 3);
        for i in 0..m {
            a[(i, m + i)] = 1.0;
        }
        for (j, &qj) in coords.iter().enumerate() {
            let (mut qp, mut qm) = (eq.q, eq.q);
            qp[qj] += d;
            qm[qj] -= d;
            let (fp, fm) = (acc(qp, [0.0; 5], eq.u), acc(qm, [0.0; 5], eq.u));
            let (mut vp, mut vm) = ([0.0; 5], [0.0; 5]);
            vp[qj] = d;
            vm[qj] = -d;
            let (gp, gm) = (acc(eq.q, vp, eq.u), acc(eq.q, vm, eq.u));
            for (i, &qi) in coords.iter().enumerate() {
                a[(m + i, j)] = (fp[qi] - fm[qi]) / (2.0 * d);
                a[(m + i, m + j)] = (gp[qi] - gm[qi]) / (2.0 * d);
            }
        }
        for k in 0..3 {
            let (mut up, mut um) = (eq.u, eq.u);
            up[k] += d;
            um[k] -= d;
            let (fp, fm) = (acc(eq.q, [0.0; 5], up), acc(eq.q, [0.0; 5], um));
            for (i, &qi) in coords.iter().enumerate() {
                b[(m + i, k)] = (fp[qi] - fm[qi]) / (2.0 * d);
            }
        }
        (a, b)
    }

    #[test]
    fn jacobians_match_central_differences_of_the_model() {
        for elastic in [false, true] {
            for theta12 in [0.0, 0.5] {
                let p = Params::nominal(elastic);
                let eq = equilibrium(&p, theta12);
                let lin = linearize(&p, &eq);
                let (a, b) = finite_difference(&p, &eq);
                assert!(
                    (&lin.a - &a).amax() < 1e-7,
                    "A, elastic={elastic}:\n{}\n{a}",
                    lin.a
                );
                assert!(
                    (&lin.b - &b).amax() < 1e-7,
                    "B, elastic={elastic}:\n{}\n{b}",
                    lin.b
                );
            }
        }
    }

    #[test]
    fn hover_linearization_has_the_textbook_pvtol_entries() {
        // At θ1 = 0 a tilt turns the thrust u_t = ms g into −g θ1 of forward acceleration of
        // the system's centre of mass (ms ẍ_c = −sin θ1 u_t); x_c = x1 + (m2/ms) d2z sin θ12
        // at d2x = 0. Thrust lifts everything (−z) at 1/ms; u_r acts on θ1 through J1 alone;
        // at rest no rate enters any acceleration (the velocity terms are quadratic).
        let p = Params::nominal(false);
        let lin = linearize(&p, &equilibrium(&p, 0.0));
        let m = 4;
        let com_x = lin.a[(m, 2)] + p.m2 / p.ms() * p.d2z * lin.a[(m + 3, 2)];
        assert!((com_x + p.g).abs() < 1e-12, "{com_x}");
        assert!((lin.b[(m + 1, 0)] + 1.0 / p.ms()).abs() < 1e-12);
        assert!((lin.b[(m + 2, 1)] - 1.0 / p.j1).abs() < 1e-12);
        assert!(lin.a.view((m, m), (m, m)).amax() < 1e-15);
    }
}

//! The equations of motion of `docs/model.md`, written once, generic over [`Scalar`].
//!
//! Generalized coordinates are always five, `q = [x1, z1, θ1, θ12, θ1m]`: in Case-R the motor
//! is rigidly geared to the link, so θ1m is θ12 and its acceleration is θ̈12. Inputs are
//! `u = [u_t, u_r, τ]`; `f_ext` is a world-frame force applied at the end effector P_E.
//!
//! The mass matrix has a structure that makes an explicit solve cheap and exact: θ1 is
//! driven only by the torques, the rotor only by τ and the spring, and the remaining
//! (x1, z1, θ12) block couples through `m2 a` with `aᵀ b = 0` and `|a| = |d2|` constant. The
//! translational rows give p̈_c1 once θ̈12 is known; substituting them into the link row
//! leaves one scalar equation whose coefficient, `mB − m2² |d2|² / ms` (Case-R; `mL − …` in
//! Case-E), is the link inertia seen from a free-floating base and is always positive.

use crate::params::Params;
use crate::scalar::Scalar;

/// Index of each generalized coordinate in `q`, `q̇` and `q̈`.
pub const X1: usize = 0;
pub const Z1: usize = 1;
pub const THETA1: usize = 2;
pub const THETA12: usize = 3;
pub const THETA1M: usize = 4;

/// Index of each input in `u`.
pub const U_T: usize = 0;
pub const U_R: usize = 1;
pub const TAU: usize = 2;

/// `a = R'(θ12) d`, the derivative of the rotated vector, and `b = R(θ12) d`.
#[inline(always)]
fn rotated<T: Scalar>(s: T, c: T, dx: f64, dz: f64) -> ([T; 2], [T; 2]) {
    let a = [c * dz - s * dx, -(c * dx) - s * dz];
    let b = [c * dx + s * dz, c * dz - s * dx];
    (a, b)
}

/// q̈ for the given state, inputs and end-effector force.
#[inline]
pub fn accelerations<T: Scalar>(
    p: &Params,
    q: &[T; 5],
    qd: &[T; 5],
    u: &[T; 3],
    f_ext: &[T; 2],
) -> [T; 5] {
    let ms = p.ms();
    let (s1, c1) = q[THETA1].sin_cos();
    let (s, c) = q[THETA12].sin_cos();
    let (a, b) = rotated(s, c, p.d2x, p.d2z);
    let (je, _) = rotated(s, c, p.d2x + p.dex, p.d2z + p.dez);
    let w2 = qd[THETA12] * qd[THETA12];

    // Translational force on the whole system plus the centripetal term of the link CoM.
    let fx = -(s1 * u[U_T]) + f_ext[0] + b[0] * w2 * p.m2;
    let fz = -(c1 * u[U_T]) + f_ext[1] + b[1] * w2 * p.m2 + ms * p.g;

    let g4 = (c * p.d2x + s * p.d2z) * (p.m2 * p.g);
    let link_force = je[0] * f_ext[0] + je[1] * f_ext[1] - g4;
    let d2_sq = p.d2x * p.d2x + p.d2z * p.d2z;
    let (link_torque, link_inertia) = if p.elastic_joint {
        let spring = (q[THETA12] - q[THETA1M]) * p.ke;
        (link_force - spring, p.ml())
    } else {
        (link_force + u[TAU], p.mb())
    };
    let reduced_inertia = link_inertia - p.m2 * p.m2 * d2_sq / ms;
    let coupling = (a[0] * fx + a[1] * fz) * (p.m2 / ms);
    let th12_dd = (link_torque - coupling) / reduced_inertia;

    let x_dd = (fx - a[0] * th12_dd * p.m2) / ms;
    let z_dd = (fz - a[1] * th12_dd * p.m2) / ms;
    let th1_dd = (u[U_R] - u[TAU] + u[U_T] * p.dgx) / p.j1;
    let th1m_dd = if p.elastic_joint {
        (u[TAU] - (q[THETA1M] - q[THETA12]) * p.ke) / p.jm
    } else {
        th12_dd
    };
    [x_dd, z_dd, th1_dd, th12_dd, th1m_dd]
}

/// End-effector position p_e = p_c1 + R(θ12)(d2 + de).
pub fn end_effector<T: Scalar>(p: &Params, q: &[T; 5]) -> [T; 2] {
    let (s, c) = q[THETA12].sin_cos();
    let (_, b) = rotated(s, c, p.d2x + p.dex, p.d2z + p.dez);
    [q[X1] + b[0], q[Z1] + b[1]]
}

/// End-effector velocity ṗ_e = ṗ_c1 + R'(θ12)(d2 + de) θ̇12 = J(q) q̇.
pub fn end_effector_velocity<T: Scalar>(p: &Params, q: &[T; 5], qd: &[T; 5]) -> [T; 2] {
    let (s, c) = q[THETA12].sin_cos();
    let (je, _) = rotated(s, c, p.d2x + p.dex, p.d2z + p.dez);
    [qd[X1] + je[0] * qd[THETA12], qd[Z1] + je[1] * qd[THETA12]]
}

/// Position of the whole system's centre of mass, p_c = (mP p_c1 + m2 p_c2) / ms.
pub fn centre_of_mass<T: Scalar>(p: &Params, q: &[T; 5]) -> [T; 2] {
    let (s, c) = q[THETA12].sin_cos();
    let (_, b) = rotated(s, c, p.d2x, p.d2z);
    let k = p.m2 / p.ms();
    [q[X1] + b[0] * k, q[Z1] + b[1] * k]
}

/// Total linear momentum ms ṗ_c1 + m2 a θ̇12.
pub fn linear_momentum(p: &Params, q: &[f64; 5], qd: &[f64; 5]) -> [f64; 2] {
    let (s, c) = q[THETA12].sin_cos();
    let (a, _) = rotated(s, c, p.d2x, p.d2z);
    let ms = p.ms();
    [
        ms * qd[X1] + p.m2 * a[0] * qd[THETA12],
        ms * qd[Z1] + p.m2 * a[1] * qd[THETA12],
    ]
}

/// Mechanical energy T + V (gravity and, in Case-E, the joint spring).
pub fn energy(p: &Params, q: &[f64; 5], qd: &[f64; 5]) -> f64 {
    let (s, c) = q[THETA12].sin_cos();
    let (a, b) = rotated(s, c, p.d2x, p.d2z);
    let v_c2 = [qd[X1] + a[0] * qd[THETA12], qd[Z1] + a[1] * qd[THETA12]];
    let rotor = if p.elastic_joint {
        0.5 * p.jm * qd[THETA1M] * qd[THETA1M]
    } else {
        0.5 * p.jm * qd[THETA12] * qd[THETA12]
    };
    let kinetic = 0.5 * p.mp() * (qd[X1] * qd[X1] + qd[Z1] * qd[Z1])
        + 0.5 * p.j1 * qd[THETA1] * qd[THETA1]
        + 0.5 * p.m2 * (v_c2[0] * v_c2[0] + v_c2[1] * v_c2[1])
        + 0.5 * p.j2 * qd[THETA12] * qd[THETA12]
        + rotor;
    let gravity = -p.mp() * p.g * q[Z1] - p.m2 * p.g * (q[Z1] + b[1]);
    let spring = if p.elastic_joint {
        let d = q[THETA1M] - q[THETA12];
        0.5 * p.ke * d * d
    } else {
        0.0
    };
    kinetic + gravity + spring
}

/// The inputs that hold the system still at (x1, z1, θ1 = 0, θ12): u_t = ms g, τ = g4(θ12),
/// u_r = τ − dGx u_t; and in Case-E the motor angle θ1m = θ12 + τ / ke that the spring needs.
pub fn hover_inputs(p: &Params, theta12: f64) -> ([f64; 3], f64) {
    let (s, c) = theta12.sin_cos();
    let u_t = p.ms() * p.g;
    let tau = p.m2 * p.g * (p.d2x * c + p.d2z * s);
    let theta1m = if p.elastic_joint {
        theta12 + tau / p.ke
    } else {
        theta12
    };
    ([u_t, tau - p.dgx * u_t, tau], theta1m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_md_hover_figures() {
        let p = Params::nominal(false);
        let (u, _) = hover_inputs(&p, 0.0);
        assert!((u[U_T] - 14.715).abs() < 1e-12);
        assert!((u[U_R] + 0.14715).abs() < 1e-12);
        assert!(u[TAU].abs() < 1e-15);
        let (u, _) = hover_inputs(&p, 0.5);
        // model.md prints these to five decimals.
        assert!((u[U_R] - 0.13504).abs() < 5e-6);
        assert!((u[TAU] - 0.28219).abs() < 5e-6);
    }

    #[test]
    fn hover_is_an_equilibrium_in_both_cases() {
        for elastic in [false, true] {
            let p = Params::nominal(elastic);
            for th12 in [0.0, 0.5, -1.2] {
                let (u, th1m) = hover_inputs(&p, th12);
                let q = [0.3, -0.2, 0.0, th12, th1m];
                let acc = accelerations(&p, &q, &[0.0; 5], &u, &[0.0; 2]);
                for a in acc {
                    assert!(
                        a.abs() < 1e-13,
                        "case elastic={elastic} θ12={th12}: {acc:?}"
                    );
                }
            }
        }
    }
}

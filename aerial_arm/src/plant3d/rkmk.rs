//! One Runge–Kutta–Munthe-Kaas step (classical RK4 coefficients) of the 3D plant.
//!
//! Positions, joint angles and all velocities are integrated exactly as the planar plant's
//! RK4 does (`plant/rk4.rs`: the same stages, weights and operation order). The attitude is
//! advanced as q ⊗ exp(ξ), with ξ integrated by the same RK4 from ξ(0) = 0 along
//! ξ̇ = dexp⁻¹_ξ(ω): each stage attitude is an exact rotation (no drift off the unit sphere
//! beyond rounding, which the final renormalization removes), the method keeps RK4's fourth
//! order (Munthe-Kaas 1998; `tests/manifold.rs` measures it), and in planar motion ξ ∥ ω
//! makes dexp⁻¹ the identity, so ξ's stages are the planar θ1 stages minus θ1: the 3D step
//! reproduces the planar step to rounding (`tests/planar.rs`).

use super::config::OutOfPlane;
use super::dynamics::{Accelerations, accelerations};
use super::quat::{Quat, dexp_inv};
use super::state::State3;
use crate::params::Params;

/// The state's rates at one stage, with ξ̇ in place of ω for the attitude.
struct Rates {
    p: [f64; 3],
    xi: [f64; 3],
    joint: [f64; 2],
    acc: Accelerations,
}

/// The stage state `s0` + `c` × (rates), the attitude at q0 ⊗ exp(c ξ̇).
fn stage(s0: &State3, k: &Rates, c: f64) -> (State3, [f64; 3]) {
    let xi: [f64; 3] = std::array::from_fn(|i| c * k.xi[i]);
    let along3 =
        |x: &[f64; 3], dx: &[f64; 3]| -> [f64; 3] { std::array::from_fn(|i| x[i] + c * dx[i]) };
    let along2 =
        |x: &[f64; 2], dx: &[f64; 2]| -> [f64; 2] { std::array::from_fn(|i| x[i] + c * dx[i]) };
    let s = State3 {
        p: along3(&s0.p, &k.p),
        att: s0.att.mul(&Quat::exp(&xi)),
        joint: along2(&s0.joint, &k.joint),
        v: along3(&s0.v, &k.acc.v_dot),
        omega: along3(&s0.omega, &k.acc.omega_dot),
        joint_rate: along2(&s0.joint_rate, &k.acc.joint_acc),
    };
    (s, xi)
}

fn rates(
    p: &Params,
    o: &OutOfPlane,
    s: &State3,
    xi: &[f64; 3],
    u: &[f64; 5],
    f_ext: &[f64; 3],
) -> Rates {
    Rates {
        p: s.v,
        xi: dexp_inv(xi, &s.omega),
        joint: s.joint_rate,
        acc: accelerations(p, o, s, u, f_ext),
    }
}

/// Advance `s` by `h` with the inputs `u` and end-effector force `f_ext` held.
#[inline]
pub fn step(
    p: &Params,
    o: &OutOfPlane,
    s: &State3,
    u: &[f64; 5],
    f_ext: &[f64; 3],
    h: f64,
) -> State3 {
    let k1 = rates(p, o, s, &[0.0; 3], u, f_ext);
    let (s2, xi2) = stage(s, &k1, 0.5 * h);
    let k2 = rates(p, o, &s2, &xi2, u, f_ext);
    let (s3, xi3) = stage(s, &k2, 0.5 * h);
    let k3 = rates(p, o, &s3, &xi3, u, f_ext);
    let (s4, xi4) = stage(s, &k3, h);
    let k4 = rates(p, o, &s4, &xi4, u, f_ext);
    let w = h / 6.0;
    let sum3 = |x: &[f64; 3], f: &dyn Fn(&Rates) -> [f64; 3]| -> [f64; 3] {
        let (a, b, c, d) = (f(&k1), f(&k2), f(&k3), f(&k4));
        std::array::from_fn(|i| x[i] + w * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]))
    };
    let sum2 = |x: &[f64; 2], f: &dyn Fn(&Rates) -> [f64; 2]| -> [f64; 2] {
        let (a, b, c, d) = (f(&k1), f(&k2), f(&k3), f(&k4));
        std::array::from_fn(|i| x[i] + w * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]))
    };
    let xi = sum3(&[0.0; 3], &|k| k.xi);
    State3 {
        p: sum3(&s.p, &|k| k.p),
        att: s.att.mul(&Quat::exp(&xi)).normalized(),
        joint: sum2(&s.joint, &|k| k.joint),
        v: sum3(&s.v, &|k| k.acc.v_dot),
        omega: sum3(&s.omega, &|k| k.acc.omega_dot),
        joint_rate: sum2(&s.joint_rate, &|k| k.acc.joint_acc),
    }
}

//! One classical Runge–Kutta step of the second-order system q̈ = f(q, q̇).
//!
//! RK4 rather than an adaptive or symplectic scheme: the inputs are zero-order held and every
//! discontinuity (grasp, end of impact, sensor instant) is a step boundary, so the right-hand
//! side is smooth inside each step and a fixed-step fourth-order method keeps its full order
//! there, for 16 evaluations per millisecond at the default step, with a cost that is the
//! same on every step (what a real-time-capable co-simulation slave wants).

use crate::dynamics::accelerations;
use crate::params::Params;

/// Advance (q, q̇) by `h` with the inputs `u` and end-effector force `f_ext` held.
#[inline]
pub fn step(
    p: &Params,
    q: &[f64; 5],
    qd: &[f64; 5],
    u: &[f64; 3],
    f_ext: &[f64; 2],
    h: f64,
) -> ([f64; 5], [f64; 5]) {
    step_with(p, q, qd, |_| *u, f_ext, h)
}

/// [`step`] with inputs that depend on the configuration at each stage: the external-joint
/// mode's torque, extrapolated through the joint's stiffness. With a constant `u` it is the
/// very same arithmetic as [`step`].
#[inline]
pub fn step_with(
    p: &Params,
    q: &[f64; 5],
    qd: &[f64; 5],
    u: impl Fn(&[f64; 5]) -> [f64; 3],
    f_ext: &[f64; 2],
    h: f64,
) -> ([f64; 5], [f64; 5]) {
    let along = |x: &[f64; 5], dx: &[f64; 5], s: f64| -> [f64; 5] {
        std::array::from_fn(|i| x[i] + s * dx[i])
    };
    let a1 = accelerations(p, q, qd, &u(q), f_ext);
    let v1 = *qd;
    let q2 = along(q, &v1, 0.5 * h);
    let v2 = along(qd, &a1, 0.5 * h);
    let a2 = accelerations(p, &q2, &v2, &u(&q2), f_ext);
    let q3 = along(q, &v2, 0.5 * h);
    let v3 = along(qd, &a2, 0.5 * h);
    let a3 = accelerations(p, &q3, &v3, &u(&q3), f_ext);
    let q4 = along(q, &v3, h);
    let v4 = along(qd, &a3, h);
    let a4 = accelerations(p, &q4, &v4, &u(&q4), f_ext);
    let w = h / 6.0;
    let q_next = std::array::from_fn(|i| q[i] + w * (v1[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]));
    let qd_next = std::array::from_fn(|i| qd[i] + w * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]));
    (q_next, qd_next)
}

//! Unit quaternions for the attitude, and the exponential coordinates the integrator uses.
//!
//! Hamilton convention, `[w, x, y, z]`, body to world: v_world = q ⊗ v_body ⊗ q*. The
//! attitude kinematics are q̇ = ½ q ⊗ (0, ω) with ω the body-frame angular velocity.
//!
//! Why a quaternion and these coordinates: Euler angles are singular at ±90° of pitch, a
//! rotation matrix needs re-orthogonalization, and a quaternion integrated componentwise by
//! RK4 leaves the unit sphere at truncation order and, worse, its RK4 stages are not the
//! rotations the planar RK4 stages are (see `rkmk.rs`). Each step here moves along
//! q ⊗ exp(ξ) with ξ ∈ ℝ³ in the body frame (Runge–Kutta–Munthe-Kaas): every stage is an
//! exact rotation, and a rotation about one fixed axis is integrated exactly as the planar
//! plant integrates θ1.

use serde::{Deserialize, Serialize};

/// A unit quaternion `[w, x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quat(pub [f64; 4]);

impl Quat {
    pub const IDENTITY: Quat = Quat([1.0, 0.0, 0.0, 0.0]);

    /// The Hamilton product self ⊗ other.
    #[inline]
    pub fn mul(&self, other: &Quat) -> Quat {
        let [a0, a1, a2, a3] = self.0;
        let [b0, b1, b2, b3] = other.0;
        Quat([
            a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
        ])
    }

    /// exp(ξ): the rotation by |ξ| about ξ / |ξ| (ξ a body-frame rotation vector).
    #[inline]
    pub fn exp(xi: &[f64; 3]) -> Quat {
        let angle_sq = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
        let angle = angle_sq.sqrt();
        let (half_sin, half_cos) = libm::sincos(0.5 * angle);
        // sin(θ/2)/θ, by its series where the division would lose digits (the next term,
        // θ⁶/322560, is below 1e-17 for θ < 1e-2).
        let k = if angle < 1e-2 {
            0.5 - angle_sq / 48.0 + angle_sq * angle_sq / 3840.0
        } else {
            half_sin / angle
        };
        Quat([half_cos, k * xi[0], k * xi[1], k * xi[2]])
    }

    /// Rescaled to unit norm; only removes the rounding an exact rotation accumulates.
    #[inline]
    pub fn normalized(&self) -> Quat {
        let n = self.0.iter().map(|c| c * c).sum::<f64>().sqrt();
        Quat(self.0.map(|c| c / n))
    }

    /// The rotation matrix (body to world), row-major.
    #[inline]
    pub fn matrix(&self) -> [[f64; 3]; 3] {
        let [w, x, y, z] = self.0;
        [
            [
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - w * z),
                2.0 * (x * z + w * y),
            ],
            [
                2.0 * (x * y + w * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - w * x),
            ],
            [
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                1.0 - 2.0 * (x * x + y * y),
            ],
        ]
    }

    /// The attitude with ZYX (yaw ψ, pitch θ, roll φ) Euler angles: R = Rz(ψ) Ry(θ) Rx(φ).
    pub fn from_euler(roll: f64, pitch: f64, yaw: f64) -> Quat {
        let (sr, cr) = libm::sincos(0.5 * roll);
        let (sp, cp) = libm::sincos(0.5 * pitch);
        let (sy, cy) = libm::sincos(0.5 * yaw);
        let qz = Quat([cy, 0.0, 0.0, sy]);
        let qy = Quat([cp, 0.0, sp, 0.0]);
        let qx = Quat([cr, sr, 0.0, 0.0]);
        qz.mul(&qy).mul(&qx)
    }
}

/// ZYX Euler angles (roll φ, pitch θ, yaw ψ) of a rotation matrix, R = Rz(ψ) Ry(θ) Rx(φ).
/// Pitch is in [−π/2, π/2] (atan2 of the sine against the cosine's magnitude, accurate near
/// zero where asin is not); roll and yaw in (−π, π]. Singular only at pitch ±π/2, which is
/// an output convention: the integrated attitude has no singularity.
#[inline]
pub fn euler(r: &[[f64; 3]; 3]) -> [f64; 3] {
    let pitch = (-r[2][0]).atan2(r[2][1].hypot(r[2][2]));
    let roll = r[2][1].atan2(r[2][2]);
    let yaw = r[1][0].atan2(r[0][0]);
    [roll, pitch, yaw]
}

/// ZYX Euler-angle rates from the body rates ω = (p, q, r) at roll φ and pitch θ.
#[inline]
pub fn euler_rates(roll: f64, pitch: f64, omega: &[f64; 3]) -> [f64; 3] {
    let (sr, cr) = libm::sincos(roll);
    let (sp, cp) = libm::sincos(pitch);
    let [p, q, r] = *omega;
    let across = q * sr + r * cr;
    [p + across * sp / cp, q * cr - r * sr, across / cp]
}

/// Body rates from ZYX Euler-angle rates (the inverse of [`euler_rates`]).
#[inline]
pub fn body_rates(roll: f64, pitch: f64, rates: &[f64; 3]) -> [f64; 3] {
    let (sr, cr) = libm::sincos(roll);
    let (sp, cp) = libm::sincos(pitch);
    let [droll, dpitch, dyaw] = *rates;
    [
        droll - dyaw * sp,
        dpitch * cr + dyaw * cp * sr,
        -dpitch * sr + dyaw * cp * cr,
    ]
}

/// ξ̇ = dexp⁻¹_ξ(ω): the rate of the exponential coordinates ξ (q = q0 ⊗ exp(ξ)) for the
/// body rate ω. This is the inverse right Jacobian of SO(3),
/// ω + ½ ξ × ω + (1/θ² − (1 + cos θ) / (2θ sin θ)) ξ × (ξ × ω), θ = |ξ|; exact, so RKMK keeps
/// the full fourth order. When ξ ∥ ω (a rotation about one axis) both cross products are
/// exactly zero and ξ̇ = ω: the planar case.
#[inline]
pub fn dexp_inv(xi: &[f64; 3], omega: &[f64; 3]) -> [f64; 3] {
    let angle_sq = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
    // 1/12 + θ²/720 + θ⁴/30240 below θ = 1e-2 (next term below 1e-15 of it).
    let c = if angle_sq < 1e-4 {
        1.0 / 12.0 + angle_sq / 720.0 + angle_sq * angle_sq / 30240.0
    } else {
        let angle = angle_sq.sqrt();
        let (s, co) = libm::sincos(angle);
        1.0 / angle_sq - (1.0 + co) / (2.0 * angle * s)
    };
    let a = cross(xi, omega);
    let b = cross(xi, &a);
    std::array::from_fn(|i| omega[i] + 0.5 * a[i] + c * b[i])
}

#[inline(always)]
pub fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < tol)
    }

    #[test]
    fn pitch_is_the_planar_rotation_on_x_z() {
        // R(θ) = [[c, s], [−s, c]] on (x, z) of model.md is the rotation about +y.
        let th = 0.7_f64;
        let r = Quat::from_euler(0.0, th, 0.0).matrix();
        let (s, c) = th.sin_cos();
        assert!(close(
            &[r[0][0], r[0][2], r[2][0], r[2][2]],
            &[c, s, -s, c],
            1e-15
        ));
        assert!(close(&r[1], &[0.0, 1.0, 0.0], 1e-15));
    }

    #[test]
    fn euler_round_trip_and_rates_inverse() {
        let (roll, pitch, yaw) = (0.3, -0.4, 2.5);
        let e = euler(&Quat::from_euler(roll, pitch, yaw).matrix());
        assert!(close(&e, &[roll, pitch, yaw], 1e-14), "{e:?}");
        let rates = [0.2, -1.1, 0.7];
        let back = euler_rates(roll, pitch, &body_rates(roll, pitch, &rates));
        assert!(close(&back, &rates, 1e-14));
    }

    #[test]
    fn dexp_inv_inverts_the_exponential_derivative() {
        // d/ds [q0 ⊗ exp(ξ + s η)] at s = 0 is q ⊗ (0, ω/2) with ω = J_r(ξ) η; check
        // dexp_inv(ξ, ω) = η by differentiating exp numerically (fourth-order stencil).
        for xi in [[0.3, -0.2, 0.5], [1e-3, 2e-3, -1e-3], [1.2, 0.4, -0.9]] {
            let eta = [0.7, -0.3, 0.2];
            let at = |s: f64| Quat::exp(&std::array::from_fn(|i| xi[i] + s * eta[i]));
            let d = 1e-4;
            let (p1, m1, p2, m2) = (at(d), at(-d), at(2.0 * d), at(-2.0 * d));
            let dq: [f64; 4] = std::array::from_fn(|i| {
                (8.0 * (p1.0[i] - m1.0[i]) - (p2.0[i] - m2.0[i])) / (12.0 * d)
            });
            // ω = 2 q* ⊗ q̇ (vector part).
            let q = at(0.0);
            let conj = Quat([q.0[0], -q.0[1], -q.0[2], -q.0[3]]);
            let w = conj.mul(&Quat(dq));
            let omega = [2.0 * w.0[1], 2.0 * w.0[2], 2.0 * w.0[3]];
            let back = dexp_inv(&xi, &omega);
            // Stencil truncation ~ d⁴ |q⁽⁵⁾| ~ 1e-16; rounding ~ 1e-16 / d = 1e-12.
            assert!(close(&back, &eta, 1e-10), "ξ = {xi:?}: {back:?}");
        }
    }
}

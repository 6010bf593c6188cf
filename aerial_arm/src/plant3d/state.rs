//! The 3D state, and the Plane-A coordinates the planar plant's outputs are made of.
//!
//! Configuration: PC1 position p (world, z down), attitude quaternion (body to world), the
//! joint angle α (link relative to body, about body y) and the rotor angle β (output side,
//! relative to body; β = α in Case-R). Velocities: ṗ (world), ω (body), α̇, β̇.
//!
//! Plane-A coordinates: x1 = p_x, z1 = p_z, θ1 = the ZYX pitch, θ12 = θ1 + α (the link's
//! absolute angle in the body x-z plane), θ1m = θ1 + β, and their time derivatives (θ̇1 the
//! ZYX pitch rate). With roll = yaw = 0 the attitude is R_y(θ1), whose (x, z) block is
//! model.md's R(θ1), so these are exactly the planar plant's coordinates.

use serde::{Deserialize, Serialize};

use super::config::OutOfPlaneInitial;
use super::quat::{Quat, body_rates, euler, euler_rates};

/// Indices in the joint pair.
pub const ALPHA: usize = 0;
pub const BETA: usize = 1;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct State3 {
    pub p: [f64; 3],
    pub att: Quat,
    /// [α, β].
    pub joint: [f64; 2],
    pub v: [f64; 3],
    /// Body-frame angular velocity (p, q, r).
    pub omega: [f64; 3],
    /// [α̇, β̇].
    pub joint_rate: [f64; 2],
}

impl State3 {
    /// The state whose Plane-A coordinates are the planar (q, q̇) and whose out-of-plane
    /// coordinates are `b`.
    pub fn from_plane_a(q: &[f64; 5], qd: &[f64; 5], b: &OutOfPlaneInitial) -> State3 {
        let (roll, pitch, yaw) = (b.roll, q[2], b.yaw);
        let omega = body_rates(roll, pitch, &[b.roll_dot, qd[2], b.yaw_dot]);
        State3 {
            p: [q[0], b.y, q[1]],
            att: Quat::from_euler(roll, pitch, yaw),
            joint: [q[3] - q[2], q[4] - q[2]],
            v: [qd[0], b.y_dot, qd[1]],
            omega,
            joint_rate: [qd[3] - qd[2], qd[4] - qd[2]],
        }
    }

    /// ZYX (roll, pitch, yaw).
    pub fn euler(&self) -> [f64; 3] {
        euler(&self.att.matrix())
    }

    /// ZYX Euler-angle rates.
    pub fn euler_rates(&self) -> [f64; 3] {
        let [roll, pitch, _] = self.euler();
        euler_rates(roll, pitch, &self.omega)
    }

    /// The Plane-A state in the planar plant's measured order x1, z1, θ1, θ12, θ1m, ẋ1, ż1,
    /// θ̇1, θ̇12, θ̇1m.
    pub fn plane_a(&self) -> [f64; 10] {
        let [roll, pitch, _] = self.euler();
        let pitch_rate = euler_rates(roll, pitch, &self.omega)[1];
        [
            self.p[0],
            self.p[2],
            pitch,
            pitch + self.joint[ALPHA],
            pitch + self.joint[BETA],
            self.v[0],
            self.v[2],
            pitch_rate,
            pitch_rate + self.joint_rate[ALPHA],
            pitch_rate + self.joint_rate[BETA],
        ]
    }

    /// The out-of-plane state y, ẏ, roll, yaw, roll rate, yaw rate (ZYX).
    pub fn plane_b(&self) -> [f64; 6] {
        let [roll, _, yaw] = self.euler();
        let rates = self.euler_rates();
        [self.p[1], self.v[1], roll, yaw, rates[0], rates[2]]
    }

    pub fn is_finite(&self) -> bool {
        self.p
            .iter()
            .chain(&self.att.0)
            .chain(&self.joint)
            .chain(&self.v)
            .chain(&self.omega)
            .chain(&self.joint_rate)
            .all(|v| v.is_finite())
    }
}

//! The 3D equations of motion: a quadrotor rigid body with the one-joint arm at its CoM,
//! by Kane's method with generalized speeds ν = [ṗ (world), ω (body), α̇, β̇].
//!
//! Bodies (model.md's, extended to 3D): body 1 (PVTOL mass m1 + stator mm at PC1, inertia
//! diag(J1x, J1, J1z) in the body frame); the link (mass m2 at p + R R_y(α) d2, inertia J2
//! about both axes transverse to the rod and J2a about the rod, see [`OutOfPlane`]); the
//! rotor (an axial inertia Jm about the joint axis, body y, spinning at ω_y + β̇ in Case-E and
//! ω_y + α̇ in Case-R, where it is rigidly geared to the link as in model.md). With each
//! body's CoM velocity v_k = J_vk ν (+ bias a_k on accelerations) and angular velocity
//! ω_k = J_ωk ν (+ bias α_k), Kane's equations are
//!
//!   Σ_k J_vkᵀ m_k (J_vk ν̇ + a_k) + J_ωkᵀ (I_k (J_ωk ν̇ + α_k) + ω_k × I_k ω_k) = Q,
//!
//! one 8 × 8 symmetric positive-definite solve (Case-R fills the β row with β̈ = α̈). Why
//! Kane's method and not Lagrange's with Euler angles: ω is the natural rate of a quaternion
//! attitude, and no angle parameterization (with its singularity) enters the dynamics. The
//! Lagrangian test (`tests/lagrange.rs`) checks these equations against Euler-angle
//! Lagrange equations derived numerically from [`energy`] alone.
//!
//! Inputs u = [u_t, u_r, τ, u_roll, u_yaw]: thrust along −z_body at PC1 + R dG (its moment
//! dG × thrust adds dGx u_t about body y, as in the plane), the body torques (u_roll, u_r,
//! u_yaw) about body (x, y, z), and the motor torque τ, on the link in Case-R and on the
//! rotor in Case-E, with its reaction −τ on body 1. `f_ext` is a world-frame force at P_E,
//! entering as J_eᵀ f_ext.

use super::config::OutOfPlane;
use super::quat::cross;
use super::state::{ALPHA, BETA, State3};
use crate::params::Params;

pub const U_T: usize = 0;
pub const U_R: usize = 1;
pub const TAU: usize = 2;
pub const U_ROLL: usize = 3;
pub const U_YAW: usize = 4;

/// ν̇ split like the state's velocities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accelerations {
    pub v_dot: [f64; 3],
    pub omega_dot: [f64; 3],
    pub joint_acc: [f64; 2],
}

type V3 = [f64; 3];
type M3 = [[f64; 3]; 3];

const E_Y: V3 = [0.0, 1.0, 0.0];

#[inline(always)]
fn dot(a: &V3, b: &V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline(always)]
fn mul(m: &M3, v: &V3) -> V3 {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

#[inline(always)]
fn mul_t(m: &M3, v: &V3) -> V3 {
    std::array::from_fn(|j| m[0][j] * v[0] + m[1][j] * v[1] + m[2][j] * v[2])
}

#[inline(always)]
fn axpy(a: f64, x: &V3, y: &V3) -> V3 {
    std::array::from_fn(|i| a * x[i] + y[i])
}

/// The arm's geometry at joint angle α, in the body frame.
struct Arm {
    /// Joint (PC1) to link CoM, R_y(α) d2.
    r: V3,
    /// Joint to end effector, R_y(α)(d2 + de).
    re: V3,
    /// The link's inertia about its CoM, J2 I + (J2a − J2) û ûᵀ with û along re.
    inertia: M3,
}

impl Arm {
    fn at(p: &Params, o: &OutOfPlane, alpha: f64) -> Arm {
        let (s, c) = libm::sincos(alpha);
        let rot = |x: f64, z: f64| [c * x + s * z, 0.0, c * z - s * x];
        let r = rot(p.d2x, p.d2z);
        let re = rot(p.d2x + p.dex, p.d2z + p.dez);
        let length = dot(&re, &re).sqrt();
        let u = if length > 0.0 {
            re.map(|x| x / length)
        } else {
            [0.0, 0.0, 1.0]
        };
        let k = o.j2_axial - p.j2;
        let inertia = std::array::from_fn(|i| {
            std::array::from_fn(|j| k * u[i] * u[j] + if i == j { p.j2 } else { 0.0 })
        });
        Arm { r, re, inertia }
    }
}

/// ν̇ for the state `s`, inputs `u` (already limited) and end-effector force `f_ext`.
pub fn accelerations(
    p: &Params,
    o: &OutOfPlane,
    s: &State3,
    u: &[f64; 5],
    f_ext: &[f64; 3],
) -> Accelerations {
    let rm = s.att.matrix();
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    let (r, il) = (&arm.r, &arm.inertia);
    let w = &s.omega;
    let ad = s.joint_rate[ALPHA];
    let rotor_rate = w[1]
        + if p.elastic_joint {
            s.joint_rate[BETA]
        } else {
            ad
        };
    let wl = [w[0], w[1] + ad, w[2]];
    let ey_r = cross(&E_Y, r);
    let ms = p.ms();

    // Acceleration biases: the link's angular ω × α̇ e_y and its CoM's, in the body frame.
    let alpha_b = cross(w, &[0.0, ad, 0.0]);
    let c_l = {
        let a = cross(&alpha_b, r);
        let b = cross(&wl, &cross(&wl, r));
        std::array::from_fn(|i| a[i] + b[i])
    };
    let il_wl = mul(il, &wl);
    let ib_w = [o.j1x * w[0], p.j1 * w[1], o.j1z * w[2]];
    let link_euler: V3 = {
        let a = mul(il, &alpha_b);
        let b = cross(&wl, &il_wl);
        std::array::from_fn(|i| a[i] + b[i])
    };
    let body_gyro = cross(w, &ib_w);
    let rotor_gyro = cross(w, &E_Y).map(|x| p.jm * rotor_rate * x);

    // Applied forces: gravity and thrust (world), the end-effector force; in the body frame
    // for the moments.
    let g_b = rm[2].map(|x| x * p.g);
    let f_b = mul_t(&rm, f_ext);
    let thrust_w = [-rm[0][2] * u[U_T], -rm[1][2] * u[U_T], -rm[2][2] * u[U_T]];
    let link_gravity = cross(r, &g_b.map(|x| x * p.m2));
    let effector = cross(&arm.re, &f_b);

    let mut m = nalgebra::SMatrix::<f64, 8, 8>::zeros();
    let mut rhs = nalgebra::SVector::<f64, 8>::zeros();
    let c_l_w = mul(&rm, &c_l);
    let r_c_l = cross(r, &c_l);
    for i in 0..3 {
        m[(i, i)] = ms;
        rhs[i] = thrust_w[i] + f_ext[i] - p.m2 * c_l_w[i];
    }
    rhs[2] += ms * p.g;
    // Link-translation coupling M_vω = −m2 R [r]× (column k: m2 R (e_k × r)) and
    // M_vα = m2 R (e_y × r).
    for k in 0..3 {
        let col = cross(&unit(k), r).map(|x| x * p.m2);
        let col_w = mul(&rm, &col);
        for i in 0..3 {
            m[(i, 3 + k)] = col_w[i];
            m[(3 + k, i)] = col_w[i];
        }
    }
    let va = mul(&rm, &ey_r).map(|x| x * p.m2);
    for i in 0..3 {
        m[(i, 6)] = va[i];
        m[(6, i)] = va[i];
    }
    // Rotational block: body 1, link CoM offset (|r|² I − r rᵀ), link, rotor axial.
    let r_sq = dot(r, r);
    let ib = [o.j1x, p.j1, o.j1z];
    for i in 0..3 {
        for j in 0..3 {
            let offset = p.m2 * (if i == j { r_sq } else { 0.0 } - r[i] * r[j]);
            m[(3 + i, 3 + j)] = offset + il[i][j] + if i == j { ib[i] } else { 0.0 };
        }
    }
    m[(4, 4)] += p.jm;
    let r_ey_r = cross(r, &ey_r);
    for i in 0..3 {
        let v = p.m2 * r_ey_r[i] + il[i][1] + if p.elastic_joint { 0.0 } else { p.jm * E_Y[i] };
        m[(3 + i, 6)] = v;
        m[(6, 3 + i)] = v;
    }
    m[(6, 6)] = p.m2 * dot(&ey_r, &ey_r) + il[1][1] + if p.elastic_joint { 0.0 } else { p.jm };
    let torques = [u[U_ROLL], u[U_R] + p.dgx * u[U_T], u[U_YAW]];
    for i in 0..3 {
        rhs[3 + i] = torques[i] + link_gravity[i] + effector[i]
            - p.m2 * r_c_l[i]
            - link_euler[i]
            - body_gyro[i]
            - rotor_gyro[i];
    }
    rhs[6] = link_gravity[1] + effector[1] - p.m2 * dot(&ey_r, &c_l) - link_euler[1];
    if p.elastic_joint {
        let spring = p.ke * (s.joint[ALPHA] - s.joint[BETA]);
        rhs[6] -= spring;
        m[(4, 7)] = p.jm;
        m[(7, 4)] = p.jm;
        m[(7, 7)] = p.jm;
        rhs[7] = u[TAU] + spring;
    } else {
        rhs[6] += u[TAU];
        // The rotor is no coordinate of its own: a decoupled row, overwritten below.
        m[(7, 7)] = 1.0;
    }
    // Positive definite for every physical parameter set (validated) and finite state; a
    // non-finite state (a diverged loop) yields NaN, which the simulator reports as an error.
    let x = match m.cholesky() {
        Some(c) => c.solve(&rhs),
        None => nalgebra::SVector::<f64, 8>::repeat(f64::NAN),
    };
    let alpha_acc = x[6];
    Accelerations {
        v_dot: [x[0], x[1], x[2]],
        omega_dot: [x[3], x[4], x[5]],
        joint_acc: [alpha_acc, if p.elastic_joint { x[7] } else { alpha_acc }],
    }
}

#[inline(always)]
fn unit(k: usize) -> V3 {
    std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
}

/// World-frame position and velocity of the link CoM.
fn link_com(p: &Params, o: &OutOfPlane, s: &State3) -> (V3, V3) {
    let rm = s.att.matrix();
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    let wl = [s.omega[0], s.omega[1] + s.joint_rate[ALPHA], s.omega[2]];
    let pos = axpy(1.0, &mul(&rm, &arm.r), &s.p);
    let vel = axpy(1.0, &mul(&rm, &cross(&wl, &arm.r)), &s.v);
    (pos, vel)
}

/// End-effector position p + R R_y(α)(d2 + de), world frame.
pub fn end_effector(p: &Params, o: &OutOfPlane, s: &State3) -> [f64; 3] {
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    axpy(1.0, &mul(&s.att.matrix(), &arm.re), &s.p)
}

/// End-effector velocity ṗ + R (ω_L × R_y(α)(d2 + de)) = J_e ν, world frame.
pub fn end_effector_velocity(p: &Params, o: &OutOfPlane, s: &State3) -> [f64; 3] {
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    let wl = [s.omega[0], s.omega[1] + s.joint_rate[ALPHA], s.omega[2]];
    axpy(1.0, &mul(&s.att.matrix(), &cross(&wl, &arm.re)), &s.v)
}

fn rotor_rate(p: &Params, s: &State3) -> f64 {
    s.omega[1]
        + if p.elastic_joint {
            s.joint_rate[BETA]
        } else {
            s.joint_rate[ALPHA]
        }
}

/// Mechanical energy T + V, written directly from each body's velocities (not from the
/// mass matrix), so that it is an independent definition of the model.
pub fn energy(p: &Params, o: &OutOfPlane, s: &State3) -> f64 {
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    let (pc2, vc2) = link_com(p, o, s);
    let w = &s.omega;
    let wl = [w[0], w[1] + s.joint_rate[ALPHA], w[2]];
    let rotor = rotor_rate(p, s);
    let kinetic = 0.5 * p.mp() * dot(&s.v, &s.v)
        + 0.5 * (o.j1x * w[0] * w[0] + p.j1 * w[1] * w[1] + o.j1z * w[2] * w[2])
        + 0.5 * p.m2 * dot(&vc2, &vc2)
        + 0.5 * dot(&wl, &mul(&arm.inertia, &wl))
        + 0.5 * p.jm * rotor * rotor;
    let gravity = -p.g * (p.mp() * s.p[2] + p.m2 * pc2[2]);
    let spring = if p.elastic_joint {
        let d = s.joint[BETA] - s.joint[ALPHA];
        0.5 * p.ke * d * d
    } else {
        0.0
    };
    kinetic + gravity + spring
}

/// Total linear momentum mP ṗ + m2 ṗ_c2 (world).
pub fn linear_momentum(p: &Params, o: &OutOfPlane, s: &State3) -> [f64; 3] {
    let (_, vc2) = link_com(p, o, s);
    std::array::from_fn(|i| p.mp() * s.v[i] + p.m2 * vc2[i])
}

/// Total angular momentum about the world origin (world frame): each body's m p × v plus
/// its spin R I ω.
pub fn angular_momentum(p: &Params, o: &OutOfPlane, s: &State3) -> [f64; 3] {
    let rm = s.att.matrix();
    let arm = Arm::at(p, o, s.joint[ALPHA]);
    let (pc2, vc2) = link_com(p, o, s);
    let w = &s.omega;
    let wl = [w[0], w[1] + s.joint_rate[ALPHA], w[2]];
    let spin_b: V3 = {
        let body = [o.j1x * w[0], p.j1 * w[1], o.j1z * w[2]];
        let link = mul(&arm.inertia, &wl);
        let rotor = p.jm * rotor_rate(p, s);
        std::array::from_fn(|i| body[i] + link[i] + rotor * E_Y[i])
    };
    let spin = mul(&rm, &spin_b);
    let a = cross(&s.p, &s.v.map(|x| x * p.mp()));
    let b = cross(&pc2, &vc2.map(|x| x * p.m2));
    std::array::from_fn(|i| a[i] + b[i] + spin[i])
}

//! The coupling the planar model lacks, checked against an independent derivation.
//!
//! A yaw spin with the link swinging about body y: the link's (and rotor's) angular momentum
//! about y, carried round by the yaw rate, is a torque about body x, so the vehicle rolls
//! although nothing commands roll. The check of the magnitude is independent of Kane's
//! equations in `dynamics.rs`: Lagrange's equations d/dt ∂L/∂q̇ − ∂L/∂q = Q in ZYX Euler
//! coordinates q = (x, y, z, φ, θ, ψ, α[, β]), with L built here from elementary rotation
//! matrices (ω from RᵀṘ, no quaternion, no mass matrix), ∂L/∂q and ∂L/∂q̇ by central
//! differences and d/dt by a five-point stencil along the 3D plant's trajectory.

use crate::params::Params;
use crate::plant3d::quat::{euler, euler_rates};
use crate::plant3d::{OutOfPlane, OutOfPlaneInitial, Plant3, Plant3Config, State3};

use super::plant;

type M3 = [[f64; 3]; 3];

fn mat(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn add(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] + b[i][j]))
}

fn transpose(a: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

fn apply(a: &M3, v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

/// An elementary rotation about axis `axis` by `angle` and its derivative by the angle.
fn elementary(axis: usize, angle: f64) -> (M3, M3) {
    let (s, c) = angle.sin_cos();
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut r = [[0.0; 3]; 3];
    let mut d = [[0.0; 3]; 3];
    r[axis][axis] = 1.0;
    r[i][i] = c;
    r[j][j] = c;
    r[i][j] = -s;
    r[j][i] = s;
    d[i][i] = -s;
    d[j][j] = -s;
    d[i][j] = -c;
    d[j][i] = c;
    (r, d)
}

/// The angular velocity in the rotating frame from [ω]× = RᵀṘ.
fn spin(r: &M3, rd: &M3) -> [f64; 3] {
    let w = mat(&transpose(r), rd);
    [w[2][1], w[0][2], w[1][0]]
}

/// The configuration's rotations: body R = Rz(ψ) Ry(θ) Rx(φ) with Ṙ, and R R_y(angle) with
/// its rate, for the link (angle α) and the rotor (β or, in Case-R, α).
struct Kinematics {
    body: (M3, M3),
    link: (M3, M3),
    rotor: (M3, M3),
}

fn kinematics(q: &[f64], qd: &[f64], elastic: bool) -> Kinematics {
    let (rx, dx) = elementary(0, q[3]);
    let (ry, dy) = elementary(1, q[4]);
    let (rz, dz) = elementary(2, q[5]);
    let r = mat(&rz, &mat(&ry, &rx));
    let scale = |m: M3, k: f64| m.map(|row| row.map(|x| x * k));
    let rd = add(
        &add(
            &scale(mat(&dz, &mat(&ry, &rx)), qd[5]),
            &scale(mat(&rz, &mat(&dy, &rx)), qd[4]),
        ),
        &scale(mat(&rz, &mat(&ry, &dx)), qd[3]),
    );
    let joint = |i: usize| {
        let (ra, da) = elementary(1, q[i]);
        (
            mat(&r, &ra),
            add(&mat(&rd, &ra), &scale(mat(&r, &da), qd[i])),
        )
    };
    Kinematics {
        body: (r, rd),
        link: joint(6),
        rotor: joint(if elastic { 7 } else { 6 }),
    }
}

fn lagrangian(p: &Params, o: &OutOfPlane, q: &[f64], qd: &[f64]) -> f64 {
    let k = kinematics(q, qd, p.elastic_joint);
    let w = spin(&k.body.0, &k.body.1);
    let wl = spin(&k.link.0, &k.link.1);
    let wr = spin(&k.rotor.0, &k.rotor.1);
    let d2 = [p.d2x, 0.0, p.d2z];
    let pc2 = apply(&k.link.0, &d2);
    let vc2: [f64; 3] = std::array::from_fn(|i| qd[i] + apply(&k.link.1, &d2)[i]);
    // The link as a thin rod along d2 + de (link frame): J2 across it, J2a along it.
    let axis = [p.d2x + p.dex, 0.0, p.d2z + p.dez];
    let len = (axis[0] * axis[0] + axis[2] * axis[2]).sqrt();
    let along = (wl[0] * axis[0] + wl[2] * axis[2]) / len;
    let wl_sq: f64 = wl.iter().map(|x| x * x).sum();
    let link_spin = p.j2 * (wl_sq - along * along) + o.j2_axial * along * along;
    let v_sq = qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2];
    let kinetic = 0.5 * p.mp() * v_sq
        + 0.5 * (o.j1x * w[0] * w[0] + p.j1 * w[1] * w[1] + o.j1z * w[2] * w[2])
        + 0.5 * p.m2 * vc2.iter().map(|x| x * x).sum::<f64>()
        + 0.5 * link_spin
        + 0.5 * p.jm * wr[1] * wr[1];
    let spring = if p.elastic_joint {
        0.5 * p.ke * (q[7] - q[6]).powi(2)
    } else {
        0.0
    };
    let potential = -p.g * (p.mp() * q[2] + p.m2 * (q[2] + pc2[2])) + spring;
    kinetic - potential
}

/// Q from the power of the motor torque pair: +τ about the joint axis on the link (Case-R)
/// or the rotor (Case-E), −τ on the body; the power is τ (ω_driven,y − ω_y).
fn generalized_force(p: &Params, q: &[f64], qd: &[f64], tau: f64, i: usize) -> f64 {
    let power = |qd: &[f64]| {
        let k = kinematics(q, qd, p.elastic_joint);
        let driven = if p.elastic_joint { &k.rotor } else { &k.link };
        tau * (spin(&driven.0, &driven.1)[1] - spin(&k.body.0, &k.body.1)[1])
    };
    central(|s| power(&bump(qd, i, s)), 1e-3)
}

/// Q from the body torque u_r about body y: power u_r ω_y.
fn body_torque(q: &[f64], qd: &[f64], u_r: f64, i: usize) -> f64 {
    let power = |qd: &[f64]| {
        let k = kinematics(q, qd, false);
        u_r * spin(&k.body.0, &k.body.1)[1]
    };
    central(|s| power(&bump(qd, i, s)), 1e-3)
}

fn bump(x: &[f64], i: usize, s: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    y[i] += s;
    y
}

/// Fourth-order central difference of f at 0.
fn central(f: impl Fn(f64) -> f64, d: f64) -> f64 {
    (8.0 * (f(d) - f(-d)) - (f(2.0 * d) - f(-2.0 * d))) / (12.0 * d)
}

/// (q, q̇) in Euler coordinates of a 3D state; `yaw` continues the previous sample's branch.
fn coordinates(s: &State3, elastic: bool, previous_yaw: f64) -> (Vec<f64>, Vec<f64>) {
    let [roll, pitch, mut yaw] = euler(&s.att.matrix());
    let turn = 2.0 * std::f64::consts::PI;
    yaw += turn * ((previous_yaw - yaw) / turn).round();
    let rates = euler_rates(roll, pitch, &s.omega);
    let mut q = vec![s.p[0], s.p[1], s.p[2], roll, pitch, yaw, s.joint[0]];
    let mut qd = vec![
        s.v[0],
        s.v[1],
        s.v[2],
        rates[0],
        rates[1],
        rates[2],
        s.joint_rate[0],
    ];
    if elastic {
        q.push(s.joint[1]);
        qd.push(s.joint_rate[1]);
    }
    (q, qd)
}

fn spinning(elastic: bool) -> Plant3 {
    let mut c = Plant3Config::nominal(elastic);
    c.planar.limits.enabled = false;
    c.planar.initial = ([0.0, 0.0, 0.1, 0.2, 0.3], [0.0, 0.0, 0.0, 5.0, 4.0]);
    c.out_of_plane.j2_axial = 2e-4;
    c.initial = OutOfPlaneInitial {
        yaw_dot: 3.0,
        ..OutOfPlaneInitial::default()
    };
    plant(c)
}

#[test]
fn a_yaw_spin_with_the_link_swinging_rolls_the_vehicle_as_lagrange_says() {
    for elastic in [false, true] {
        let tau = 0.4;
        let mut plant = spinning(elastic);
        let (p, o) = (*plant.params(), plant.config().out_of_plane);
        // u_r cancels the motor's reaction and the thrust offset: no net pitch torque, so
        // the Euler angles stay far from their pitch singularity.
        let u = [p.ms() * p.g, tau - p.dgx * p.ms() * p.g, tau, 0.0, 0.0];
        let dt = 1e-3;
        let mut samples = Vec::new();
        let mut yaw = 0.0;
        let (mut roll_peak, mut pitch_peak) = (0.0_f64, 0.0_f64);
        for k in 0..1000 {
            let (q, qd) = coordinates(plant.state(), elastic, yaw);
            yaw = q[5];
            roll_peak = roll_peak.max(q[3].abs());
            pitch_peak = pitch_peak.max(q[4].abs());
            samples.push((q, qd));
            plant.step(k as f64 * dt, dt, u).unwrap();
        }
        let n = samples[0].0.len();
        let momentum = |k: usize, i: usize| {
            let (q, qd) = &samples[k];
            central(|s| lagrangian(&p, &o, q, &bump(qd, i, s)), 1e-3)
        };
        let (mut worst, mut scale, mut roll_term) = (0.0_f64, 0.0_f64, 0.0_f64);
        for k in (2..samples.len() - 2).step_by(7) {
            let (q, qd) = &samples[k];
            for i in 0..n {
                let rate = (momentum(k - 2, i) - 8.0 * momentum(k - 1, i)
                    + 8.0 * momentum(k + 1, i)
                    - momentum(k + 2, i))
                    / (12.0 * dt);
                let force = central(|s| lagrangian(&p, &o, &bump(q, i, s), qd), 1e-4);
                let applied = generalized_force(&p, q, qd, tau, i) + body_torque(q, qd, u[1], i);
                // The thrust: −u_t along body z at PC1 + R dG (power F · (ṗ + Ṙ dG)).
                let thrust = central(
                    |s| {
                        let qd = bump(qd, i, s);
                        let kin = kinematics(q, &qd, elastic);
                        let r = &kin.body.0;
                        let dg = apply(&kin.body.1, &[p.dgx, 0.0, p.dgz]);
                        (0..3)
                            .map(|j| -u[0] * r[j][2] * (qd[j] + dg[j]))
                            .sum::<f64>()
                    },
                    1e-3,
                );
                let residual = rate - force - applied - thrust;
                worst = worst.max(residual.abs());
                scale = scale.max(rate.abs()).max(force.abs());
                if i == 3 {
                    roll_term = roll_term.max(rate.abs());
                }
            }
        }
        println!(
            "elastic={elastic}: roll reaches {roll_peak:.3e} rad (pitch {pitch_peak:.2}); Lagrange residual {worst:.2e} \
             of terms up to {scale:.2e} (roll row {roll_term:.2e})"
        );
        // The planar model would keep roll at exactly zero (see `planar.rs`).
        assert!(roll_peak > 1e-2, "roll {roll_peak}");
        // Residual sources: the stencil in time, Δt⁴/30 · |p⁽⁵⁾| with Δt = 1 ms and rates up
        // to ~10 rad/s (~3e-9 of the terms), nested central differences (~1e-10) and the
        // plant's own RK4 error (~1e-10): 1e-6 of the largest term leaves a margin of 100
        // while a missing gyroscopic term (the roll row is of the order of `roll_term`)
        // would fail it by orders of magnitude.
        assert!(worst < 1e-6 * scale, "residual {worst} vs {scale}");
        assert!(
            roll_term > 1e-3 * scale,
            "the roll row is exercised: {roll_term}"
        );
    }
}

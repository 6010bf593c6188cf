//! The near-hover Plane-B model: with the joint angle α held (it moves only in Plane-A) the
//! quadrotor and the arm roll and yaw as one rigid body, about the composite CoM.
//!
//! The link CoM sits at r = R_y(α) d2 from PC1 (body frame). Its z component r_z puts the
//! composite CoM κ = (m2/ms) r_z below PC1 along body z, on the thrust line, so the thrust
//! has no roll moment about it: ms ÿ_c = u_t sin φ and J_φ φ̈ = u_roll, with
//! y_c = y1 − κ sin φ and J_φ = J1x + I_L,xx + (mP m2/ms) r_z² (parallel axes for the two
//! bodies about their common CoM). Its x component r_x offsets the CoM horizontally, which
//! adds (mP m2/ms) r_x² to the yaw inertia J_ψ = J1z + I_L,zz + (mP m2/ms) r_x². The link's
//! inertia is the plant's thin rod: J2 across, J2a along its axis (`plant3d::config`).

use crate::params::Params;
use crate::plant3d::OutOfPlane;

/// The near-hover quantities at joint angle `alpha`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearHover {
    /// κ: composite CoM below PC1 along body z [m].
    pub kappa: f64,
    /// Roll inertia about the composite CoM [kg m²].
    pub roll_inertia: f64,
    /// Yaw inertia about the composite CoM [kg m²].
    pub yaw_inertia: f64,
}

pub fn near_hover(p: &Params, o: &OutOfPlane, alpha: f64) -> NearHover {
    let (s, c) = alpha.sin_cos();
    let (rx, rz) = (c * p.d2x + s * p.d2z, c * p.d2z - s * p.d2x);
    let (ex, ez) = (p.d2x + p.dex, p.d2z + p.dez);
    let (ux, uz) = {
        let (x, z) = (c * ex + s * ez, c * ez - s * ex);
        let n = x.hypot(z);
        if n > 0.0 { (x / n, z / n) } else { (0.0, 1.0) }
    };
    let reduced = p.mp() * p.m2 / p.ms();
    let rod = |u: f64| p.j2 + (o.j2_axial - p.j2) * u * u;
    NearHover {
        kappa: p.m2 / p.ms() * rz,
        roll_inertia: o.j1x + rod(ux) + reduced * rz * rz,
        yaw_inertia: o.j1z + rod(uz) + reduced * rx * rx,
    }
}

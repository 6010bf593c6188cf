//! Everything that defines one 3D plant run: the planar run's description (Table I in
//! Plane-A, unchanged) plus what only exists out of Plane-A.
//!
//! Every out-of-plane value is a **choice** (the report prints none); each says why.

use serde::{Deserialize, Serialize};

use crate::plant::{Limits, PlantConfig};

/// Applied [u_t, u_r, τ, u_roll, u_yaw]: Table I's box on the first three (the planar
/// plant's own clamp), the symmetric bounds on the others, all switched by the same
/// `limits.enabled`.
#[inline]
pub fn apply_limits(limits: &Limits, out: &OutOfPlaneLimits, u: [f64; 5]) -> [f64; 5] {
    if !limits.enabled {
        return u;
    }
    let [u_t, u_r, tau] = limits.apply([u[0], u[1], u[2]]);
    let roll = u[3].clamp(-out.u_roll_max, out.u_roll_max);
    let yaw = u[4].clamp(-out.u_yaw_max, out.u_yaw_max);
    [u_t, u_r, tau, roll, yaw]
}

/// Inertias the planar model does not have. Table I's J1 is the pitch inertia (about body
/// y, Plane-A) and J2 the link's inertia about the joint axis; these are the others.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutOfPlane {
    /// Roll inertia of the quadrotor about body x [kg m²]. **Choice**: J1 (= 0.028), a
    /// quadrotor being symmetric under a quarter turn about its vertical axis.
    pub j1x: f64,
    /// Yaw inertia about body z [kg m²]. **Choice**: 2 J1 (= 0.056), the perpendicular-axis
    /// theorem for a flat frame whose mass lies in its rotor plane.
    pub j1z: f64,
    /// The link's inertia about its own axis (the joint–end-effector line) [kg m²].
    /// **Choice**: 0, a thin rod; about both transverse axes it has J2 (Table I's, which
    /// is the one about the joint axis), before and after the grasp.
    pub j2_axial: f64,
}

impl OutOfPlane {
    pub const fn nominal() -> Self {
        OutOfPlane {
            j1x: 0.028,
            j1z: 0.056,
            j2_axial: 0.0,
        }
    }

    fn validate(&self) -> Result<(), String> {
        for (name, value) in [("J1x", self.j1x), ("J1z", self.j1z)] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(format!("{name} = {value} must be positive and finite"));
            }
        }
        if !(self.j2_axial >= 0.0 && self.j2_axial.is_finite()) {
            return Err(format!(
                "J2a = {} must be non-negative and finite",
                self.j2_axial
            ));
        }
        Ok(())
    }
}

/// Limits of the two inputs the planar plant lacks. **Choice**: independent symmetric
/// bounds on the body torques, like Table I's on u_r; no rotor mixer is modelled, so the
/// Plane-A limits stay exactly Table I's box (a mixer with per-rotor thrust bounds would
/// make the u_r bound depend on u_t and on the roll and yaw commands, and the planar
/// comparison would no longer be like for like).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutOfPlaneLimits {
    /// |u_roll| bound [N m]. **Choice**: 3, Table I's u_r bound (the same rotor pairs).
    pub u_roll_max: f64,
    /// |u_yaw| bound [N m]. **Choice**: 1, a rotor drag-to-thrust ratio of ~0.016 m on the
    /// ~64 N a differential pair of Table I's thrust range could give.
    pub u_yaw_max: f64,
}

impl OutOfPlaneLimits {
    pub const fn nominal() -> Self {
        OutOfPlaneLimits {
            u_roll_max: 3.0,
            u_yaw_max: 1.0,
        }
    }
}

/// Initial values of the out-of-plane coordinates: lateral position y, roll φ and yaw ψ
/// (ZYX Euler angles), and their rates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OutOfPlaneInitial {
    pub y: f64,
    pub roll: f64,
    pub yaw: f64,
    pub y_dot: f64,
    pub roll_dot: f64,
    pub yaw_dot: f64,
}

/// One 3D plant run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant3Config {
    /// Table I parameters, Plane-A limits, grasp, sensors, the Plane-A initial state
    /// (x1, z1, θ1 = pitch, θ12, θ1m and their rates, as in the planar plant) and the
    /// integration step: the very same description as a planar run.
    pub planar: PlantConfig,
    pub out_of_plane: OutOfPlane,
    pub limits: OutOfPlaneLimits,
    pub initial: OutOfPlaneInitial,
}

impl Plant3Config {
    /// The planar run `planar` with the nominal out-of-plane choices, at rest out of plane.
    pub fn from_planar(planar: PlantConfig) -> Self {
        Plant3Config {
            planar,
            out_of_plane: OutOfPlane::nominal(),
            limits: OutOfPlaneLimits::nominal(),
            initial: OutOfPlaneInitial::default(),
        }
    }

    pub fn nominal(elastic_joint: bool) -> Self {
        Self::from_planar(PlantConfig::nominal(elastic_joint))
    }

    /// Applied [u_t, u_r, τ, u_roll, u_yaw] ([`apply_limits`]).
    #[inline]
    pub fn apply_limits(&self, u: [f64; 5]) -> [f64; 5] {
        apply_limits(&self.planar.limits, &self.limits, u)
    }

    pub fn validate(&self) -> Result<(), String> {
        self.planar.validate()?;
        self.out_of_plane.validate()?;
        let i = &self.initial;
        for (name, value) in [
            ("u_roll_max", self.limits.u_roll_max),
            ("u_yaw_max", self.limits.u_yaw_max),
        ] {
            if !value.is_finite() {
                return Err(format!("{name} = {value} must be finite"));
            }
            if self.planar.limits.enabled && value < 0.0 {
                return Err(format!("{name} = {value} must be non-negative"));
            }
        }
        for (name, value) in [
            ("y1_0", i.y),
            ("roll_0", i.roll),
            ("yaw_0", i.yaw),
            ("y1_dot_0", i.y_dot),
            ("roll_dot_0", i.roll_dot),
            ("yaw_dot_0", i.yaw_dot),
        ] {
            if !value.is_finite() {
                return Err(format!("{name} = {value} must be finite"));
            }
        }
        // ZYX rates are singular at pitch ±π/2: the initial state is given in them.
        let pitch = self.planar.initial.0[crate::dynamics::THETA1];
        if pitch.cos() <= 1e-6 {
            return Err(format!(
                "theta1_0 = {pitch} rad is at (or beyond) ±π/2, where the Euler rates of the \
                 initial state are singular"
            ));
        }
        Ok(())
    }
}

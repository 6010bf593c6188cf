//! The physical parameters of the PVTOL + arm, their Table I defaults, and the grasp update.
//!
//! Table I of the report is garbled by its text extraction; the readings used here, and why,
//! are in `docs/model.md` ("Reading Table I").

use serde::{Deserialize, Serialize};

/// Standard gravity. The report prints none; 9.81 is the value its hover thrust implies.
pub const G_NOMINAL: f64 = 9.81;

/// Motor inertia reflected through the gearbox: Jm = gr² · mr rr² / 2 with gr = 270,
/// mr = 0.05 kg, rr = 0.015 m (a solid cylinder), which is Table I's 0.4101 kg m².
pub const JM_NOMINAL: f64 = 270.0 * 270.0 * 0.05 * 0.015 * 0.015 / 2.0;

/// Link inertia J2 = m2 L² / 12 of Table I's rod: m2 = 0.3 kg, L = |d2 + de| = 0.4 m.
pub const J2_NOMINAL: f64 = 0.3 * 0.4 * 0.4 / 12.0;

/// The model parameters shared by the plant (the truth) and the controller (its belief).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// false: Case-R (rigid joint); true: Case-E (elastic joint).
    pub elastic_joint: bool,
    pub g: f64,
    /// PVTOL body mass.
    pub m1: f64,
    /// Motor stator mass, located at the PVTOL CoM (protocentric joint).
    pub mm: f64,
    /// Link mass (grows to m2 + mo at the grasp).
    pub m2: f64,
    pub j1: f64,
    pub j2: f64,
    pub jm: f64,
    /// Joint to link CoM, in the link frame.
    pub d2x: f64,
    pub d2z: f64,
    /// Link CoM to end effector, in the link frame.
    pub dex: f64,
    pub dez: f64,
    /// PVTOL CoM to thrust application point; only dGx enters the planar dynamics.
    pub dgx: f64,
    pub dgz: f64,
    /// Joint stiffness (Case-E only).
    pub ke: f64,
}

/// The FMI names of the model parameters every FMU of this project declares (the plant's
/// truth, the controllers' belief), in the order of [`Params::from_array`].
pub const MODEL_PARAMETER_NAMES: [&str; 14] = [
    "g", "m1", "mm", "m2", "J1", "J2", "Jm", "d2x", "d2z", "dex", "dez", "dGx", "dGz", "ke",
];

impl Params {
    /// The parameters from their values in `MODEL_PARAMETER_NAMES` order: the order in which
    /// every FMU declares them as one block of its variable table.
    pub const fn from_array(elastic_joint: bool, values: [f64; 14]) -> Self {
        let [g, m1, mm, m2, j1, j2, jm, d2x, d2z, dex, dez, dgx, dgz, ke] = values;
        Params {
            elastic_joint,
            g,
            m1,
            mm,
            m2,
            j1,
            j2,
            jm,
            d2x,
            d2z,
            dex,
            dez,
            dgx,
            dgz,
            ke,
        }
    }

    /// Table I's nominal values for the given case (`const`, so FMU variable tables can take
    /// their start values from it).
    pub const fn nominal(elastic_joint: bool) -> Self {
        Params {
            elastic_joint,
            g: G_NOMINAL,
            m1: 1.0,
            mm: 0.2,
            m2: 0.3,
            j1: 0.028,
            j2: J2_NOMINAL,
            jm: JM_NOMINAL,
            d2x: 0.0,
            d2z: 0.2,
            dex: 0.0,
            dez: 0.2,
            dgx: 0.01,
            dgz: 0.05,
            ke: 8.0,
        }
    }

    /// Mass of body 1: the PVTOL plus the motor stator, both at PC1.
    pub fn mp(&self) -> f64 {
        self.m1 + self.mm
    }

    /// Total mass.
    pub fn ms(&self) -> f64 {
        self.m1 + self.mm + self.m2
    }

    /// Link inertia about the joint: J2 + m2 |d2|².
    pub fn ml(&self) -> f64 {
        self.j2 + self.m2 * (self.d2x * self.d2x + self.d2z * self.d2z)
    }

    /// Case-R link-side inertia including the rigidly geared rotor: mL + Jm.
    pub fn mb(&self) -> f64 {
        self.ml() + self.jm
    }

    /// Joint to end effector, |d2 + de|: the rod length L of J2 = m2 L² / 12.
    pub fn link_length(&self) -> f64 {
        let (x, z) = (self.d2x + self.dex, self.d2z + self.dez);
        (x * x + z * z).sqrt()
    }

    /// The parameters after grasping an object of mass `mo` at the end effector (report
    /// Sec. II-A): m2 → m2 + mo, the link CoM moves by dε = (mo / m2t) de towards the end
    /// effector, and J2 → m2t L² / 12 + m2t |dε|², the report's formula kept as written.
    pub fn after_grasp(&self, mo: f64) -> Self {
        let m2t = self.m2 + mo;
        let (dex_eps, dez_eps) = (mo / m2t * self.dex, mo / m2t * self.dez);
        let length = self.link_length();
        Params {
            m2: m2t,
            d2x: self.d2x + dex_eps,
            d2z: self.d2z + dez_eps,
            dex: self.dex - dex_eps,
            dez: self.dez - dez_eps,
            j2: m2t * length * length / 12.0 + m2t * (dex_eps * dex_eps + dez_eps * dez_eps),
            ..*self
        }
    }

    /// Physical consistency, with the offending parameter named. Finiteness is the FMI
    /// layer's job; this checks what only the model knows.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("m1", self.m1),
            ("m2", self.m2),
            ("J1", self.j1),
            ("J2", self.j2),
            ("Jm", self.jm),
        ];
        for (name, value) in positive {
            if !(value > 0.0 && value.is_finite()) {
                return Err(format!("{name} = {value} must be positive and finite"));
            }
        }
        if !(self.mm >= 0.0 && self.mm.is_finite()) {
            return Err(format!("mm = {} must be non-negative and finite", self.mm));
        }
        if self.elastic_joint && !(self.ke > 0.0 && self.ke.is_finite()) {
            return Err(format!(
                "ke = {} must be positive and finite in Case-E (elastic_joint = true)",
                self.ke
            ));
        }
        for (name, value) in [
            ("g", self.g),
            ("d2x", self.d2x),
            ("d2z", self.d2z),
            ("dex", self.dex),
            ("dez", self.dez),
            ("dGx", self.dgx),
            ("dGz", self.dgz),
        ] {
            if !value.is_finite() {
                return Err(format!("{name} = {value} must be finite"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_one_derived_values() {
        let p = Params::nominal(false);
        assert!((p.jm - 0.4100625).abs() < 1e-12);
        assert!((p.j2 - 0.004).abs() < 1e-15);
        assert!((p.mb() - 0.4260625).abs() < 1e-12);
        assert!((p.ms() - 1.5).abs() < 1e-15);
    }

    #[test]
    fn grasp_keeps_link_length_and_moves_com_to_the_object() {
        let p = Params::nominal(false);
        let q = p.after_grasp(0.5);
        assert!((q.m2 - 0.8).abs() < 1e-15);
        assert!((q.link_length() - p.link_length()).abs() < 1e-15);
        // Combined CoM of link (at d2) and object (at d2 + de).
        let expected = (p.m2 * p.d2z + 0.5 * (p.d2z + p.dez)) / 0.8;
        assert!((q.d2z - expected).abs() < 1e-15);
    }
}

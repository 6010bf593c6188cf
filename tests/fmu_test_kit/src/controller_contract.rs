//! The controller contract of `docs/interface.md` ("What a replacement controller must
//! declare"): what the SSP files and the studies wire and set on any controller FMU. It is
//! spelled out here from the document, not from a controller's own constants, so that a
//! controller cannot drift from the contract together with the constants it was built from.

use model_description::{Causality, ModelDescription, VarType};

/// The ten measured-state inputs, wired from the plant's `*_meas` outputs, with their units.
pub const STATE_INPUTS: [(&str, &str); 10] = [
    ("x1", "m"),
    ("z1", "m"),
    ("theta1", "rad"),
    ("theta12", "rad"),
    ("theta1m", "rad"),
    ("x1_dot", "m/s"),
    ("z1_dot", "m/s"),
    ("theta1_dot", "rad/s"),
    ("theta12_dot", "rad/s"),
    ("theta1m_dot", "rad/s"),
];

/// The plant inputs, then the desired flat outputs the metrics compare the plant against.
pub const OUTPUTS: [(&str, &str); 6] = [
    ("u_t", "N"),
    ("u_r", "N.m"),
    ("tau", "N.m"),
    ("x1_d", "m"),
    ("z1_d", "m"),
    ("theta12_d", "rad"),
];

/// The Real parameters the studies set: the controller's model (`g` … `ke`), the grasp and
/// the oscillation.
pub const REAL_PARAMETERS: [(&str, &str); 18] = [
    ("g", "m/s2"),
    ("m1", "kg"),
    ("mm", "kg"),
    ("m2", "kg"),
    ("J1", "kg.m2"),
    ("J2", "kg.m2"),
    ("Jm", "kg.m2"),
    ("d2x", "m"),
    ("d2z", "m"),
    ("dex", "m"),
    ("dez", "m"),
    ("dGx", "m"),
    ("dGz", "m"),
    ("ke", "N.m/rad"),
    ("t_g", "s"),
    ("m_o", "kg"),
    ("osc_period", "s"),
    ("osc_amplitude", "rad"),
];

/// Optional: a controller need not follow external references, but if it declares them
/// they are these.
pub const REFERENCE_INPUTS: [(&str, &str); 3] =
    [("x1_ref", "m"), ("z1_ref", "m"), ("theta12_ref", "rad")];

fn check(md: &ModelDescription, name: &str, ty: VarType, causality: Causality, unit: Option<&str>) {
    let v = md
        .by_name(name)
        .unwrap_or_else(|| panic!("{}: {name} is not declared", md.info.model_name));
    assert_eq!(
        (v.ty, v.causality, v.unit),
        (ty, causality, unit),
        "{}: {name}",
        md.info.model_name
    );
}

/// `md` declares every variable of the contract with its type, causality and unit.
pub fn is_declared(md: &ModelDescription) {
    use Causality::{Input, Output, Parameter};
    use VarType::{Boolean, Integer, Real};
    for (name, unit) in STATE_INPUTS {
        check(md, name, Real, Input, Some(unit));
    }
    for (name, unit) in OUTPUTS {
        check(md, name, Real, Output, Some(unit));
    }
    for (name, unit) in REAL_PARAMETERS {
        check(md, name, Real, Parameter, Some(unit));
    }
    for name in ["elastic_joint", "known_object_mass"] {
        check(md, name, Boolean, Parameter, None);
    }
    check(md, "trajectory", Integer, Parameter, None);
    for (name, unit) in REFERENCE_INPUTS {
        if md.by_name(name).is_some() {
            check(md, name, Real, Input, Some(unit));
        }
    }
}

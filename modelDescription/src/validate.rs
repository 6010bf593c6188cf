//! The declaration check: everything the FMI 2.0 standard requires of a variable table that
//! the type system cannot express. Each FMU's tests call [`ModelDescription::validate`], and
//! the describe CLI refuses to write a modelDescription.xml for a table that fails it, so a
//! broken declaration never reaches an importer.
use std::collections::HashSet;

use crate::DeclarationError;
use crate::rules::{combination_is_legal, initial_is_allowed, variability_fits_type};
use crate::units::unit_definition;
use crate::{Causality, ModelDescription, ModelInfo, Start, VarType, Variable};

impl ModelDescription {
    /// Every problem of the declaration, or `Ok` if it is a legal FMI 2.0 interface.
    pub fn validate(&self) -> Result<(), Vec<DeclarationError>> {
        let mut errors = Vec::new();
        check_info(self.info, &mut errors);
        check_names(self.variables, &mut errors);
        check_value_references(self, &mut errors);
        for v in self.variables {
            check_kind(v, &mut errors);
            check_start(v, &mut errors);
            check_bounds_and_unit(v, &mut errors);
            check_dependencies(self, v, &mut errors);
            check_initial_dependencies(self, v, &mut errors);
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }
}

/// XML 1.0 cannot carry most control characters at all; `normalized` fields (the schema's
/// normalizedString, and names under the flat convention) cannot carry tab or line breaks.
fn text_is_legal(text: &str, normalized: bool) -> bool {
    text.chars().all(|c| match c {
        '\t' | '\n' | '\r' => !normalized,
        c => !c.is_control(),
    })
}

fn check_text(
    field: impl Fn() -> String,
    text: &str,
    normalized: bool,
    e: &mut Vec<DeclarationError>,
) {
    if !text_is_legal(text, normalized) {
        e.push(DeclarationError::IllegalCharacter { field: field() });
    }
}

fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_info(info: &ModelInfo, e: &mut Vec<DeclarationError>) {
    if !is_c_identifier(info.model_identifier) {
        e.push(DeclarationError::BadModelIdentifier {
            identifier: info.model_identifier,
        });
    }
    if info.model_name.is_empty() {
        e.push(DeclarationError::EmptyModelName);
    }
    let texts = [
        ("modelName", info.model_name, false),
        ("description", info.description, false),
        ("author", info.author, false),
        ("version", info.version, true),
        ("copyright", info.copyright, false),
        ("license", info.license, false),
        ("generationTool", info.generation_tool, true),
    ];
    for (field, text, normalized) in texts {
        check_text(|| field.to_string(), text, normalized, e);
    }
    let times = [
        info.default_start_time,
        info.default_stop_time,
        info.default_tolerance,
        info.default_step_size,
    ];
    if times.iter().any(|t| !t.is_finite()) {
        e.push(DeclarationError::BadDefaultExperiment {
            reason: "a value is not finite",
        });
    } else if info.default_stop_time <= info.default_start_time {
        e.push(DeclarationError::BadDefaultExperiment {
            reason: "stopTime <= startTime",
        });
    } else if info.default_tolerance <= 0.0 || info.default_step_size <= 0.0 {
        e.push(DeclarationError::BadDefaultExperiment {
            reason: "tolerance and stepSize must be positive",
        });
    }
    let mut seen = HashSet::new();
    for c in info.log_categories {
        check_text(|| format!("log category \"{}\"", c.name), c.name, true, e);
        check_text(
            || format!("log category \"{}\" description", c.name),
            c.description,
            false,
            e,
        );
        if c.name.is_empty() || !seen.insert(c.name) {
            e.push(DeclarationError::DuplicateLogCategory { name: c.name });
        }
    }
}

fn check_names(variables: &[Variable], e: &mut Vec<DeclarationError>) {
    let mut seen = HashSet::new();
    for (position, v) in variables.iter().enumerate() {
        if v.name.is_empty() {
            e.push(DeclarationError::EmptyName { position });
        } else if !seen.insert(v.name) {
            e.push(DeclarationError::DuplicateName { name: v.name });
        }
        check_text(|| format!("name of \"{}\"", v.name), v.name, true, e);
        check_text(
            || format!("description of \"{}\"", v.name),
            v.description,
            false,
            e,
        );
    }
}

fn check_value_references(md: &ModelDescription, e: &mut Vec<DeclarationError>) {
    let mut seen: HashSet<(VarType, u32)> = HashSet::new();
    for v in md.variables {
        let count = md.count(v.ty);
        if !seen.insert((v.ty, v.vr)) {
            e.push(DeclarationError::DuplicateValueReference {
                name: v.name,
                ty: v.ty,
                vr: v.vr,
            });
        } else if v.vr as usize >= count {
            e.push(DeclarationError::ValueReferenceNotDense {
                name: v.name,
                ty: v.ty,
                vr: v.vr,
                count,
            });
        }
    }
}

fn check_kind(v: &Variable, e: &mut Vec<DeclarationError>) {
    if !combination_is_legal(v.causality, v.variability) {
        e.push(DeclarationError::IllegalCombination {
            name: v.name,
            causality: v.causality,
            variability: v.variability,
        });
        return;
    }
    if !variability_fits_type(v.ty, v.variability) {
        e.push(DeclarationError::ContinuousNonReal { name: v.name });
    }
    if let Some(initial) = v.initial
        && !initial_is_allowed(v.causality, v.variability, initial)
    {
        e.push(DeclarationError::IllegalInitial {
            name: v.name,
            initial,
        });
    }
}

/// The start value as a number, for range checks; `None` for Boolean, absent and
/// non-finite starts (the last are reported on their own).
fn numeric_start(start: Start) -> Option<f64> {
    match start {
        Start::Real(x) => x.is_finite().then_some(x),
        Start::Integer(i) => Some(f64::from(i)),
        Start::None | Start::Boolean(_) => None,
    }
}

fn check_start(v: &Variable, e: &mut Vec<DeclarationError>) {
    let typed_right = matches!(
        (v.ty, v.start),
        (_, Start::None)
            | (VarType::Real, Start::Real(_))
            | (VarType::Integer, Start::Integer(_))
            | (VarType::Boolean, Start::Boolean(_))
    );
    if !typed_right {
        e.push(DeclarationError::StartTypeMismatch { name: v.name });
    }
    match v.start {
        Start::None if v.requires_start() => {
            e.push(DeclarationError::MissingStart { name: v.name })
        }
        Start::None => {}
        _ if v.forbids_start() => e.push(DeclarationError::ForbiddenStart { name: v.name }),
        _ => {}
    }
    if let Start::Real(x) = v.start
        && !x.is_finite()
    {
        e.push(DeclarationError::NonFinite {
            name: v.name,
            attribute: "start",
        });
    }
}

fn check_bounds_and_unit(v: &Variable, e: &mut Vec<DeclarationError>) {
    let not_allowed = |attribute| DeclarationError::AttributeNotAllowed {
        name: v.name,
        attribute,
    };
    if v.ty != VarType::Real && v.unit.is_some() {
        e.push(not_allowed("unit"));
    }
    if let Some(unit) = v.unit
        && unit_definition(unit).is_none()
    {
        e.push(DeclarationError::UnknownUnit { name: v.name, unit });
    }
    if v.ty == VarType::Boolean {
        if v.min.is_some() {
            e.push(not_allowed("min"));
        }
        if v.max.is_some() {
            e.push(not_allowed("max"));
        }
        return;
    }
    for (attribute, bound) in [("min", v.min), ("max", v.max)] {
        let Some(b) = bound else { continue };
        if !b.is_finite() {
            e.push(DeclarationError::NonFinite {
                name: v.name,
                attribute,
            });
        } else if v.ty == VarType::Integer
            && (b.fract() != 0.0 || b < f64::from(i32::MIN) || b > f64::from(i32::MAX))
        {
            e.push(DeclarationError::NonIntegerBound { name: v.name });
        }
    }
    let lo = v.min.unwrap_or(f64::NEG_INFINITY);
    let hi = v.max.unwrap_or(f64::INFINITY);
    if lo > hi {
        e.push(DeclarationError::OutOfRange {
            name: v.name,
            attribute: "min > max",
        });
    } else if let Some(x) = numeric_start(v.start)
        && !(lo <= x && x <= hi)
    {
        e.push(DeclarationError::OutOfRange {
            name: v.name,
            attribute: "start",
        });
    }
}

fn check_dependencies(md: &ModelDescription, v: &Variable, e: &mut Vec<DeclarationError>) {
    if v.depends_on.is_empty() {
        return;
    }
    if v.causality != Causality::Output {
        e.push(DeclarationError::DependsOnNotOutput { name: v.name });
        return;
    }
    let mut seen = HashSet::new();
    for &dependency in v.depends_on {
        match md.by_name(dependency) {
            None => e.push(DeclarationError::UnknownDependency {
                name: v.name,
                dependency,
            }),
            Some(d) if d.causality != Causality::Input => {
                e.push(DeclarationError::DependencyNotInput {
                    name: v.name,
                    dependency,
                })
            }
            Some(_) => {}
        }
        if !seen.insert(dependency) {
            e.push(DeclarationError::DuplicateDependency {
                name: v.name,
                dependency,
            });
        }
    }
}

/// The initial dependencies name declared knowns of Initialization Mode, once each, on an
/// initial unknown only; and an output's direct input dependencies are among them (an input
/// it reads at every communication point it reads at the first one too).
fn check_initial_dependencies(md: &ModelDescription, v: &Variable, e: &mut Vec<DeclarationError>) {
    let Some(knowns) = v.initial_dependencies() else {
        return;
    };
    if !v.is_initial_unknown() {
        e.push(DeclarationError::InitialDependsOnNotInitialUnknown { name: v.name });
        return;
    }
    let mut seen = HashSet::new();
    for dependency in knowns {
        match md.by_name(dependency) {
            None => e.push(DeclarationError::UnknownDependency {
                name: v.name,
                dependency,
            }),
            Some(d) if !d.is_initial_known() => {
                e.push(DeclarationError::InitialDependencyNotKnown {
                    name: v.name,
                    dependency,
                })
            }
            Some(_) => {}
        }
        if !seen.insert(dependency) {
            e.push(DeclarationError::DuplicateDependency {
                name: v.name,
                dependency,
            });
        }
    }
    for &input in v.depends_on {
        if !seen.contains(input) {
            e.push(DeclarationError::DirectDependencyNotInitial {
                name: v.name,
                dependency: input,
            });
        }
    }
}

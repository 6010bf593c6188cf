//! What the declaration check reports: one value per mistake, so tests can name the exact
//! mistake they expect and the describe CLI can list them all at once.
use std::fmt;

use crate::{Causality, Initial, VarType, Variability};

/// One thing wrong with a declaration, naming the variable (or model-level field) concerned.
#[derive(Clone, Debug, PartialEq)]
pub enum DeclarationError {
    /// The variable at this 0-based position has an empty name.
    EmptyName {
        position: usize,
    },
    /// A text field holds a character XML 1.0 cannot carry, or a line break or tab where
    /// the schema's normalizedString (or the flat naming convention) forbids it.
    IllegalCharacter {
        field: String,
    },
    DuplicateName {
        name: &'static str,
    },
    DuplicateValueReference {
        name: &'static str,
        ty: VarType,
        vr: u32,
    },
    /// Value references of a type must be exactly 0..count.
    ValueReferenceNotDense {
        name: &'static str,
        ty: VarType,
        vr: u32,
        count: usize,
    },
    IllegalCombination {
        name: &'static str,
        causality: Causality,
        variability: Variability,
    },
    ContinuousNonReal {
        name: &'static str,
    },
    IllegalInitial {
        name: &'static str,
        initial: Initial,
    },
    MissingStart {
        name: &'static str,
    },
    ForbiddenStart {
        name: &'static str,
    },
    StartTypeMismatch {
        name: &'static str,
    },
    NonFinite {
        name: &'static str,
        attribute: &'static str,
    },
    /// `min <= start <= max` or `min <= max` is violated.
    OutOfRange {
        name: &'static str,
        attribute: &'static str,
    },
    /// A bound that is not an `xs:int` on an Integer variable.
    NonIntegerBound {
        name: &'static str,
    },
    /// `unit`, `min` or `max` on a type that has no such attribute.
    AttributeNotAllowed {
        name: &'static str,
        attribute: &'static str,
    },
    UnknownUnit {
        name: &'static str,
        unit: &'static str,
    },
    DependsOnNotOutput {
        name: &'static str,
    },
    UnknownDependency {
        name: &'static str,
        dependency: &'static str,
    },
    DependencyNotInput {
        name: &'static str,
        dependency: &'static str,
    },
    DuplicateDependency {
        name: &'static str,
        dependency: &'static str,
    },
    /// `initial_depends_on` on a variable that is no initial unknown.
    InitialDependsOnNotInitialUnknown {
        name: &'static str,
    },
    /// An initial dependency that is neither an input nor an `initial="exact"` variable.
    InitialDependencyNotKnown {
        name: &'static str,
        dependency: &'static str,
    },
    /// An output's direct input dependency missing from its initial dependencies.
    DirectDependencyNotInitial {
        name: &'static str,
        dependency: &'static str,
    },
    /// The modelIdentifier names the shared library and prefixes its symbols, so it must be
    /// a C identifier.
    BadModelIdentifier {
        identifier: &'static str,
    },
    EmptyModelName,
    BadDefaultExperiment {
        reason: &'static str,
    },
    DuplicateLogCategory {
        name: &'static str,
    },
}

impl fmt::Display for DeclarationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use DeclarationError as E;
        match self {
            E::EmptyName { position } => write!(f, "variable #{position} has an empty name"),
            E::IllegalCharacter { field } => write!(f, "{field} contains an illegal character"),
            E::DuplicateName { name } => write!(f, "variable name \"{name}\" is declared twice"),
            E::DuplicateValueReference { name, ty, vr } => {
                write!(f, "\"{name}\": {ty:?} value reference {vr} is already used")
            }
            E::ValueReferenceNotDense {
                name,
                ty,
                vr,
                count,
            } => write!(
                f,
                "\"{name}\": {ty:?} value reference {vr} is outside 0..{count} \
                 (each type's value references must be dense)"
            ),
            E::IllegalCombination {
                name,
                causality,
                variability,
            } => write!(
                f,
                "\"{name}\": causality {causality:?} with variability {variability:?} is not allowed"
            ),
            E::ContinuousNonReal { name } => {
                write!(f, "\"{name}\": only Real variables can be continuous")
            }
            E::IllegalInitial { name, initial } => {
                write!(f, "\"{name}\": initial {initial:?} is not allowed here")
            }
            E::MissingStart { name } => write!(f, "\"{name}\": a start value is required"),
            E::ForbiddenStart { name } => write!(f, "\"{name}\": a start value is not allowed"),
            E::StartTypeMismatch { name } => {
                write!(
                    f,
                    "\"{name}\": the start value's type differs from the variable's"
                )
            }
            E::NonFinite { name, attribute } => write!(f, "\"{name}\": {attribute} is not finite"),
            E::OutOfRange { name, attribute } => {
                write!(f, "\"{name}\": {attribute} violates min <= start <= max")
            }
            E::NonIntegerBound { name } => {
                write!(
                    f,
                    "\"{name}\": min/max of an Integer must be 32-bit integers"
                )
            }
            E::AttributeNotAllowed { name, attribute } => {
                write!(f, "\"{name}\": its type has no attribute {attribute}")
            }
            E::UnknownUnit { name, unit } => write!(
                f,
                "\"{name}\": unit \"{unit}\" is not in model_description's unit table"
            ),
            E::DependsOnNotOutput { name } => {
                write!(f, "\"{name}\": only outputs declare dependencies")
            }
            E::UnknownDependency { name, dependency } => {
                write!(
                    f,
                    "\"{name}\" depends on \"{dependency}\", which is not declared"
                )
            }
            E::DependencyNotInput { name, dependency } => {
                write!(
                    f,
                    "\"{name}\" depends on \"{dependency}\", which is not an input"
                )
            }
            E::DuplicateDependency { name, dependency } => {
                write!(f, "\"{name}\" lists \"{dependency}\" twice")
            }
            E::InitialDependsOnNotInitialUnknown { name } => write!(
                f,
                "\"{name}\": only initial unknowns declare initial dependencies"
            ),
            E::InitialDependencyNotKnown { name, dependency } => write!(
                f,
                "\"{name}\" is initialized from \"{dependency}\", which is neither an input \
                 nor a variable with initial=\"exact\""
            ),
            E::DirectDependencyNotInitial { name, dependency } => write!(
                f,
                "\"{name}\" depends on input \"{dependency}\" but does not list it among its \
                 initial dependencies"
            ),
            E::BadModelIdentifier { identifier } => {
                write!(f, "modelIdentifier \"{identifier}\" is not a C identifier")
            }
            E::EmptyModelName => write!(f, "modelName is empty"),
            E::BadDefaultExperiment { reason } => write!(f, "DefaultExperiment: {reason}"),
            E::DuplicateLogCategory { name } => {
                write!(f, "log category \"{name}\" is declared twice")
            }
        }
    }
}

impl std::error::Error for DeclarationError {}

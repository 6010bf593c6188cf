//! The single source of truth for an FMU's interface.
//!
//! Every variable of an FMU is declared once, as a [`Variable`] in a `static` table owned by
//! the FMU's crate. The FMI layer reads the same table to check value references, types and
//! causalities at run time, and [`ModelDescription::to_xml`] turns it into
//! `modelDescription.xml`, so the two can never disagree.

mod cli;
mod declaration;
mod declaration_error;
pub mod declare;
mod guid;
mod html;
mod rules;
mod table;
mod units;
mod validate;
mod xml;
mod xml_schema;

#[cfg(test)]
mod tests;

pub use cli::{describe, describe_main};
pub use declaration::{
    Causality, Initial, Knowns, LogCategory, ModelDescription, ModelInfo, Start, VarType,
    Variability, Variable,
};
pub use declaration_error::DeclarationError;
pub use html::escape_html;
pub use table::{Boolean, Integer, Real, Reals, numbered};
pub use units::{UNITS, UnitDefinition, unit_definition};

//! Short constructors for the variable tables: most variables of this project are a Real
//! input, output or parameter with a unit and a description, and spelling the builder chain
//! out a hundred times hides the table's content.

use crate::Variable;

/// A Real input starting at 0.
pub const fn input(name: &'static str, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_input(name, 0.0).unit(unit).describe(what)
}

/// A Real output with no direct dependency on any input.
pub const fn output(name: &'static str, unit: &'static str, what: &'static str) -> Variable {
    Variable::real_output(name).unit(unit).describe(what)
}

/// A fixed Real parameter.
pub const fn param(
    name: &'static str,
    start: f64,
    unit: &'static str,
    what: &'static str,
) -> Variable {
    Variable::real_parameter(name, start)
        .unit(unit)
        .describe(what)
}

/// A parameter that cannot be negative (zero may still be rejected by the model).
pub const fn non_negative(
    name: &'static str,
    start: f64,
    unit: &'static str,
    what: &'static str,
) -> Variable {
    param(name, start, unit, what).min(0.0)
}

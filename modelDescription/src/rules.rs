//! The FMI 2.0 rules on combining `causality`, `variability` and `initial` (standard §2.2.7,
//! the two tables under "variability" and "initial"), in one place so that the XML writer,
//! the ModelStructure and the declaration check cannot disagree about them.
use crate::{Causality, Initial, VarType, Variability, Variable};

/// Whether the standard allows this causality with this variability. The combinations it
/// rules out make no sense (a constant input, a continuous parameter) and importers reject
/// them.
pub(crate) fn combination_is_legal(causality: Causality, variability: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    match causality {
        C::Parameter | C::CalculatedParameter => matches!(variability, V::Fixed | V::Tunable),
        C::Input => matches!(variability, V::Discrete | V::Continuous),
        C::Output => matches!(variability, V::Constant | V::Discrete | V::Continuous),
        C::Local => true,
        C::Independent => variability == V::Continuous,
    }
}

/// Only Real variables can change continuously; every other type is piecewise constant.
pub(crate) fn variability_fits_type(ty: VarType, variability: Variability) -> bool {
    ty == VarType::Real || variability != Variability::Continuous
}

/// The `initial` the standard assumes when the attribute is absent; `None` where the
/// attribute must not be given at all (inputs and the independent variable) or the
/// combination is illegal.
pub(crate) fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    if !combination_is_legal(causality, variability) {
        return None;
    }
    match (causality, variability) {
        (C::Input | C::Independent, _) => None,
        (C::Parameter, _) => Some(Initial::Exact),
        (_, V::Constant) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// Whether `initial` may be declared for this combination.
pub(crate) fn initial_is_allowed(
    causality: Causality,
    variability: Variability,
    initial: Initial,
) -> bool {
    use Causality as C;
    use Variability as V;
    let Some(default) = default_initial(causality, variability) else {
        return false;
    };
    match (causality, variability) {
        // Set by the environment or constant: the start value is the value.
        (C::Parameter, _) | (_, V::Constant) => initial == default,
        // Computed from parameters during initialization: an exact start would be overwritten.
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => initial != Initial::Exact,
        _ => true,
    }
}

impl Variable {
    /// The `initial` in force: the declared one, else the standard's default; `None` for
    /// inputs and the independent variable, which have no `initial`.
    pub fn effective_initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Input | Causality::Independent => None,
            _ => self
                .initial
                .or_else(|| default_initial(self.causality, self.variability)),
        }
    }

    /// The standard requires a start value for inputs and for `initial` exact or approx.
    pub fn requires_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(
                self.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            )
    }

    /// The standard forbids a start value for `initial` calculated and for the independent
    /// variable (its value is the start time).
    pub fn forbids_start(&self) -> bool {
        self.causality == Causality::Independent
            || self.effective_initial() == Some(Initial::Calculated)
    }

    /// Whether the variable is a known of Initialization Mode, which an initial unknown may
    /// list in its `dependencies`: an input, a variable with `initial="exact"`, or the
    /// independent variable (the standard's list, in the schema's `InitialUnknowns`).
    pub fn is_initial_known(&self) -> bool {
        matches!(self.causality, Causality::Input | Causality::Independent)
            || self.effective_initial() == Some(Initial::Exact)
    }

    /// Whether the variable is an unknown of Initialization Mode (`InitialUnknowns`): an
    /// output the FMU computes or refines, or a calculated parameter. This project exposes no
    /// state derivatives, so the standard's third group is empty.
    pub fn is_initial_unknown(&self) -> bool {
        match self.causality {
            Causality::CalculatedParameter => true,
            Causality::Output => matches!(
                self.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            ),
            _ => false,
        }
    }
}

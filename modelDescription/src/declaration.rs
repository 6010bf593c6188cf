//! The declaration types. They are `const`-constructible so that an FMU's variable table is a
//! plain `static` array, checked by the compiler and free at run time.

/// The FMI 2.0 base types this project uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A start value, typed like the variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// One model variable, exactly as it appears in `ModelVariables`.
///
/// `vr` is the value reference within the variable's type: FMI 2.0 gives each base type its
/// own value-reference space, and this project keeps each space dense (0..n) so that the FMI
/// layer can index its value arrays directly. Tables number it with [`crate::variables!`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Start,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    /// For outputs: the names of the inputs this output depends on directly (within the same
    /// communication point). Empty means "no direct dependency on any input".
    pub depends_on: &'static [&'static str],
    /// For initial unknowns (outputs the FMU computes at initialization, calculated
    /// parameters): the knowns of Initialization Mode (inputs and `initial="exact"`
    /// variables) whose values this one is computed from there, given in groups that are
    /// joined (so that tables can share lists). `None` leaves the `dependencies` attribute
    /// out, which importers read as "depends on every known" and OMSimulator then treats as
    /// an algebraic loop through every connected input.
    pub initial_depends_on: Option<Knowns>,
}

/// Groups of variable names, joined: the knowns an initial unknown is computed from.
pub type Knowns = &'static [&'static [&'static str]];

impl Variable {
    const fn base(name: &'static str, ty: VarType, causality: Causality) -> Self {
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::CalculatedParameter => (Variability::Fixed, Some(Initial::Calculated)),
            Causality::Input => (Variability::Continuous, None),
            Causality::Output => (Variability::Continuous, Some(Initial::Calculated)),
            Causality::Local => (Variability::Continuous, Some(Initial::Calculated)),
            Causality::Independent => (Variability::Continuous, None),
        };
        let variability = match (ty, variability) {
            (VarType::Real, v) => v,
            (_, Variability::Continuous) => Variability::Discrete,
            (_, v) => v,
        };
        Variable {
            name,
            // Given by the table's position ([`crate::numbered`]), not by hand.
            vr: 0,
            ty,
            causality,
            variability,
            initial,
            start: Start::None,
            unit: None,
            min: None,
            max: None,
            description: "",
            depends_on: &[],
            initial_depends_on: None,
        }
    }

    /// A Real parameter (fixed, exact) with a start value.
    pub const fn real_parameter(name: &'static str, start: f64) -> Self {
        let mut v = Self::base(name, VarType::Real, Causality::Parameter);
        v.start = Start::Real(start);
        v
    }

    /// An Integer parameter (fixed, exact) with a start value.
    pub const fn integer_parameter(name: &'static str, start: i32) -> Self {
        let mut v = Self::base(name, VarType::Integer, Causality::Parameter);
        v.start = Start::Integer(start);
        v
    }

    /// A Boolean parameter (fixed, exact) with a start value.
    pub const fn boolean_parameter(name: &'static str, start: bool) -> Self {
        let mut v = Self::base(name, VarType::Boolean, Causality::Parameter);
        v.start = Start::Boolean(start);
        v
    }

    /// A continuous Real input; FMI 2.0 requires a start value for inputs.
    pub const fn real_input(name: &'static str, start: f64) -> Self {
        let mut v = Self::base(name, VarType::Real, Causality::Input);
        v.start = Start::Real(start);
        v
    }

    /// A continuous Real output, computed by the model (initial = calculated).
    pub const fn real_output(name: &'static str) -> Self {
        Self::base(name, VarType::Real, Causality::Output)
    }

    /// A discrete Boolean output, computed by the model (initial = calculated).
    pub const fn boolean_output(name: &'static str) -> Self {
        Self::base(name, VarType::Boolean, Causality::Output)
    }

    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }

    pub const fn depends_on(mut self, inputs: &'static [&'static str]) -> Self {
        self.depends_on = inputs;
        self
    }

    /// Declares what the variable's value at the end of Initialization Mode is computed
    /// from (see [`Variable::initial_depends_on`]); `&[]` says "from no known at all".
    pub const fn initial_depends_on(mut self, knowns: Knowns) -> Self {
        self.initial_depends_on = Some(knowns);
        self
    }

    /// The names of [`Variable::initial_depends_on`], joined; `None` if undeclared.
    pub fn initial_dependencies(&self) -> Option<impl Iterator<Item = &'static str>> {
        self.initial_depends_on
            .map(|groups| groups.iter().flat_map(|g| g.iter().copied()))
    }

    /// Makes a parameter tunable (settable between steps).
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
}

/// A log category declared in `LogCategories` and honoured by `fmi2SetDebugLogging`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
}

/// The model-level facts of `fmiModelDescription` and `CoSimulation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub copyright: &'static str,
    pub license: &'static str,
    pub generation_tool: &'static str,
    pub default_start_time: f64,
    pub default_stop_time: f64,
    pub default_tolerance: f64,
    pub default_step_size: f64,
    pub log_categories: &'static [LogCategory],
}

/// An FMU's whole interface: its model-level facts and its variable table.
#[derive(Clone, Copy, Debug)]
pub struct ModelDescription {
    pub info: &'static ModelInfo,
    pub variables: &'static [Variable],
}

impl ModelDescription {
    /// The variable of type `ty` with value reference `vr`, if declared.
    pub fn variable(&self, ty: VarType, vr: u32) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.ty == ty && v.vr == vr)
    }

    /// The variable named `name`, if declared.
    pub fn by_name(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// How many variables of type `ty` are declared (their value references are 0..n).
    pub fn count(&self, ty: VarType) -> usize {
        self.variables.iter().filter(|v| v.ty == ty).count()
    }
}

//! modelDescription.xml, built from the declaration.
//!
//! The declaration order is the ModelVariables order, so a variable's 1-based position in
//! the `variables` table is its ScalarVariable index in ModelStructure.
use crate::units::UNITS;
use crate::xml_schema as x;
use crate::{Causality, Initial, ModelDescription, Start, VarType, Variability, Variable};

impl ModelDescription {
    /// The complete, XSD-valid FMI 2.0 Co-Simulation modelDescription.xml.
    ///
    /// It is pure: an invalid declaration still yields XML (check it with
    /// [`ModelDescription::validate`] first; the describe CLI does).
    pub fn to_xml(&self) -> String {
        self.render(Some(&self.guid()))
    }

    /// The XML with or without the `guid` attribute; the GUID is the hash of the latter.
    pub(crate) fn render(&self, guid: Option<&str>) -> String {
        let document = self.document(guid);
        let emitter = xml::EmitterConfig::new()
            .perform_indent(true)
            .indent_string("  ");
        let mut out = serde_xml_rs::SerdeXml::new()
            .emitter(emitter)
            .to_string(&document)
            // The tree holds only strings, integers and booleans, and writes to memory: the
            // serializer has no way to fail on it.
            .expect("serializing the modelDescription tree cannot fail");
        out.push('\n');
        out
    }

    fn document<'a>(&'a self, guid: Option<&'a str>) -> x::FmiModelDescription<'a> {
        let info = self.info;
        x::FmiModelDescription {
            fmi_version: "2.0",
            model_name: info.model_name,
            guid,
            description: non_empty(info.description),
            author: non_empty(info.author),
            version: non_empty(info.version),
            copyright: non_empty(info.copyright),
            license: non_empty(info.license),
            generation_tool: non_empty(info.generation_tool),
            variable_naming_convention: "flat",
            number_of_event_indicators: 0,
            co_simulation: x::CoSimulation {
                model_identifier: info.model_identifier,
                needs_execution_tool: false,
                can_handle_variable_communication_step_size: true,
                can_interpolate_inputs: false,
                max_output_derivative_order: 0,
                can_run_asynchronuously: false,
                can_be_instantiated_only_once_per_process: false,
                can_not_use_memory_management_functions: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                provides_directional_derivative: false,
            },
            unit_definitions: self.unit_definitions(),
            log_categories: (!info.log_categories.is_empty()).then(|| x::LogCategories {
                categories: info
                    .log_categories
                    .iter()
                    .map(|c| x::Category {
                        name: c.name,
                        description: non_empty(c.description),
                    })
                    .collect(),
            }),
            default_experiment: x::DefaultExperiment {
                start_time: xs_double(info.default_start_time),
                stop_time: xs_double(info.default_stop_time),
                tolerance: xs_double(info.default_tolerance),
                step_size: xs_double(info.default_step_size),
            },
            model_variables: x::ModelVariables {
                variables: self.variables.iter().map(scalar_variable).collect(),
            },
            model_structure: self.model_structure(),
        }
    }

    /// The units the variables use, in the unit table's order (so the output does not
    /// depend on declaration order); a unit missing from the table is left out here and
    /// reported by `validate`.
    fn unit_definitions(&self) -> Option<x::UnitDefinitions> {
        let used = |name: &str| self.variables.iter().any(|v| v.unit == Some(name));
        let units: Vec<x::Unit> = UNITS
            .iter()
            .filter(|u| used(u.name))
            .map(|u| x::Unit {
                name: u.name,
                base_unit: x::BaseUnit {
                    kg: u.kg,
                    m: u.m,
                    s: u.s,
                    a: u.a,
                    k: u.k,
                    mol: u.mol,
                    cd: u.cd,
                    rad: u.rad,
                },
            })
            .collect();
        (!units.is_empty()).then_some(x::UnitDefinitions { units })
    }

    /// Outputs with their direct input dependencies, and the initial unknowns with the
    /// knowns they are computed from in Initialization Mode (inputs and exact parameters, as
    /// declared in `initial_depends_on`; left out where undeclared, which reads "depends on
    /// all knowns", the statement that is always true).
    fn model_structure(&self) -> x::ModelStructure {
        let outputs: Vec<x::Unknown> = self
            .indexed()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(index, v)| {
                let mut inputs: Vec<usize> = v
                    .depends_on
                    .iter()
                    .filter_map(|name| self.index_of(name))
                    .collect();
                inputs.sort_unstable();
                inputs.dedup();
                self.unknown(index, v.depends_on.iter().copied())
            })
            .collect();
        let initial_unknowns: Vec<x::Unknown> = self
            .indexed()
            .filter(|(_, v)| v.is_initial_unknown())
            .map(|(index, v)| match v.initial_dependencies() {
                Some(knowns) => self.unknown(index, knowns),
                None => x::Unknown {
                    index,
                    dependencies: None,
                    dependencies_kind: None,
                },
            })
            .collect();
        x::ModelStructure {
            outputs: (!outputs.is_empty()).then_some(x::UnknownList { unknowns: outputs }),
            initial_unknowns: (!initial_unknowns.is_empty()).then_some(x::UnknownList {
                unknowns: initial_unknowns,
            }),
        }
    }

    /// One `<Unknown>` depending on the variables `names`, by ascending index as the
    /// standard orders them; each enters "without a particular structure" (`dependent`).
    /// An empty list is written as such: "depends on none".
    fn unknown(&self, index: usize, names: impl Iterator<Item = &'static str>) -> x::Unknown {
        let mut knowns: Vec<usize> = names.filter_map(|name| self.index_of(name)).collect();
        knowns.sort_unstable();
        knowns.dedup();
        let join = |items: Vec<String>| items.join(" ");
        x::Unknown {
            index,
            dependencies_kind: (!knowns.is_empty())
                .then(|| join(knowns.iter().map(|_| "dependent".to_string()).collect())),
            dependencies: Some(join(knowns.iter().map(usize::to_string).collect())),
        }
    }

    /// Variables with their 1-based ScalarVariable index.
    fn indexed(&self) -> impl Iterator<Item = (usize, &'static Variable)> {
        self.variables.iter().enumerate().map(|(i, v)| (i + 1, v))
    }

    /// The 1-based ScalarVariable index of the variable named `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i + 1)
    }
}

fn non_empty(s: &str) -> Option<&str> {
    (!s.is_empty()).then_some(s)
}

fn scalar_variable(v: &'static Variable) -> x::ScalarVariable<'static> {
    let real = |s| match s {
        Start::Real(r) => Some(xs_double(r)),
        _ => None,
    };
    let type_element = match v.ty {
        VarType::Real => x::TypeElement::Real {
            unit: v.unit,
            min: v.min.map(xs_double),
            max: v.max.map(xs_double),
            start: real(v.start),
        },
        // `validate` guarantees integral bounds in range; `as` saturates otherwise.
        VarType::Integer => x::TypeElement::Integer {
            min: v.min.map(|m| m as i32),
            max: v.max.map(|m| m as i32),
            start: match v.start {
                Start::Integer(i) => Some(i),
                _ => None,
            },
        },
        VarType::Boolean => x::TypeElement::Boolean {
            start: match v.start {
                Start::Boolean(b) => Some(b),
                _ => None,
            },
        },
    };
    x::ScalarVariable {
        name: v.name,
        value_reference: v.vr,
        description: non_empty(v.description),
        causality: causality_name(v.causality),
        variability: variability_name(v.variability),
        initial: v.effective_initial().map(initial_name),
        type_element,
    }
}

pub(crate) fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub(crate) fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// An `xs:double` literal that parses back to exactly `x`. Rust's `Debug` for `f64` prints
/// the shortest digits that round-trip, switching to an exponent (`1e-6`, `1.5e300`) where
/// `Display` would write hundreds of zeros; both forms are XSD lexical doubles. The
/// non-finite spellings are XSD's, not Rust's (`validate` rejects them in declarations).
pub(crate) fn xs_double(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.to_string()
    } else {
        format!("{x:?}")
    }
}

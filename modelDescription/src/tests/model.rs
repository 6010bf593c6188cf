//! Test declarations. `TEST` covers every kind of variable the writer handles, with text
//! that needs escaping and numbers that need care; `MINIMAL` has no units, outputs or log
//! categories, to check that optional elements are left out rather than written empty.
use crate::{
    Causality, Initial, LogCategory, ModelDescription, ModelInfo, Start, Variability, Variable,
};

pub static INFO: ModelInfo = ModelInfo {
    model_name: "Test <Model> & \"Co\"",
    model_identifier: "TestModel",
    description: "A model to test 'escaping' <of> & \"text\"",
    author: "Tester",
    version: "1.2.3",
    copyright: "(c) nobody",
    license: "MIT OR Apache-2.0",
    generation_tool: "model_description tests",
    default_start_time: 0.0,
    default_stop_time: 10.0,
    default_tolerance: 1e-6,
    default_step_size: 1e-3,
    log_categories: &[
        LogCategory {
            name: "logEvents",
            description: "informative events",
        },
        LogCategory {
            name: "logStatusWarning",
            description: "warnings",
        },
    ],
};

pub static VARIABLES: [Variable; 16] = crate::numbered([
    Variable::real_parameter("mass", 1.5)
        .unit("kg")
        .min(0.0)
        .max(100.0)
        .describe("mass <m> & \"quoted\" 'single'"),
    Variable::real_parameter("tiny", 1e-6).unit("s"),
    Variable::real_parameter("huge", 1.5e300),
    Variable::integer_parameter("seed", 42).min(0.0).max(1000.0),
    Variable::boolean_parameter("enabled", true),
    Variable::real_input("force", 0.0).unit("N"),
    Variable::real_input("torque", 0.25)
        .unit("N.m")
        .min(-5.0)
        .max(5.0),
    Variable::real_output("position")
        .unit("m")
        .describe("depends on no input")
        .initial_depends_on(&[&["mass", "enabled"]]),
    // Groups are joined and listed by ascending index.
    Variable::real_output("accel")
        .unit("m/s2")
        .depends_on(&["torque", "force"])
        .initial_depends_on(&[&["torque", "force"], &["mass"]]),
    Variable::boolean_output("flag"),
    // A calculated parameter: an initial unknown although it is no output; computed from no
    // known at all.
    Variable {
        causality: Causality::CalculatedParameter,
        initial: Some(Initial::Calculated),
        start: Start::None,
        ..Variable::real_parameter("inertia", 0.0)
            .unit("kg.m2")
            .initial_depends_on(&[])
    },
    // An output fixed by its start value: not an initial unknown.
    Variable {
        initial: Some(Initial::Exact),
        start: Start::Real(2.0),
        ..Variable::real_output("offset").unit("m")
    },
    // An output whose start is a guess the FMU refines: an initial unknown.
    Variable {
        initial: Some(Initial::Approx),
        start: Start::Real(0.5),
        ..Variable::real_output("estimate").unit("rad")
    },
    // A local: in ModelVariables only.
    Variable {
        causality: Causality::Local,
        ..Variable::real_output("internal")
    },
    Variable::real_parameter("gain", 2.0).unit("1/s").tunable(),
    // A discrete Integer output with the standard's default initial (calculated).
    Variable {
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: None,
        start: Start::None,
        ..Variable::integer_parameter("count", 0)
    },
]);

pub static TEST: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

pub static MINIMAL_INFO: ModelInfo = ModelInfo {
    model_name: "Minimal",
    model_identifier: "Minimal",
    description: "",
    author: "",
    version: "",
    copyright: "",
    license: "",
    generation_tool: "",
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_tolerance: 1e-4,
    default_step_size: 0.01,
    log_categories: &[],
};

pub static MINIMAL_VARIABLES: [Variable; 1] = crate::numbered([Variable::real_parameter("k", 1.0)]);

pub static MINIMAL: ModelDescription = ModelDescription {
    info: &MINIMAL_INFO,
    variables: &MINIMAL_VARIABLES,
};

/// A copy of `TEST` with one variable changed, leaked so it is `'static` like a real table
/// (and has its own address, so the GUID cache sees a new description).
pub fn with_variable(index: usize, change: impl FnOnce(&mut Variable)) -> ModelDescription {
    let mut variables = VARIABLES.to_vec();
    change(&mut variables[index]);
    ModelDescription {
        info: &INFO,
        variables: Vec::leak(variables),
    }
}

/// A copy of `TEST` with the model-level facts changed.
pub fn with_info(change: impl FnOnce(&mut ModelInfo)) -> ModelDescription {
    let mut info = INFO;
    change(&mut info);
    ModelDescription {
        info: Box::leak(Box::new(info)),
        variables: &VARIABLES,
    }
}

/// A description of exactly these variables, with `TEST`'s model-level facts.
pub fn of_variables(variables: Vec<Variable>) -> ModelDescription {
    ModelDescription {
        info: &INFO,
        variables: Vec::leak(variables),
    }
}

//! A first-order lag `tau·dx/dt = k·u − x`, with one of each kind of variable the layer
//! handles, and magic inputs that make it panic or fail so the layer's handling of both can
//! be tested. Shared by fmi_export's tests and the thin crate `fmi_dummy_fmu_cdylib`.

use fmi_export::{FmuModel, LOG_CATEGORIES, Log, ModelError, Severity, Values};
use model_description::{
    Causality, Initial, ModelDescription, ModelInfo, Start, VarType, Variability, Variable,
};
use serde::{Deserialize, Serialize};

/// Value references (dense per type).
pub mod vr {
    pub const U: u32 = 0;
    pub const Y: u32 = 1;
    pub const K: u32 = 2;
    pub const TAU: u32 = 3;
    pub const Y_DIRECT: u32 = 4;
    pub const X0: u32 = 5;
    /// Integer parameter: 0 = exact discretization, 1 = explicit Euler.
    pub const MODE: u32 = 0;
    /// Integer output: steps taken.
    pub const STEPS: u32 = 1;
    /// Boolean tunable parameter: hold the state.
    pub const FROZEN: u32 = 0;
    /// Boolean output: |x| ≥ [`super::SATURATION`].
    pub const SATURATED: u32 = 1;
}

/// An input the model panics on (in `update_outputs` and `do_step`).
pub const PANIC_INPUT: f64 = 13.0;
/// An input `do_step` refuses with a `ModelError` whose text contains printf directives.
pub const REFUSED_INPUT: f64 = 42.0;
/// The model's error message for [`REFUSED_INPUT`].
pub const REFUSED_MESSAGE: &str = "u = 42 is refused: 100% %s %n %d";
/// `|y|` above this logs a warning.
pub const WARN_LEVEL: f64 = 50.0;
pub const SATURATION: f64 = 10.0;

static INFO: ModelInfo = ModelInfo {
    model_name: "FirstOrder",
    model_identifier: "fmi_dummy_fmu",
    description: "Test model: first-order lag",
    author: "AerialArm developers",
    version: "0.1.0",
    copyright: "",
    license: "MIT OR Apache-2.0",
    generation_tool: "fmi_export",
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_tolerance: 1e-6,
    default_step_size: 1e-2,
    log_categories: LOG_CATEGORIES,
};

static VARIABLES: [Variable; 10] = [
    Variable::real_input("u", vr::U, 0.0).min(-100.0).max(100.0),
    Variable::real_output("y", vr::Y),
    Variable::real_parameter("k", vr::K, 2.0).min(0.0),
    Variable::real_parameter("tau", vr::TAU, 0.5)
        .min(1e-3)
        .tunable(),
    Variable::real_output("y_direct", vr::Y_DIRECT).depends_on(&["u"]),
    Variable::real_parameter("x0", vr::X0, 0.0),
    Variable::integer_parameter("mode", vr::MODE, 0)
        .min(0.0)
        .max(1.0),
    Variable {
        name: "steps",
        vr: vr::STEPS,
        ty: VarType::Integer,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(Initial::Calculated),
        start: Start::None,
        unit: None,
        min: None,
        max: None,
        description: "Steps taken",
        depends_on: &[],
        // None taken yet.
        initial_depends_on: Some(&[]),
    },
    Variable::boolean_parameter("frozen", vr::FROZEN, false).tunable(),
    Variable::boolean_output("saturated", vr::SATURATED),
];

static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstOrder {
    x: f64,
    steps: i32,
}

fn real(v: &Values, vr: u32) -> f64 {
    v.reals[vr as usize]
}

impl FirstOrder {
    fn write_outputs(&self, v: &mut Values) {
        let direct = real(v, vr::K) * real(v, vr::U) + self.x;
        v.reals[vr::Y as usize] = self.x;
        v.reals[vr::Y_DIRECT as usize] = direct;
        v.integers[vr::STEPS as usize] = self.steps;
        v.booleans[vr::SATURATED as usize] = self.x.abs() >= SATURATION;
    }

    fn check_magic(v: &Values, method: &str) {
        let u = real(v, vr::U);
        if u == PANIC_INPUT {
            panic!("test model: magic input u = {u} in {method}");
        }
    }
}

impl FmuModel for FirstOrder {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        FirstOrder { x: 0.0, steps: 0 }
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.x = real(values, vr::X0);
        self.steps = 0;
        log.log(
            Severity::Event,
            &format!("initialized at t = {start_time} with x = {}", self.x),
        );
        self.write_outputs(values);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        Self::check_magic(values, "update_outputs");
        self.write_outputs(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        Self::check_magic(values, "do_step");
        let u = real(values, vr::U);
        if u == REFUSED_INPUT {
            return Err(ModelError::new(REFUSED_MESSAGE));
        }
        if !values.booleans[vr::FROZEN as usize] {
            let target = real(values, vr::K) * u;
            let tau = real(values, vr::TAU);
            self.x = match values.integers[vr::MODE as usize] {
                0 => target + (self.x - target) * (-h / tau).exp(),
                _ => self.x + h * (target - self.x) / tau,
            };
        }
        self.steps += 1;
        if self.x.abs() > WARN_LEVEL {
            log.log(
                Severity::Warning,
                &format!("|y| = {} exceeds {WARN_LEVEL}", self.x.abs()),
            );
        }
        self.write_outputs(values);
        Ok(())
    }
}

//! A first-order lag `tau·dx/dt = k·u − x`, with one of each kind of variable the layer
//! handles, and magic inputs that make it panic or fail so the layer's handling of both can
//! be tested. Shared by fmi_export's tests and the thin crate `fmi_dummy_fmu_cdylib`.

use fmi_export::{FmuModel, Log, ModelError, Severity, Values, project_info};
use model_description::{ModelDescription, ModelInfo};
use serde::{Deserialize, Serialize};

/// An input the model panics on (in `update_outputs` and `do_step`).
pub const PANIC_INPUT: f64 = 13.0;
/// An input `do_step` refuses with a `ModelError` whose text contains printf directives.
pub const REFUSED_INPUT: f64 = 42.0;
/// The model's error message for [`REFUSED_INPUT`].
pub const REFUSED_MESSAGE: &str = "u = 42 is refused: 100% %s %n %d";
/// `|y|` above this logs a warning.
pub const WARN_LEVEL: f64 = 50.0;
pub const SATURATION: f64 = 10.0;

/// The variables and their handles (`vr::U` is the Real input `u`; `vr::U.0` its value
/// reference, for calls through a host).
pub mod vr {
    use model_description::{Causality, Initial, Start, VarType, Variability, Variable};

    model_description::variables! {
        /// The table, in `ModelVariables` order.
        pub static VARIABLES;
        U: Real = Variable::real_input("u", 0.0).min(-100.0).max(100.0),
        Y: Real = Variable::real_output("y"),
        K: Real = Variable::real_parameter("k", 2.0).min(0.0),
        TAU: Real = Variable::real_parameter("tau", 0.5).min(1e-3).tunable(),
        Y_DIRECT: Real = Variable::real_output("y_direct").depends_on(&["u"]),
        X0: Real = Variable::real_parameter("x0", 0.0),
        /// 0 = exact discretization, 1 = explicit Euler.
        MODE: Integer = Variable::integer_parameter("mode", 0).min(0.0).max(1.0),
        /// Steps taken: the one discrete Integer output, which no constructor makes.
        STEPS: Integer = Variable {
            name: "steps",
            vr: 0,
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
        /// Tunable: hold the state.
        FROZEN: Boolean = Variable::boolean_parameter("frozen", false).tunable(),
        /// |x| ≥ [`super::SATURATION`].
        SATURATED: Boolean = Variable::boolean_output("saturated"),
    }
}

/// A test model's experiment is a second at 10 ms; its name differs from its identifier so
/// that tests tell the two apart.
static INFO: ModelInfo = ModelInfo {
    model_name: "FirstOrder",
    default_stop_time: 1.0,
    default_step_size: 1e-2,
    ..project_info(
        "fmi_dummy_fmu",
        "Test model: first-order lag",
        env!("CARGO_PKG_VERSION"),
    )
};

static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &vr::VARIABLES,
};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstOrder {
    x: f64,
    steps: i32,
}

impl FirstOrder {
    fn write_outputs(&self, v: &mut Values) {
        let direct = v[vr::K] * v[vr::U] + self.x;
        v[vr::Y] = self.x;
        v[vr::Y_DIRECT] = direct;
        v[vr::STEPS] = self.steps;
        v[vr::SATURATED] = self.x.abs() >= SATURATION;
    }

    fn check_magic(v: &Values, method: &str) {
        let u = v[vr::U];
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
        self.x = values[vr::X0];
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
        let u = values[vr::U];
        if u == REFUSED_INPUT {
            return Err(ModelError::new(REFUSED_MESSAGE));
        }
        if !values[vr::FROZEN] {
            let target = values[vr::K] * u;
            let tau = values[vr::TAU];
            self.x = match values[vr::MODE] {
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

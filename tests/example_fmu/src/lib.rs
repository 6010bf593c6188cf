//! Decay: `dx/dt = −k·x`, solved exactly over each step. The smallest FMU that has an input
//! (none is needed, so a tunable rate stands in), a parameter and an output, built by
//! following docs/adding-an-fmu.md.

use fmi_export::{FmuModel, Log, ModelError, Values, project_info};
use model_description::{ModelDescription, ModelInfo, Variable, variables};
use serde::{Deserialize, Serialize};

variables! {
    /// The table, in `ModelVariables` order; each name is the handle the model indexes with.
    pub static VARIABLES;
    X: Real = Variable::real_output("x").describe("The decaying quantity"),
    K: Real = Variable::real_parameter("k", 1.0)
        .min(0.0)
        .unit("1/s")
        .describe("Decay rate"),
    X0: Real = Variable::real_parameter("x0", 1.0).describe("Initial value of x"),
}

/// A decay is over in a second at the rates of interest, so the default experiment is short.
static INFO: ModelInfo = ModelInfo {
    default_stop_time: 1.0,
    default_step_size: 1e-2,
    ..project_info(
        "Decay",
        "Exponential decay dx/dt = -k x (the example of docs/adding-an-fmu.md)",
        env!("CARGO_PKG_VERSION"),
    )
};

pub static DESCRIPTION: ModelDescription = ModelDescription {
    info: &INFO,
    variables: &VARIABLES,
};

/// Everything that decides the future of a run (here, nothing beyond the values the layer
/// keeps), serialized as the FMU state.
#[derive(Serialize, Deserialize)]
pub struct Decay;

impl FmuModel for Decay {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        Decay
    }

    fn initialize(&mut self, v: &mut Values, _t0: f64, _: &mut dyn Log) -> Result<(), ModelError> {
        v[X] = v[X0];
        Ok(())
    }

    fn update_outputs(&mut self, _: &mut Values) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        h: f64,
        _: &mut dyn Log,
    ) -> Result<(), ModelError> {
        v[X] *= (-v[K] * h).exp();
        Ok(())
    }
}

//! Decay: `dx/dt = −k·x`, solved exactly over each step. The smallest FMU that has an input
//! (none is needed, so a tunable rate stands in), a parameter and an output, built by
//! following docs/adding-an-fmu.md.

use fmi_export::{FmuModel, LOG_CATEGORIES, Log, ModelError, Values};
use model_description::{ModelDescription, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// Value references, dense per type: the Reals in table order.
pub mod vr {
    pub const X: u32 = 0;
    pub const K: u32 = 1;
    pub const X0: u32 = 2;
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Decay",
    model_identifier: "Decay",
    description: "Exponential decay dx/dt = -k x (the example of docs/adding-an-fmu.md)",
    author: "AerialArm developers",
    version: env!("CARGO_PKG_VERSION"),
    copyright: "",
    license: "MIT OR Apache-2.0",
    generation_tool: "aerial_arm fmi_export",
    default_start_time: 0.0,
    default_stop_time: 1.0,
    default_tolerance: 1e-6,
    default_step_size: 1e-2,
    log_categories: LOG_CATEGORIES,
};

static VARIABLES: [Variable; 3] = [
    Variable::real_output("x", vr::X).describe("The decaying quantity"),
    Variable::real_parameter("k", vr::K, 1.0)
        .min(0.0)
        .unit("1/s")
        .describe("Decay rate"),
    Variable::real_parameter("x0", vr::X0, 1.0).describe("Initial value of x"),
];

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
        v.reals[vr::X as usize] = v.reals[vr::X0 as usize];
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
        v.reals[vr::X as usize] *= (-v.reals[vr::K as usize] * h).exp();
        Ok(())
    }
}

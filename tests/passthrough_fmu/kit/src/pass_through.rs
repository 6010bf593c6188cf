//! The host's floor: a model with a real FMU's variable declaration and no physics, exported
//! through the same FMI layer. A master loop driving it pays everything a real co-simulation
//! pays (the host's own work, the C calls, the layer's checks on the same numbers of values)
//! except the model's computation, so the ratio of a study's wall time to the same study
//! on pass-through FMUs is the cost the models add.
//!
//! Exported by the two pass-through cdylib crates (one per declaration, since a shared
//! library is one FMU).

use std::marker::PhantomData;

use fmi_export::{FmuModel, Log, ModelError, Values};
use model_description::{Causality, ModelDescription, VarType};
use serde::{Deserialize, Serialize};

/// Which declaration a pass-through FMU carries.
pub trait Declaration: Send + 'static {
    fn description() -> &'static ModelDescription;
}

/// Copies the Real inputs onto the Real outputs (output k gets input k mod n): each step
/// writes every output, like a real model does, from values the host just set, and does
/// nothing else.
#[derive(Serialize, Deserialize)]
#[serde(bound = "")]
pub struct PassThrough<D: Declaration> {
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    #[serde(skip)]
    declaration: PhantomData<D>,
}

/// The value references of `description`'s Real variables of `causality`, in table order.
pub fn real_vrs(description: &ModelDescription, causality: Causality) -> Vec<u32> {
    description
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == causality)
        .map(|v| v.vr)
        .collect()
}

impl<D: Declaration> PassThrough<D> {
    fn copy(&self, values: &mut Values) {
        if self.inputs.is_empty() {
            return;
        }
        for (k, &out) in self.outputs.iter().enumerate() {
            let from = self.inputs[k % self.inputs.len()];
            values.reals[out as usize] = values.reals[from as usize];
        }
    }
}

impl<D: Declaration> FmuModel for PassThrough<D> {
    fn description() -> &'static ModelDescription {
        D::description()
    }

    fn new() -> Self {
        let description = D::description();
        PassThrough {
            inputs: real_vrs(description, Causality::Input),
            outputs: real_vrs(description, Causality::Output),
            declaration: PhantomData,
        }
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        _start_time: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.copy(values);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        self.copy(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.copy(values);
        Ok(())
    }
}

//! The FMI adaptor: FMI variable values in, [`Plant`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::plant`; this file only maps between the variable table
//! of `variables.rs` and the plant's configuration, inputs and outputs.

use aerial_arm::plant::{Plant, PlantConfig};
use fmi_export::{FmuModel, Log, ModelError, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::planar::report;
use crate::variables::*;

/// The plant FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct PlantFmu {
    plant: Option<Plant>,
}

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> PlantConfig {
    PLANAR.config(values)
}

/// The inputs as the actuators deliver them: depends on the inputs only, so it is valid
/// before initialization too.
fn write_applied(values: &mut Values) {
    values[APPLIED] = PLANAR.limits(values).apply(values[INPUTS]);
}

fn write_outputs(plant: &Plant, values: &mut Values) {
    values[STATE] = plant.truth();
    values[MEASURED] = plant.measured();
    let (pe, ve) = (plant.end_effector(), plant.end_effector_velocity());
    values[END_EFFECTOR] = [pe[0], pe[1], ve[0], ve[1]];
    write_applied(values);
    values[GRASPED] = plant.grasped();
}

impl FmuModel for PlantFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        PlantFmu { plant: None }
    }

    fn check_restored(&self) -> Result<(), String> {
        self.plant.as_ref().map_or(Ok(()), Plant::check_restored)
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let config = config_from(values);
        let external = values[EXTERNAL_JOINT];
        let plant = if external {
            Plant::with_external_joint(config, start_time)
        } else {
            Plant::new(config, start_time)
        }
        .map_err(ModelError)?;
        let mode = if external {
            "external joint (torque from tau_joint)"
        } else {
            report::joint(&config)
        };
        report::started("AerialArmPlant", mode, start_time, &config, log);
        write_outputs(&plant, values);
        self.plant = Some(plant);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        write_applied(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| ModelError::new("do_step before initialization"))?;
        let was_grasped = plant.grasped();
        let result = if plant.external_joint() {
            let u = [values[U_T], values[U_R], values[TAU_JOINT]];
            plant.step_joint(t, h, u, values[JOINT_STIFFNESS])
        } else {
            plant.step(t, h, values[INPUTS])
        };
        // Even on failure the plant holds its last finite state: publish it.
        write_outputs(plant, values);
        result.map_err(ModelError)?;
        if plant.grasped() && !was_grasped {
            report::grasped(t, plant.params().m2, log);
        }
        Ok(())
    }
}

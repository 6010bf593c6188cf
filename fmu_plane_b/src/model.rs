//! The FMI adaptor: parameter values in, a [`PlaneBController`], torque commands out. The
//! law is static (no controller state), so the outputs are recomputed from the inputs
//! whenever they are read.

use aerial_arm::params::Params;
use aerial_arm::plane_b::{PlaneBConfig, PlaneBController, PlaneBMeasurement};
use aerial_arm::plant3d::OutOfPlane;
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;

/// The controller FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct PlaneBFmu {
    controller: Option<PlaneBController>,
}

pub fn config_from(values: &Values) -> PlaneBConfig {
    PlaneBConfig {
        // The law does not depend on the joint case (the joint is held in its model).
        model: Params::from_array(false, values[MODEL]),
        out_of_plane: OutOfPlane {
            j1x: values[J1X],
            j1z: values[J1Z],
            j2_axial: values[J2A],
        },
        pole_y: values[POLE_Y],
        pole_yaw: values[POLE_YAW],
        y_ref: values[Y1_REF],
        yaw_ref: values[YAW_REF],
    }
}

fn measurement(values: &Values) -> Result<PlaneBMeasurement, ModelError> {
    let x = values[MEASURED];
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        let name = MEASUREMENT_NAMES[i];
        return Err(ModelError(format!("input {name} = {} is not finite", x[i])));
    }
    let [y, y_dot, roll, yaw, roll_dot, yaw_dot, theta1, theta12, u_t] = x;
    Ok(PlaneBMeasurement {
        y,
        y_dot,
        roll,
        yaw,
        roll_dot,
        yaw_dot,
        theta1,
        theta12,
        u_t,
    })
}

fn publish(c: &PlaneBController, values: &mut Values) -> Result<(), ModelError> {
    let [u_roll, u_yaw] = c.outputs(&measurement(values)?);
    values[U_ROLL] = u_roll;
    values[U_YAW] = u_yaw;
    Ok(())
}

impl FmuModel for PlaneBFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        PlaneBFmu { controller: None }
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let config = config_from(values);
        let controller = PlaneBController::new(config).map_err(ModelError)?;
        log.log_fmt(
            Severity::Event,
            format_args!(
                "PlaneBHoverController from t = {start_time}: lateral poles {} (x4), yaw {} \
                 (x2) rad/s",
                config.pole_y, config.pole_yaw
            ),
        );
        publish(&controller, values)?;
        self.controller = Some(controller);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        match &self.controller {
            Some(c) => publish(c, values),
            None => Ok(()),
        }
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        _h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let c = self
            .controller
            .as_ref()
            .ok_or_else(|| ModelError::new("do_step before initialization"))?;
        publish(c, values)
    }
}

//! The FMI adaptor: parameter values in, a [`HoverController`], control outputs out.

use aerial_arm::control::{ControllerConfig, Trajectory};
use aerial_arm::params::Params;
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;
use aerial_arm::hover::controller::{HoverConfig, HoverController};
use aerial_arm::hover::lqr::{Weights, design};

/// The controller FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct HoverFmu {
    controller: Option<HoverController>,
    time: f64,
}

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> Result<HoverConfig, String> {
    let mut base = ControllerConfig::nominal(false);
    base.model = Params::from_array(values[ELASTIC_JOINT], values[MODEL]);
    base.trajectory = Trajectory::from_code(values[TRAJECTORY])?;
    base.desired_start = values[DESIRED_START];
    base.t_g = values[T_G];
    base.m_o = values[M_O];
    base.known_object_mass = values[KNOWN_OBJECT_MASS];
    base.grasp_shape.x_travel = values[GRASP_X_TRAVEL];
    base.grasp_shape.z_amplitude = values[GRASP_Z_AMPLITUDE];
    base.grasp_shape.z_after = values[GRASP_Z_AFTER];
    base.grasp_shape.theta12_amplitude = values[GRASP_THETA12_AMPLITUDE];
    base.oscillation.period = values[OSC_PERIOD];
    base.oscillation.amplitude = values[OSC_AMPLITUDE];
    base.oscillation.ramp = values[OSC_RAMP];
    base.oscillation.peak_time = values[OSC_PEAK_TIME];
    base.tg_poles = values[TG_POLES];
    Ok(HoverConfig {
        base,
        weights: Weights {
            state: values[LQR_STATE],
            input: values[LQR_INPUT],
        },
    })
}

fn write_outputs(c: &HoverController, t: f64, values: &mut Values) -> Result<(), ModelError> {
    let out = c.outputs(t, &values[MEASURED]).map_err(ModelError)?;
    values[COMMANDS] = out.u;
    values[DESIRED] = out.y_d;
    Ok(())
}

impl FmuModel for HoverFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        HoverFmu {
            controller: None,
            time: 0.0,
        }
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let config = config_from(values).map_err(ModelError)?;
        let controller =
            HoverController::new(config, start_time, &values[REFERENCES]).map_err(ModelError)?;
        let base = &config.base;
        if let Ok((_, eigen)) = design(&base.model, base.desired_start[2], &config.weights) {
            let slowest = eigen.iter().map(|e| e.0).fold(f64::NEG_INFINITY, f64::max);
            log.log_fmt(
                Severity::Event,
                format_args!(
                    "AerialArmHoverController: {}, LQR about hover at theta12 = {} rad, \
                     slowest closed-loop eigenvalue real part {slowest:.3} 1/s",
                    if base.model.elastic_joint {
                        "Case-E"
                    } else {
                        "Case-R"
                    },
                    base.desired_start[2]
                ),
            );
        }
        write_outputs(&controller, start_time, values)?;
        self.controller = Some(controller);
        self.time = start_time;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        match &self.controller {
            Some(c) => write_outputs(c, self.time, values),
            None => Ok(()),
        }
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let refs = values[REFERENCES];
        let c = self
            .controller
            .as_mut()
            .ok_or_else(|| ModelError::new("do_step before initialization"))?;
        c.step(t, h, &refs).map_err(ModelError)?;
        let base = c.config().base;
        if base.known_object_mass && t < base.t_g && t + h >= base.t_g - 1e-9 {
            log.log_fmt(
                Severity::Event,
                format_args!(
                    "t_g = {} s: switched to the gains for the model with the object",
                    base.t_g
                ),
            );
        }
        self.time = t + h;
        write_outputs(c, self.time, values)
    }
}

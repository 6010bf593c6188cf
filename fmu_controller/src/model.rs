//! The FMI adaptor: FMI variable values in, [`Controller`] calls, FMI variable values out.
//!
//! All control lives in `aerial_arm::control`; this file only maps between the variable
//! table of `variables.rs` and the controller's configuration, inputs and outputs. The
//! singularity warning is raised by the controller once per run and logged at the next call
//! that has a logger (`update_outputs` has none).

use aerial_arm::control::{
    ControlOutputs, Controller, ControllerConfig, GraspShape, Oscillation, Trajectory,
};
use aerial_arm::params::Params;
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;

/// The controller FMU. `controller` is `None` until `fmi2ExitInitializationMode`; `time` is
/// the current communication point, at which `update_outputs` evaluates the law.
#[derive(Serialize, Deserialize)]
pub struct ControllerFmu {
    controller: Option<Controller>,
    time: f64,
}

/// The run the parameters in `values` describe (validated by `Controller::new`).
pub fn config_from(values: &Values) -> Result<ControllerConfig, ModelError> {
    Ok(ControllerConfig {
        model: Params::from_array(values[ELASTIC_JOINT], values[MODEL]),
        trajectory: Trajectory::from_code(values[TRAJECTORY]).map_err(ModelError)?,
        desired_start: values[DESIRED_START],
        t_g: values[T_G],
        m_o: values[M_O],
        known_object_mass: values[KNOWN_OBJECT_MASS],
        grasp_shape: GraspShape {
            x_travel: values[GRASP_X_TRAVEL],
            z_amplitude: values[GRASP_Z_AMPLITUDE],
            z_after: values[GRASP_Z_AFTER],
            theta12_amplitude: values[GRASP_THETA12_AMPLITUDE],
        },
        oscillation: Oscillation {
            period: values[OSC_PERIOD],
            amplitude: values[OSC_AMPLITUDE],
            ramp: values[OSC_RAMP],
            peak_time: values[OSC_PEAK_TIME],
        },
        lc_poles: values[LC_POLES],
        tg_poles: values[TG_POLES],
        u_t_floor: values[U_T_FLOOR],
    })
}

fn write_outputs(out: &ControlOutputs, values: &mut Values) {
    values[COMMANDS] = out.u;
    values[DESIRED] = out.y_d;
    values[THRUST_FLOOR_ACTIVE] = out.regularized;
}

/// Evaluate the law at `t` on the current inputs and publish it.
fn publish(controller: &mut Controller, t: f64, values: &mut Values) -> Result<(), ModelError> {
    let out = controller
        .outputs(t, &values[MEASURED], &values[REFERENCES])
        .map_err(ModelError)?;
    write_outputs(&out, values);
    Ok(())
}

fn log_pending(controller: &mut Controller, log: &mut dyn Log) {
    if let Some(warning) = controller.take_warning() {
        log.log(Severity::Warning, &warning);
    }
}

impl ControllerFmu {
    fn controller(&mut self) -> Result<&mut Controller, ModelError> {
        self.controller
            .as_mut()
            .ok_or_else(|| ModelError::new("the controller is not initialized"))
    }
}

impl FmuModel for ControllerFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        ControllerFmu {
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
        let config = config_from(values)?;
        let mut controller = Controller::new(config)
            .map_err(ModelError)?
            .with_zoh_compensation(values[ZOH_COMPENSATION]);
        controller
            .initialize(start_time, &values[MEASURED], &values[REFERENCES])
            .map_err(ModelError)?;
        if config.model.elastic_joint
            && config.trajectory == Trajectory::Grasp
            && !config.known_object_mass
        {
            log.log(
                Severity::Warning,
                "Case-E aerial grasp with known_object_mass = false: if the plant grasps an \
                 object of a few tenths of a kg the link inertia grows several-fold, beyond \
                 what the elastic-joint linearization tolerates, and the loop is expected to \
                 diverge after t_g (see the documentation); set known_object_mass = true",
            );
        }
        log.log_fmt(
            Severity::Event,
            format_args!(
                "AerialArmController: {} model, trajectory {:?}, from t = {start_time}",
                if config.model.elastic_joint {
                    "Case-E (elastic joint)"
                } else {
                    "Case-R (rigid joint)"
                },
                config.trajectory,
            ),
        );
        self.time = start_time;
        publish(&mut controller, start_time, values)?;
        log_pending(&mut controller, log);
        self.controller = Some(controller);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        let t = self.time;
        publish(self.controller()?, t, values)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let controller = self.controller()?;
        controller
            .step(t, h, &values[MEASURED], &values[REFERENCES])
            .map_err(ModelError)?;
        let t_end = t + h;
        let crossed_grasp = controller.model_at(t) != controller.model_at(t_end);
        // The outputs at t + h with the inputs still held; the host's new inputs refresh
        // them through `update_outputs`.
        publish(controller, t_end, values)?;
        log_pending(controller, log);
        if crossed_grasp {
            log.log_fmt(
                Severity::Event,
                format_args!("t = {t_end}: the controller now uses the post-grasp model"),
            );
        }
        self.time = t_end;
        Ok(())
    }
}

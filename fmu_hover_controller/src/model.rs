//! The FMI adaptor: parameter values in, a [`HoverController`], control outputs out.

use aerial_arm::control::{ControllerConfig, Trajectory};
use aerial_arm::params::Params;
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::{DESCRIPTION, vr};
use aerial_arm::hover::controller::{HoverConfig, HoverController};
use aerial_arm::hover::lqr::{Weights, design};

/// The controller FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct HoverFmu {
    controller: Option<HoverController>,
    time: f64,
}

fn real(values: &Values, vr: u32) -> f64 {
    values.reals[vr as usize]
}

fn block<const N: usize>(values: &Values, first: u32) -> [f64; N] {
    std::array::from_fn(|i| values.reals[first as usize + i])
}

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> Result<HoverConfig, String> {
    let mut base = ControllerConfig::nominal(false);
    base.model = Params::from_named(values.booleans[vr::ELASTIC_JOINT as usize], |name| {
        values.real_named(&DESCRIPTION, name)
    });
    base.trajectory = Trajectory::from_code(values.integers[vr::TRAJECTORY as usize])?;
    base.desired_start = block(values, vr::X1_D0);
    base.t_g = real(values, vr::T_G);
    base.m_o = real(values, vr::M_O);
    base.known_object_mass = values.booleans[vr::KNOWN_OBJECT_MASS as usize];
    base.grasp_shape.x_travel = real(values, vr::GRASP_X_TRAVEL);
    base.grasp_shape.z_amplitude = real(values, vr::GRASP_Z_AMPLITUDE);
    base.grasp_shape.z_after = real(values, vr::GRASP_Z_AFTER);
    base.grasp_shape.theta12_amplitude = real(values, vr::GRASP_THETA12_AMPLITUDE);
    base.oscillation.period = real(values, vr::OSC_PERIOD);
    base.oscillation.amplitude = real(values, vr::OSC_AMPLITUDE);
    base.oscillation.ramp = real(values, vr::OSC_RAMP);
    base.oscillation.peak_time = real(values, vr::OSC_PEAK_TIME);
    base.tg_poles = block(values, vr::TG_POLE_X1);
    Ok(HoverConfig {
        base,
        weights: Weights {
            state: block(values, vr::LQR_MAX_STATE),
            input: block(values, vr::LQR_MAX_INPUT),
        },
    })
}

fn refs(values: &Values) -> [f64; 3] {
    block(values, vr::X1_REF)
}

fn write_outputs(c: &HoverController, t: f64, values: &mut Values) -> Result<(), ModelError> {
    let meas: [f64; 10] = block(values, vr::X1);
    let out = c.outputs(t, &meas).map_err(ModelError)?;
    let at = |values: &mut Values, first: u32, data: [f64; 3]| {
        values.reals[first as usize..first as usize + 3].copy_from_slice(&data);
    };
    at(values, vr::U_T, out.u);
    at(values, vr::X1_D, out.y_d);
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
            HoverController::new(config, start_time, &refs(values)).map_err(ModelError)?;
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
        let refs = refs(values);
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

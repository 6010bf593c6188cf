//! The FMI adaptor: FMI variable values in, [`Qbmove`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::qbmove`; this file maps the variable table of
//! `variables.rs` to the device's parameters, command and shaft, and back.

use aerial_arm::qbmove::{Command, EncoderNoise, Qbmove, QbmoveParams, Springs};
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;

/// The device FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct QbmoveFmu {
    device: Option<Qbmove>,
}

/// The device's parameters in `values`.
pub fn params_from(values: &Values) -> QbmoveParams {
    QbmoveParams {
        springs: Springs {
            k: values[SPRING_K],
            a: values[SPRING_A],
            max_def: values[MAX_DEF],
        },
        jm: values[MOTOR_J],
        bm: values[MOTOR_D],
        kp: values[KP_MOTOR],
        kd: values[KD_MOTOR],
        tau_max: values[TAU_MAX_MOTOR],
        preset_max: values[PRESET_MAX],
        rate_meas: values[RATE_MEAS],
        max_step: values[INTEGRATION_STEP],
    }
}

/// The encoders' noise in `values`: Table II's levels, switched and seeded as the plant's
/// (the seed's 32 bits, as the plant reads its `noise_seed`).
pub fn noise_from(values: &Values) -> EncoderNoise {
    EncoderNoise::table_two(values[NOISE_ENABLED], u64::from(values[NOISE_SEED] as u32))
}

/// The command on the inputs, by `command_mode`; an unknown mode is an error naming it.
pub fn command_from(values: &Values) -> Result<Command, String> {
    let eq = values[THETA_EQ];
    match values[COMMAND_MODE] {
        0 => Ok(Command::Motors(values[MOTOR_REFS])),
        1 => Ok(Command::EqPreset {
            eq,
            preset: values[PRESET],
        }),
        2 => Ok(Command::EqStiffness {
            eq,
            stiffness: values[STIFFNESS_REF],
        }),
        other => Err(format!(
            "command_mode = {other} must be 0 (motor references), 1 (equilibrium + preset) or \
             2 (equilibrium + stiffness)"
        )),
    }
}

/// The shaft angle θ12 − θ1 and its rate.
fn shaft(values: &Values) -> (f64, f64) {
    let [theta12, theta1, theta12_dot, theta1_dot] = values[PLANT_ANGLES];
    (theta12 - theta1, theta12_dot - theta1_dot)
}

/// The outputs that depend on the shaft's angle (an input): torque, stiffness, deflection.
fn write_shaft_outputs(device: &Qbmove, values: &mut Values) {
    let (q, _) = shaft(values);
    let (theta, _) = device.motors();
    values[TAU_JOINT] = device.torque(q);
    values[JOINT_STIFFNESS] = device.stiffness(q);
    values[DEFLECTION] = q - 0.5 * (theta[0] + theta[1]);
}

fn write_outputs(device: &Qbmove, values: &mut Values) {
    let (theta, omega) = device.motors();
    let [m1, m2, q, m1_dot, m2_dot, q_dot] = device.measured();
    values[ANGLE_ENCODERS] = [m1, m2, q];
    values[RATE_ENCODERS] = [m1_dot, m2_dot, q_dot];
    values[MOTOR_ANGLES] = theta;
    values[MOTOR_RATES] = omega;
    values[MOTOR_TORQUES] = device.motor_torques();
    write_shaft_outputs(device, values);
}

impl FmuModel for QbmoveFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        QbmoveFmu { device: None }
    }

    fn check_restored(&self) -> Result<(), String> {
        self.device.as_ref().map_or(Ok(()), crate::restored::check)
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let params = params_from(values);
        let command = command_from(values).map_err(ModelError)?;
        let device = Qbmove::with_encoders(
            params,
            noise_from(values),
            command,
            shaft(values),
            start_time,
        )
        .map_err(ModelError)?;
        let (lo, hi) = params.stiffness_range();
        log.log_fmt(
            Severity::Event,
            format_args!(
                "QbmoveVSA: from t = {start_time}, stiffness range [{lo:.4}, {hi:.4}] N.m/rad, \
                 motors at {:?} rad",
                device.refs()
            ),
        );
        write_outputs(&device, values);
        self.device = Some(device);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        if let Some(device) = &self.device {
            write_shaft_outputs(device, values);
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let device = self
            .device
            .as_mut()
            .ok_or_else(|| ModelError::new("do_step before initialization"))?;
        let command = command_from(values).map_err(ModelError)?;
        let (q, q_dot) = shaft(values);
        let result = device.step(t, h, command, q, q_dot);
        // The shaft's angle at t + h is the plant's to publish: until the host sets it, the
        // torque is evaluated at the last one it gave (update_outputs refreshes it on set).
        write_outputs(device, values);
        result.map_err(ModelError)
    }
}

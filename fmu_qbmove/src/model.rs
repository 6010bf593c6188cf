//! The FMI adaptor: FMI variable values in, [`Qbmove`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::qbmove`; this file maps the variable table of
//! `variables.rs` to the device's parameters, command and shaft, and back.

use aerial_arm::qbmove::{Command, EncoderNoise, Qbmove, QbmoveParams, Springs};
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::{DESCRIPTION, vr};

/// The device FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct QbmoveFmu {
    device: Option<Qbmove>,
}

fn real(values: &Values, vr: u32) -> f64 {
    values.reals[vr as usize]
}

/// The device's parameters in `values`.
pub fn params_from(values: &Values) -> QbmoveParams {
    QbmoveParams {
        springs: Springs {
            k: [real(values, vr::SPRING_K1), real(values, vr::SPRING_K2)],
            a: [real(values, vr::SPRING_A1), real(values, vr::SPRING_A2)],
            max_def: real(values, vr::MAX_DEF),
        },
        jm: real(values, vr::MOTOR_J),
        bm: real(values, vr::MOTOR_D),
        kp: real(values, vr::KP_MOTOR),
        kd: real(values, vr::KD_MOTOR),
        tau_max: real(values, vr::TAU_MAX_MOTOR),
        preset_max: real(values, vr::PRESET_MAX),
        rate_meas: real(values, vr::RATE_MEAS),
        max_step: real(values, vr::INTEGRATION_STEP),
    }
}

/// The encoders' noise in `values`: Table II's levels, switched and seeded as the plant's
/// (the seed's 32 bits, as the plant reads its `noise_seed`).
pub fn noise_from(values: &Values) -> EncoderNoise {
    EncoderNoise::table_two(
        values.booleans[vr::NOISE_ENABLED as usize],
        u64::from(values.integers[vr::NOISE_SEED as usize] as u32),
    )
}

/// The command on the inputs, by `command_mode`; an unknown mode is an error naming it.
pub fn command_from(values: &Values) -> Result<Command, String> {
    let eq = real(values, vr::THETA_EQ);
    match values.integers[vr::COMMAND_MODE as usize] {
        0 => Ok(Command::Motors([
            real(values, vr::MOTOR_REF_1),
            real(values, vr::MOTOR_REF_2),
        ])),
        1 => Ok(Command::EqPreset {
            eq,
            preset: real(values, vr::PRESET),
        }),
        2 => Ok(Command::EqStiffness {
            eq,
            stiffness: real(values, vr::STIFFNESS_REF),
        }),
        other => Err(format!(
            "command_mode = {other} must be 0 (motor references), 1 (equilibrium + preset) or \
             2 (equilibrium + stiffness)"
        )),
    }
}

/// The shaft angle θ12 − θ1 and its rate.
fn shaft(values: &Values) -> (f64, f64) {
    (
        real(values, vr::THETA12) - real(values, vr::THETA1),
        real(values, vr::THETA12_DOT) - real(values, vr::THETA1_DOT),
    )
}

/// The outputs that depend on the shaft's angle (an input): torque, stiffness, deflection.
fn write_shaft_outputs(device: &Qbmove, values: &mut Values) {
    let (q, _) = shaft(values);
    let (theta, _) = device.motors();
    for (vr, v) in [
        (vr::TAU_JOINT, device.torque(q)),
        (vr::JOINT_STIFFNESS, device.stiffness(q)),
        (vr::DEFLECTION, q - 0.5 * (theta[0] + theta[1])),
    ] {
        values.reals[vr as usize] = v;
    }
}

fn write_outputs(device: &Qbmove, values: &mut Values) {
    let (theta, omega) = device.motors();
    let meas = device.measured();
    let torques = device.motor_torques();
    for (vr, v) in [
        (vr::MOTOR_1_MEAS, meas[0]),
        (vr::MOTOR_2_MEAS, meas[1]),
        (vr::SHAFT_MEAS, meas[2]),
        (vr::MOTOR_1_DOT_MEAS, meas[3]),
        (vr::MOTOR_2_DOT_MEAS, meas[4]),
        (vr::SHAFT_DOT_MEAS, meas[5]),
        (vr::MOTOR_1, theta[0]),
        (vr::MOTOR_2, theta[1]),
        (vr::MOTOR_1_DOT, omega[0]),
        (vr::MOTOR_2_DOT, omega[1]),
        (vr::MOTOR_TORQUE_1, torques[0]),
        (vr::MOTOR_TORQUE_2, torques[1]),
    ] {
        values.reals[vr as usize] = v;
    }
    write_shaft_outputs(device, values);
}

impl FmuModel for QbmoveFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        QbmoveFmu { device: None }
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

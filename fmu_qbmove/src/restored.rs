//! What a device restored from bytes must satisfy: the device's own check (valid
//! parameters, finite state, an encoder clock that belongs to its time) and, beyond it, each
//! parameter within its variable's declared range (the FMI layer refuses a value outside it
//! when the host sets it, but not inside a state). A rate or an integration step past its
//! bound would make the next step run for hours.

use aerial_arm::qbmove::Qbmove;
use model_description::{Real, VarType};

use crate::variables::*;

/// Refuses a restored `device` that initialization could never have produced.
pub fn check(device: &Qbmove) -> Result<(), String> {
    device.check_restored()?;
    let p = device.params();
    for (handle, v) in [
        (SPRING_K1, p.springs.k[0]),
        (SPRING_K2, p.springs.k[1]),
        (SPRING_A1, p.springs.a[0]),
        (SPRING_A2, p.springs.a[1]),
        (MAX_DEF, p.springs.max_def),
        (MOTOR_J, p.jm),
        (MOTOR_D, p.bm),
        (KP_MOTOR, p.kp),
        (KD_MOTOR, p.kd),
        (TAU_MAX_MOTOR, p.tau_max),
        (PRESET_MAX, p.preset_max),
        (RATE_MEAS, p.rate_meas),
        (INTEGRATION_STEP, p.max_step),
    ] {
        in_declared_range(handle, v)?;
    }
    Ok(())
}

fn in_declared_range(handle: Real, v: f64) -> Result<(), String> {
    let var = DESCRIPTION
        .variable(VarType::Real, handle.0)
        .expect("a handle names a declared Real");
    let (lo, hi) = (
        var.min.unwrap_or(f64::NEG_INFINITY),
        var.max.unwrap_or(f64::INFINITY),
    );
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(format!(
            "restored {} = {v} is outside its declared range [{lo}, {hi}]",
            var.name
        ))
    }
}

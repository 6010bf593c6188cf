//! The FMI adaptor: FMI variable values in, [`Bridge`] calls, FMI variable values out.

use aerial_arm::qbmove::{Bridge, BridgeParams, Shaft};
use fmi_export::{FmuModel, Log, ModelError, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::{DESCRIPTION, vr};

/// The bridge FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct BridgeFmu {
    bridge: Option<Bridge>,
}

fn real(values: &Values, vr: u32) -> f64 {
    values.reals[vr as usize]
}

pub fn params_from(values: &Values) -> BridgeParams {
    BridgeParams {
        ke: real(values, vr::KE),
        c: real(values, vr::C),
        jm: real(values, vr::JM),
        stiffness_ref: real(values, vr::STIFFNESS_SETTING),
        omega: real(values, vr::OMEGA_SERVO),
        zeta: real(values, vr::ZETA_SERVO),
        max_step: real(values, vr::INTEGRATION_STEP),
    }
}

fn shaft(values: &Values) -> Shaft {
    Shaft {
        theta12: real(values, vr::THETA12),
        theta1: real(values, vr::THETA1),
        theta12_dot: real(values, vr::THETA12_DOT),
        theta1_dot: real(values, vr::THETA1_DOT),
    }
}

/// The outputs that depend on the inputs directly.
fn write_commands(bridge: &Bridge, values: &mut Values) {
    let s = shaft(values);
    let (e, r) = bridge.commands(real(values, vr::TAU), &s);
    for (vr, v) in [
        (vr::THETA_EQ, r),
        (vr::EQUILIBRIUM, e),
        (vr::TAU_MODEL, bridge.link_torque(s.theta12)),
        (
            vr::U_R_PLANT,
            Bridge::pvtol_torque(
                real(values, vr::U_R),
                real(values, vr::TAU),
                real(values, vr::TAU_JOINT),
            ),
        ),
    ] {
        values.reals[vr as usize] = v;
    }
}

fn write_outputs(bridge: &Bridge, values: &mut Values) {
    let (theta_m, omega_m) = bridge.rotor();
    values.reals[vr::THETA1M_MEAS as usize] = theta_m;
    values.reals[vr::THETA1M_DOT_MEAS as usize] = omega_m;
    values.reals[vr::STIFFNESS_REF as usize] = bridge.params().stiffness_ref;
    write_commands(bridge, values);
}

impl FmuModel for BridgeFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        BridgeFmu { bridge: None }
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        _start_time: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let bridge = Bridge::new(
            params_from(values),
            real(values, vr::THETA1M_0),
            real(values, vr::THETA1M_DOT_0),
        )
        .map_err(ModelError)?;
        write_outputs(&bridge, values);
        self.bridge = Some(bridge);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError> {
        if let Some(bridge) = &self.bridge {
            write_commands(bridge, values);
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let bridge = self
            .bridge
            .as_mut()
            .ok_or_else(|| ModelError::new("do_step before initialization"))?;
        let s = shaft(values);
        let result = bridge.step(h, real(values, vr::TAU), s.theta12, s.theta12_dot);
        write_outputs(bridge, values);
        result.map_err(ModelError)
    }
}

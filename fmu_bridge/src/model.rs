//! The FMI adaptor: FMI variable values in, [`Bridge`] calls, FMI variable values out.

use aerial_arm::qbmove::{Bridge, BridgeParams, Shaft};
use fmi_export::{FmuModel, Log, ModelError, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;

/// The bridge FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct BridgeFmu {
    bridge: Option<Bridge>,
}

pub fn params_from(values: &Values) -> BridgeParams {
    BridgeParams {
        ke: values[KE],
        c: values[C],
        jm: values[JM],
        stiffness_ref: values[STIFFNESS_SETTING],
        omega: values[OMEGA_SERVO],
        zeta: values[ZETA_SERVO],
        max_step: values[INTEGRATION_STEP],
    }
}

fn shaft(values: &Values) -> Shaft {
    let [theta12, theta1, theta12_dot, theta1_dot] = values[SHAFT];
    Shaft {
        theta12,
        theta1,
        theta12_dot,
        theta1_dot,
    }
}

/// The outputs that depend on the inputs directly.
fn write_commands(bridge: &Bridge, values: &mut Values) {
    let s = shaft(values);
    let (e, r) = bridge.commands(values[TAU], &s);
    values[THETA_EQ] = r;
    values[EQUILIBRIUM] = e;
    values[TAU_MODEL] = bridge.link_torque(s.theta12);
    values[U_R_PLANT] = Bridge::pvtol_torque(values[U_R], values[TAU], values[TAU_JOINT]);
}

fn write_outputs(bridge: &Bridge, values: &mut Values) {
    let (theta_m, omega_m) = bridge.rotor();
    values[THETA1M_MEAS] = theta_m;
    values[THETA1M_DOT_MEAS] = omega_m;
    values[STIFFNESS_REF] = bridge.params().stiffness_ref;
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
            values[THETA1M_0],
            values[THETA1M_DOT_0],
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
        let result = bridge.step(h, values[TAU], s.theta12, s.theta12_dot);
        write_outputs(bridge, values);
        result.map_err(ModelError)
    }
}

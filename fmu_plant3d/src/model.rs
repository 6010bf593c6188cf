//! The FMI adaptor: FMI variable values in, [`Plant3`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::plant3d`; the planar part of the configuration is read
//! exactly as AerialArmPlant reads it (`fmu_plant::planar`: same names, same meaning), the
//! rest from this FMU's own variables.

use aerial_arm::plant3d::{
    OutOfPlane, OutOfPlaneInitial, OutOfPlaneLimits, Plant3, Plant3Config, apply_limits,
};
use fmi_export::{FmuModel, Log, ModelError, Values};
use fmu_plant::planar::report;
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::*;

/// The 3D plant FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct Plant3Fmu {
    plant: Option<Plant3>,
}

fn out_of_plane_limits(values: &Values) -> OutOfPlaneLimits {
    OutOfPlaneLimits {
        u_roll_max: values[U_ROLL_MAX],
        u_yaw_max: values[U_YAW_MAX],
    }
}

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> Plant3Config {
    let [y, roll, yaw, y_dot, roll_dot, yaw_dot] = values[INITIAL_B];
    Plant3Config {
        planar: PLANAR.config(values),
        out_of_plane: OutOfPlane {
            j1x: values[J1X],
            j1z: values[J1Z],
            j2_axial: values[J2A],
        },
        limits: out_of_plane_limits(values),
        initial: OutOfPlaneInitial {
            y,
            roll,
            yaw,
            y_dot,
            roll_dot,
            yaw_dot,
        },
    }
}

/// The inputs as the actuators deliver them: depends on the inputs and limits only, so it
/// is valid before initialization too.
fn write_applied(values: &mut Values) {
    let limits = PLANAR.limits(values);
    values[APPLIED] = apply_limits(&limits, &out_of_plane_limits(values), values[INPUTS]);
}

fn write_outputs(plant: &Plant3, values: &mut Values) {
    let (a_meas, b_meas) = plant.measured();
    values[PLANE_A] = plant.plane_a();
    values[PLANE_A_MEASURED] = a_meas;
    values[PLANE_B] = plant.plane_b();
    values[PLANE_B_MEASURED] = b_meas;
    let s = plant.state();
    values[ATTITUDE] = s.att.0;
    values[BODY_RATES] = s.omega;
    values[JOINT] = [s.joint[0], s.joint_rate[0], s.joint[1], s.joint_rate[1]];
    let (pe, ve) = (plant.end_effector(), plant.end_effector_velocity());
    values[END_EFFECTOR] = [pe[0], pe[1], pe[2], ve[0], ve[1], ve[2]];
    write_applied(values);
    values[GRASPED] = plant.grasped();
}

impl FmuModel for Plant3Fmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        Plant3Fmu { plant: None }
    }

    fn check_restored(&self) -> Result<(), String> {
        self.plant.as_ref().map_or(Ok(()), Plant3::check_restored)
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let config = config_from(values);
        let plant = if values[EXTERNAL_JOINT] {
            Plant3::with_external_joint(config, start_time)
        } else {
            Plant3::new(config, start_time)
        }
        .map_err(ModelError)?;
        let planar = &config.planar;
        report::started(
            "AerialArm3DPlant",
            report::joint(planar),
            start_time,
            planar,
            log,
        );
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
            let mut u = values[INPUTS];
            u[2] = values[TAU_JOINT];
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

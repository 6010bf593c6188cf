//! The FMI adaptor: FMI variable values in, [`Plant3`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::plant3d`; the planar part of the configuration is read
//! exactly as AerialArmPlant reads it (same names, same meaning), the rest from this FMU's
//! own variables.

use aerial_arm::params::Params;
use aerial_arm::plant::{Grasp, Limits, NoiseLevels, PlantConfig, SensorConfig};
use aerial_arm::plant3d::{
    OutOfPlane, OutOfPlaneInitial, OutOfPlaneLimits, Plant3, Plant3Config, apply_limits,
};
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::{DESCRIPTION, vr};

/// The 3D plant FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct Plant3Fmu {
    plant: Option<Plant3>,
}

fn real(values: &Values, vr: u32) -> f64 {
    values.reals[vr as usize]
}

fn boolean(values: &Values, vr: u32) -> bool {
    values.booleans[vr as usize]
}

fn block<const N: usize>(values: &Values, first: u32) -> [f64; N] {
    std::array::from_fn(|i| values.reals[first as usize + i])
}

fn write<const N: usize>(values: &mut Values, first: u32, data: &[f64; N]) {
    values.reals[first as usize..first as usize + N].copy_from_slice(data);
}

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> Plant3Config {
    let params = Params::from_named(boolean(values, vr::ELASTIC_JOINT), |name| {
        values.real_named(&DESCRIPTION, name)
    });
    let grasp = boolean(values, vr::GRASP_ENABLED).then(|| Grasp {
        t_g: real(values, vr::T_G),
        m_o: real(values, vr::M_O),
        t_i: real(values, vr::T_I),
    });
    let [pos, vel, theta1, theta1_dot, joint, joint_dot] = block(values, vr::NOISE_POS);
    let levels = NoiseLevels {
        pos,
        vel,
        theta1,
        theta1_dot,
        joint,
        joint_dot,
    };
    let sensors = SensorConfig {
        noise_enabled: boolean(values, vr::NOISE_ENABLED),
        // As AerialArmPlant: the Integer's two's-complement bits.
        seed: u64::from(values.integers[vr::NOISE_SEED as usize] as u32),
        sampling_enabled: boolean(values, vr::SAMPLING_ENABLED),
        rate_pos: real(values, vr::RATE_POS),
        rate_att: real(values, vr::RATE_ATT),
        sigma: levels.sigma(),
    };
    let initial: [f64; 10] = block(values, vr::X1_0);
    let planar = PlantConfig {
        params,
        limits: limits(values),
        grasp,
        sensors,
        initial: (
            std::array::from_fn(|i| initial[i]),
            std::array::from_fn(|i| initial[5 + i]),
        ),
        max_step: real(values, vr::INTEGRATION_STEP),
    };
    let [y, roll, yaw, y_dot, roll_dot, yaw_dot] = block(values, vr::Y1_0);
    Plant3Config {
        planar,
        out_of_plane: OutOfPlane {
            j1x: real(values, vr::J1X),
            j1z: real(values, vr::J1Z),
            j2_axial: real(values, vr::J2A),
        },
        limits: OutOfPlaneLimits {
            u_roll_max: real(values, vr::U_ROLL_MAX),
            u_yaw_max: real(values, vr::U_YAW_MAX),
        },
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

fn limits(values: &Values) -> Limits {
    Limits {
        enabled: boolean(values, vr::LIMITS_ENABLED),
        u_t_min: real(values, vr::U_T_MIN),
        u_t_max: real(values, vr::U_T_MAX),
        u_r_max: real(values, vr::U_R_MAX),
        tau_max: real(values, vr::TAU_MAX),
    }
}

fn inputs(values: &Values) -> [f64; 5] {
    block(values, vr::U_T)
}

/// The inputs as the actuators deliver them: depends on the inputs and limits only, so it
/// is valid before initialization too.
fn write_applied(values: &mut Values) {
    let out = OutOfPlaneLimits {
        u_roll_max: real(values, vr::U_ROLL_MAX),
        u_yaw_max: real(values, vr::U_YAW_MAX),
    };
    let applied = apply_limits(&limits(values), &out, inputs(values));
    write(values, vr::U_T_APPLIED, &applied);
}

fn write_outputs(plant: &Plant3, values: &mut Values) {
    let (a_meas, b_meas) = plant.measured();
    write(values, vr::X1, &plant.plane_a());
    write(values, vr::X1_MEAS, &a_meas);
    write(values, vr::Y1, &plant.plane_b());
    write(values, vr::Y1_MEAS, &b_meas);
    let s = plant.state();
    write(values, vr::Q_W, &s.att.0);
    write(values, vr::OMEGA_X, &s.omega);
    write(
        values,
        vr::ALPHA,
        &[s.joint[0], s.joint_rate[0], s.joint[1], s.joint_rate[1]],
    );
    let (pe, ve) = (plant.end_effector(), plant.end_effector_velocity());
    write(values, vr::XE, &[pe[0], pe[1], pe[2], ve[0], ve[1], ve[2]]);
    write_applied(values);
    values.booleans[vr::GRASPED as usize] = plant.grasped();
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
        let plant = if values.booleans[vr::EXTERNAL_JOINT as usize] {
            Plant3::with_external_joint(config, start_time)
        } else {
            Plant3::new(config, start_time)
        }
        .map_err(ModelError)?;
        if let Some(omega) = config.planar.joint_frequency() {
            // As AerialArmPlant: warn well before RK4 loses the joint mode.
            let wh = omega * config.planar.max_step;
            if wh > 0.1 {
                log.log_fmt(
                    Severity::Warning,
                    format_args!(
                        "ke = {} gives a joint mode of {omega:.1} rad/s: integration_step = {} \
                         (ω h = {wh:.2}) is too coarse for RK4; use at most {:.2e} s",
                        config.planar.params.ke,
                        config.planar.max_step,
                        0.1 / omega
                    ),
                );
            }
        }
        log.log_fmt(
            Severity::Event,
            format_args!(
                "AerialArm3DPlant: {} from t = {start_time}, grasp {}, noise {}, sampling {}",
                if config.planar.params.elastic_joint {
                    "Case-E (elastic joint)"
                } else {
                    "Case-R (rigid joint)"
                },
                on_off(config.planar.grasp.is_some()),
                on_off(config.planar.sensors.noise_enabled),
                on_off(config.planar.sensors.sampling_enabled),
            ),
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
            let mut u = inputs(values);
            u[2] = values.reals[vr::TAU_JOINT as usize];
            let stiffness = values.reals[vr::JOINT_STIFFNESS as usize];
            plant.step_joint(t, h, u, stiffness)
        } else {
            plant.step(t, h, inputs(values))
        };
        // Even on failure the plant holds its last finite state: publish it.
        write_outputs(plant, values);
        result.map_err(ModelError)?;
        if plant.grasped() && !was_grasped {
            let m2 = plant.params().m2;
            log.log_fmt(
                Severity::Event,
                format_args!("grasp in the step from t = {t}: link mass now {m2} kg"),
            );
        }
        Ok(())
    }
}

fn on_off(on: bool) -> &'static str {
    if on { "on" } else { "off" }
}

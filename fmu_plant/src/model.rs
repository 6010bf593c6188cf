//! The FMI adaptor: FMI variable values in, [`Plant`] calls, FMI variable values out.
//!
//! All physics lives in `aerial_arm::plant`; this file only maps between the variable table
//! of `variables.rs` and the plant's configuration, inputs and outputs.

use aerial_arm::params::Params;
use aerial_arm::plant::{Grasp, Limits, NoiseLevels, Plant, PlantConfig, SensorConfig};
use fmi_export::{FmuModel, Log, ModelError, Severity, Values};
use model_description::ModelDescription;
use serde::{Deserialize, Serialize};

use crate::variables::{DESCRIPTION, vr};

/// The plant FMU. `None` until `fmi2ExitInitializationMode` (and after a reset).
#[derive(Serialize, Deserialize)]
pub struct PlantFmu {
    plant: Option<Plant>,
}

fn real(values: &Values, vr: u32) -> f64 {
    values.reals[vr as usize]
}

fn boolean(values: &Values, vr: u32) -> bool {
    values.booleans[vr as usize]
}

/// Ten consecutive Reals from `first` (a state-ordered block of the table).
fn block(values: &Values, first: u32) -> [f64; 10] {
    std::array::from_fn(|i| values.reals[first as usize + i])
}

fn inputs(values: &Values) -> [f64; 3] {
    [
        real(values, vr::U_T),
        real(values, vr::U_R),
        real(values, vr::TAU),
    ]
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

/// The run the parameters in `values` describe.
pub fn config_from(values: &Values) -> PlantConfig {
    let params = Params::from_named(boolean(values, vr::ELASTIC_JOINT), |name| {
        values.real_named(&DESCRIPTION, name)
    });
    let grasp = boolean(values, vr::GRASP_ENABLED).then(|| Grasp {
        t_g: real(values, vr::T_G),
        m_o: real(values, vr::M_O),
        t_i: real(values, vr::T_I),
    });
    let levels = NoiseLevels {
        pos: real(values, vr::NOISE_POS),
        vel: real(values, vr::NOISE_VEL),
        theta1: real(values, vr::NOISE_THETA1),
        theta1_dot: real(values, vr::NOISE_THETA1_DOT),
        joint: real(values, vr::NOISE_JOINT),
        joint_dot: real(values, vr::NOISE_JOINT_DOT),
    };
    let sensors = SensorConfig {
        noise_enabled: boolean(values, vr::NOISE_ENABLED),
        // The Integer's two's-complement bits: every seed, negative ones included, is a
        // distinct generator.
        seed: u64::from(values.integers[vr::NOISE_SEED as usize] as u32),
        sampling_enabled: boolean(values, vr::SAMPLING_ENABLED),
        rate_pos: real(values, vr::RATE_POS),
        rate_att: real(values, vr::RATE_ATT),
        sigma: levels.sigma(),
    };
    let initial = block(values, vr::X1_0);
    PlantConfig {
        params,
        limits: limits(values),
        grasp,
        sensors,
        initial: (
            std::array::from_fn(|i| initial[i]),
            std::array::from_fn(|i| initial[5 + i]),
        ),
        max_step: real(values, vr::INTEGRATION_STEP),
    }
}

/// The inputs as the actuators deliver them: depends on the inputs only, so it is valid
/// before initialization too.
fn write_applied(values: &mut Values) {
    let applied = limits(values).apply(inputs(values));
    for (i, a) in applied.into_iter().enumerate() {
        values.reals[vr::U_T_APPLIED as usize + i] = a;
    }
}

fn write_outputs(plant: &Plant, values: &mut Values) {
    let blocks = [(vr::X1, plant.truth()), (vr::X1_MEAS, plant.measured())];
    for (first, data) in blocks {
        values.reals[first as usize..first as usize + 10].copy_from_slice(&data);
    }
    let (pe, ve) = (plant.end_effector(), plant.end_effector_velocity());
    for (vr, v) in [
        (vr::XE, pe[0]),
        (vr::ZE, pe[1]),
        (vr::XE_DOT, ve[0]),
        (vr::ZE_DOT, ve[1]),
    ] {
        values.reals[vr as usize] = v;
    }
    write_applied(values);
    values.booleans[vr::GRASPED as usize] = plant.grasped();
}

impl FmuModel for PlantFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        PlantFmu { plant: None }
    }

    fn check_restored(&self) -> Result<(), String> {
        self.plant.as_ref().map_or(Ok(()), Plant::check_restored)
    }

    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let config = config_from(values);
        let external = boolean(values, vr::EXTERNAL_JOINT);
        let plant = if external {
            Plant::with_external_joint(config, start_time)
        } else {
            Plant::new(config, start_time)
        }
        .map_err(ModelError)?;
        if let Some(omega) = config.joint_frequency() {
            // RK4 is accurate to ~1e-7 at ω h = 0.015 (the nominal ke = 50) and unstable
            // beyond ω h ≈ 2.8; warn well before the accuracy is gone.
            let wh = omega * config.max_step;
            if wh > 0.1 {
                log.log_fmt(
                    Severity::Warning,
                    format_args!(
                        "ke = {} gives a joint mode of {omega:.1} rad/s: integration_step = {} \
                         (ω h = {wh:.2}) is too coarse for RK4; use at most {:.2e} s",
                        config.params.ke,
                        config.max_step,
                        0.1 / omega
                    ),
                );
            }
        }
        log.log_fmt(
            Severity::Event,
            format_args!(
                "AerialArmPlant: {} from t = {start_time}, grasp {}, noise {}, sampling {}",
                if external {
                    "external joint (torque from tau_joint)"
                } else if config.params.elastic_joint {
                    "Case-E (elastic joint)"
                } else {
                    "Case-R (rigid joint)"
                },
                on_off(config.grasp.is_some()),
                on_off(config.sensors.noise_enabled),
                on_off(config.sensors.sampling_enabled),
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
            let u = [
                real(values, vr::U_T),
                real(values, vr::U_R),
                real(values, vr::TAU_JOINT),
            ];
            plant.step_joint(t, h, u, real(values, vr::JOINT_STIFFNESS))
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

//! What both plant FMUs log about a run: its start, a step too coarse for the joint mode,
//! the grasp.

use aerial_arm::plant::PlantConfig;
use fmi_export::{Log, Severity};

/// Logs the run's start, and warns when the integration step is too coarse for the Case-E
/// joint mode. `mode` names the joint (Case-R, Case-E, external).
pub fn started(model: &str, mode: &str, start_time: f64, config: &PlantConfig, log: &mut dyn Log) {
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
            "{model}: {mode} from t = {start_time}, grasp {}, noise {}, sampling {}",
            on_off(config.grasp.is_some()),
            on_off(config.sensors.noise_enabled),
            on_off(config.sensors.sampling_enabled),
        ),
    );
}

/// The joint of a run without the external device.
pub fn joint(config: &PlantConfig) -> &'static str {
    if config.params.elastic_joint {
        "Case-E (elastic joint)"
    } else {
        "Case-R (rigid joint)"
    }
}

/// Logs a grasp that happened in the step from `t`, with the link's new mass.
pub fn grasped(t: f64, m2: f64, log: &mut dyn Log) {
    log.log_fmt(
        Severity::Event,
        format_args!("grasp in the step from t = {t}: link mass now {m2} kg"),
    );
}

fn on_off(on: bool) -> &'static str {
    if on { "on" } else { "off" }
}

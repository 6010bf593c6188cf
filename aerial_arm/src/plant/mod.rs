//! The plant: the true physics of the PVTOL + arm as a co-simulation slave, with actuator
//! limits, the aerial grasp and the sensors of the report's simulations.
//!
//! [`PlantConfig`] describes a run; [`Plant`] integrates it one communication step at a
//! time with the inputs held, stopping exactly on every event instant.

mod config;
pub mod joint;
mod rk4;
pub(crate) mod sensors;
pub(crate) mod simulator;

pub use config::{
    DEFAULT_MAX_STEP, Grasp, Limits, MAX_MAX_STEP, MAX_SENSOR_RATE, MIN_MAX_STEP,
    NOISE_REDRAW_RATE, NoiseLevels, PlantConfig, REPORT_RATE_ATT, REPORT_RATE_POS, SensorConfig,
};
pub use simulator::{MAX_SUBSTEPS_PER_STEP, Plant};

#[cfg(test)]
mod tests;

//! TorqueToPositionBridge: the report's outer loop around the Qbmove
//! (`aerial_arm::qbmove::bridge`) as an FMI 2.0 Co-Simulation FMU. The logic is in
//! `aerial_arm`; this crate declares the variables and maps them.

pub mod model;
pub mod variables;

pub use model::BridgeFmu;

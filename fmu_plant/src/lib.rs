//! AerialArmPlant: the PVTOL with a rigid- or elastic-joint arm (`aerial_arm::plant`) as an
//! FMI 2.0 Co-Simulation FMU. The physics is in `aerial_arm`; this crate declares the
//! variables and maps them to the plant.
//! The FMU's shared library is the thin crate `fmu_plant_cdylib` (`cdylib/`), so that any
//! number of models link into one test or bench binary without clashing `fmi2…` symbols.

pub mod model;
pub mod planar;
pub mod variables;

pub use model::PlantFmu;

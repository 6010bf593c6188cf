//! The initial-dependency check every FMU's tests run, from bases of the FMU's own switches
//! (`fmi_export::initial_dependencies`): the same call for a plant as for a controller.

pub use crate::controller_initial::are_observed;

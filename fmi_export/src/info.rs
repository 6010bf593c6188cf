//! The model-level facts every FMU of this project shares, so that an FMU's declaration
//! states only what is its own (name, description) and a new one cannot drift from the rest.

use model_description::ModelInfo;

/// `fmiModelDescription` and `CoSimulation` facts for an FMU of this project: `name` is both
/// `modelName` and `modelIdentifier` (the shared library's name), `version` is the crate's
/// (`env!("CARGO_PKG_VERSION")`); the default experiment is 10 s at the plant's 1 ms.
/// Change a field with struct update syntax: `ModelInfo { default_stop_time: 5.0, ..info }`.
pub const fn project_info(
    name: &'static str,
    description: &'static str,
    version: &'static str,
) -> ModelInfo {
    ModelInfo {
        model_name: name,
        model_identifier: name,
        description,
        author: "AerialArm developers",
        version,
        copyright: "",
        license: "MIT OR Apache-2.0",
        generation_tool: "aerial_arm fmi_export",
        default_start_time: 0.0,
        default_stop_time: 10.0,
        default_tolerance: 1e-6,
        default_step_size: 1e-3,
        log_categories: crate::LOG_CATEGORIES,
    }
}

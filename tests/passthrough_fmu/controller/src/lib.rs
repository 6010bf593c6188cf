//! AerialArmControllerPassThrough: AerialArmController's own variable declaration (the model crate's
//! table, so names, types, value references, bounds and counts are the same by
//! construction) around the pass-through model. Only the model identifier, and so the GUID,
//! differ.

passthrough_kit::pass_through_fmu!(
    ControllerPassThrough,
    fmu_controller::variables,
    "AerialArmControllerPassThrough",
    "Benchmark-only: AerialArmController's variables, no model (a host's floor)"
);

fmi_export::export_fmu!(ControllerPassThrough);

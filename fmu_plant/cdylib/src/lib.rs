//! AerialArmPlant.fmu's shared library: the model of `fmu_plant` behind the FMI 2.0 C ABI. Exporting is
//! this crate's only job, so that tests, benches and other FMUs link `fmu_plant` (any number
//! of models in one binary) without a second copy of the `fmi2…` symbols.

fmi_export::export_fmu!(fmu_plant::PlantFmu);

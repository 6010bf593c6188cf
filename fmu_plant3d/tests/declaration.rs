//! The variable table: a valid FMI 2.0 declaration whose shared names are AerialArmPlant's.

use fmi_export::FmuModel;
use fmu_plant::PlantFmu;
use fmu_plant3d::Plant3Fmu;

#[test]
fn declaration_is_valid_fmi() {
    fmu_test_kit::declaration::is_valid_fmi::<Plant3Fmu>("AerialArm3DPlant");
}

/// Every variable of the planar plant exists here with the same type, causality,
/// variability, unit, start value and bounds: a controller or a scenario written for the
/// planar plant sets and reads the 3D plant by the same names and gets the same meaning.
#[test]
fn every_planar_plant_variable_is_declared_alike() {
    let full = Plant3Fmu::description();
    for p in PlantFmu::description().variables {
        let f = full
            .by_name(p.name)
            .unwrap_or_else(|| panic!("{} missing", p.name));
        assert_eq!(
            (p.ty, p.causality, p.variability, p.unit, p.start),
            (f.ty, f.causality, f.variability, f.unit, f.start),
            "{}",
            p.name
        );
        assert_eq!((p.min, p.max), (f.min, f.max), "{}", p.name);
    }
}

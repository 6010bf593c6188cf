//! The external-joint mode through the 3D adaptor: the same start values and joint torque
//! in both plant FMUs give the same Plane-A motion, and Case-E is refused by name.

use fmi_export::{FmuModel, Log, Severity, Values};
use fmu_plant::PlantFmu;
use fmu_plant3d::Plant3Fmu;
use model_description::{ModelDescription, VarType};

struct Silent;

impl Log for Silent {
    fn log(&mut self, _: Severity, _: &str) {}
}

fn setup(md: &ModelDescription, elastic: bool) -> Values {
    let mut v = Values::from_start_values(md);
    let b = |name: &str| md.by_name(name).unwrap().vr as usize;
    v.booleans[b("external_joint")] = true;
    v.booleans[b("elastic_joint")] = elastic;
    let r = |name: &str| {
        let var = md.by_name(name).unwrap();
        assert_eq!(var.ty, VarType::Real);
        var.vr as usize
    };
    v.reals[r("g")] = 0.0;
    v.reals[r("tau_joint")] = 0.01;
    v.reals[r("joint_stiffness")] = 2.0;
    v
}

fn theta12_after<M: FmuModel>(values: &mut Values, steps: usize) -> Result<f64, String> {
    let mut fmu = M::new();
    fmu.initialize(values, 0.0, &mut Silent).map_err(|e| e.0)?;
    for k in 0..steps {
        fmu.do_step(values, k as f64 * 1e-3, 1e-3, &mut Silent)
            .map_err(|e| e.0)?;
    }
    let md = M::description();
    Ok(values.reals[md.by_name("theta12").unwrap().vr as usize])
}

#[test]
fn the_joint_torque_moves_both_plants_alike() {
    let flat = theta12_after::<PlantFmu>(&mut setup(PlantFmu::description(), false), 200);
    let full = theta12_after::<Plant3Fmu>(&mut setup(Plant3Fmu::description(), false), 200);
    let (flat, full) = (flat.unwrap(), full.unwrap());
    assert!(flat > 1e-3, "{flat}");
    // Per-stage (planar) against per-substep-midpoint (3D) extrapolation of a torque that
    // changes by σ Δq ≈ 2 · 0.02: a relative 1e-4 of the motion at most.
    assert!((flat - full).abs() < 1e-4 * flat.abs(), "{flat} vs {full}");
    let err =
        theta12_after::<Plant3Fmu>(&mut setup(Plant3Fmu::description(), true), 1).unwrap_err();
    assert!(err.starts_with("elastic_joint"), "{err}");
}

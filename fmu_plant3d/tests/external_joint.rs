//! The external-joint mode through the 3D adaptor: the same start values and joint torque
//! in both plant FMUs give the same Plane-A motion, and Case-E is refused by name.

use fmi_export::{FmuModel, Values};
use fmu_plant::PlantFmu;
use fmu_plant::variables as flat;
use fmu_plant3d::Plant3Fmu;
use fmu_plant3d::variables as full;
use fmu_test_kit::{Recorder, start_values};

/// Both plants in the external-joint mode without gravity, the device's torque and
/// stiffness on: the same entries of `fmu_plant::planar`, under each table's handles.
fn flat_plant(elastic: bool) -> Values {
    let mut v = start_values::<PlantFmu>();
    v[flat::EXTERNAL_JOINT] = true;
    v[flat::ELASTIC_JOINT] = elastic;
    v[flat::G] = 0.0;
    v[flat::TAU_JOINT] = 0.01;
    v[flat::JOINT_STIFFNESS] = 2.0;
    v
}

fn full_plant(elastic: bool) -> Values {
    let mut v = start_values::<Plant3Fmu>();
    v[full::EXTERNAL_JOINT] = true;
    v[full::ELASTIC_JOINT] = elastic;
    v[full::G] = 0.0;
    v[full::TAU_JOINT] = 0.01;
    v[full::JOINT_STIFFNESS] = 2.0;
    v
}

/// Runs `M` for `steps` ms from `values`; `values` then holds its outputs.
fn run<M: FmuModel>(values: &mut Values, steps: usize) -> Result<(), String> {
    let mut fmu = M::new();
    let mut log = Recorder::default();
    fmu.initialize(values, 0.0, &mut log).map_err(|e| e.0)?;
    for k in 0..steps {
        fmu.do_step(values, k as f64 * 1e-3, 1e-3, &mut log)
            .map_err(|e| e.0)?;
    }
    Ok(())
}

#[test]
fn the_joint_torque_moves_both_plants_alike() {
    let (mut p, mut f) = (flat_plant(false), full_plant(false));
    run::<PlantFmu>(&mut p, 200).unwrap();
    run::<Plant3Fmu>(&mut f, 200).unwrap();
    let (a, b) = (p[flat::THETA12], f[full::THETA12]);
    assert!(a > 1e-3, "{a}");
    // Per-stage (planar) against per-substep-midpoint (3D) extrapolation of a torque that
    // changes by σ Δq ≈ 2 · 0.02: a relative 1e-4 of the motion at most.
    assert!((a - b).abs() < 1e-4 * a.abs(), "{a} vs {b}");
    let err = run::<Plant3Fmu>(&mut full_plant(true), 1).unwrap_err();
    assert!(err.starts_with("elastic_joint"), "{err}");
}

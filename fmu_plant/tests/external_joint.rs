//! The external-joint mode through the adaptor: tau_joint drives the link and is reacted on
//! the PVTOL, tau is unused, Case-E is refused by name.

use fmi_export::{FmuModel, Values};
use fmu_plant::PlantFmu;
use fmu_plant::variables::*;
use fmu_test_kit::{Recorder, start_values};

fn run(values: &mut Values, steps: usize) -> Result<(), String> {
    let mut fmu = PlantFmu::new();
    let mut log = Recorder::default();
    fmu.initialize(values, 0.0, &mut log).map_err(|e| e.0)?;
    for k in 0..steps {
        fmu.do_step(values, k as f64 * 1e-3, 1e-3, &mut log)
            .map_err(|e| e.0)?;
    }
    Ok(())
}

fn free_external() -> Values {
    let mut values = start_values::<PlantFmu>();
    values[EXTERNAL_JOINT] = true;
    values[G] = 0.0;
    values
}

#[test]
fn case_e_and_a_negative_stiffness_are_refused_by_name() {
    let mut values = free_external();
    values[ELASTIC_JOINT] = true;
    let err = run(&mut values, 0).unwrap_err();
    assert!(err.starts_with("elastic_joint"), "{err}");
    let mut values = free_external();
    values[JOINT_STIFFNESS] = -1.0;
    let err = run(&mut values, 1).unwrap_err();
    assert!(err.starts_with("joint_stiffness"), "{err}");
}

#[test]
fn tau_joint_turns_link_and_pvtol_apart_and_tau_is_unused() {
    let mut values = free_external();
    values[TAU_JOINT] = 0.01;
    run(&mut values, 100).unwrap();
    let (link, body) = (values[THETA12], values[THETA1]);
    assert!(link > 0.0 && body < 0.0, "{link} {body}");
    // With τ constant and g = 0 the system's angular momentum about its CoM grows by τ t
    // on the link and −τ t on the PVTOL: θ̈1 = −τ / J1 exactly, so θ1(0.1 s) = −τ t² / 2J1.
    let expected = -0.01 * 0.1 * 0.1 / (2.0 * 0.028);
    assert!((body - expected).abs() < 1e-12, "{body} vs {expected}");

    let mut with_tau = free_external();
    with_tau[TAU_JOINT] = 0.01;
    with_tau[TAU] = 3.0;
    run(&mut with_tau, 100).unwrap();
    assert_eq!(with_tau[THETA12], link);
}

#[test]
fn the_default_is_the_built_in_joint() {
    // tau_joint is ignored unless external_joint is on.
    let mut a = start_values::<PlantFmu>();
    a[G] = 0.0;
    a[TAU] = 0.01;
    let mut b = a.clone();
    b[TAU_JOINT] = 5.0;
    run(&mut a, 50).unwrap();
    run(&mut b, 50).unwrap();
    assert_eq!(a[THETA12], b[THETA12]);
}

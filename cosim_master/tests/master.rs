//! The compiled master against the packaged FMUs (`cargo run --release -p packaging` writes
//! them to target/fmu; the tests are skipped with a note when they are missing).

use std::path::PathBuf;
use std::sync::Arc;

use cosim_master::{COLUMNS, ErrorKind, Fmu, RunSpec, Start, Value, co_simulate, columns};

fn packaged(name: &str) -> Option<Arc<Fmu>> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../target/fmu")
        .join(name);
    if !path.is_file() {
        eprintln!(
            "{} is missing: run `cargo run --release -p packaging`",
            path.display()
        );
        return None;
    }
    Some(Fmu::load(&path).expect("the packaged FMU loads"))
}

fn fmus() -> Option<(Arc<Fmu>, Arc<Fmu>)> {
    Some((
        packaged("AerialArmPlant.fmu")?,
        packaged("AerialArmController.fmu")?,
    ))
}

#[test]
fn a_hover_run_is_stable_and_recorded_at_every_communication_point() {
    let Some((plant, controller)) = fmus() else {
        return;
    };
    let spec = RunSpec::new(vec![], vec![], 0.5, 1e-3);
    let run = co_simulate(plant, controller, &spec).expect("the run starts");
    assert_eq!(run.verdict, "stable", "{:?}", run.plant_messages);
    assert_eq!(run.samples, 501);
    assert_eq!(run.rows.len(), 501 * COLUMNS);
    assert_eq!(columns().len(), COLUMNS);
    let time = run.signal("time").unwrap();
    assert!(time.iter().enumerate().all(|(k, t)| *t == k as f64 * 1e-3));
    assert!(run.rows.iter().all(|x| x.is_finite()));
}

#[test]
fn the_same_run_twice_is_bit_identical() {
    let Some((plant, controller)) = fmus() else {
        return;
    };
    let spec = RunSpec::new(
        vec![
            Start::new("x1_0", Value::Real(0.2)),
            Start::new("noise_enabled", Value::Boolean(true)),
        ],
        vec![],
        0.2,
        1e-3,
    );
    let a = co_simulate(Arc::clone(&plant), Arc::clone(&controller), &spec).unwrap();
    let b = co_simulate(plant, controller, &spec).unwrap();
    assert_eq!(a.rows.len(), b.rows.len());
    assert!(
        a.rows
            .iter()
            .zip(&b.rows)
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
}

#[test]
fn a_refused_start_value_is_an_error_with_the_fmus_reason() {
    let Some((plant, controller)) = fmus() else {
        return;
    };
    let spec = RunSpec::new(vec![Start::new("m1", Value::Real(-1.0))], vec![], 0.1, 1e-3);
    let error = co_simulate(plant, controller, &spec).unwrap_err();
    assert_eq!(error.kind, ErrorKind::Fmu);
    assert_eq!(error.status, Some(3));
    assert!(
        error
            .message
            .starts_with("AerialArmPlant: fmi2SetReal(m1 = -1.0) failed: "),
        "{}",
        error.message
    );
    assert!(error.message.contains("m1"), "{}", error.message);
}

#[test]
fn an_unknown_variable_and_a_missing_file_are_named() {
    let Some((plant, controller)) = fmus() else {
        return;
    };
    let spec = RunSpec::new(
        vec![Start::new("no_such", Value::Real(1.0))],
        vec![],
        0.1,
        1e-3,
    );
    let error = co_simulate(plant, controller, &spec).unwrap_err();
    assert_eq!(error.message, "AerialArmPlant has no variable 'no_such'");
    let error = Fmu::load(std::path::Path::new("/nonexistent/x.fmu")).unwrap_err();
    assert!(
        error
            .message
            .starts_with("cannot read the FMU /nonexistent/x.fmu"),
        "{}",
        error.message
    );
}

#[test]
fn a_diverging_run_stops_with_the_runners_verdict_and_keeps_its_last_row() {
    let Some((plant, controller)) = fmus() else {
        return;
    };
    // An attitude bound no state meets: the run diverges at its first point.
    let spec = RunSpec {
        diverged_attitude: -1.0,
        ..RunSpec::new(vec![], vec![], 1.0, 1e-3)
    };
    let run = co_simulate(plant, controller, &spec).unwrap();
    assert_eq!(run.verdict, "unstable: diverged at t = 0.000 s");
    assert_eq!(run.samples, 1);
    assert_eq!(run.rows.len(), COLUMNS);
}

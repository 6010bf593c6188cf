//! `aerialarm._cosim_master`: the compiled master (`cosim_master`) for the Python runner.
//!
//! Thin on purpose: it converts the runner's start values (Python `bool`, `int`, `float`)
//! to [`Value`]s, releases the GIL for the run, and returns the recording as one NumPy
//! array per signal. Errors become `FmiError` (an FMU's refusal, with its log; the runner
//! re-raises it as `FmuError`) or `ValueError`, as the FMPy backend raises them. PyO3
//! turns a panic into `PanicException`, so none unwinds into the interpreter.

use std::path::PathBuf;

use cosim_master::{ErrorKind, Fmu, RunSpec, Start, Value};
use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList};

create_exception!(
    _cosim_master,
    FmiError,
    PyRuntimeError,
    "An FMU could not be loaded or refused a call; the message carries its log."
);

fn to_py(error: cosim_master::Error) -> PyErr {
    match error.kind {
        ErrorKind::Fmu => FmiError::new_err((error.message, error.status)),
        ErrorKind::Value => PyValueError::new_err(error.message),
    }
}

/// The start values of a dict, in its order (the order the runner sets them in).
fn starts(values: &Bound<'_, PyDict>) -> PyResult<Vec<Start>> {
    values
        .iter()
        .map(|(name, value)| {
            let name: String = name.extract()?;
            // bool before int: a Python bool is an int too.
            let value = if value.is_instance_of::<PyBool>() {
                Value::Boolean(value.extract()?)
            } else if value.is_instance_of::<PyInt>() {
                Value::Integer(value.extract()?)
            } else if value.is_instance_of::<PyFloat>() {
                Value::Real(value.extract()?)
            } else if let Ok(x) = value.extract::<f64>() {
                Value::Real(x) // e.g. a NumPy scalar
            } else {
                return Err(PyTypeError::new_err(format!(
                    "{name}: a start value must be a bool, int or float, not {}",
                    value.get_type().name()?
                )));
            };
            Ok(Start::new(name, value))
        })
        .collect()
}

/// Unpacks and describes the FMU at `path` into the process's cache (no FMU code runs):
/// a parent does this before forking an isolated run, so that the child finds it ready.
#[pyfunction]
fn prepare(py: Python<'_>, path: PathBuf) -> PyResult<()> {
    py.detach(|| Fmu::load(&path).map(|_| ())).map_err(to_py)
}

/// Forgets the cached FMUs (removing their unpacked copies once unused).
#[pyfunction]
fn clear_cache() {
    cosim_master::clear_cache();
}

/// The column names of the recording, in order.
#[pyfunction]
fn columns() -> Vec<&'static str> {
    cosim_master::columns()
}

/// (signals, verdict, plant messages, controller messages).
type Recorded<'py> = (
    Bound<'py, PyDict>,
    String,
    Bound<'py, PyList>,
    Bound<'py, PyList>,
);

/// Runs one closed loop; returns (signals, verdict, plant messages, controller messages),
/// `signals` a dict of one float64 array per column.
#[pyfunction]
#[pyo3(signature = (plant_fmu, controller_fmu, plant, controller, duration, step, steps,
                    diverged_position_error, diverged_attitude))]
#[allow(clippy::too_many_arguments)]
fn co_simulate<'py>(
    py: Python<'py>,
    plant_fmu: PathBuf,
    controller_fmu: PathBuf,
    plant: &Bound<'py, PyDict>,
    controller: &Bound<'py, PyDict>,
    duration: f64,
    step: f64,
    steps: usize,
    diverged_position_error: f64,
    diverged_attitude: f64,
) -> PyResult<Recorded<'py>> {
    let spec = RunSpec {
        plant: starts(plant)?,
        controller: starts(controller)?,
        duration,
        step,
        steps,
        diverged_position_error,
        diverged_attitude,
    };
    let run = py
        .detach(|| {
            let plant = Fmu::load(&plant_fmu)?;
            let controller = Fmu::load(&controller_fmu)?;
            cosim_master::co_simulate(plant, controller, &spec)
        })
        .map_err(to_py)?;
    let signals = PyDict::new(py);
    for (i, name) in cosim_master::columns().into_iter().enumerate() {
        let column: Vec<f64> = run
            .rows
            .iter()
            .skip(i)
            .step_by(cosim_master::COLUMNS)
            .copied()
            .collect();
        let array = PyArray1::from_vec(py, column);
        signals.set_item(name, array)?;
    }
    Ok((
        signals,
        run.verdict,
        PyList::new(py, run.plant_messages)?,
        PyList::new(py, run.controller_messages)?,
    ))
}

#[pymodule]
fn _cosim_master(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("FmiError", m.py().get_type::<FmiError>())?;
    m.add_function(wrap_pyfunction!(prepare, m)?)?;
    m.add_function(wrap_pyfunction!(clear_cache, m)?)?;
    m.add_function(wrap_pyfunction!(columns, m)?)?;
    m.add_function(wrap_pyfunction!(co_simulate, m)?)?;
    Ok(())
}

//! The runner's master algorithm (python/aerialarm/master.py, `co_simulate`), step for step.
//!
//! Initialization: the plant is instantiated, given its start values and initialized; the
//! controller is instantiated, given its start values and left in initialization mode
//! while its state inputs are set from the plant's measured outputs at t = 0, then
//! initialized. At each communication point t = k h: the controller's inputs are set from
//! the plant's `*_meas`, its command (`u_t`, `u_r`, `tau` and the desired flat outputs) is
//! read and the first three are set as the plant's inputs, the plant's outputs and the
//! command are recorded, the divergence check runs, and the controller then the plant step
//! from t to t + h. The operations, their order and the arithmetic are the runner's, so the
//! signals equal FMPy's bit for bit; the verdict texts are the runner's too.

use std::sync::Arc;

use crate::error::{CallFailed, Error};
use crate::fmu::Fmu;
use crate::instance::Instance;
use crate::value::Start;

/// The plant's state, in the runner's order: the controller's inputs carry these names.
pub const STATE: [&str; 10] = aerial_arm::control::MEASUREMENT_NAMES;
/// The plant's measured outputs (`STATE` with `_meas`).
pub const MEASURED: [&str; 10] = aerial_arm::control::MEASURED_OUTPUT_NAMES;
pub const CONTROL: [&str; 3] = ["u_t", "u_r", "tau"];
pub const APPLIED: [&str; 3] = ["u_t_applied", "u_r_applied", "tau_applied"];
pub const DESIRED: [&str; 3] = ["x1_d", "z1_d", "theta12_d"];
/// The end effector's position, recorded after the applied inputs.
pub const EFFECTOR: [&str; 2] = ["xe", "ze"];

const RECORDED: usize = STATE.len() + MEASURED.len() + APPLIED.len() + EFFECTOR.len();
const COMMAND: usize = CONTROL.len() + DESIRED.len();
/// Columns of a recorded row: time, the plant's recorded outputs, the command.
pub const COLUMNS: usize = 1 + RECORDED + COMMAND;

/// The column names of [`Run::rows`], in order (the runner's `signals` keys).
pub fn columns() -> Vec<&'static str> {
    let mut names = vec!["time"];
    for group in [
        &STATE[..],
        &MEASURED,
        &APPLIED,
        &EFFECTOR,
        &CONTROL,
        &DESIRED,
    ] {
        names.extend_from_slice(group);
    }
    names
}

/// The runner's divergence bounds (master.py `DIVERGED_*`).
pub const DIVERGED_POSITION_ERROR: f64 = 1.0;
pub const DIVERGED_ATTITUDE: f64 = std::f64::consts::PI;

/// One closed-loop run: both FMUs' start values (already limited to what the controller
/// declares) and the timing.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub plant: Vec<Start>,
    pub controller: Vec<Start>,
    /// The FMUs' stop time [s].
    pub duration: f64,
    /// The communication step h [s].
    pub step: f64,
    /// The number of steps; the run records `steps + 1` communication points.
    pub steps: usize,
    /// Position error beyond the initial one [m] that counts as diverged.
    pub diverged_position_error: f64,
    /// |θ1| [rad] beyond which the run counts as diverged.
    pub diverged_attitude: f64,
}

impl RunSpec {
    /// A spec with the runner's divergence bounds and `duration / step` steps.
    pub fn new(plant: Vec<Start>, controller: Vec<Start>, duration: f64, step: f64) -> RunSpec {
        RunSpec {
            plant,
            controller,
            duration,
            step,
            steps: (duration / step).round() as usize,
            diverged_position_error: DIVERGED_POSITION_ERROR,
            diverged_attitude: DIVERGED_ATTITUDE,
        }
    }
}

/// What a run recorded.
#[derive(Debug, Clone)]
pub struct Run {
    /// `samples` rows of [`COLUMNS`] values, row after row (see [`columns`]).
    pub rows: Vec<f64>,
    pub samples: usize,
    /// "stable" or "unstable: why".
    pub verdict: String,
    /// Every message each FMU logged during the run, in order.
    pub plant_messages: Vec<String>,
    pub controller_messages: Vec<String>,
}

impl Run {
    /// The column `name` (see [`columns`]), one value per sample.
    pub fn signal(&self, name: &str) -> Option<Vec<f64>> {
        let column = columns().iter().position(|c| *c == name)?;
        Some(
            self.rows
                .iter()
                .skip(column)
                .step_by(COLUMNS)
                .copied()
                .collect(),
        )
    }

    pub fn stable(&self) -> bool {
        self.verdict == "stable"
    }
}

/// The value references the loop exchanges, looked up once.
struct Wiring {
    measured: Vec<u32>,
    recorded: Vec<u32>,
    controller_in: Vec<u32>,
    controller_out: Vec<u32>,
    plant_in: Vec<u32>,
}

impl Wiring {
    fn new(plant: &Fmu, controller: &Fmu) -> Result<Wiring, Error> {
        let recorded: Vec<&str> = [&STATE[..], &MEASURED, &APPLIED, &EFFECTOR].concat();
        Ok(Wiring {
            measured: plant.reals(&MEASURED)?,
            recorded: plant.reals(&recorded)?,
            controller_in: controller.reals(&STATE)?,
            controller_out: controller.reals(&[&CONTROL[..], &DESIRED].concat())?,
            plant_in: plant.reals(&CONTROL)?,
        })
    }
}

/// Runs one closed loop (see the module's documentation). Setup failures are `Err` (the
/// runner raises them); a failing FMI call during the loop ends the run with an
/// "unstable: …" verdict, as the runner's does.
pub fn co_simulate(plant: Arc<Fmu>, controller: Arc<Fmu>, spec: &RunSpec) -> Result<Run, Error> {
    let mut plant = Instance::new(plant, "plant", &spec.plant, spec.duration, true)?;
    let mut controller = Instance::new(
        controller,
        "controller",
        &spec.controller,
        spec.duration,
        false,
    )?;
    let wiring = Wiring::new(plant.fmu(), controller.fmu())?;
    let mut measured = [0.0; MEASURED.len()];
    plant
        .get_real(&wiring.measured, &mut measured)
        .map_err(|call| Error::fmu(format!("{}: {call}", plant.fmu().model_name)))?;
    let initial: Vec<Start> = STATE
        .iter()
        .zip(measured)
        .map(|(name, x)| Start::new(*name, crate::Value::Real(x)))
        .collect();
    controller.set(&initial)?;
    controller.exit_initialization()?;

    let (rows, samples, verdict) = match run_loop(&mut plant, &mut controller, &wiring, spec) {
        Ok((rows, samples, verdict)) => (rows, samples, verdict),
        Err(Failure { rows, k, call }) => {
            let plant_messages = plant.messages();
            let controller_messages = controller.messages();
            let last = controller_messages.last().or(plant_messages.last());
            let reason = last.cloned().unwrap_or_else(|| call.to_string());
            let t = k as f64 * spec.step;
            let samples = k;
            let mut rows = rows;
            rows.truncate(samples * COLUMNS);
            return Ok(Run {
                rows,
                samples,
                verdict: format!("unstable: {reason} (t = {t:.3} s)"),
                plant_messages,
                controller_messages,
            });
        }
    };
    Ok(Run {
        rows,
        samples,
        verdict,
        plant_messages: plant.messages(),
        controller_messages: controller.messages(),
    })
}

/// A call that failed at communication point `k`: the rows before it are kept.
struct Failure {
    rows: Vec<f64>,
    k: usize,
    call: CallFailed,
}

fn run_loop(
    plant: &mut Instance,
    controller: &mut Instance,
    wiring: &Wiring,
    spec: &RunSpec,
) -> Result<(Vec<f64>, usize, String), Failure> {
    let h = spec.step;
    let n = spec.steps;
    let mut rows = vec![f64::NAN; (n + 1) * COLUMNS];
    let mut measured = [0.0; MEASURED.len()];
    let mut command = [0.0; COMMAND];
    let mut outputs = [0.0; RECORDED];
    let (x1, z1, theta1) = (0, 1, 2); // indices in STATE, hence in the recorded outputs
    let mut bound = None;
    for k in 0..=n {
        let t = k as f64 * h;
        let step = |result: Result<(), CallFailed>, rows: &mut Vec<f64>| {
            result.map_err(|call| Failure {
                rows: std::mem::take(rows),
                k,
                call,
            })
        };
        step(plant.get_real(&wiring.measured, &mut measured), &mut rows)?;
        step(
            controller.set_real(&wiring.controller_in, &measured),
            &mut rows,
        )?;
        step(
            controller.get_real(&wiring.controller_out, &mut command),
            &mut rows,
        )?;
        step(
            plant.set_real(&wiring.plant_in, &command[..CONTROL.len()]),
            &mut rows,
        )?;
        step(plant.get_real(&wiring.recorded, &mut outputs), &mut rows)?;
        let row = &mut rows[k * COLUMNS..(k + 1) * COLUMNS];
        row[0] = t;
        row[1..1 + RECORDED].copy_from_slice(&outputs);
        row[1 + RECORDED..].copy_from_slice(&command);
        let error = (command[3] - outputs[x1]).hypot(command[4] - outputs[z1]);
        let bound = *bound.get_or_insert(error + spec.diverged_position_error);
        // Written so that a NaN state counts as diverged too.
        if !(error <= bound && outputs[theta1].abs() <= spec.diverged_attitude) {
            rows.truncate((k + 1) * COLUMNS);
            return Ok((rows, k + 1, format!("unstable: diverged at t = {t:.3} s")));
        }
        if k == n {
            break;
        }
        step(controller.do_step(t, h), &mut rows)?;
        step(plant.do_step(t, h), &mut rows)?;
    }
    Ok((rows, n + 1, "stable".to_string()))
}

//! One FMU instance, in safe Rust: the state machine, the clock, the values, the model and
//! the logging. The FFI module only turns pointers into references and slices and calls
//! these methods; everything the standard asks to be checked is checked here.
//!
//! Error policy: every failure, whether a call in the wrong state, a bad argument, a bad
//! value or a model error, is logged under `logStatusError` and returns `fmi2Error`, and the
//! instance enters state `Error`, as the standard's state machine prescribes for `fmi2Error`.
//! From there only what the table allows works: reading values for debugging, taking and
//! restoring FMU states, `fmi2Reset` and `fmi2FreeInstance`. `fmi2SetFMUstate` puts the
//! instance back into the state-machine state recorded in the FMU state.

mod instantiate;
mod lifecycle;
mod stepping;
mod values;

use crate::fmu_state::{self, RunState, StateError};
use crate::logging::{Category, LogConfig, Logger, MessageSink};
use crate::model::{FmuModel, Values};
use crate::state_machine::{Call, State};
use crate::status::{Failure, Outcome, Status};
use crate::variables::VarTable;

pub use instantiate::InstantiateArgs;
pub use stepping::{TIME_REL_EPS, times_agree};

/// The clock and state machine right after `fmi2Instantiate` or `fmi2Reset`. Hosts must call
/// `fmi2SetupExperiment`; if one does not, the run starts at 0.
const INITIAL_RUN: RunState = RunState {
    state: State::Instantiated,
    time: 0.0,
    start_time: 0.0,
    stop_time: None,
    tolerance: None,
    outputs_stale: false,
};

pub struct Instance<M: FmuModel> {
    pub(crate) run: RunState,
    pub(crate) values: Values,
    pub(crate) model: M,
    vars: VarTable,
    guid: String,
    pub(crate) log: Logger,
}

impl<M: FmuModel> Instance<M> {
    /// A new instance at its start values, from already validated parts.
    fn build(vars: VarTable, guid: String, sink: Box<dyn MessageSink>, logging_on: bool) -> Self {
        Instance {
            run: INITIAL_RUN,
            values: Values::from_start_values(M::description()),
            model: M::new(),
            vars,
            guid,
            log: Logger {
                config: LogConfig::new(logging_on),
                sink,
            },
        }
    }

    /// Runs one FMI call: checks the state-machine table, runs `body`, and turns a failure
    /// into `fmi2Error` + log + state `Error`.
    #[inline]
    pub fn call(&mut self, call: Call, body: impl FnOnce(&mut Self) -> Outcome) -> Status {
        if self.log.enabled(Category::Calls) {
            self.log.emit(Status::Ok, Category::Calls, call.name());
        }
        let outcome = if call.is_allowed(self.run.state) {
            body(self)
        } else {
            Err(Failure(format!(
                "{} is not allowed in state {}",
                call.name(),
                self.run.state
            )))
        };
        match outcome {
            Ok(status) => status,
            Err(failure) => self.fail(failure),
        }
    }

    /// Logs `failure` and enters `Error` (a `Fatal` instance stays `Fatal`).
    pub fn fail(&mut self, failure: Failure) -> Status {
        self.log
            .emit(Status::Error, Category::StatusError, &failure.0);
        if self.run.state != State::Fatal {
            self.run.state = State::Error;
        }
        Status::Error
    }

    /// A panic caught at the C boundary during `call`.
    pub fn panicked(&mut self, call: Call, message: &str) -> Status {
        self.fail(Failure::new(
            call,
            format_args!("panic: {message}; the instance is now in state Error"),
        ))
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, call: Call, on: bool, categories: &[&str]) -> Outcome {
        self.log.config.apply(on, categories).map_err(|name| {
            let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
            Failure::new(
                call,
                format_args!(
                    "unknown log category \"{name}\" (known: {})",
                    known.join(", ")
                ),
            )
        })?;
        Ok(Status::Ok)
    }

    /// Emits a message under `category` if enabled, formatting it only then.
    pub(crate) fn note(
        &self,
        status: Status,
        category: Category,
        message: impl FnOnce() -> String,
    ) {
        if self.log.enabled(category) {
            self.log.emit(status, category, &message());
        }
    }

    /// After every model call that computes values: each Real must be finite. Inputs and
    /// parameters are (the Set calls and state restores check them), so a NaN or infinity
    /// here is the model's, and it is reported as the call's failure instead of being
    /// handed to the host as a value.
    pub(crate) fn check_finite(&self, call: Call) -> Result<(), Failure> {
        match self.values.reals.iter().position(|x| !x.is_finite()) {
            None => Ok(()),
            Some(vr) => {
                let name = self
                    .vars
                    .get(model_description::VarType::Real, vr as u32)
                    .map_or("?", |s| s.var.name);
                Err(Failure::new(
                    call,
                    format_args!(
                        "the model computed {name} (vr {vr}) = {}, which is not a finite number",
                        self.values.reals[vr]
                    ),
                ))
            }
        }
    }

    /// `fmi2GetFMUstate`: the envelope bytes of the current state.
    pub fn save_state(&self, call: Call) -> Result<Vec<u8>, Failure> {
        fmu_state::encode(&self.guid, self.run, &self.values, &self.model)
            .map_err(|e| Failure::new(call, e))
    }

    /// Validates bytes claimed to be a state of this FMU (`fmi2DeSerializeFMUstate`,
    /// `fmi2SetFMUstate`).
    pub fn check_state(&self, call: Call, bytes: &[u8]) -> Result<(), Failure> {
        self.decode_state(bytes)
            .map(|_| ())
            .map_err(|e| Failure::new(call, e))
    }

    fn decode_state(&self, bytes: &[u8]) -> Result<fmu_state::Snapshot<M>, StateError> {
        fmu_state::checked(fmu_state::decode(bytes, &self.guid, M::description())?)
    }

    /// `fmi2SetFMUstate`: everything, including the state-machine state, becomes what it was
    /// when the state was taken.
    pub fn restore_state(&mut self, call: Call, bytes: &[u8]) -> Outcome {
        let snapshot = self
            .decode_state(bytes)
            .map_err(|e| Failure::new(call, e))?;
        self.run = snapshot.run;
        self.values = snapshot.values;
        self.model = snapshot.model;
        Ok(Status::Ok)
    }
}

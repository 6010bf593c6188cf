//! The contract between the generic FMI layer and one concrete model.
//!
//! A model is plain, safe Rust: it never sees a pointer. The layer owns the variable values
//! ([`Values`]), checks every call against the FMI state machine, the value references and
//! types against the model's declaration, rejects non-finite or out-of-range values naming
//! the variable, and calls the model only with validated data.

use model_description::{Boolean, Integer, ModelDescription, Real, Reals};
use serde::{Serialize, de::DeserializeOwned};
use std::ops::{Index, IndexMut};

/// The current value of every declared variable, indexed by value reference within each type
/// (the declaration keeps each type's value references dense, 0..n).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
}

impl Values {
    /// Every variable at its declared start value (0, 0 or false where none is declared), as
    /// the layer sets them at `fmi2Instantiate` and `fmi2Reset`.
    pub fn from_start_values(description: &ModelDescription) -> Self {
        use model_description::{Start, VarType};
        let mut values = Values {
            reals: vec![0.0; description.count(VarType::Real)],
            integers: vec![0; description.count(VarType::Integer)],
            booleans: vec![false; description.count(VarType::Boolean)],
        };
        // `get_mut`: a declaration with value references that are not dense is refused by
        // the layer at instantiation; here it just leaves the stray start value out.
        for v in description.variables {
            let i = v.vr as usize;
            match (v.ty, v.start) {
                (VarType::Real, Start::Real(x)) => values.reals.get_mut(i).map(|r| *r = x),
                (VarType::Integer, Start::Integer(n)) => values.integers.get_mut(i).map(|r| *r = n),
                (VarType::Boolean, Start::Boolean(b)) => values.booleans.get_mut(i).map(|r| *r = b),
                _ => None,
            };
        }
        values
    }
}

/// Typed access by the handles of [`model_description::variables!`]: `values[U_T]` is an
/// `f64`, `values[ELASTIC_JOINT]` a `bool`, `values[STATE]` a `[f64; 10]`, so an adaptor
/// can neither read a variable as the wrong type nor mistype a reference.
impl Index<Real> for Values {
    type Output = f64;
    #[inline]
    fn index(&self, r: Real) -> &f64 {
        &self.reals[r.0 as usize]
    }
}

impl IndexMut<Real> for Values {
    #[inline]
    fn index_mut(&mut self, r: Real) -> &mut f64 {
        &mut self.reals[r.0 as usize]
    }
}

impl Index<Integer> for Values {
    type Output = i32;
    #[inline]
    fn index(&self, r: Integer) -> &i32 {
        &self.integers[r.0 as usize]
    }
}

impl IndexMut<Integer> for Values {
    #[inline]
    fn index_mut(&mut self, r: Integer) -> &mut i32 {
        &mut self.integers[r.0 as usize]
    }
}

impl Index<Boolean> for Values {
    type Output = bool;
    #[inline]
    fn index(&self, r: Boolean) -> &bool {
        &self.booleans[r.0 as usize]
    }
}

impl IndexMut<Boolean> for Values {
    #[inline]
    fn index_mut(&mut self, r: Boolean) -> &mut bool {
        &mut self.booleans[r.0 as usize]
    }
}

impl<const N: usize> Index<Reals<N>> for Values {
    type Output = [f64; N];
    #[inline]
    fn index(&self, block: Reals<N>) -> &[f64; N] {
        let first = block.0 as usize;
        self.reals[first..first + N]
            .try_into()
            .expect("a block spans N values")
    }
}

impl<const N: usize> IndexMut<Reals<N>> for Values {
    #[inline]
    fn index_mut(&mut self, block: Reals<N>) -> &mut [f64; N] {
        let first = block.0 as usize;
        (&mut self.reals[first..first + N])
            .try_into()
            .expect("a block spans N values")
    }
}

/// Severity of a message the model sends to the host's logger.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// Informative event (category `logEvents`); shown only when debug logging is on.
    Event,
    /// Something the user should know (category `logStatusWarning`).
    Warning,
}

/// Where a model sends messages. The layer routes them to the host's logger with the right
/// category and status, honouring `fmi2SetDebugLogging`.
pub trait Log {
    fn log(&mut self, severity: Severity, message: &str);

    /// [`Log::log`] of a message that is formatted only if it will be delivered: in a
    /// step, write `log.log_fmt(Severity::Event, format_args!("…{t}…"))` rather than
    /// `log.log(…, &format!(…))`, so that a disabled category (`logEvents` is off unless
    /// the host turns debug logging on) costs no allocation. The layer's own `Log` filters;
    /// this default, for recorders in tests, delivers everything.
    fn log_fmt(&mut self, severity: Severity, message: std::fmt::Arguments<'_>) {
        match message.as_str() {
            Some(text) => self.log(severity, text),
            None => self.log(severity, &message.to_string()),
        }
    }
}

/// An error the model reports; the layer turns it into `fmi2Error` plus a log message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError(pub String);

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError(message.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// One FMU's behaviour. The layer calls these in the order the FMI 2.0 state machine allows.
///
/// The model's internal state (`Self`) is serialized with serde for `fmi2GetFMUstate` and
/// the serialize functions, so everything that influences the future of a run (integrator
/// state, noise generator, held samples, latched events) must live in `Self`.
pub trait FmuModel: Sized + Send + Serialize + DeserializeOwned + 'static {
    /// The model's declaration, from which modelDescription.xml and the GUID are generated.
    fn description() -> &'static ModelDescription;

    /// A model at its start values, before initialization (`fmi2Instantiate`, `fmi2Reset`).
    fn new() -> Self;

    /// `fmi2ExitInitializationMode`: validate the parameters and inputs in `values` (every
    /// Real is already known to be finite and within its declared min/max), set up the run at
    /// `start_time`, and write every output into `values`.
    ///
    /// It must be idempotent, a pure function of `values` and `start_time`: the layer also
    /// calls it when a host reads outputs during initialization mode, so that hosts which
    /// propagate initial values see the outputs the run will start from.
    fn initialize(
        &mut self,
        values: &mut Values,
        start_time: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;

    /// Recompute the outputs that depend directly on inputs, after the host set inputs at the
    /// current communication point. Called lazily by the layer before outputs are read.
    fn update_outputs(&mut self, values: &mut Values) -> Result<(), ModelError>;

    /// `fmi2DoStep`: advance from `t` to `t + h` (validated: finite, `h > 0`, `t` equal to the
    /// current time) with the inputs in `values` held, then write the outputs at `t + h`.
    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;

    /// A state restored from bytes (`fmi2DeSerializeFMUstate`, [`crate::decode_state`])
    /// has passed the envelope's checks and every variable's declared range, but the model's
    /// own fields came from the bytes too. Refuse what initialization could never have
    /// produced (a sensor clock past its rate bound, an integration step outside its range),
    /// so that a doctored state is an `fmi2Error`, not a step that runs for hours.
    fn check_restored(&self) -> Result<(), String> {
        Ok(())
    }
}

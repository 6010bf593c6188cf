//! A compiled co-simulation master for FMI 2.0 co-simulation FMUs: the master algorithm of
//! the Python runner (python/aerialarm/master.py), run through the FMUs' C ABI instead of
//! FMPy, for studies at the FMUs' own speed.
//!
//! [`Fmu::load`] unpacks and describes an archive (any FMI 2.0 CS FMU: the project's or a
//! user's controller; the `fmi` crate reads it), [`co_simulate`] runs one closed loop and
//! returns the runner's recording and verdict. The Python binding is `cosim_master_py`;
//! nothing here knows about Python.
//!
//! A crash inside a dlopened FMU takes the process with it: callers run FMUs they do not
//! trust in a child process (the Python runner does, for every foreign FMU).

mod error;
mod fmu;
mod instance;
mod log;
mod master;
mod value;

pub use error::{CallFailed, Error, ErrorKind};
pub use fmu::{Fmu, Kind, Variable, clear_cache};
pub use instance::Instance;
pub use log::{Message, Sink};
pub use master::{
    APPLIED, COLUMNS, CONTROL, DESIRED, DIVERGED_ATTITUDE, DIVERGED_POSITION_ERROR, EFFECTOR,
    MEASURED, Run, RunSpec, STATE, co_simulate, columns,
};
pub use value::{Start, Value, python_repr};

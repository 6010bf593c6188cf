//! Errors the caller can act on, with the texts the FMPy runner gives for the same cause.

use std::fmt;

/// What kind of mistake an [`Error`] reports; the Python binding maps `Fmu` to
/// `aerialarm.fmu.FmuError` and `Value` to `ValueError`, as the FMPy runner raises them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The FMU cannot be read, loaded, or refused a call (the message has its log).
    Fmu,
    /// A start value that cannot be given to the variable (e.g. NaN for an Integer).
    Value,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    pub kind: ErrorKind,
    pub message: String,
    /// The FMI status of the call that failed, when an FMI call did.
    pub status: Option<u32>,
}

impl Error {
    pub fn fmu(message: impl Into<String>) -> Self {
        Error {
            kind: ErrorKind::Fmu,
            message: message.into(),
            status: None,
        }
    }

    pub fn value(message: impl Into<String>) -> Self {
        Error {
            kind: ErrorKind::Value,
            message: message.into(),
            status: None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// An FMI function that returned a status above fmi2Warning.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CallFailed {
    pub function: &'static str,
    pub status: u32,
}

impl fmt::Display for CallFailed {
    /// FMPy's wording (`FMICallException`), so that verdicts read the same with either
    /// backend when the FMU logged no reason.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let label = match self.status {
            0 => "ok",
            1 => "warning",
            2 => "discard",
            3 => "error",
            4 => "fatal",
            _ => "illegal return code",
        };
        write!(
            f,
            "{} failed with status {} ({label}).",
            self.function, self.status
        )
    }
}

//! A logger for calling a model directly, without the FMI layer.

use fmi_export::{Log, Severity};

/// Collects what the model logs.
#[derive(Default)]
pub struct Recorder(pub Vec<(Severity, String)>);

impl Log for Recorder {
    fn log(&mut self, severity: Severity, message: &str) {
        self.0.push((severity, message.to_string()));
    }
}

impl Recorder {
    /// How many warnings were logged.
    pub fn warnings(&self) -> usize {
        self.0
            .iter()
            .filter(|(s, _)| *s == Severity::Warning)
            .count()
    }
}

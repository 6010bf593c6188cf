//! The runner's native backend (`cosim_master_py`, the Python extension of the compiled
//! master) is built with the FMUs, so that a checkout never runs an extension older than
//! its sources: run.sh and test.sh call `cargo run --release -p packaging`, and the package
//! loads the extension from this build when it runs from the checkout.
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::cargo::{cargo, parse_messages};

const PACKAGE: &str = "cosim_master_py";
const LIB_TARGET: &str = "_cosim_master";

/// `cargo build --release -p cosim_master_py`; returns the extension's `.so`.
///
/// PyO3 builds for the interpreter named by PYO3_PYTHON: the caller's when it sets one
/// (setup.py passes the interpreter pip runs), else the checkout's virtualenv's. Both name
/// the interpreter by its real path (a virtualenv's `python` is a link to it), so that
/// builds for virtualenvs of one interpreter agree and do not rebuild PyO3 for each other.
pub fn build(workspace: &Path) -> Result<PathBuf, String> {
    let mut command = Command::new(cargo());
    command
        .args([
            "build",
            "--release",
            "--message-format=json-render-diagnostics",
        ])
        .arg("--manifest-path")
        .arg(workspace.join("Cargo.toml"))
        .args(["-p", PACKAGE]);
    let venv_python = std::fs::canonicalize(workspace.join(".venv/bin/python"));
    if let (None, Ok(python)) = (std::env::var_os("PYO3_PYTHON"), venv_python) {
        command.env("PYO3_PYTHON", python);
    }
    let output = command
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let text = String::from_utf8_lossy(&output.stdout);
    let artifacts = parse_messages(text.lines().map(str::to_owned));
    if !output.status.success() || artifacts.success == Some(false) {
        return Err(format!(
            "cargo build --release -p {PACKAGE} failed ({})",
            output.status
        ));
    }
    artifacts
        .cdylibs
        .get(LIB_TARGET)
        .cloned()
        .ok_or_else(|| format!("{PACKAGE} built no cdylib {LIB_TARGET}"))
}

//! One co-simulation instance of an [`Fmu`], driven through the FMI 2.0 C ABI.
//!
//! The `fmi` crate's own instance type instantiates with fixed callbacks that send every
//! message to the process-wide `log` facade with a null `componentEnvironment` (so the
//! messages of concurrent runs, or of a run's two FMUs, cannot be told apart) and that
//! panic on a status outside FMI's enumeration (an abort inside a foreign FMU's call). The
//! master needs each FMU's messages for its errors and verdicts, so it instantiates through
//! the `fmi-sys` binding the `fmi` crate loads, with its own callbacks (`log.rs`).
//!
//! Setup errors are [`Error`]s worded as the FMPy runner's `Fmu` words them: the model,
//! the call, FMPy's status text and what the FMU logged meanwhile.

use std::ffi::CString;
use std::sync::Arc;

use fmi_sys::fmi2 as ffi;

use crate::error::{CallFailed, Error};
use crate::fmu::{Fmu, Kind};
use crate::log::{Sink, cosim_master_log};
use crate::value::{Start, python_repr};

pub struct Instance {
    fmu: Arc<Fmu>,
    binding: ffi::Fmi2Binding,
    component: ffi::fmi2Component,
    /// Where the FMU's logger calls land: boxed, so its address (the FMU's
    /// componentEnvironment) stays put; dropped only after fmi2FreeInstance.
    sink: Box<Sink>,
    /// FMI 2.0 lets an FMU keep the pointer to its callbacks for its whole life.
    _callbacks: Box<ffi::fmi2CallbackFunctions>,
}

/// Returns `CallFailed` for a status above fmi2Warning, as FMPy raises for it.
fn check(function: &'static str, status: ffi::fmi2Status) -> Result<(), CallFailed> {
    if status > ffi::fmi2Status_fmi2Warning {
        Err(CallFailed { function, status })
    } else {
        Ok(())
    }
}

/// The library functions the master calls: checked once at load, so that a library
/// lacking one is an error naming it instead of a panic in the middle of a run.
fn missing_function(b: &ffi::Fmi2Binding) -> Option<&'static str> {
    [
        ("fmi2Instantiate", b.fmi2Instantiate.is_err()),
        ("fmi2FreeInstance", b.fmi2FreeInstance.is_err()),
        ("fmi2SetupExperiment", b.fmi2SetupExperiment.is_err()),
        (
            "fmi2EnterInitializationMode",
            b.fmi2EnterInitializationMode.is_err(),
        ),
        (
            "fmi2ExitInitializationMode",
            b.fmi2ExitInitializationMode.is_err(),
        ),
        ("fmi2Terminate", b.fmi2Terminate.is_err()),
        ("fmi2GetReal", b.fmi2GetReal.is_err()),
        ("fmi2SetReal", b.fmi2SetReal.is_err()),
        ("fmi2SetInteger", b.fmi2SetInteger.is_err()),
        ("fmi2SetBoolean", b.fmi2SetBoolean.is_err()),
        ("fmi2DoStep", b.fmi2DoStep.is_err()),
    ]
    .into_iter()
    .find_map(|(name, missing)| missing.then_some(name))
}

impl Instance {
    /// Instantiates, sets up the experiment (start 0, `stop_time`), sets the start values
    /// in order and enters initialization mode; with `initialize` it also leaves it.
    pub fn new(
        fmu: Arc<Fmu>,
        instance_name: &str,
        starts: &[Start],
        stop_time: f64,
        initialize: bool,
    ) -> Result<Instance, Error> {
        let binding = fmu.binding()?;
        if let Some(name) = missing_function(&binding) {
            return Err(Error::fmu(format!(
                "{}: its library does not export {name}",
                fmu.model_name
            )));
        }
        let name = CString::new(instance_name)
            .map_err(|_| Error::value("an instance name contains a NUL byte"))?;
        let sink = Box::<Sink>::default();
        let callbacks = Box::new(ffi::fmi2CallbackFunctions {
            logger: Some(cosim_master_log),
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: (&*sink as *const Sink).cast_mut().cast(),
        });
        // SAFETY: the strings and the callbacks outlive the call (the callbacks and the
        // sink live in the returned Instance until after fmi2FreeInstance).
        let component = unsafe {
            binding.fmi2Instantiate(
                name.as_ptr(),
                ffi::fmi2Type_fmi2CoSimulation,
                fmu.guid.as_ptr(),
                fmu.resource_location.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            let logged = sink.texts_since(0);
            return Err(failed(
                &fmu.model_name,
                "fmi2Instantiate",
                Err("Failed to instantiate model"),
                &logged,
            ));
        }
        let mut instance = Instance {
            fmu,
            binding,
            component,
            sink,
            _callbacks: callbacks,
        };
        instance.set_up(starts, stop_time)?;
        if initialize {
            instance.exit_initialization()?;
        }
        Ok(instance)
    }

    fn set_up(&mut self, starts: &[Start], stop_time: f64) -> Result<(), Error> {
        let before = self.sink.len();
        // SAFETY: a live component of this binding.
        let status = unsafe {
            self.binding
                .fmi2SetupExperiment(self.component, 0, 0.0, 0.0, 1, stop_time)
        };
        let result = check("fmi2SetupExperiment", status);
        self.checked("fmi2SetupExperiment".into(), before, result)?;
        self.set(starts)?;
        let before = self.sink.len();
        // SAFETY: as above.
        let status = unsafe { self.binding.fmi2EnterInitializationMode(self.component) };
        let result = check("fmi2EnterInitializationMode", status);
        self.checked("fmi2EnterInitializationMode".into(), before, result)
    }

    pub fn exit_initialization(&mut self) -> Result<(), Error> {
        let before = self.sink.len();
        // SAFETY: a live component of this binding.
        let status = unsafe { self.binding.fmi2ExitInitializationMode(self.component) };
        let result = check("fmi2ExitInitializationMode", status);
        self.checked("fmi2ExitInitializationMode".into(), before, result)
    }

    /// Sets each start value by name, one FMI call per variable, converted to its type.
    pub fn set(&mut self, starts: &[Start]) -> Result<(), Error> {
        for start in starts {
            let variable = self.fmu.variable(&start.name)?;
            let vr = [variable.value_reference];
            let name = &start.name;
            let before = self.sink.len();
            let (what, result) = match variable.kind {
                Kind::Real => {
                    let x = start.value.as_real();
                    let what = format!("fmi2SetReal({name} = {})", python_repr(x));
                    (what, self.set_real(&vr, &[x]))
                }
                Kind::Integer => {
                    let i = start.value.as_integer(name)?;
                    let what = format!("fmi2SetInteger({name} = {i})");
                    // SAFETY: one value reference, one value.
                    let status = unsafe {
                        self.binding
                            .fmi2SetInteger(self.component, vr.as_ptr(), 1, &i)
                    };
                    (what, check("fmi2SetInteger", status))
                }
                Kind::Boolean => {
                    let b = start.value.as_boolean();
                    let what = format!(
                        "fmi2SetBoolean({name} = {})",
                        if b { "True" } else { "False" }
                    );
                    let value = ffi::fmi2Boolean::from(b);
                    // SAFETY: one value reference, one value.
                    let status = unsafe {
                        self.binding
                            .fmi2SetBoolean(self.component, vr.as_ptr(), 1, &value)
                    };
                    (what, check("fmi2SetBoolean", status))
                }
                kind => {
                    return Err(Error::fmu(format!(
                        "{}: {name} has the unsupported type {}",
                        self.fmu.model_name,
                        kind.name()
                    )));
                }
            };
            self.checked(what, before, result)?;
        }
        Ok(())
    }

    /// `Err` with the runner's wording if `result` failed: the reason is what the FMU
    /// logged since `before` (its message count when the call began), as the runner's
    /// `Fmu._call` reports it.
    fn checked(
        &self,
        what: String,
        before: usize,
        result: Result<(), CallFailed>,
    ) -> Result<(), Error> {
        result.map_err(|call| {
            failed(
                &self.fmu.model_name,
                &what,
                Ok(call),
                &self.sink.texts_since(before),
            )
        })
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallFailed> {
        debug_assert_eq!(vrs.len(), values.len());
        let n = vrs.len().min(values.len());
        // SAFETY: both slices hold at least n elements.
        let status = unsafe {
            self.binding
                .fmi2SetReal(self.component, vrs.as_ptr(), n, values.as_ptr())
        };
        check("fmi2SetReal", status)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), CallFailed> {
        debug_assert_eq!(vrs.len(), values.len());
        let n = vrs.len().min(values.len());
        // SAFETY: both slices hold at least n elements; the FMU writes n values.
        let status = unsafe {
            self.binding
                .fmi2GetReal(self.component, vrs.as_ptr(), n, values.as_mut_ptr())
        };
        check("fmi2GetReal", status)
    }

    /// One communication step from `t` by `h` (noSetFMUStatePriorToCurrentPoint true, as
    /// FMPy's default).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), CallFailed> {
        // SAFETY: a live component of this binding.
        let status = unsafe { self.binding.fmi2DoStep(self.component, t, h, 1) };
        check("fmi2DoStep", status)
    }

    /// The texts of every message the FMU has logged so far.
    pub fn messages(&self) -> Vec<String> {
        self.sink.texts_since(0)
    }

    pub fn fmu(&self) -> &Fmu {
        &self.fmu
    }
}

/// The runner's error text: `model: call failed: logged; …`, or, when the FMU logged
/// nothing, `model: call failed (FMPy's status text); the FMU logged no reason`.
fn failed(model: &str, what: &str, call: Result<CallFailed, &str>, logged: &[String]) -> Error {
    let logged: Vec<&str> = logged
        .iter()
        .map(String::as_str)
        .filter(|m| !m.is_empty())
        .collect();
    let status = call.ok().map(|c| c.status);
    let message = if logged.is_empty() {
        let reason = match call {
            Ok(call) => call.to_string(),
            Err(reason) => reason.to_string(),
        };
        format!("{model}: {what} failed ({reason}); the FMU logged no reason")
    } else {
        format!("{model}: {what} failed: {}", logged.join("; "))
    };
    Error {
        status,
        ..Error::fmu(message)
    }
}

impl Drop for Instance {
    /// Terminates (a refusal, e.g. after an fmi2Error, is expected and ignored) and frees
    /// the instance, as the runner's `Fmu.free` does.
    fn drop(&mut self) {
        // SAFETY: the component is live and freed exactly once, here; the sink and the
        // callbacks are dropped after this function returns.
        unsafe {
            self.binding.fmi2Terminate(self.component);
            self.binding.fmi2FreeInstance(self.component);
        }
    }
}

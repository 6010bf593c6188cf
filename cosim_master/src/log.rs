//! The messages an FMU instance logs, kept with that instance.
//!
//! Every instance gets its own [`Sink`], passed to the FMU as FMI's `componentEnvironment`:
//! the FMU hands it back with each message, so a run's plant and controller messages never
//! mix with each other's or with another run's (a global logger could only tell them apart
//! by instance name). The variadic formatting is done in C (`logger.c`).

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::Mutex;

use fmi_sys::fmi2 as ffi;

/// One logger call of an FMU: its status, category and the formatted message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    pub status: i32,
    pub category: String,
    pub text: String,
}

/// The messages of one instance, in the order the FMU logged them. A mutex, not a
/// `RefCell`, because an FMU may log from a thread of its own.
#[derive(Debug, Default)]
pub struct Sink {
    messages: Mutex<Vec<Message>>,
}

impl Sink {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Message>> {
        // A panic while holding the lock cannot leave the list half-written (push is the
        // only mutation), so a poisoned lock is still a valid list.
        self.messages.lock().unwrap_or_else(|e| e.into_inner())
    }

    pub fn push(&self, message: Message) {
        self.lock().push(message);
    }

    /// How many messages have been logged so far.
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The texts of the messages logged since the first `from`.
    pub fn texts_since(&self, from: usize) -> Vec<String> {
        self.lock()
            .iter()
            .skip(from)
            .map(|m| m.text.clone())
            .collect()
    }

    /// Every message so far.
    pub fn messages(&self) -> Vec<Message> {
        self.lock().clone()
    }
}

unsafe extern "C" {
    /// The logger callback (`logger.c`): formats the message and calls
    /// [`cosim_master_log_sink`].
    pub fn cosim_master_log(
        environment: ffi::fmi2ComponentEnvironment,
        instance_name: ffi::fmi2String,
        status: ffi::fmi2Status,
        category: ffi::fmi2String,
        message: ffi::fmi2String,
        ...
    );
}

/// Lossy, so that an FMU's message in another encoding still reaches the user.
///
/// # Safety
/// `text` is null or a NUL-terminated string valid for the call.
unsafe fn text(text: *const c_char) -> String {
    if text.is_null() {
        return String::new();
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(text) }
        .to_string_lossy()
        .into_owned()
}

/// Receives one formatted message from `logger.c`. Called by foreign code, so it never
/// unwinds: a panic here (none is expected) drops the message instead of aborting.
#[unsafe(no_mangle)]
extern "C" fn cosim_master_log_sink(
    environment: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if environment.is_null() {
            return; // an FMU that lost its environment: nowhere to put the message
        }
        // SAFETY: the master sets componentEnvironment to a `Sink` it keeps alive until
        // after fmi2FreeInstance (instance.rs); the strings are valid for this call.
        let sink = unsafe { &*(environment as *const Sink) };
        sink.push(Message {
            status,
            category: unsafe { text(category) },
            text: unsafe { text(message) },
        });
    });
}

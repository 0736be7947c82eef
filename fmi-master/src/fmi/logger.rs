//! Logging: the FMU's messages, with instance name, status and category, forwarded to a Rust sink.
//!
//! FMI 2.0's logger is a variadic printf-style C function. Stable Rust cannot define one, so the
//! function handed to the FMU is a tiny C shim (`logger_shim.c`, compiled by `build.rs`) that
//! formats the message with `vsnprintf` and calls [`receive`] with the finished text. The FMU's
//! `#<type><vr>#` variable references are passed on unchanged.
//!
//! FMI 3.0's `fmi3LogMessageCallback` takes the finished message and no instance name: it is
//! [`receive3`], which names the message after the instance the environment belongs to. Both
//! end in the same sink, with the same record of the last reason.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::{Arc, Mutex};

use super::Status;
use super::binary::{LogMessage3Fn, LoggerFn};

/// One message logged by an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    /// The instance that logged it.
    pub instance: String,
    /// The status the FMU attached.
    pub status: Status,
    /// The log category (e.g. `logStatusError`).
    pub category: String,
    /// The formatted message.
    pub message: String,
}

impl std::fmt::Display for LogMessage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} [{}] {}: {}",
            self.instance, self.category, self.status, self.message
        )
    }
}

/// Where FMU messages go. Implementations must be cheap and must not panic.
pub trait LogSink: Send + Sync {
    /// Receives one message.
    fn log(&self, message: &LogMessage);
}

/// Prints messages to standard error: all of them when `verbose`, else only warnings (a
/// message with status Discard, Error or Fatal is quoted by the error that stops the run, so it
/// is not printed twice).
#[derive(Debug, Clone, Copy, Default)]
pub struct StderrSink {
    /// Print fmi2OK messages too.
    pub verbose: bool,
}

impl LogSink for StderrSink {
    fn log(&self, message: &LogMessage) {
        if self.verbose || message.status == Status::Warning {
            eprintln!("{message}");
        }
    }
}

/// Keeps every message in memory (tests, or callers that want to show them later).
#[derive(Debug, Default)]
pub struct CollectingSink {
    messages: Mutex<Vec<LogMessage>>,
}

impl CollectingSink {
    /// A copy of the messages received so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.messages
            .lock()
            .map(|m| m.clone())
            .unwrap_or_else(|p| p.into_inner().clone())
    }
}

impl LogSink for CollectingSink {
    fn log(&self, message: &LogMessage) {
        let mut messages = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        messages.push(message.clone());
    }
}

/// Discards every message.
#[derive(Debug, Clone, Copy, Default)]
pub struct NullSink;

impl LogSink for NullSink {
    fn log(&self, _message: &LogMessage) {}
}

type SinkFn = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// The component environment handed to the FMU. Layout contract with the C shim: `sink_fn` first.
#[repr(C)]
pub(crate) struct LogEnvironment {
    sink_fn: SinkFn,
    sink: Arc<dyn LogSink>,
    /// The instance's name, for FMI 3.0 messages (which do not carry it).
    instance: String,
    /// The last message with a status other than OK (the FMU's reason for a failure), else the
    /// last message.
    last: Mutex<Option<LogMessage>>,
}

impl LogEnvironment {
    pub(crate) fn new(sink: Arc<dyn LogSink>, instance: &str) -> Box<LogEnvironment> {
        Box::new(LogEnvironment {
            sink_fn: receive,
            sink,
            instance: instance.to_string(),
            last: Mutex::new(None),
        })
    }

    /// The last message worth quoting as a reason (see the field).
    pub(crate) fn last_message(&self) -> Option<LogMessage> {
        self.last.lock().unwrap_or_else(|p| p.into_inner()).clone()
    }
}

unsafe extern "C" {
    fn harness_fmi2_logger(
        env: *mut c_void,
        instance_name: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn harness_fmi2_allocate(count: usize, size: usize) -> *mut c_void;
    fn harness_fmi2_free(pointer: *mut c_void);
}

/// The logger to put into `fmi2CallbackFunctions` (the C shim).
pub(crate) fn logger_function() -> LoggerFn {
    harness_fmi2_logger
}

/// The memory callbacks to put into `fmi2CallbackFunctions` (calloc / free).
pub(crate) fn memory_functions() -> (
    unsafe extern "C" fn(usize, usize) -> *mut c_void,
    unsafe extern "C" fn(*mut c_void),
) {
    (harness_fmi2_allocate, harness_fmi2_free)
}

fn text(pointer: *const c_char) -> String {
    if pointer.is_null() {
        return String::new();
    }
    // SAFETY: the FMU passes NUL-terminated strings; the shim always passes its own buffer.
    unsafe { CStr::from_ptr(pointer) }
        .to_string_lossy()
        .into_owned()
}

/// Called by the C shim with the formatted message. Never unwinds into C.
unsafe extern "C" fn receive(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: `env` is the `LogEnvironment` we passed as componentEnvironment; it outlives
        // the instance (freed after fmi2FreeInstance).
        let environment = unsafe { &*(env as *const LogEnvironment) };
        environment.deliver(LogMessage {
            instance: text(instance_name),
            status: Status::from_raw(status),
            category: text(category),
            message: text(message),
        });
    }));
}

impl LogEnvironment {
    fn deliver(&self, entry: LogMessage) {
        self.sink.log(&entry);
        let mut last = self.last.lock().unwrap_or_else(|p| p.into_inner());
        let keep_previous =
            entry.status == Status::Ok && last.as_ref().is_some_and(|m| m.status != Status::Ok);
        if !keep_previous {
            *last = Some(entry);
        }
    }
}

/// The `fmi3LogMessageCallback` to pass to fmi3InstantiateCoSimulation.
pub(crate) fn log_message3_function() -> LogMessage3Fn {
    receive3
}

/// FMI 3.0's logger: the message as the FMU formatted it. Never unwinds into C.
unsafe extern "C" fn receive3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: `env` is the `LogEnvironment` we passed as instanceEnvironment; it outlives
        // the instance (freed after fmi3FreeInstance).
        let environment = unsafe { &*(env as *const LogEnvironment) };
        environment.deliver(LogMessage {
            instance: environment.instance.clone(),
            status: Status::from_raw3(status),
            category: text(category),
            message: text(message),
        });
    }));
}

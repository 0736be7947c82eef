//! A logger callback that records every message of an instance, so tests see what an importer sees.

use fmi_export::abi::*;
use std::ffi::{CStr, c_char};
use std::sync::Mutex;

/// One logged message.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// The status the FMU logged it with.
    pub status: fmi2Status,
    /// The log category.
    pub category: String,
    /// The text.
    pub text: String,
}

/// The messages of one instance; its address is the instance's `componentEnvironment`.
pub type Log = Mutex<Vec<Message>>;

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    // SAFETY: as `record_in`'s contract, which the FMU's logger calls meet.
    unsafe { record_in(env, status, category, message) }
}

/// Appends one message to the [`Log`] at `env` (nothing if `env` is NULL).
///
/// # Safety
/// `env` is NULL or the address of a live [`Log`]; `category` and `message` are NULL or
/// NUL-terminated.
pub(crate) unsafe fn record_in(
    env: *mut std::ffi::c_void,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: the environment is the address of a `Log` that outlives the instance (see `Instance`).
    let log = unsafe { &*(env as *const Log) };
    if let Ok(mut v) = log.lock() {
        v.push(Message {
            status,
            category: text(category),
            text: text(message),
        });
    }
}

/// The recording logger as the variadic FMI logger type. The FMUs pass no variadic arguments (their
/// messages are preformatted), and on x86-64 System V a non-variadic callee reads the fixed arguments
/// exactly as a variadic one would, so this cast is sound for these calls.
pub fn recording_logger() -> fmi2CallbackLogger {
    type Plain = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: see the doc comment.
    Some(unsafe { std::mem::transmute::<Plain, Variadic>(record as Plain) })
}

//! The generic bodies of the 34 exported functions: turn raw pointers into Rust references and slices
//! (null, alignment and identity checks), apply the one state guard, contain panics, and hand over to
//! [`Instance`]. [`crate::export_fmi2!`] generates one `#[no_mangle] extern "C"` function per body.
//!
//! # Safety
//! Every function here is `unsafe` for the same reason: the caller (the importer) must pass pointers that
//! are either NULL or valid for the lengths it gives, as the FMI standard requires of it. Everything that
//! can be checked is checked: NULL, alignment, that an `fmi2Component` was made by this FMU (a magic
//! number in the first word), and that an `fmi2FMUstate` is one the instance made and has not freed
//! (a registry of live states per instance, consulted before the pointer is read).

use crate::abi::*;
use crate::description::Described;
use crate::fmu_state::{SNAPSHOT_MAGIC, Snapshot};
use crate::instance::{CallResult, INSTANCE_MAGIC, Instance};
use crate::lifecycle::Call;
use crate::logging::{CategoryFilter, Logger};
use crate::model::{Experiment, Model, ModelError};
use crate::state_calls;
use crate::status::Status;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

const CO_SIMULATION: fmi2Type = 1;

pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, if `c` is a live instance of this FMU.
pub(crate) unsafe fn instance_mut<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    let p = c as *mut Instance<M>;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    // SAFETY: non-null and aligned; the importer passes what fmi2Instantiate returned. The magic word
    // (first field, repr(C)) rejects freed instances and foreign pointers in the common cases.
    let instance = unsafe { &mut *p };
    (instance.magic == INSTANCE_MAGIC).then_some(instance)
}

/// The snapshot behind `s`, if `s` is a live FMU state that `instance` made. The address is looked up
/// in the instance's registry before anything is read through it, so a foreign, freed or garbage
/// pointer is an error, never a read.
pub(crate) fn owned_snapshot<'a, M: Model>(
    instance: &Instance<M>,
    s: fmi2FMUstate,
) -> Result<&'a mut Snapshot<M>, ModelError> {
    if s.is_null() {
        return Err(ModelError::error("argument FMUstate is NULL"));
    }
    if !instance.fmu_states.contains(&(s as usize)) {
        return Err(foreign_state());
    }
    // SAFETY: registered addresses are live boxes of Snapshot<M> (see `register_state`).
    let snapshot = unsafe { &mut *(s as *mut Snapshot<M>) };
    if snapshot.magic == SNAPSHOT_MAGIC {
        Ok(snapshot)
    } else {
        Err(foreign_state())
    }
}

/// A new FMU state owned by `instance`.
pub(crate) fn register_state<M: Model>(
    instance: &mut Instance<M>,
    snapshot: Snapshot<M>,
) -> fmi2FMUstate {
    let state = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
    instance.fmu_states.insert(state as usize);
    state
}

/// The `fmi2FMUstate*` argument of get, free and deserialize. An importer that passes the state itself
/// instead of a pointer to it gets an error naming the mistake, and nothing is read through it.
pub(crate) fn state_slot<'a, M: Model>(
    instance: &Instance<M>,
    slot: *mut fmi2FMUstate,
) -> Result<&'a mut fmi2FMUstate, ModelError> {
    if instance.fmu_states.contains(&(slot as usize)) {
        return Err(ModelError::error(
            "argument FMUstate* is an FMUstate of this instance, not a pointer to one: pass &state",
        ));
    }
    // SAFETY: the importer passes a pointer to its fmi2FMUstate variable, as the standard requires.
    unsafe { output_ref(slot, "FMUstate") }
}

/// Run `body` on the instance behind `c` after the state guard of `call`, containing panics. Failures
/// are logged through the instance's logger and move it to the error state where the standard says so.
unsafe fn guarded<M: Model>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { guarded_in(c, call.c_name(), |state| call.check(state), body) }.code()
}

/// The guard of both FMI versions: the instance behind `c` if it is a live instance of this FMU
/// (else Error, nothing read), `check` of its lifecycle state, then `body`, with panics contained;
/// a refusal or failure is logged as from `function` and moves the instance to the error state
/// where the standard says so.
///
/// # Safety
/// See the module documentation.
pub(crate) unsafe fn guarded_in<M: Model>(
    c: *mut std::ffi::c_void,
    function: &'static str,
    check: impl FnOnce(crate::lifecycle::Lifecycle) -> Result<(), String>,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see the module documentation.
        let Some(instance) = (unsafe { instance_mut::<M>(c) }) else {
            return Status::Error;
        };
        if let Err(message) = check(instance.lifecycle()) {
            return instance.fail_in(function, &ModelError::error(message));
        }
        match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
            Ok(Ok(status)) => status,
            Ok(Err(failure)) => instance.fail_in(function, &failure),
            Err(payload) => instance.fail_in(
                function,
                &ModelError::error(format!(
                    "internal error, the model panicked: {}",
                    panic_text(&*payload)
                )),
            ),
        }
    }));
    outcome.unwrap_or(Status::Error)
}

pub(crate) unsafe fn input_slice<'a, T>(
    ptr: *const T,
    n: usize,
    name: &str,
) -> Result<&'a [T], ModelError> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(ModelError::error(format!(
            "argument {name} is NULL but its length is {n}"
        )));
    }
    if !ptr.is_aligned() {
        return Err(ModelError::error(format!("argument {name} is not aligned")));
    }
    // SAFETY: non-null, aligned, and the importer guarantees n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

pub(crate) unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    n: usize,
    name: &str,
) -> Result<&'a mut [T], ModelError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(ModelError::error(format!(
            "argument {name} is NULL but its length is {n}"
        )));
    }
    if !ptr.is_aligned() {
        return Err(ModelError::error(format!("argument {name} is not aligned")));
    }
    // SAFETY: non-null, aligned, and the importer guarantees n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

pub(crate) unsafe fn output_ref<'a, T>(ptr: *mut T, name: &str) -> Result<&'a mut T, ModelError> {
    // SAFETY: forwarded.
    Ok(&mut unsafe { output_slice(ptr, 1, name) }?[0])
}

pub(crate) unsafe fn c_str<'a>(ptr: *const c_char, name: &str) -> Result<&'a str, ModelError> {
    if ptr.is_null() {
        return Err(ModelError::error(format!("argument {name} is NULL")));
    }
    // SAFETY: the importer passes NUL-terminated strings.
    unsafe { CStr::from_ptr(ptr) }
        .to_str()
        .map_err(|_| ModelError::error(format!("argument {name} is not valid UTF-8")))
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Parse the `fmuResourceLocation` URI: `file:///abs`, `file:/abs` or `file://localhost/abs`,
/// percent-encoded. Returns the folder.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://localhost/")
        .or_else(|| uri.strip_prefix("file:///"))
        .or_else(|| uri.strip_prefix("file:/").filter(|r| !r.starts_with('/')))
        .ok_or_else(|| {
            format!("resource location \"{uri}\" is not a local file URI (file:///path, file:/path or file://localhost/path)")
        })?;
    let mut bytes = Vec::with_capacity(rest.len() + 1);
    bytes.push(b'/');
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' {
            let hex = raw
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| {
                    format!("resource location \"{uri}\" has a bad percent escape at byte {i}")
                })?;
            bytes.push(hex);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(bytes)
        .map_err(|_| format!("resource location \"{uri}\" is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(path))
}

/// `fmi2Instantiate`. `description` is called inside the panic guard (it builds the description on
/// first use). Returns NULL, after logging why, for a NULL name or callbacks, a wrong fmuType or GUID.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    description: impl FnOnce() -> &'static Described<M>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| -> fmi2Component {
        if functions.is_null() || !functions.is_aligned() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, aligned; the importer passes a valid callback struct.
        let callbacks = unsafe { *functions };
        // SAFETY: see the module documentation.
        let name = unsafe { c_str(instance_name, "instanceName") };
        let logger = Logger::new(
            callbacks.logger,
            callbacks.component_environment,
            name.as_ref().map_or("", |n| n),
            CategoryFilter::at_instantiation(logging_on != FMI2_FALSE),
        );
        let made = (|| {
            let description = catch_unwind(AssertUnwindSafe(description)).map_err(|p| {
                format!(
                    "internal error building the model description: {}",
                    panic_text(&*p)
                )
            })?;
            name.map_err(|e| e.message)?;
            // SAFETY: see the module documentation.
            unsafe { check_identity(description, fmu_type, fmu_guid) }?;
            // SAFETY: see the module documentation.
            let resource_dir = unsafe { resource_dir(fmu_resource_location, &logger) }?;
            create(description, &logger, resource_dir)
        })();
        made.unwrap_or_else(|message| {
            logger.log(Status::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        })
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// The importer asks for co-simulation and for the GUID of this build's modelDescription.
unsafe fn check_identity<M>(
    description: &Described<M>,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
) -> Result<(), String> {
    if fmu_type != CO_SIMULATION {
        return Err(format!(
            "fmuType {fmu_type} requested, but {} supports co-simulation only (fmuType must be \
             fmi2CoSimulation = 1)",
            description.info.model_identifier
        ));
    }
    // SAFETY: see the module documentation.
    let guid = unsafe { c_str(fmu_guid, "fmuGUID") }.map_err(|e| e.message)?;
    if guid != description.guid() {
        return Err(format!(
            "GUID {guid} does not match this binary's GUID {}: the modelDescription.xml and the \
             library come from different builds",
            description.guid()
        ));
    }
    Ok(())
}

/// The resource folder of `fmuResourceLocation`: None for NULL or empty, and (with a warning) for a
/// URI that is not a local file.
unsafe fn resource_dir(location: fmi2String, logger: &Logger) -> Result<Option<PathBuf>, String> {
    if location.is_null() {
        return Ok(None);
    }
    // SAFETY: see the module documentation.
    match unsafe { c_str(location, "fmuResourceLocation") }.map_err(|e| e.message)? {
        "" => Ok(None),
        uri => match resource_dir_from_uri(uri) {
            Ok(dir) => Ok(Some(dir)),
            Err(e) => {
                logger.log(
                    Status::Warning,
                    &format!("fmi2Instantiate: {e}; resources are unavailable"),
                );
                Ok(None)
            }
        },
    }
}

/// A new boxed instance, as the `fmi2Component` handed to the importer.
fn create<M: Model>(
    description: &'static Described<M>,
    logger: &Logger,
    resource_dir: Option<PathBuf>,
) -> Result<fmi2Component, String> {
    let (instance, _) =
        Instance::new(description, logger.clone(), resource_dir).map_err(|e| e.message)?;
    instance.logger.log_in(
        crate::logging::Category::Events,
        Status::Ok,
        &format!(
            "fmi2Instantiate: instance of {} created",
            description.info.model_identifier
        ),
    );
    Ok(Box::into_raw(Box::new(instance)) as fmi2Component)
}

/// `fmi2FreeInstance`: NULL is ignored.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see the module documentation.
        let Some(instance) = (unsafe { instance_mut::<M>(c) }) else {
            return;
        };
        if let Err(message) = Call::FreeInstance.check(instance.lifecycle()) {
            instance.fail(Call::FreeInstance, &ModelError::error(message));
            return;
        }
        instance.magic = 0;
        // SAFETY: c came from Box::into_raw in instantiate and is live (magic checked), freed once.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    }));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetDebugLogging, |i| {
            let raw = input_slice(categories, n_categories, "categories")?;
            let names = raw
                .iter()
                .enumerate()
                .map(|(k, p)| c_str(*p, &format!("categories[{k}]")))
                .collect::<Result<Vec<&str>, _>>()?;
            i.set_debug_logging(logging_on != FMI2_FALSE, &names)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let experiment = Experiment {
        tolerance: (tolerance_defined != FMI2_FALSE).then_some(tolerance),
        start_time,
        stop_time: (stop_time_defined != FMI2_FALSE).then_some(stop_time),
    };
    unsafe { guarded::<M>(c, Call::SetupExperiment, |i| i.setup_experiment(experiment)) }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::EnterInitializationMode, |i| {
            i.enter_initialization()
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::ExitInitializationMode, |i| i.exit_initialization()) }
}

/// `fmi2Terminate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::Terminate, |i| i.terminate()) }
}

/// `fmi2Reset`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::Reset, |i| i.reset()) }
}

/// `fmi2GetReal`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetReal, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let out = output_slice(value, nvr, "value")?;
            i.get_real(vr, out)
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetInteger, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let out = output_slice(value, nvr, "value")?;
            i.get_integer(vr, out)
        })
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetBoolean, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let out = output_slice(value, nvr, "value")?;
            let mut values = vec![false; nvr];
            let status = i.get_boolean(vr, &mut values)?;
            for (o, b) in out.iter_mut().zip(values) {
                *o = if b { FMI2_TRUE } else { FMI2_FALSE };
            }
            Ok(status)
        })
    }
}

/// `fmi2GetString`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetString, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let out = output_slice(value, nvr, "value")?;
            let (status, pointers) = i.get_string(vr)?;
            out.copy_from_slice(&pointers);
            Ok(status)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetReal, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let values = input_slice(value, nvr, "value")?;
            i.set_real(vr, values)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetInteger, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let values = input_slice(value, nvr, "value")?;
            i.set_integer(vr, values)
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetBoolean, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let values: Vec<bool> = input_slice(value, nvr, "value")?
                .iter()
                .map(|b| *b != FMI2_FALSE)
                .collect();
            i.set_boolean(vr, &values)
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetString, |i| {
            let vr = input_slice(vr, nvr, "vr")?;
            let values = input_slice(value, nvr, "value")?
                .iter()
                .enumerate()
                .map(|(k, p)| c_str(*p, &format!("value[{k}]")).map(str::to_owned))
                .collect::<Result<Vec<String>, _>>()?;
            i.set_string(vr, values)
        })
    }
}

pub(crate) fn foreign_state() -> ModelError {
    ModelError::error("the FMUstate was not made by this FMU or was already freed")
}

/// `fmi2GetFMUstate`: a new state if `*state` is NULL, else overwrites the state it points to.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::GetFMUstate, |i| state_calls::get(i, state)) }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::SetFMUstate, |i| state_calls::set(i, state)) }
}

/// `fmi2FreeFMUstate`: sets `*state` to NULL; NULL or `*state == NULL` is a no-op.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { guarded::<M>(c, Call::FreeFMUstate, |i| state_calls::free(i, state)) }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SerializedFMUstateSize, |i| {
            state_calls::serialized_size(i, state, size)
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be what `fmi2SerializedFMUstateSize` returned.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SerializeFMUstate, |i| {
            state_calls::serialize(
                i,
                state,
                bytes as *mut u8,
                size,
                "fmi2SerializedFMUstateSize",
            )
        })
    }
}

/// `fmi2DeSerializeFMUstate`: a checked buffer becomes a new FMU state (or overwrites `*state`).
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::DeSerializeFMUstate, |i| {
            state_calls::deserialize(i, bytes as *const u8, size, state)
        })
    }
}

/// `fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative = false).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetDirectionalDerivative, |_| {
            Err(ModelError::error(
                "not supported: this FMU declares providesDirectionalDerivative=\"false\"",
            ))
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs = false).
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_real_input_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::SetRealInputDerivatives, |_| {
            Err(ModelError::error(
                "not supported: this FMU declares canInterpolateInputs=\"false\"",
            ))
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetRealOutputDerivatives, |_| {
            Err(ModelError::error(
                "not supported: this FMU declares maxOutputDerivativeOrder=\"0\"",
            ))
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::DoStep, |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: only legal while an asynchronous step runs, which never happens here.
///
/// # Safety
/// See the module documentation.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::CancelStep, |_| {
            Err(ModelError::error(
                "no asynchronous step to cancel (canRunAsynchronuously=\"false\")",
            ))
        })
    }
}

/// `fmi2GetStatus`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetStatus, |i| {
            let out = output_ref(value, "value")?;
            let status = i.status_status(kind)?;
            *out = status.code();
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetRealStatus` (fmi2LastSuccessfulTime, s).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetRealStatus, |i| {
            let out = output_ref(value, "value")?;
            *out = i.real_status(kind)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetIntegerStatus` (none defined by FMI 2.0).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetIntegerStatus, |i| {
            let out = output_ref(value, "value")?;
            *out = i.integer_status(kind)?;
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetBooleanStatus` (fmi2Terminated).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetBooleanStatus, |i| {
            let out = output_ref(value, "value")?;
            *out = if i.boolean_status(kind)? {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            };
            Ok(Status::Ok)
        })
    }
}

/// `fmi2GetStringStatus` (fmi2PendingStatus: never pending).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guarded::<M>(c, Call::GetStringStatus, |i| {
            let _ = output_ref(value, "value")?;
            i.string_status(kind)?;
            Ok(Status::Ok)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::resource_dir_from_uri;
    use std::path::PathBuf;

    #[test]
    fn resource_uris() {
        let expected = PathBuf::from("/tmp/my fmu/resources");
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(resource_dir_from_uri(uri).unwrap(), expected, "{uri}");
        }
        assert!(resource_dir_from_uri("http://x/y").is_err());
        assert!(resource_dir_from_uri("file://server/share").is_err());
        assert!(resource_dir_from_uri("file:///bad%2").is_err());
    }
}

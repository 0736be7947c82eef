//! The C ABI of FMI 2.0 co-simulation: the platform types of `fmi2TypesPlatform.h`, the callback struct
//! and enumerations of `fmi2FunctionTypes.h`, and one function-pointer type per exported function.
//!
//! cbindgen turns this module into `include/fmi_export_fmi2.h` (every item prefixed `fmiexport_`); a
//! test compiles that header together with the official `fmi2Functions.h` and assigns every official
//! function to the matching `fmiexport_fmi2XxxFn` pointer type, so any signature difference is a C
//! compile error. The export macro in turn binds every exported function to the same pointer type, so
//! the Rust compiler rejects an exported function whose signature differs from this module.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: opaque pointer to one FMU instance.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: opaque pointer the importer passes back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`: the handle of a variable (modelDescription `valueReference`).
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`: a real number (C `double`).
pub type fmi2Real = f64;
/// `fmi2Integer`: an integer (C `int`).
pub type fmi2Integer = c_int;
/// `fmi2Boolean`: C `int`, 0 = false, anything else = true.
pub type fmi2Boolean = c_int;
/// `fmi2Char`: one byte of a string.
pub type fmi2Char = c_char;
/// `fmi2String`: NUL-terminated byte string.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`: one byte of a serialised FMU state.
pub type fmi2Byte = c_char;

/// `fmi2Status` (a C enum with values 0..=5, so of C type `unsigned int` on gcc and clang).
pub type fmi2Status = c_uint;
/// `fmi2Type` (C enum: 0 = fmi2ModelExchange, 1 = fmi2CoSimulation).
pub type fmi2Type = c_uint;
/// `fmi2StatusKind` (C enum: 0 = fmi2DoStepStatus, 1 = fmi2PendingStatus, 2 = fmi2LastSuccessfulTime,
/// 3 = fmi2Terminated).
pub type fmi2StatusKind = c_uint;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2CallbackLogger`: the importer's variadic, printf-style logger.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        component_environment: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory` (calloc-like). Unused: instances live in Rust's allocator.
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`. Unused, see `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// `fmi2StepFinished`: only for asynchronous `fmi2DoStep`, which this layer never does.
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(component_environment: fmi2ComponentEnvironment, status: fmi2Status),
>;

/// `fmi2CallbackFunctions`: the importer's callbacks, passed to `fmi2Instantiate`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// The logger (may be NULL: messages are then dropped).
    pub logger: fmi2CallbackLogger,
    /// The allocator (unused).
    pub allocate_memory: fmi2CallbackAllocateMemory,
    /// The deallocator (unused).
    pub free_memory: fmi2CallbackFreeMemory,
    /// Asynchronous-step notification (unused).
    pub step_finished: fmi2StepFinished,
    /// Passed back as first argument of the logger.
    pub component_environment: fmi2ComponentEnvironment,
}

/// `fmi2GetTypesPlatform`.
pub type fmi2GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
/// `fmi2GetVersion`.
pub type fmi2GetVersionFn = unsafe extern "C" fn() -> *const c_char;
/// `fmi2SetDebugLogging`.
pub type fmi2SetDebugLoggingFn = unsafe extern "C" fn(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status;
/// `fmi2Instantiate`.
pub type fmi2InstantiateFn = unsafe extern "C" fn(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component;
/// `fmi2FreeInstance`.
pub type fmi2FreeInstanceFn = unsafe extern "C" fn(c: fmi2Component);
/// `fmi2SetupExperiment`.
pub type fmi2SetupExperimentFn = unsafe extern "C" fn(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status;
/// `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`, `fmi2Terminate`, `fmi2Reset`,
/// `fmi2CancelStep`: functions of the instance alone.
pub type fmi2ComponentFn = unsafe extern "C" fn(c: fmi2Component) -> fmi2Status;
/// `fmi2GetReal`.
pub type fmi2GetRealFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status;
/// `fmi2GetInteger`.
pub type fmi2GetIntegerFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status;
/// `fmi2GetBoolean`.
pub type fmi2GetBooleanFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status;
/// `fmi2GetString`.
pub type fmi2GetStringFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status;
/// `fmi2SetReal`.
pub type fmi2SetRealFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status;
/// `fmi2SetInteger`.
pub type fmi2SetIntegerFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status;
/// `fmi2SetBoolean`.
pub type fmi2SetBooleanFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status;
/// `fmi2SetString`.
pub type fmi2SetStringFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status;
/// `fmi2GetFMUstate`.
pub type fmi2GetFMUstateFn =
    unsafe extern "C" fn(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SetFMUstate`.
pub type fmi2SetFMUstateFn =
    unsafe extern "C" fn(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status;
/// `fmi2FreeFMUstate`.
pub type fmi2FreeFMUstateFn =
    unsafe extern "C" fn(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
/// `fmi2SerializedFMUstateSize`.
pub type fmi2SerializedFMUstateSizeFn =
    unsafe extern "C" fn(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status;
/// `fmi2SerializeFMUstate`.
pub type fmi2SerializeFMUstateFn = unsafe extern "C" fn(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status;
/// `fmi2DeSerializeFMUstate`.
pub type fmi2DeSerializeFMUstateFn = unsafe extern "C" fn(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status;
/// `fmi2GetDirectionalDerivative`.
pub type fmi2GetDirectionalDerivativeFn = unsafe extern "C" fn(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status;
/// `fmi2SetRealInputDerivatives`.
pub type fmi2SetRealInputDerivativesFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status;
/// `fmi2GetRealOutputDerivatives`.
pub type fmi2GetRealOutputDerivativesFn = unsafe extern "C" fn(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status;
/// `fmi2DoStep`.
pub type fmi2DoStepFn = unsafe extern "C" fn(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status;
/// `fmi2GetStatus`.
pub type fmi2GetStatusFn = unsafe extern "C" fn(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status;
/// `fmi2GetRealStatus`.
pub type fmi2GetRealStatusFn = unsafe extern "C" fn(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status;
/// `fmi2GetIntegerStatus`.
pub type fmi2GetIntegerStatusFn = unsafe extern "C" fn(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status;
/// `fmi2GetBooleanStatus`.
pub type fmi2GetBooleanStatusFn = unsafe extern "C" fn(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status;
/// `fmi2GetStringStatus`.
pub type fmi2GetStringStatusFn = unsafe extern "C" fn(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status;

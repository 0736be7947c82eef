//! The C ABI of FMI 3.0 co-simulation: the platform types of `fmi3PlatformTypes.h`, the callbacks
//! and enumerations of `fmi3FunctionTypes.h`, and one function-pointer type per exported function
//! (`fmi3XxxFn` for the official `fmi3XxxTYPE`).
//!
//! cbindgen turns this module into `include/fmi_export_fmi3.h` (every item prefixed `fmiexport_`); a
//! test compiles that header together with the official `fmi3Functions.h` and assigns every official
//! function to the matching `fmiexport_fmi3XxxFn` pointer type, so any signature difference is a C
//! compile error. `export_fmi3!` in turn binds every exported function to the same pointer type, so
//! the Rust compiler rejects an exported function whose signature differs from this module.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_uint, c_void};

/// `fmi3Instance`: opaque pointer to one FMU instance.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: opaque pointer the importer passes back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: opaque pointer to a saved FMU state.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`: the handle of a variable (modelDescription `valueReference`).
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean`: C `bool`, passed by value in scalar arguments.
pub type fmi3Boolean = bool;
/// `fmi3Char`: one byte of a string.
pub type fmi3Char = c_char;
/// `fmi3String`: NUL-terminated byte string.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`: one byte of a serialised FMU state or a binary value.
pub type fmi3Byte = u8;
/// `fmi3Binary`: pointer to the bytes of a binary value.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock`: C `bool`.
pub type fmi3Clock = bool;

/// `fmi3Status` (C enum 0..=4: OK, Warning, Discard, Error, Fatal; without negative values, so of
/// C type `unsigned int` on gcc and clang).
pub type fmi3Status = c_uint;
/// `fmi3DependencyKind` (C enum: 0 independent, 1 constant, 2 fixed, 3 tunable, 4 discrete,
/// 5 dependent; `unsigned int` as [`fmi3Status`]).
pub type fmi3DependencyKind = c_uint;
/// `fmi3IntervalQualifier` (C enum 0..=2; `unsigned int` as [`fmi3Status`]).
pub type fmi3IntervalQualifier = c_uint;

/// `fmi3DependencyKind` `fmi3Dependent`: no particular structure.
pub const FMI3_DEPENDENT: fmi3DependencyKind = 5;

/// `fmi3LogMessageCallback`.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instance_environment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;
/// `fmi3IntermediateUpdateCallback`: never called (providesIntermediateUpdate = false).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instance_environment: fmi3InstanceEnvironment,
        intermediate_update_time: fmi3Float64,
        intermediate_variable_set_requested: fmi3Boolean,
        intermediate_variable_get_allowed: fmi3Boolean,
        intermediate_step_finished: fmi3Boolean,
        can_return_early: fmi3Boolean,
        early_return_requested: *mut fmi3Boolean,
        early_return_time: *mut fmi3Float64,
    ),
>;
/// `fmi3ClockUpdateCallback` (scheduled execution, unsupported).
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instance_environment: fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` (scheduled execution, unsupported).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// `fmi3UnlockPreemptionCallback` (scheduled execution, unsupported).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// `fmi3GetVersionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetVersionFn = unsafe extern "C" fn() -> *const c_char;
/// `fmi3SetDebugLoggingTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetDebugLoggingFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status;
/// `fmi3InstantiateModelExchangeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3InstantiateModelExchangeFn = unsafe extern "C" fn(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance;
/// `fmi3InstantiateCoSimulationTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3InstantiateCoSimulationFn = unsafe extern "C" fn(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance;
/// `fmi3InstantiateScheduledExecutionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3InstantiateScheduledExecutionFn = unsafe extern "C" fn(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    clock_update: fmi3ClockUpdateCallback,
    lock_preemption: fmi3LockPreemptionCallback,
    unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance;
/// `fmi3FreeInstanceTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3FreeInstanceFn = unsafe extern "C" fn(instance: fmi3Instance);
/// `fmi3EnterInitializationModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EnterInitializationModeFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status;
/// `fmi3ExitInitializationModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3ExitInitializationModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3EnterEventModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EnterEventModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3TerminateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3TerminateFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3ResetTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3ResetFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3GetFloat32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetFloat32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Float32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetFloat64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetFloat64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetInt8TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetInt8Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int8,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetUInt8TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetUInt8Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt8,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetInt16TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetInt16Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int16,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetUInt16TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetUInt16Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt16,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetInt32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetInt32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetUInt32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetUInt32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetInt64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetInt64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetUInt64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetUInt64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetBooleanTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetBooleanFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetStringTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetStringFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetBinaryTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetBinaryFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status;
/// `fmi3GetClockTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetClockFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Clock,
) -> fmi3Status;
/// `fmi3SetFloat32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetFloat32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Float32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetFloat64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetFloat64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetInt8TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetInt8Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int8,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetUInt8TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetUInt8Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt8,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetInt16TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetInt16Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int16,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetUInt16TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetUInt16Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt16,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetInt32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetInt32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetUInt32TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetUInt32Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt32,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetInt64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetInt64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetUInt64TYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetUInt64Fn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetBooleanTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetBooleanFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetStringTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetStringFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetBinaryTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetBinaryFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status;
/// `fmi3SetClockTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetClockFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Clock,
) -> fmi3Status;
/// `fmi3GetNumberOfVariableDependenciesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetNumberOfVariableDependenciesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_reference: fmi3ValueReference,
    n_dependencies: *mut usize,
) -> fmi3Status;
/// `fmi3GetVariableDependenciesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetVariableDependenciesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n_dependencies: usize,
) -> fmi3Status;
/// `fmi3GetFMUStateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetFMUStateFn =
    unsafe extern "C" fn(instance: fmi3Instance, fmu_state: *mut fmi3FMUState) -> fmi3Status;
/// `fmi3SetFMUStateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetFMUStateFn =
    unsafe extern "C" fn(instance: fmi3Instance, fmu_state: fmi3FMUState) -> fmi3Status;
/// `fmi3FreeFMUStateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3FreeFMUStateFn =
    unsafe extern "C" fn(instance: fmi3Instance, fmu_state: *mut fmi3FMUState) -> fmi3Status;
/// `fmi3SerializedFMUStateSizeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SerializedFMUStateSizeFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    fmu_state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status;
/// `fmi3SerializeFMUStateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SerializeFMUStateFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    fmu_state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status;
/// `fmi3DeserializeFMUStateTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3DeserializeFMUStateFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status;
/// `fmi3GetDirectionalDerivativeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetDirectionalDerivativeFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status;
/// `fmi3GetAdjointDerivativeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetAdjointDerivativeFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status;
/// `fmi3EnterConfigurationModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EnterConfigurationModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3ExitConfigurationModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3ExitConfigurationModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3GetIntervalDecimalTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetIntervalDecimalFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status;
/// `fmi3GetIntervalFractionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetIntervalFractionFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status;
/// `fmi3GetShiftDecimalTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetShiftDecimalFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status;
/// `fmi3GetShiftFractionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetShiftFractionFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status;
/// `fmi3SetIntervalDecimalTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetIntervalDecimalFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status;
/// `fmi3SetIntervalFractionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetIntervalFractionFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status;
/// `fmi3SetShiftDecimalTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetShiftDecimalFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status;
/// `fmi3SetShiftFractionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetShiftFractionFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status;
/// `fmi3EvaluateDiscreteStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EvaluateDiscreteStatesFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3UpdateDiscreteStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3UpdateDiscreteStatesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status;
/// `fmi3EnterContinuousTimeModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EnterContinuousTimeModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3CompletedIntegratorStepTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3CompletedIntegratorStepFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status;
/// `fmi3SetTimeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetTimeFn =
    unsafe extern "C" fn(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
/// `fmi3SetContinuousStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3SetContinuousStatesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    continuous_states: *const fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status;
/// `fmi3GetContinuousStateDerivativesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetContinuousStateDerivativesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status;
/// `fmi3GetEventIndicatorsTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetEventIndicatorsFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    event_indicators: *mut fmi3Float64,
    n_event_indicators: usize,
) -> fmi3Status;
/// `fmi3GetContinuousStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetContinuousStatesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    continuous_states: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status;
/// `fmi3GetNominalsOfContinuousStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetNominalsOfContinuousStatesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status;
/// `fmi3GetNumberOfEventIndicatorsTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetNumberOfEventIndicatorsFn =
    unsafe extern "C" fn(instance: fmi3Instance, n_event_indicators: *mut usize) -> fmi3Status;
/// `fmi3GetNumberOfContinuousStatesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetNumberOfContinuousStatesFn =
    unsafe extern "C" fn(instance: fmi3Instance, n_continuous_states: *mut usize) -> fmi3Status;
/// `fmi3EnterStepModeTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3EnterStepModeFn = unsafe extern "C" fn(instance: fmi3Instance) -> fmi3Status;
/// `fmi3GetOutputDerivativesTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3GetOutputDerivativesFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status;
/// `fmi3DoStepTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3DoStepFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status;
/// `fmi3ActivateModelPartitionTYPE` of `fmi3FunctionTypes.h`, as a pointer type.
pub type fmi3ActivateModelPartitionFn = unsafe extern "C" fn(
    instance: fmi3Instance,
    clock_reference: fmi3ValueReference,
    activation_time: fmi3Float64,
) -> fmi3Status;

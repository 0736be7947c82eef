//! The C ABI of FMI 3.0 co-simulation: the platform types of `fmi3PlatformTypes.h` and the
//! callbacks and enumerations of `fmi3FunctionTypes.h` that the exported functions use.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_void};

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

/// `fmi3Status` (C enum 0..=4: OK, Warning, Discard, Error, Fatal).
pub type fmi3Status = c_int;
/// `fmi3DependencyKind` (C enum: 0 independent, 1 constant, 2 fixed, 3 tunable, 4 discrete,
/// 5 dependent).
pub type fmi3DependencyKind = c_int;
/// `fmi3IntervalQualifier` (C enum).
pub type fmi3IntervalQualifier = c_int;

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

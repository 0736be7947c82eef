//! The generic bodies of the exported FMI 3.0 functions, over the same [`Instance`] as FMI 2.0:
//! raw pointers become checked slices, one state guard ([`Call3::check`]) per call, panics are
//! contained, failures are logged through the importer's `logMessage`. [`crate::export_fmi3!`]
//! generates one `#[no_mangle] extern "C"` function per body.
//!
//! # Safety
//! As for the FMI 2.0 adapter ([`crate::adapter`]): the importer passes pointers that are NULL or
//! valid for the lengths it gives; NULL, alignment, instance identity (magic word) and FMU-state
//! ownership (the instance's registry of live states) are checked before anything is read.

use crate::adapter::{
    c_str, guarded_in, input_slice, instance_mut, output_ref, output_slice, panic_text,
};
use crate::description::Described;
use crate::fmi3::abi::*;
use crate::fmi3::description::time_value_reference;
use crate::fmi3::lifecycle::Call3;
use crate::instance::{CallResult, Instance};
use crate::lifecycle::Lifecycle;
use crate::logging::{CategoryFilter, Logger};
use crate::model::{Experiment, Model, ModelError};
use crate::state_calls;
use crate::status::Status;
use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

fn code(status: Status) -> fmi3Status {
    status.code() as fmi3Status
}

/// Run `body` on the instance behind `c` after the state guard of `call`, containing panics.
unsafe fn guarded<M: Model>(
    c: fmi3Instance,
    call: Call3,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi3Status {
    // SAFETY: forwarded.
    code(unsafe { guarded_in(c, call.c_name(), |state| call.check(state), body) })
}

/// `fmi3GetVersion`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`. Returns NULL, after logging why, for a NULL name, a wrong
/// instantiationToken, or a request for event mode (hasEventMode = false).
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    description: impl FnOnce() -> &'static Described<M>,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| -> fmi3Instance {
        // SAFETY: see the module documentation.
        let name = unsafe { c_str(instance_name, "instanceName") };
        let logger = Logger::fmi3(
            log_message,
            instance_environment,
            name.as_ref().map_or("", |n| n),
            CategoryFilter::at_instantiation(logging_on),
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
            let token = unsafe { c_str(instantiation_token, "instantiationToken") }
                .map_err(|e| e.message)?;
            if token != description.guid() {
                return Err(format!(
                    "instantiationToken {token} does not match this binary's {}: the \
                     modelDescription.xml and the library come from different builds",
                    description.guid()
                ));
            }
            if event_mode_used {
                return Err(format!(
                    "eventModeUsed = true, but {} has no event mode (hasEventMode=\"false\"); \
                     instantiate it with eventModeUsed = false",
                    description.info.model_identifier
                ));
            }
            // SAFETY: see the module documentation.
            let resource_dir = unsafe { resource_dir(resource_path) }?;
            let (instance, _) =
                Instance::new(description, logger.clone(), resource_dir).map_err(|e| e.message)?;
            instance.logger.log_in(
                crate::logging::Category::Events,
                Status::Ok,
                &format!(
                    "fmi3InstantiateCoSimulation: instance of {} created",
                    description.info.model_identifier
                ),
            );
            Ok(Box::into_raw(Box::new(instance)) as fmi3Instance)
        })();
        made.unwrap_or_else(|message| {
            logger.log(
                Status::Error,
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        })
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// The resource folder: FMI 3.0 passes a native path (with a trailing separator); NULL or empty
/// means none.
unsafe fn resource_dir(path: fmi3String) -> Result<Option<PathBuf>, String> {
    if path.is_null() {
        return Ok(None);
    }
    // SAFETY: see the module documentation.
    match unsafe { c_str(path, "resourcePath") }.map_err(|e| e.message)? {
        "" => Ok(None),
        dir => Ok(Some(PathBuf::from(dir))),
    }
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: this FMU is
/// co-simulation only; logs the reason through `log_message` and returns NULL.
///
/// # Safety
/// See the module documentation.
pub unsafe fn instantiate_unsupported(
    function: &str,
    model_identifier: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::fmi3(
            log_message,
            instance_environment,
            "",
            CategoryFilter::at_instantiation(false),
        );
        logger.log(
            Status::Error,
            &format!(
                "{function}: {model_identifier} supports co-simulation only; use \
                 fmi3InstantiateCoSimulation"
            ),
        );
    }));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`: NULL is ignored.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: see the module documentation.
        let Some(instance) = (unsafe { instance_mut::<M>(c) }) else {
            return;
        };
        if let Err(message) = Call3::FreeInstance.check(instance.lifecycle()) {
            instance.fail_in("fmi3FreeInstance", &ModelError::error(message));
            return;
        }
        instance.magic = 0;
        // SAFETY: c came from Box::into_raw in instantiate and is live (magic checked), freed once.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    }));
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SetDebugLogging, |i| {
            let raw = input_slice(categories, n_categories, "categories")?;
            let names = raw
                .iter()
                .enumerate()
                .map(|(k, p)| c_str(*p, &format!("categories[{k}]")))
                .collect::<Result<Vec<&str>, _>>()?;
            i.set_debug_logging(logging_on, &names)
        })
    }
}

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's `fmi2SetupExperiment`) and the entry
/// into initialisation in one call.
///
/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let experiment = Experiment {
        tolerance: tolerance_defined.then_some(tolerance),
        start_time,
        stop_time: stop_time_defined.then_some(stop_time),
    };
    unsafe {
        guarded::<M>(c, Call3::EnterInitializationMode, |i| {
            let setup = i.setup_experiment(experiment)?;
            Ok(setup.max(i.enter_initialization()?))
        })
    }
}

/// `fmi3ExitInitializationMode`: into Step Mode (no event mode).
///
/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::ExitInitializationMode, |i| {
            i.exit_initialization()
        })
    }
}

/// `fmi3Terminate`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe { guarded::<M>(c, Call3::Terminate, |i| i.terminate()) }
}

/// `fmi3Reset`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe { guarded::<M>(c, Call3::Reset, |i| i.reset()) }
}

/// FMI 3.0 getters and setters take the number of values too: for scalar variables it must be
/// the number of value references.
fn check_counts(n_value_references: usize, n_values: usize) -> Result<(), ModelError> {
    if n_values == n_value_references {
        Ok(())
    } else {
        Err(ModelError::error(format!(
            "nValues = {n_values} but nValueReferences = {n_value_references}: every variable of \
             this FMU is a scalar (one value per value reference)"
        )))
    }
}

fn time_is_not_settable(vr: &[u32], n_variables: usize) -> Result<(), ModelError> {
    if vr.contains(&time_value_reference(n_variables)) {
        return Err(ModelError::error(format!(
            "value reference {} is the independent variable time, which cannot be set",
            time_value_reference(n_variables)
        )));
    }
    Ok(())
}

/// `fmi3GetFloat64`; the independent variable `time` reads the instance's time (s).
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetFloat64, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let out = output_slice(values, nvr, "values")?;
            let time_vr = time_value_reference(i.description.variables.len());
            if !vr.contains(&time_vr) {
                return i.get_real(vr, out);
            }
            let mut status = Status::Ok;
            for (r, o) in vr.iter().zip(out.iter_mut()) {
                if *r == time_vr {
                    *o = i.adapter.time;
                } else {
                    status =
                        status.max(i.get_real(std::slice::from_ref(r), std::slice::from_mut(o))?);
                }
            }
            Ok(status)
        })
    }
}

/// `fmi3GetInt32`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetInt32, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let out = output_slice(values, nvr, "values")?;
            i.get_integer(vr, out)
        })
    }
}

/// `fmi3GetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetBoolean, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            // Written as bytes 0/1: the importer's buffer need not hold valid bools before.
            let out = output_slice(values as *mut u8, nvr, "values")?;
            let mut read = vec![false; nvr];
            let status = i.get_boolean(vr, &mut read)?;
            for (o, b) in out.iter_mut().zip(read) {
                *o = u8::from(b);
            }
            Ok(status)
        })
    }
}

/// `fmi3GetString`: the pointers stay valid until the next `fmi3GetString` on this instance.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetString, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let out = output_slice(values, nvr, "values")?;
            let (status, pointers) = i.get_string(vr)?;
            out.copy_from_slice(&pointers);
            Ok(status)
        })
    }
}

/// `fmi3SetFloat64`: NaN is rejected for every variable, values outside [min, max] for parameters.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SetFloat64, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            time_is_not_settable(vr, i.description.variables.len())?;
            let values = input_slice(values, nvr, "values")?;
            i.set_real(vr, values)
        })
    }
}

/// `fmi3SetInt32`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SetInt32, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let values = input_slice(values, nvr, "values")?;
            i.set_integer(vr, values)
        })
    }
}

/// `fmi3SetBoolean`: any non-zero byte is true.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SetBoolean, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let values: Vec<bool> = input_slice(values as *const u8, nvr, "values")?
                .iter()
                .map(|b| *b != 0)
                .collect();
            i.set_boolean(vr, &values)
        })
    }
}

/// `fmi3SetString`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SetString, |i| {
            check_counts(nvr, n_values)?;
            let vr = input_slice(vr, nvr, "valueReferences")?;
            let values = input_slice(values, nvr, "values")?
                .iter()
                .enumerate()
                .map(|(k, p)| c_str(*p, &format!("values[{k}]")).map(str::to_owned))
                .collect::<Result<Vec<String>, _>>()?;
            i.set_string(vr, values)
        })
    }
}

/// The getters and setters of the types this FMU has no variable of (Float32, the 8-, 16- and
/// 64-bit integers, UInt32, Binary, Clock): no value reference is one of them, so any is an error
/// naming the variable it is; an empty list is fine.
///
/// # Safety
/// See the module documentation.
pub unsafe fn access_absent_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    type_name: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::Unsupported(function), |i| {
            let vr = input_slice(vr, nvr, "valueReferences")?;
            match vr.first() {
                None => Ok(Status::Ok),
                Some(r) => {
                    let what = match i.description.variable(*r) {
                        Some(v) => format!("the {} variable \"{}\"", variable_type(v), v.name),
                        None if *r == time_value_reference(i.description.variables.len()) => {
                            "the Float64 variable \"time\"".to_string()
                        }
                        None => "no variable of this FMU".to_string(),
                    };
                    Err(ModelError::error(format!(
                        "value reference {r} is {what}; this FMU has no {type_name} variables"
                    )))
                }
            }
        })
    }
}

fn variable_type<M>(v: &crate::variables::Variable<M>) -> &'static str {
    use crate::variables::Kind;
    match v.kind {
        Kind::Real { .. } => "Float64",
        Kind::Integer { .. } => "Int32",
        Kind::Boolean { .. } => "Boolean",
        Kind::String { .. } => "String",
    }
}

/// The knowns `dependent` depends on in `state`: during instantiation and initialisation its
/// `<InitialUnknown>` dependencies (direct inputs and every parameter), later its `<Output>` ones.
fn dependencies_of<M>(
    description: &Described<M>,
    dependent: u32,
    state: Lifecycle,
) -> Result<Vec<u32>, ModelError> {
    use crate::variables::Causality;
    let v = description.variable(dependent).ok_or_else(|| {
        ModelError::error(format!(
            "value reference {dependent} is not the value reference of an output of this FMU"
        ))
    })?;
    if v.causality != Causality::Output {
        return Err(ModelError::error(format!(
            "value reference {dependent} is \"{}\" (causality {}); only outputs have dependencies",
            v.name,
            v.causality.name()
        )));
    }
    if !matches!(
        state,
        Lifecycle::Instantiated | Lifecycle::InitializationMode
    ) {
        return Ok(description.direct_inputs[dependent as usize].clone());
    }
    Ok(crate::description::initial_knowns(
        &description.variables,
        &description.direct_inputs,
        dependent as usize,
    ))
}

/// `fmi3GetNumberOfVariableDependencies`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_number_of_variable_dependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    n_dependencies: *mut usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetNumberOfVariableDependencies, |i| {
            let out = output_ref(n_dependencies, "nDependencies")?;
            *out = dependencies_of(i.description, dependent, i.lifecycle())?.len();
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetVariableDependencies`: scalars only (element indices 0), every kind fmi3Dependent.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_variable_dependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n_dependencies: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::GetVariableDependencies, |i| {
            let knowns = dependencies_of(i.description, dependent, i.lifecycle())?;
            if knowns.len() != n_dependencies {
                return Err(ModelError::error(format!(
                    "nDependencies = {n_dependencies}, but value reference {dependent} has {} \
                     (from fmi3GetNumberOfVariableDependencies)",
                    knowns.len()
                )));
            }
            let n = knowns.len();
            output_slice(element_indices_of_dependent, n, "elementIndicesOfDependent")?.fill(0);
            output_slice(independents, n, "independents")?.copy_from_slice(&knowns);
            output_slice(
                element_indices_of_independents,
                n,
                "elementIndicesOfIndependents",
            )?
            .fill(0);
            output_slice(dependency_kinds, n, "dependencyKinds")?.fill(FMI3_DEPENDENT);
            Ok(Status::Ok)
        })
    }
}

/// `fmi3GetFMUState`: a new state if `*state` is NULL, else overwrites the state it points to.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { guarded::<M>(c, Call3::GetFMUState, |i| state_calls::get(i, state)) }
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe { guarded::<M>(c, Call3::SetFMUState, |i| state_calls::set(i, state)) }
}

/// `fmi3FreeFMUState`: sets `*state` to NULL; NULL or `*state == NULL` is a no-op.
///
/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe { guarded::<M>(c, Call3::FreeFMUState, |i| state_calls::free(i, state)) }
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SerializedFMUStateSize, |i| {
            state_calls::serialized_size(i, state, size)
        })
    }
}

/// `fmi3SerializeFMUState`: `size` must be what `fmi3SerializedFMUStateSize` returned.
///
/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::SerializeFMUState, |i| {
            state_calls::serialize(i, state, bytes, size, "fmi3SerializedFMUStateSize")
        })
    }
}

/// `fmi3DeserializeFMUState`: a checked buffer becomes a new FMU state (or overwrites `*state`).
///
/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::DeserializeFMUState, |i| {
            state_calls::deserialize(i, bytes, size, state)
        })
    }
}

/// `fmi3DoStep`. On success `lastSuccessfulTime` is the new time and the flags are false (no
/// event mode, never an early return). When the model cannot do the step it returns fmi3Discard
/// with `terminateSimulation = true` and `lastSuccessfulTime` the time before the step; the
/// instance then accepts the getters, `fmi3Terminate`, a saved FMU state or `fmi3Reset`, not
/// another step.
///
/// # Safety
/// See the module documentation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::DoStep, |i| {
            let event = output_ref(event_handling_needed as *mut u8, "eventHandlingNeeded")?;
            let terminate = output_ref(terminate_simulation as *mut u8, "terminateSimulation")?;
            let early = output_ref(early_return as *mut u8, "earlyReturn")?;
            let last = output_ref(last_successful_time, "lastSuccessfulTime")?;
            let result = i.do_step(current_communication_point, communication_step_size);
            *event = 0;
            *early = 0;
            *terminate = u8::from(i.adapter.terminated);
            *last = i.adapter.last_successful_time;
            result
        })
    }
}

/// Any function this FMU does not support: fmi3Error with `reason` logged.
///
/// # Safety
/// See the module documentation.
pub unsafe fn unsupported<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    unsafe {
        guarded::<M>(c, Call3::Unsupported(function), |_| {
            Err(ModelError::error(format!("not supported: {reason}")))
        })
    }
}

//! The FMI 2.0 functions of the driver ([`crate::driver`]): the kit's loaded library and
//! instances ([`fmi_testkit`]), each operation mapped to its `fmi2*` function, and the FMI 2.0
//! state table (`fmi_export::lifecycle`).

use crate::driver::{
    Experiment, FmuInstance, Functions, Made, Status, StepFlags, WARNING, status_name,
};
use crate::ops::{DependencyCount, Instantiation, NullArray, Op, StatusFunction, Unsupported};
use crate::target::Version;
use fmi_export::abi::*;
use fmi_export::lifecycle::{Call, Lifecycle};
use fmi_testkit::log::{Log, recording_logger};
use fmi_testkit::{Args, CO_SIMULATION, Fmu, FmuState, Instance, MODEL_EXCHANGE, Message};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

/// An FMI 2.0 FMU: the kit's functions and layout.
pub struct Fmi2 {
    /// The loaded library and the archive's layout.
    pub fmu: Fmu,
}

impl Functions for Fmi2 {
    fn version(&self) -> Version {
        Version::Fmi2
    }

    fn instantiate(&self, how: Instantiation) -> Made<'_> {
        let args = match how {
            Instantiation::Correct => Args::default(),
            Instantiation::LoggingOn => Args {
                logging_on: true,
                ..Args::default()
            },
            Instantiation::NoResources => Args {
                resources: None,
                ..Args::default()
            },
            Instantiation::ForeignResources => Args {
                resources: Some("http://example.invalid/resources".into()),
                ..Args::default()
            },
            Instantiation::WrongGuid => Args {
                guid: Some("{00000000-0000-0000-0000-000000000000}".into()),
                ..Args::default()
            },
            Instantiation::ModelExchange => Args {
                fmu_type: MODEL_EXCHANGE,
                ..Args::default()
            },
            Instantiation::NullCallbacks | Instantiation::NullName | Instantiation::NullGuid => {
                return self.instantiate_with_null(how);
            }
            // FMI 3.0's ways only; the generator makes them for FMI 3.0 FMUs.
            Instantiation::EventMode | Instantiation::ScheduledExecution => {
                return Made::Null(Vec::new());
            }
        };
        match self.fmu.try_instantiate(args) {
            Ok(instance) => Made::Instance(Box::new(instance)),
            Err(log) => Made::Null(log),
        }
    }

    fn on_null_instance(&self, op: &Op) -> Option<Status> {
        let api = &self.fmu.api;
        let null: fmi2Component = std::ptr::null_mut();
        let vr = 0u32;
        let mut x = 0.0;
        // SAFETY: a NULL instance must be rejected, not dereferenced.
        let status = unsafe {
            match op {
                Op::FreeInstance { .. } => {
                    (api.free_instance)(null);
                    return None;
                }
                Op::VariableDependencies { .. } => return None,
                Op::SetupExperiment { .. } => (api.setup_experiment)(null, 0, 0.0, 0.0, 0, 0.0),
                Op::EnterInitializationMode { .. } => (api.enter_initialization_mode)(null),
                Op::ExitInitializationMode { .. } => (api.exit_initialization_mode)(null),
                Op::Terminate { .. } => (api.terminate)(null),
                Op::Reset { .. } => (api.reset)(null),
                Op::SetReal { .. } => (api.set_real)(null, &vr, 1, &x),
                Op::DoStep { h_s, .. } => (api.do_step)(null, 0.0, *h_s, 0),
                Op::GetFmuState { .. } => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    (api.get_fmu_state)(null, &mut s)
                }
                Op::SetDebugLogging { .. } => (api.set_debug_logging)(null, 1, 0, std::ptr::null()),
                _ => (api.get_real)(null, &vr, 1, &mut x),
            }
        };
        Some(status)
    }

    fn illegal(&self, op: &Op, lifecycle: Lifecycle) -> Option<String> {
        call_of(op)?.check(lifecycle).err()
    }
}

impl Fmi2 {
    /// `fmi2Instantiate` with a NULL callback struct, name or GUID.
    fn instantiate_with_null(&self, how: Instantiation) -> Made<'_> {
        let fmu = &self.fmu;
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = fmi2CallbackFunctions {
            logger: recording_logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const Log as *mut _,
        };
        let name = c"fuzz";
        let guid = CString::new(fmu.layout.guid.as_str()).expect("GUID without NUL");
        let resources = c"file:///tmp/fmi-fuzz/resources";
        let (name_p, guid_p, callbacks_p) = match how {
            Instantiation::NullCallbacks => (name.as_ptr(), guid.as_ptr(), std::ptr::null()),
            Instantiation::NullName => (std::ptr::null(), guid.as_ptr(), &callbacks as *const _),
            _ => (name.as_ptr(), std::ptr::null(), &callbacks as *const _),
        };
        // SAFETY: every pointer is NULL or valid for the call; the log outlives it.
        let c = unsafe {
            (fmu.api.instantiate)(
                name_p,
                CO_SIMULATION,
                guid_p,
                resources.as_ptr(),
                callbacks_p,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        if !c.is_null() {
            // Its callbacks die with this function: freed here, and reported.
            // SAFETY: the instance just made; freed once.
            unsafe { (fmu.api.free_instance)(c) };
            return Made::Freed;
        }
        let messages = log.lock().expect("log").clone();
        Made::Null(messages)
    }
}

impl FmuInstance for Instance<'_> {
    fn messages(&self) -> Vec<Message> {
        Instance::messages(self)
    }

    fn clear_log(&self) {
        Instance::clear_log(self)
    }

    fn records_log(&self) -> bool {
        true
    }

    fn setup_experiment(&self, e: &Experiment) -> Option<Status> {
        // SAFETY: live instance.
        Some(unsafe {
            (self.fmu.api.setup_experiment)(
                self.c,
                fmi2Boolean::from(e.tolerance.is_some()),
                e.tolerance.unwrap_or(0.0),
                e.start_s,
                fmi2Boolean::from(e.stop_s.is_some()),
                e.stop_s.unwrap_or(0.0),
            )
        })
    }

    fn enter_initialization_mode(&self, _: &Experiment) -> Status {
        Instance::enter_init(self)
    }

    fn exit_initialization_mode(&self) -> Status {
        Instance::exit_init(self)
    }

    fn terminate(&self) -> Status {
        Instance::terminate(self)
    }

    fn reset(&self) -> Status {
        Instance::reset(self)
    }

    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        Instance::set_reals(self, vrs, values)
    }

    fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        Instance::get_reals(self, vrs)
    }

    fn set_integer(&self, vr: u32, value: i32) -> Status {
        Instance::set_integer(self, vr, value)
    }

    fn get_integer(&self, vr: u32) -> Status {
        Instance::get_integer(self, vr).0
    }

    fn set_boolean(&self, vr: u32, value: bool) -> Status {
        Instance::set_boolean(self, vr, value)
    }

    fn get_boolean(&self, vr: u32) -> (Status, Result<bool, String>) {
        let mut b: fmi2Boolean = -7;
        // SAFETY: live instance, one value reference, one writable value.
        let status = unsafe { (self.fmu.api.get_boolean)(self.c, &vr, 1, &mut b) };
        let value = match b {
            FMI2_TRUE => Ok(true),
            FMI2_FALSE => Ok(false),
            other => Err(other.to_string()),
        };
        (status, value)
    }

    fn set_string(&self, vr: u32, value: &str) -> Status {
        Instance::set_string(self, vr, value)
    }

    fn get_string(&self, vr: u32) -> (Status, Option<String>) {
        Instance::get_string(self, vr)
    }

    fn null_array(&self, call: NullArray, vr: u32, state: FmuState) -> Option<Status> {
        let api = &self.fmu.api;
        let c = self.c;
        let vr = [vr; 2];
        let null_vr: *const fmi2ValueReference = std::ptr::null();
        let mut x = [0.0; 2];
        // SAFETY: each call passes one NULL array of length 2 to be refused; the others are valid.
        Some(unsafe {
            match call {
                NullArray::GetRealReferences => (api.get_real)(c, null_vr, 2, x.as_mut_ptr()),
                NullArray::GetRealValues => (api.get_real)(c, vr.as_ptr(), 2, std::ptr::null_mut()),
                NullArray::SetRealValues => (api.set_real)(c, vr.as_ptr(), 2, std::ptr::null()),
                NullArray::GetIntegerValues => {
                    (api.get_integer)(c, vr.as_ptr(), 2, std::ptr::null_mut())
                }
                NullArray::SetBooleanReferences => {
                    let b = [FMI2_TRUE; 2];
                    (api.set_boolean)(c, null_vr, 2, b.as_ptr())
                }
                NullArray::GetStringValues => {
                    (api.get_string)(c, vr.as_ptr(), 2, std::ptr::null_mut())
                }
                NullArray::GetFmuState => (api.get_fmu_state)(c, std::ptr::null_mut()),
                NullArray::SerializedSize => {
                    (api.serialized_fmu_state_size)(c, state.0, std::ptr::null_mut())
                }
                NullArray::StepFlags | NullArray::DependencyCount => return None,
            }
        })
    }

    fn do_step(&self, current_s: f64, h_s: f64, no_set_prior: bool) -> (Status, Option<StepFlags>) {
        // SAFETY: live instance.
        let status = unsafe {
            (self.fmu.api.do_step)(self.c, current_s, h_s, fmi2Boolean::from(no_set_prior))
        };
        (status, None)
    }

    fn get_state_into(&self, state: &mut FmuState) -> Status {
        Instance::get_state_into(self, state)
    }

    fn set_state(&self, state: FmuState) -> Status {
        Instance::set_state(self, state)
    }

    fn free_state(&self, state: FmuState) -> (Status, bool) {
        Instance::free_state(self, state)
    }

    fn serialized_state_size(&self, state: FmuState) -> (Status, usize) {
        let mut n = 0usize;
        // SAFETY: live instance; the size is written to a local.
        let status = unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, state.0, &mut n) };
        (status, n)
    }

    fn serialize_state(&self, state: FmuState, bytes: *mut u8, len: usize) -> Status {
        // SAFETY: live instance; `bytes` is valid for `len` bytes or NULL (to be refused).
        unsafe { (self.fmu.api.serialize_fmu_state)(self.c, state.0, bytes.cast(), len) }
    }

    fn deserialize_state(&self, bytes: *const u8, len: usize, state: &mut FmuState) -> Status {
        // SAFETY: live instance; `bytes` is valid for `len` bytes or NULL (to be refused).
        unsafe { (self.fmu.api.deserialize_fmu_state)(self.c, bytes.cast(), len, &mut state.0) }
    }

    fn status_query(&self, function: StatusFunction, kind: i32) -> Option<Result<Status, String>> {
        let api = &self.fmu.api;
        let c = self.c;
        let kind = kind as fmi2StatusKind;
        let name = |s| status_name(Version::Fmi2, s);
        // SAFETY: live instance; each value is written to a local.
        Some(unsafe {
            match function {
                StatusFunction::Status => {
                    let mut v: fmi2Status = 0;
                    Ok((api.get_status)(c, kind, &mut v))
                }
                StatusFunction::Real => {
                    let mut v = f64::NAN;
                    let s = (api.get_real_status)(c, kind, &mut v);
                    if s <= WARNING && !v.is_finite() {
                        Err(format!("{} with {v}", name(s)))
                    } else {
                        Ok(s)
                    }
                }
                StatusFunction::Integer => {
                    let mut v = 0;
                    Ok((api.get_integer_status)(c, kind, &mut v))
                }
                StatusFunction::Boolean => {
                    let mut v: fmi2Boolean = -7;
                    let s = (api.get_boolean_status)(c, kind, &mut v);
                    if s <= WARNING && v != FMI2_TRUE && v != FMI2_FALSE {
                        Err(format!("{} with the Boolean {v}", name(s)))
                    } else {
                        Ok(s)
                    }
                }
                StatusFunction::String => {
                    let mut v: fmi2String = std::ptr::null();
                    Ok((api.get_string_status)(c, kind, &mut v))
                }
            }
        })
    }

    fn dependencies(
        &self,
        _: u32,
        _: DependencyCount,
    ) -> Option<Result<(Status, Vec<u32>), String>> {
        None
    }

    fn set_debug_logging(&self, on: bool, categories: &[&CStr]) -> Status {
        Instance::set_debug_logging(self, on, categories)
    }

    fn unsupported(&self, function: Unsupported, output: u32, input: u32) -> Option<Status> {
        let api = &self.fmu.api;
        let c = self.c;
        let order: fmi2Integer = 1;
        let mut x = 0.0;
        let dv = 1.0;
        // SAFETY: live instance; one valid element in every array.
        Some(unsafe {
            match function {
                Unsupported::DirectionalDerivative => {
                    (api.get_directional_derivative)(c, &output, 1, &input, 1, &dv, &mut x)
                }
                Unsupported::SetInputDerivatives => {
                    (api.set_real_input_derivatives)(c, &input, 1, &order, &dv)
                }
                Unsupported::GetOutputDerivatives => {
                    (api.get_real_output_derivatives)(c, &output, 1, &order, &mut x)
                }
                Unsupported::CancelStep => (api.cancel_step)(c),
                _ => return None,
            }
        })
    }
}

/// The FMI 2.0 function an operation on a live instance calls (for the state table); `None` for
/// an operation without one.
fn call_of(op: &Op) -> Option<Call> {
    Some(match op {
        Op::Instantiate { .. } | Op::FreeInstance { .. } => Call::FreeInstance,
        Op::SetupExperiment { .. } => Call::SetupExperiment,
        Op::EnterInitializationMode { .. } => Call::EnterInitializationMode,
        Op::ExitInitializationMode { .. } => Call::ExitInitializationMode,
        Op::Terminate { .. } => Call::Terminate,
        Op::Reset { .. } => Call::Reset,
        Op::SetReal { .. } => Call::SetReal,
        Op::GetReal { .. } => Call::GetReal,
        Op::SetInteger { .. } => Call::SetInteger,
        Op::GetInteger { .. } => Call::GetInteger,
        Op::SetBoolean { .. } => Call::SetBoolean,
        Op::GetBoolean { .. } => Call::GetBoolean,
        Op::SetString { .. } => Call::SetString,
        Op::GetString { .. } => Call::GetString,
        Op::NullArray { call, .. } => match call {
            NullArray::GetRealReferences | NullArray::GetRealValues => Call::GetReal,
            NullArray::SetRealValues => Call::SetReal,
            NullArray::GetIntegerValues => Call::GetInteger,
            NullArray::SetBooleanReferences => Call::SetBoolean,
            NullArray::GetStringValues => Call::GetString,
            NullArray::GetFmuState => Call::GetFMUstate,
            NullArray::SerializedSize => Call::SerializedFMUstateSize,
            NullArray::StepFlags | NullArray::DependencyCount => return None,
        },
        Op::DoStep { .. } => Call::DoStep,
        Op::GetFmuState { .. } => Call::GetFMUstate,
        Op::SetFmuState { .. } => Call::SetFMUstate,
        Op::FreeFmuState { .. } => Call::FreeFMUstate,
        Op::SerializeFmuState { .. } => Call::SerializeFMUstate,
        Op::DeSerializeFmuState { .. } => Call::DeSerializeFMUstate,
        Op::GetStatus { function, .. } => match function {
            StatusFunction::Status => Call::GetStatus,
            StatusFunction::Real => Call::GetRealStatus,
            StatusFunction::Integer => Call::GetIntegerStatus,
            StatusFunction::Boolean => Call::GetBooleanStatus,
            StatusFunction::String => Call::GetStringStatus,
        },
        Op::SetDebugLogging { .. } => Call::SetDebugLogging,
        Op::Unsupported { function, .. } => match function {
            Unsupported::DirectionalDerivative => Call::GetDirectionalDerivative,
            Unsupported::SetInputDerivatives => Call::SetRealInputDerivatives,
            Unsupported::GetOutputDerivatives => Call::GetRealOutputDerivatives,
            Unsupported::CancelStep => Call::CancelStep,
            _ => return None,
        },
        Op::VariableDependencies { .. } => return None,
    })
}

//! The FMI 3.0 functions of the driver ([`crate::driver`]): the `fmi3*` functions of an FMU's
//! shared library bound by the kit's [`Api3`], instances with a recording `logMessage`, each
//! operation mapped to its `fmi3*` function, and the FMI 3.0 state table
//! (`fmi_export::fmi3::lifecycle`).

use crate::driver::{
    DISCARD, Experiment, FmuInstance, Functions, Made, Status, StepFlags, WARNING, status_name,
};
use crate::ops::{DependencyCount, Instantiation, NullArray, Op, StatusFunction, Unsupported};
use crate::target::Version;
use fmi_export::fmi3::abi::*;
use fmi_export::fmi3::lifecycle::Call3;
use fmi_export::lifecycle::Lifecycle;
use fmi_testkit::fmi3::{Api3, record};
use fmi_testkit::log::Log;
use fmi_testkit::{FmuState, Message};
use std::ffi::{CStr, CString, c_char};
use std::sync::Mutex;

type Instance = fmi3Instance;
type Env = fmi3InstanceEnvironment;
type State = fmi3FMUState;
type Vr = fmi3ValueReference;

/// A byte the FMU writes a C `bool` into, as the functions' `bool*` (read back as the byte, since
/// a value other than 0 or 1 is not a Rust `bool`).
fn byte(b: &mut u8) -> *mut bool {
    (b as *mut u8).cast()
}

/// An FMI 3.0 FMU: its functions and instantiation token.
pub struct Fmi3 {
    /// The functions.
    pub api: Api3,
    /// The instantiationToken of the archive's modelDescription.xml.
    pub token: String,
    /// The resource folder passed to a correct instantiation (need not exist: the FMUs read no
    /// resources).
    pub resources: String,
}

impl Functions for Fmi3 {
    fn version(&self) -> Version {
        Version::Fmi3
    }

    fn instantiate(&self, how: Instantiation) -> Made<'_> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let env = &*log as *const Log as Env;
        let name = c"fuzz";
        let token = CString::new(match how {
            Instantiation::WrongGuid => "{00000000-0000-0000-0000-000000000000}",
            _ => self.token.as_str(),
        })
        .expect("token without NUL");
        let resources = CString::new(match how {
            Instantiation::ForeignResources => "http://example.invalid/resources/",
            _ => self.resources.as_str(),
        })
        .expect("path without NUL");
        let resources_p = match how {
            Instantiation::NoResources => std::ptr::null(),
            _ => resources.as_ptr(),
        };
        let name_p = match how {
            Instantiation::NullName => std::ptr::null(),
            _ => name.as_ptr(),
        };
        let token_p = match how {
            Instantiation::NullGuid => std::ptr::null(),
            _ => token.as_ptr(),
        };
        let logger: fmi3LogMessageCallback = match how {
            Instantiation::NullCallbacks => None,
            _ => Some(record),
        };
        let logging_on = how == Instantiation::LoggingOn;
        let api = &self.api;
        // SAFETY: every pointer is NULL or valid for the call; the log moves into the instance.
        let c = unsafe {
            match how {
                Instantiation::ModelExchange => (api.instantiate_model_exchange)(
                    name_p,
                    token_p,
                    resources_p,
                    false,
                    logging_on,
                    env,
                    logger,
                ),
                Instantiation::ScheduledExecution => (api.instantiate_scheduled_execution)(
                    name_p,
                    token_p,
                    resources_p,
                    false,
                    logging_on,
                    env,
                    logger,
                    None,
                    None,
                    None,
                ),
                _ => (api.instantiate_co_simulation)(
                    name_p,
                    token_p,
                    resources_p,
                    false,
                    logging_on,
                    how == Instantiation::EventMode,
                    false,
                    std::ptr::null(),
                    0,
                    env,
                    logger,
                    None,
                ),
            }
        };
        if c.is_null() {
            return Made::Null(log.lock().expect("log").clone());
        }
        Made::Instance(Box::new(Instance3 {
            api,
            c,
            log,
            records: logger.is_some(),
        }))
    }

    fn on_null_instance(&self, op: &Op) -> Option<Status> {
        let api = &self.api;
        let null: Instance = std::ptr::null_mut();
        let vr = 0u32;
        let mut x = 0.0;
        // SAFETY: a NULL instance must be rejected, not dereferenced.
        Some(unsafe {
            match op {
                Op::FreeInstance { .. } => {
                    (api.free_instance)(null);
                    return None;
                }
                Op::SetupExperiment { .. } | Op::GetStatus { .. } => return None,
                Op::EnterInitializationMode { .. } => {
                    (api.enter_initialization_mode)(null, false, 0.0, 0.0, false, 0.0)
                }
                Op::ExitInitializationMode { .. } => (api.exit_initialization_mode)(null),
                Op::Terminate { .. } => (api.terminate)(null),
                Op::Reset { .. } => (api.reset)(null),
                Op::SetReal { .. } => (api.set_float64)(null, &vr, 1, &x, 1),
                Op::DoStep { h_s, .. } => {
                    let (mut a, mut b, mut c) = (0u8, 0u8, 0u8);
                    let mut t = 0.0;
                    (api.do_step)(
                        null,
                        0.0,
                        *h_s,
                        false,
                        byte(&mut a),
                        byte(&mut b),
                        byte(&mut c),
                        &mut t,
                    )
                }
                Op::GetFmuState { .. } => {
                    let mut s: State = std::ptr::null_mut();
                    (api.get_fmu_state)(null, &mut s)
                }
                Op::SetDebugLogging { .. } => {
                    (api.set_debug_logging)(null, true, 0, std::ptr::null())
                }
                Op::VariableDependencies { .. } => {
                    let mut n = 0usize;
                    (api.get_number_of_variable_dependencies)(null, vr, &mut n)
                }
                _ => (api.get_float64)(null, &vr, 1, &mut x, 1),
            }
        })
    }

    fn illegal(&self, op: &Op, lifecycle: Lifecycle) -> Option<String> {
        call_of(op)?.check(lifecycle).err()
    }
}

/// One FMI 3.0 instance with its recorded log; freed on drop.
struct Instance3<'a> {
    api: &'a Api3,
    c: Instance,
    log: Box<Log>,
    /// Whether a `logMessage` was given.
    records: bool,
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        // SAFETY: freed exactly once; the log it points to is dropped after this.
        unsafe { (self.api.free_instance)(self.c) }
    }
}

impl FmuInstance for Instance3<'_> {
    fn messages(&self) -> Vec<Message> {
        self.log.lock().expect("log").clone()
    }

    fn clear_log(&self) {
        self.log.lock().expect("log").clear();
    }

    fn records_log(&self) -> bool {
        self.records
    }

    fn setup_experiment(&self, _: &Experiment) -> Option<Status> {
        None
    }

    fn enter_initialization_mode(&self, e: &Experiment) -> Status {
        // SAFETY: live instance.
        unsafe {
            (self.api.enter_initialization_mode)(
                self.c,
                e.tolerance.is_some(),
                e.tolerance.unwrap_or(0.0),
                e.start_s,
                e.stop_s.is_some(),
                e.stop_s.unwrap_or(0.0),
            )
        }
    }

    fn exit_initialization_mode(&self) -> Status {
        // SAFETY: live instance.
        unsafe { (self.api.exit_initialization_mode)(self.c) }
    }

    fn terminate(&self) -> Status {
        // SAFETY: live instance.
        unsafe { (self.api.terminate)(self.c) }
    }

    fn reset(&self) -> Status {
        // SAFETY: live instance.
        unsafe { (self.api.reset)(self.c) }
    }

    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        // SAFETY: live instance; arrays of the lengths given.
        unsafe {
            (self.api.set_float64)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: live instance; arrays of the lengths given.
        let s = unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        (s, out)
    }

    fn set_integer(&self, vr: u32, value: i32) -> Status {
        // SAFETY: live instance; one value reference, one value.
        unsafe { (self.api.set_int32)(self.c, &vr, 1, &value, 1) }
    }

    fn get_integer(&self, vr: u32) -> Status {
        let mut v = 0;
        // SAFETY: live instance; one value reference, one writable value.
        unsafe { (self.api.get_int32)(self.c, &vr, 1, &mut v, 1) }
    }

    fn set_boolean(&self, vr: u32, value: bool) -> Status {
        // SAFETY: live instance; one value reference, one value.
        unsafe { (self.api.set_boolean)(self.c, &vr, 1, &value, 1) }
    }

    fn get_boolean(&self, vr: u32) -> (Status, Result<bool, String>) {
        let mut b = 7u8;
        // SAFETY: live instance; one value reference, one writable byte (read as raw bytes,
        // since a C bool other than 0 or 1 is not a Rust bool).
        let status = unsafe { (self.api.get_boolean)(self.c, &vr, 1, byte(&mut b), 1) };
        let value = match b {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("byte {other}")),
        };
        (status, value)
    }

    fn set_string(&self, vr: u32, value: &str) -> Status {
        let text = CString::new(value).expect("string without NUL");
        let p = text.as_ptr();
        // SAFETY: live instance; one value reference, one NUL-terminated string.
        unsafe { (self.api.set_string)(self.c, &vr, 1, &p, 1) }
    }

    fn get_string(&self, vr: u32) -> (Status, Option<String>) {
        let mut p: *const c_char = std::ptr::null();
        // SAFETY: live instance; one value reference, one writable pointer.
        let s = unsafe { (self.api.get_string)(self.c, &vr, 1, &mut p, 1) };
        let text = (!p.is_null())
            // SAFETY: the FMU returns a NUL-terminated string valid until its next call.
            .then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        (s, text)
    }

    fn null_array(&self, call: NullArray, vr: u32, state: FmuState) -> Option<Status> {
        let api = self.api;
        let c = self.c;
        let vr = [vr; 2];
        let null_vr: *const Vr = std::ptr::null();
        let mut x = [0.0; 2];
        // SAFETY: each call passes one NULL array of length 2 (or a NULL output) to be refused;
        // the others are valid.
        Some(unsafe {
            match call {
                NullArray::GetRealReferences => (api.get_float64)(c, null_vr, 2, x.as_mut_ptr(), 2),
                NullArray::GetRealValues => {
                    (api.get_float64)(c, vr.as_ptr(), 2, std::ptr::null_mut(), 2)
                }
                NullArray::SetRealValues => {
                    (api.set_float64)(c, vr.as_ptr(), 2, std::ptr::null(), 2)
                }
                NullArray::GetIntegerValues => {
                    (api.get_int32)(c, vr.as_ptr(), 2, std::ptr::null_mut(), 2)
                }
                NullArray::SetBooleanReferences => {
                    let b = [true; 2];
                    (api.set_boolean)(c, null_vr, 2, b.as_ptr(), 2)
                }
                NullArray::GetStringValues => {
                    (api.get_string)(c, vr.as_ptr(), 2, std::ptr::null_mut(), 2)
                }
                NullArray::GetFmuState => (api.get_fmu_state)(c, std::ptr::null_mut()),
                NullArray::SerializedSize => {
                    (api.serialized_fmu_state_size)(c, state.0, std::ptr::null_mut())
                }
                NullArray::StepFlags => {
                    let null = std::ptr::null_mut();
                    (api.do_step)(c, 0.0, 1e-3, false, null, null, null, std::ptr::null_mut())
                }
                NullArray::DependencyCount => {
                    (api.get_number_of_variable_dependencies)(c, vr[0], std::ptr::null_mut())
                }
            }
        })
    }

    fn do_step(&self, current_s: f64, h_s: f64, no_set_prior: bool) -> (Status, Option<StepFlags>) {
        let (mut event, mut terminate, mut early) = (7u8, 7u8, 7u8);
        let mut last = f64::NAN;
        // SAFETY: live instance; every output is a writable local.
        let status = unsafe {
            (self.api.do_step)(
                self.c,
                current_s,
                h_s,
                no_set_prior,
                byte(&mut event),
                byte(&mut terminate),
                byte(&mut early),
                &mut last,
            )
        };
        let flags = StepFlags {
            terminate,
            early_return: early,
            event_handling: event,
            last_successful_s: last,
        };
        (status, (status <= DISCARD).then_some(flags))
    }

    fn get_state_into(&self, state: &mut FmuState) -> Status {
        // SAFETY: live instance; the handle is NULL or one the FMU returned.
        unsafe { (self.api.get_fmu_state)(self.c, &mut state.0) }
    }

    fn set_state(&self, state: FmuState) -> Status {
        // SAFETY: live instance.
        unsafe { (self.api.set_fmu_state)(self.c, state.0) }
    }

    fn free_state(&self, mut state: FmuState) -> (Status, bool) {
        // SAFETY: live instance; the handle is written back to a local.
        let status = unsafe { (self.api.free_fmu_state)(self.c, &mut state.0) };
        (status, state.is_null())
    }

    fn serialized_state_size(&self, state: FmuState) -> (Status, usize) {
        let mut n = 0usize;
        // SAFETY: live instance; the size is written to a local.
        let status = unsafe { (self.api.serialized_fmu_state_size)(self.c, state.0, &mut n) };
        (status, n)
    }

    fn serialize_state(&self, state: FmuState, bytes: *mut u8, len: usize) -> Status {
        // SAFETY: live instance; `bytes` is valid for `len` bytes or NULL (to be refused).
        unsafe { (self.api.serialize_fmu_state)(self.c, state.0, bytes, len) }
    }

    fn deserialize_state(&self, bytes: *const u8, len: usize, state: &mut FmuState) -> Status {
        // SAFETY: live instance; `bytes` is valid for `len` bytes or NULL (to be refused).
        unsafe { (self.api.deserialize_fmu_state)(self.c, bytes, len, &mut state.0) }
    }

    fn status_query(&self, _: StatusFunction, _: i32) -> Option<Result<Status, String>> {
        None
    }

    fn dependencies(
        &self,
        vr: u32,
        count: DependencyCount,
    ) -> Option<Result<(Status, Vec<u32>), String>> {
        let name = |s| status_name(Version::Fmi3, s);
        let mut n = usize::MAX;
        // SAFETY: live instance; the count is written to a local.
        let status = unsafe { (self.api.get_number_of_variable_dependencies)(self.c, vr, &mut n) };
        if status > WARNING || count == DependencyCount::Number {
            return Some(Ok((status, Vec::new())));
        }
        // More dependencies than there can be variables is a wrong answer, not an allocation.
        if n > 1 << 20 {
            return Some(Err(format!("{} with nDependencies = {n}", name(status))));
        }
        let m = if count == DependencyCount::OneMore {
            n + 1
        } else {
            n
        };
        let mut elements = vec![usize::MAX; m.max(1)];
        let mut independents = vec![u32::MAX; m.max(1)];
        let mut independent_elements = vec![usize::MAX; m.max(1)];
        let mut kinds: Vec<fmi3DependencyKind> = vec![fmi3DependencyKind::MAX; m.max(1)];
        // SAFETY: live instance; every array holds at least `m` elements.
        let status = unsafe {
            (self.api.get_variable_dependencies)(
                self.c,
                vr,
                elements.as_mut_ptr(),
                independents.as_mut_ptr(),
                independent_elements.as_mut_ptr(),
                kinds.as_mut_ptr(),
                m,
            )
        };
        if status <= WARNING
            && let Some(k) = kinds[..m].iter().find(|k| **k > FMI3_DEPENDENT)
        {
            return Some(Err(format!(
                "{} with the dependency kind {k} (not an fmi3DependencyKind)",
                name(status)
            )));
        }
        independents.truncate(m);
        Some(Ok((status, independents)))
    }

    fn set_debug_logging(&self, on: bool, categories: &[&CStr]) -> Status {
        let ptrs: Vec<*const c_char> = categories.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: live instance; `ptrs` holds NUL-terminated strings.
        unsafe { (self.api.set_debug_logging)(self.c, on, ptrs.len(), ptrs.as_ptr()) }
    }

    fn unsupported(&self, function: Unsupported, output: u32, input: u32) -> Option<Status> {
        let api = self.api;
        let c = self.c;
        let mut x = 0.0;
        let seed = 1.0;
        let order = 1i32;
        // SAFETY: live instance; one valid element in every array.
        Some(unsafe {
            match function {
                Unsupported::DirectionalDerivative => {
                    (api.get_directional_derivative)(c, &output, 1, &input, 1, &seed, 1, &mut x, 1)
                }
                Unsupported::AdjointDerivative => {
                    (api.get_adjoint_derivative)(c, &input, 1, &output, 1, &seed, 1, &mut x, 1)
                }
                Unsupported::GetOutputDerivatives => {
                    (api.get_output_derivatives)(c, &output, 1, &order, &mut x, 1)
                }
                Unsupported::EnterEventMode => (api.enter_event_mode)(c),
                Unsupported::EnterConfigurationMode => (api.enter_configuration_mode)(c),
                Unsupported::UpdateDiscreteStates => {
                    let mut b = [7u8; 5];
                    let mut t = 0.0;
                    let [p0, p1, p2, p3, p4] = b.each_mut().map(byte);
                    (api.update_discrete_states)(c, p0, p1, p2, p3, p4, &mut t)
                }
                Unsupported::GetFloat32 => {
                    let mut f = 0f32;
                    (api.get_float32)(c, &input, 1, &mut f, 1)
                }
                Unsupported::GetClock => {
                    let mut b = 0u8;
                    (api.get_clock)(c, &input, 1, byte(&mut b))
                }
                Unsupported::SetInputDerivatives | Unsupported::CancelStep => return None,
            }
        })
    }
}

/// The FMI 3.0 function an operation on a live instance calls (for the state table); `None` for
/// an operation without one.
fn call_of(op: &Op) -> Option<Call3> {
    Some(match op {
        Op::Instantiate { .. } | Op::FreeInstance { .. } => Call3::FreeInstance,
        Op::SetupExperiment { .. } | Op::GetStatus { .. } => return None,
        Op::EnterInitializationMode { .. } => Call3::EnterInitializationMode,
        Op::ExitInitializationMode { .. } => Call3::ExitInitializationMode,
        Op::Terminate { .. } => Call3::Terminate,
        Op::Reset { .. } => Call3::Reset,
        Op::SetReal { .. } => Call3::SetFloat64,
        Op::GetReal { .. } => Call3::GetFloat64,
        Op::SetInteger { .. } => Call3::SetInt32,
        Op::GetInteger { .. } => Call3::GetInt32,
        Op::SetBoolean { .. } => Call3::SetBoolean,
        Op::GetBoolean { .. } => Call3::GetBoolean,
        Op::SetString { .. } => Call3::SetString,
        Op::GetString { .. } => Call3::GetString,
        Op::NullArray { call, .. } => match call {
            NullArray::GetRealReferences | NullArray::GetRealValues => Call3::GetFloat64,
            NullArray::SetRealValues => Call3::SetFloat64,
            NullArray::GetIntegerValues => Call3::GetInt32,
            NullArray::SetBooleanReferences => Call3::SetBoolean,
            NullArray::GetStringValues => Call3::GetString,
            NullArray::GetFmuState => Call3::GetFMUState,
            NullArray::SerializedSize => Call3::SerializedFMUStateSize,
            NullArray::StepFlags => Call3::DoStep,
            NullArray::DependencyCount => Call3::GetNumberOfVariableDependencies,
        },
        Op::DoStep { .. } => Call3::DoStep,
        Op::GetFmuState { .. } => Call3::GetFMUState,
        Op::SetFmuState { .. } => Call3::SetFMUState,
        Op::FreeFmuState { .. } => Call3::FreeFMUState,
        Op::SerializeFmuState { .. } => Call3::SerializeFMUState,
        Op::DeSerializeFmuState { .. } => Call3::DeserializeFMUState,
        Op::SetDebugLogging { .. } => Call3::SetDebugLogging,
        Op::Unsupported { .. } => Call3::Unsupported("an unsupported function"),
        Op::VariableDependencies { count, .. } => match count {
            DependencyCount::Number => Call3::GetNumberOfVariableDependencies,
            DependencyCount::Exact | DependencyCount::OneMore => Call3::GetVariableDependencies,
        },
    })
}

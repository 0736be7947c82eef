//! The FMI 3.0 binding of the kit: the `fmi3*` co-simulation functions of a built shared library
//! ([`Api3::load`]), an FMU ([`Fmu3`]) and its instances ([`Instance3`]) with a recording
//! `logMessage`, driven by the same batteries as FMI 2.0 through [`Importer`] and [`Session`].

use crate::api::library_path;
use crate::driver::{Importer, Session, Status};
use crate::instance::{FmuState, OK};
use crate::layout::Layout;
use crate::log::{Log, Message};
use fmi_export::Model;
use fmi_export::fmi3::abi::*;
use fmi_export::lifecycle::Lifecycle;
use std::cell::Cell;
use std::ffi::CString;
use std::sync::Mutex;

/// The FMI 3.0 functions the kit and the fuzzer call, bound from one library.
pub struct Api3 {
    /// The loaded library, kept loaded while bound.
    pub library: libloading::Library,
    /// `fmi3GetVersion`.
    pub get_version: fmi3GetVersionFn,
    /// `fmi3SetDebugLogging`.
    pub set_debug_logging: fmi3SetDebugLoggingFn,
    /// `fmi3InstantiateCoSimulation`.
    pub instantiate_co_simulation: fmi3InstantiateCoSimulationFn,
    /// `fmi3FreeInstance`.
    pub free_instance: fmi3FreeInstanceFn,
    /// `fmi3EnterInitializationMode`.
    pub enter_initialization_mode: fmi3EnterInitializationModeFn,
    /// `fmi3ExitInitializationMode`.
    pub exit_initialization_mode: fmi3ExitInitializationModeFn,
    /// `fmi3Terminate`.
    pub terminate: fmi3TerminateFn,
    /// `fmi3Reset`.
    pub reset: fmi3ResetFn,
    /// `fmi3GetFloat64`.
    pub get_float64: fmi3GetFloat64Fn,
    /// `fmi3SetFloat64`.
    pub set_float64: fmi3SetFloat64Fn,
    /// `fmi3GetInt32`.
    pub get_int32: fmi3GetInt32Fn,
    /// `fmi3SetInt32`.
    pub set_int32: fmi3SetInt32Fn,
    /// `fmi3GetFMUState`.
    pub get_fmu_state: fmi3GetFMUStateFn,
    /// `fmi3SetFMUState`.
    pub set_fmu_state: fmi3SetFMUStateFn,
    /// `fmi3FreeFMUState`.
    pub free_fmu_state: fmi3FreeFMUStateFn,
    /// `fmi3SerializedFMUStateSize`.
    pub serialized_fmu_state_size: fmi3SerializedFMUStateSizeFn,
    /// `fmi3SerializeFMUState`.
    pub serialize_fmu_state: fmi3SerializeFMUStateFn,
    /// `fmi3DeserializeFMUState`.
    pub deserialize_fmu_state: fmi3DeserializeFMUStateFn,
    /// `fmi3DoStep`.
    pub do_step: fmi3DoStepFn,
    /// `fmi3InstantiateModelExchange`.
    pub instantiate_model_exchange: fmi3InstantiateModelExchangeFn,
    /// `fmi3InstantiateScheduledExecution`.
    pub instantiate_scheduled_execution: fmi3InstantiateScheduledExecutionFn,
    /// `fmi3EnterEventMode`.
    pub enter_event_mode: fmi3EnterEventModeFn,
    /// `fmi3EnterConfigurationMode`.
    pub enter_configuration_mode: fmi3EnterConfigurationModeFn,
    /// `fmi3GetBoolean`.
    pub get_boolean: fmi3GetBooleanFn,
    /// `fmi3SetBoolean`.
    pub set_boolean: fmi3SetBooleanFn,
    /// `fmi3GetString`.
    pub get_string: fmi3GetStringFn,
    /// `fmi3SetString`.
    pub set_string: fmi3SetStringFn,
    /// `fmi3GetFloat32`.
    pub get_float32: fmi3GetFloat32Fn,
    /// `fmi3GetClock`.
    pub get_clock: fmi3GetClockFn,
    /// `fmi3GetNumberOfVariableDependencies`.
    pub get_number_of_variable_dependencies: fmi3GetNumberOfVariableDependenciesFn,
    /// `fmi3GetVariableDependencies`.
    pub get_variable_dependencies: fmi3GetVariableDependenciesFn,
    /// `fmi3GetDirectionalDerivative`.
    pub get_directional_derivative: fmi3GetDirectionalDerivativeFn,
    /// `fmi3GetAdjointDerivative`.
    pub get_adjoint_derivative: fmi3GetAdjointDerivativeFn,
    /// `fmi3GetOutputDerivatives`.
    pub get_output_derivatives: fmi3GetOutputDerivativesFn,
    /// `fmi3UpdateDiscreteStates`.
    pub update_discrete_states: fmi3UpdateDiscreteStatesFn,
}

impl Api3 {
    /// Loads the shared library at `path` and binds the functions; panics naming a missing one.
    pub fn load(path: &std::path::Path) -> Api3 {
        Api3::try_load(path).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Loads the shared library at `path` and binds the functions; `Err` saying which library
    /// failed to load or which function it lacks.
    pub fn try_load(path: &std::path::Path) -> Result<Api3, String> {
        // SAFETY: loading one of the workspace's FMU libraries, whose initialisers are Rust's.
        let lib = unsafe { libloading::Library::new(path) }
            .map_err(|e| format!("loading {}: {e}", path.display()))?;
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: each function is bound to its abi type, that of fmi3FunctionTypes.h
                // (and the one export_fmi3! exports it with).
                *unsafe { lib.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| format!("{} lacks {}: {e}", path.display(), $name))?
            };
        }
        Ok(Api3 {
            get_version: f!("fmi3GetVersion"),
            set_debug_logging: f!("fmi3SetDebugLogging"),
            instantiate_co_simulation: f!("fmi3InstantiateCoSimulation"),
            free_instance: f!("fmi3FreeInstance"),
            enter_initialization_mode: f!("fmi3EnterInitializationMode"),
            exit_initialization_mode: f!("fmi3ExitInitializationMode"),
            terminate: f!("fmi3Terminate"),
            reset: f!("fmi3Reset"),
            get_float64: f!("fmi3GetFloat64"),
            set_float64: f!("fmi3SetFloat64"),
            get_int32: f!("fmi3GetInt32"),
            set_int32: f!("fmi3SetInt32"),
            get_fmu_state: f!("fmi3GetFMUState"),
            set_fmu_state: f!("fmi3SetFMUState"),
            free_fmu_state: f!("fmi3FreeFMUState"),
            serialized_fmu_state_size: f!("fmi3SerializedFMUStateSize"),
            serialize_fmu_state: f!("fmi3SerializeFMUState"),
            deserialize_fmu_state: f!("fmi3DeserializeFMUState"),
            do_step: f!("fmi3DoStep"),
            instantiate_model_exchange: f!("fmi3InstantiateModelExchange"),
            instantiate_scheduled_execution: f!("fmi3InstantiateScheduledExecution"),
            enter_event_mode: f!("fmi3EnterEventMode"),
            enter_configuration_mode: f!("fmi3EnterConfigurationMode"),
            get_boolean: f!("fmi3GetBoolean"),
            set_boolean: f!("fmi3SetBoolean"),
            get_string: f!("fmi3GetString"),
            set_string: f!("fmi3SetString"),
            get_float32: f!("fmi3GetFloat32"),
            get_clock: f!("fmi3GetClock"),
            get_number_of_variable_dependencies: f!("fmi3GetNumberOfVariableDependencies"),
            get_variable_dependencies: f!("fmi3GetVariableDependencies"),
            get_directional_derivative: f!("fmi3GetDirectionalDerivative"),
            get_adjoint_derivative: f!("fmi3GetAdjointDerivative"),
            get_output_derivatives: f!("fmi3GetOutputDerivatives"),
            update_discrete_states: f!("fmi3UpdateDiscreteStates"),
            library: lib,
        })
    }
}

/// One FMI 3.0 FMU under test: its functions and what its modelDescription declares (the same
/// variable table, value references and token as its FMI 2.0 build).
pub struct Fmu3 {
    /// The functions.
    pub api: Api3,
    /// The variables and identity (the instantiation token is the FMI 2.0 GUID).
    pub layout: Layout,
}

impl Fmu3 {
    /// The built shared library of crate `crate_name` (underscored) whose model is `M`.
    pub fn load<M: Model>(crate_name: &str) -> Fmu3 {
        Fmu3 {
            api: Api3::load(&library_path(crate_name)),
            layout: Layout::of::<M>(),
        }
    }

    /// `fmi3InstantiateCoSimulation` with `token` as the instantiation token; `Err` with the
    /// logged messages when it returned NULL.
    pub fn try_instantiate(&self, token: &str) -> Result<Instance3<'_>, Vec<Message>> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = c"test";
        let token = CString::new(token).expect("token without NUL");
        let resources = c"/tmp/fmi-testkit/resources/";
        // SAFETY: valid NUL-terminated strings and logger; `log` lives as long as the instance
        // (it moves into it).
        let c = unsafe {
            (self.api.instantiate_co_simulation)(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                &*log as *const Log as *mut _,
                Some(record),
                None,
            )
        };
        if c.is_null() {
            Err(log.lock().expect("log").clone())
        } else {
            Ok(Instance3 {
                fmu: self,
                c,
                log,
                start_s: Cell::new(0.0),
            })
        }
    }
}

/// The recording `logMessage` of FMI 3.0: the instance environment is the address of the instance's
/// [`crate::log::Log`] (or NULL: nothing is recorded).
///
/// # Safety
/// Called by the FMU: `env` is NULL or the address of a live `Log`; `category` and `message` are
/// NULL or NUL-terminated.
pub unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the environment is the address of a `Log` that outlives the instance, and the FMU
    // passes NUL-terminated strings.
    unsafe { crate::log::record_in(env, status, category, message) }
}

/// One FMI 3.0 instance with its recorded log; freed on drop.
pub struct Instance3<'a> {
    /// The FMU it belongs to.
    pub fmu: &'a Fmu3,
    /// The instance pointer `fmi3InstantiateCoSimulation` returned.
    pub c: fmi3Instance,
    log: Box<Log>,
    /// The start time (s) the next `fmi3EnterInitializationMode` passes ([`Session::setup`]).
    start_s: Cell<f64>,
}

// SAFETY: an instance may be driven from any one thread at a time (canBeInstantiatedOnlyOncePer
// Process = false, and the export layer keeps no global mutable state).
unsafe impl Send for Instance3<'_> {}

impl Importer for Fmu3 {
    type Instance<'a> = Instance3<'a>;

    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn instantiate(&self) -> Instance3<'_> {
        self.try_instantiate(&self.layout.guid)
            .unwrap_or_else(|log| panic!("fmi3InstantiateCoSimulation returned NULL: {log:?}"))
    }

    fn c_name(&self, fmi2_name: &str) -> &'static str {
        crate::driver::c_names(fmi2_name).1
    }

    fn state_name(&self, state: Lifecycle) -> &'static str {
        fmi_export::fmi3::lifecycle::state_name(state)
    }
}

impl Session for Instance3<'_> {
    fn layout(&self) -> &Layout {
        &self.fmu.layout
    }

    fn messages(&self) -> Vec<Message> {
        self.log.lock().expect("log").clone()
    }

    fn setup(&self, start_s: f64) -> Status {
        self.start_s.set(start_s);
        OK
    }

    fn enter_init(&self) -> Status {
        // SAFETY: `c` is a live instance of this FMU (here and in every method below).
        unsafe {
            (self.fmu.api.enter_initialization_mode)(
                self.c,
                false,
                0.0,
                self.start_s.get(),
                false,
                0.0,
            )
        }
    }

    fn exit_init(&self) -> Status {
        unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
    }

    fn step(&self, t: f64, h: f64) -> Status {
        let (mut event, mut terminate, mut early) = (true, true, true);
        let mut last = f64::NAN;
        unsafe {
            (self.fmu.api.do_step)(
                self.c,
                t,
                h,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        }
    }

    fn terminate(&self) -> Status {
        unsafe { (self.fmu.api.terminate)(self.c) }
    }

    fn reset(&self) -> Status {
        unsafe { (self.fmu.api.reset)(self.c) }
    }

    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        unsafe {
            (self.fmu.api.set_float64)(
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
        let s = unsafe {
            (self.fmu.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        (s, out)
    }

    fn set_integer(&self, vr: u32, value: i32) -> Status {
        unsafe { (self.fmu.api.set_int32)(self.c, &vr, 1, &value, 1) }
    }

    fn get_integer(&self, vr: u32) -> (Status, i32) {
        let mut v = i32::MIN;
        let s = unsafe { (self.fmu.api.get_int32)(self.c, &vr, 1, &mut v, 1) };
        (s, v)
    }

    fn get_state_into(&self, slot: &mut FmuState) -> Status {
        unsafe { (self.fmu.api.get_fmu_state)(self.c, &mut slot.0) }
    }

    fn set_state(&self, s: FmuState) -> Status {
        unsafe { (self.fmu.api.set_fmu_state)(self.c, s.0) }
    }

    fn free_state(&self, mut s: FmuState) -> (Status, bool) {
        let status = unsafe { (self.fmu.api.free_fmu_state)(self.c, &mut s.0) };
        (status, s.is_null())
    }

    fn serialize(&self, s: FmuState) -> (Status, Vec<u8>) {
        let mut size = 0usize;
        let st = unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, s.0, &mut size) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let st =
            unsafe { (self.fmu.api.serialize_fmu_state)(self.c, s.0, bytes.as_mut_ptr(), size) };
        (st, bytes)
    }

    fn serialize_into(&self, s: FmuState, size: usize) -> Status {
        let mut bytes = vec![0u8; size];
        unsafe { (self.fmu.api.serialize_fmu_state)(self.c, s.0, bytes.as_mut_ptr(), size) }
    }

    fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState) {
        let mut s = FmuState::null();
        let st = unsafe {
            (self.fmu.api.deserialize_fmu_state)(self.c, bytes.as_ptr(), bytes.len(), &mut s.0)
        };
        (st, s)
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        // SAFETY: freed exactly once; the log it points to is dropped after this.
        unsafe { (self.fmu.api.free_instance)(self.c) }
    }
}

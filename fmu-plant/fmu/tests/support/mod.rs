//! Loads the built SpinePlant cdylib with libloading and drives it through raw FMI 2.0 calls, with a
//! logger that records every message, so tests see the library exactly as an importer does.
//!
//! The cdylib: cargo builds the `cdylib` crate type of this package's library before its integration
//! tests, as `target/<profile>/deps/libspine_plant_fmu.so`, the folder of the test binary itself. (The
//! copy in `target/<profile>/` is only refreshed by `cargo build`, so it may be stale: not used.)
#![allow(dead_code)]

use fmi_export::Described;
use fmi_export::abi::*;
use spine_plant_fmu::SpinePlant;
use std::ffi::{CStr, CString, c_char};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

/// fmi2OK .. fmi2Fatal.
pub const OK: fmi2Status = 0;
pub const WARNING: fmi2Status = 1;
pub const DISCARD: fmi2Status = 2;
pub const ERROR: fmi2Status = 3;

/// Path of the built cdylib.
pub fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let p = exe
        .parent()
        .expect("deps folder")
        .join("libspine_plant_fmu.so");
    assert!(
        p.is_file(),
        "{} not found: cargo builds it next to the test binary",
        p.display()
    );
    p
}

/// The 34 functions of one loaded library.
pub struct Api {
    _lib: libloading::Library,
    pub instantiate: fmi2InstantiateFn,
    pub free_instance: fmi2FreeInstanceFn,
    pub set_debug_logging: fmi2SetDebugLoggingFn,
    pub setup_experiment: fmi2SetupExperimentFn,
    pub enter_initialization_mode: fmi2ComponentFn,
    pub exit_initialization_mode: fmi2ComponentFn,
    pub terminate: fmi2ComponentFn,
    pub reset: fmi2ComponentFn,
    pub get_real: fmi2GetRealFn,
    pub get_integer: fmi2GetIntegerFn,
    pub get_boolean: fmi2GetBooleanFn,
    pub set_real: fmi2SetRealFn,
    pub set_integer: fmi2SetIntegerFn,
    pub set_boolean: fmi2SetBooleanFn,
    pub get_fmu_state: fmi2GetFMUstateFn,
    pub set_fmu_state: fmi2SetFMUstateFn,
    pub free_fmu_state: fmi2FreeFMUstateFn,
    pub serialized_size: fmi2SerializedFMUstateSizeFn,
    pub serialize: fmi2SerializeFMUstateFn,
    pub deserialize: fmi2DeSerializeFMUstateFn,
    pub get_directional_derivative: fmi2GetDirectionalDerivativeFn,
    pub do_step: fmi2DoStepFn,
    pub get_status: fmi2GetStatusFn,
    pub get_real_status: fmi2GetRealStatusFn,
    pub get_boolean_status: fmi2GetBooleanStatusFn,
}

/// The library, loaded once per test binary.
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| unsafe {
        let lib = libloading::Library::new(library_path()).expect("load libspine_plant_fmu.so");
        macro_rules! f {
            ($name:literal) => {
                *lib.get(concat!($name, "\0").as_bytes()).expect($name)
            };
        }
        Api {
            instantiate: f!("fmi2Instantiate"),
            free_instance: f!("fmi2FreeInstance"),
            set_debug_logging: f!("fmi2SetDebugLogging"),
            setup_experiment: f!("fmi2SetupExperiment"),
            enter_initialization_mode: f!("fmi2EnterInitializationMode"),
            exit_initialization_mode: f!("fmi2ExitInitializationMode"),
            terminate: f!("fmi2Terminate"),
            reset: f!("fmi2Reset"),
            get_real: f!("fmi2GetReal"),
            get_integer: f!("fmi2GetInteger"),
            get_boolean: f!("fmi2GetBoolean"),
            set_real: f!("fmi2SetReal"),
            set_integer: f!("fmi2SetInteger"),
            set_boolean: f!("fmi2SetBoolean"),
            get_fmu_state: f!("fmi2GetFMUstate"),
            set_fmu_state: f!("fmi2SetFMUstate"),
            free_fmu_state: f!("fmi2FreeFMUstate"),
            serialized_size: f!("fmi2SerializedFMUstateSize"),
            serialize: f!("fmi2SerializeFMUstate"),
            deserialize: f!("fmi2DeSerializeFMUstate"),
            get_directional_derivative: f!("fmi2GetDirectionalDerivative"),
            do_step: f!("fmi2DoStep"),
            get_status: f!("fmi2GetStatus"),
            get_real_status: f!("fmi2GetRealStatus"),
            get_boolean_status: f!("fmi2GetBooleanStatus"),
            _lib: lib,
        }
    })
}

/// The description the library was built from (same code, linked as rlib): GUID and value references.
pub fn description() -> &'static Described<SpinePlant> {
    static D: OnceLock<Described<SpinePlant>> = OnceLock::new();
    D.get_or_init(|| Described::try_new().expect("valid table"))
}

/// Value reference of `name`.
pub fn vr(name: &str) -> u32 {
    description()
        .value_reference(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// One logged message.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

/// Messages of one instance.
pub type Log = Arc<Mutex<Vec<Message>>>;

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let log = unsafe { &*(env as *const Mutex<Vec<Message>>) };
    if let Ok(mut v) = log.lock() {
        v.push(Message {
            status,
            category: text(category),
            text: text(message),
        });
    }
}

/// The recording logger as the variadic FMI logger type. The FMU passes no variadic arguments (its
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
    let f: Plain = record;
    // SAFETY: see the doc comment.
    Some(unsafe {
        std::mem::transmute::<
            Plain,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    })
}

/// An instance with its own recorded log; freed on drop.
pub struct Instance {
    pub c: fmi2Component,
    pub log: Log,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: an FMI instance may be driven from any one thread at a time.
unsafe impl Send for Instance {}

/// Arguments of `fmi2Instantiate`, with the correct ones as default.
pub struct Args {
    pub name: String,
    pub fmu_type: fmi2Type,
    pub guid: String,
    pub resources: Option<String>,
    pub logging_on: bool,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            name: "test".into(),
            fmu_type: 1,
            guid: description().guid().to_string(),
            resources: Some("file:///tmp/SpinePlant/resources".into()),
            logging_on: false,
        }
    }
}

/// Instantiate; `Err(log)` when the FMU returned NULL.
pub fn try_instantiate(args: Args) -> Result<Instance, Vec<Message>> {
    let log: Log = Arc::new(Mutex::new(Vec::new()));
    let callbacks = Box::new(fmi2CallbackFunctions {
        logger: recording_logger(),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: Arc::as_ptr(&log) as *mut _,
    });
    let name = CString::new(args.name).unwrap();
    let guid = CString::new(args.guid).unwrap();
    let resources = args.resources.map(|r| CString::new(r).unwrap());
    let c = unsafe {
        (api().instantiate)(
            name.as_ptr(),
            args.fmu_type,
            guid.as_ptr(),
            resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
            &*callbacks,
            0,
            i32::from(args.logging_on),
        )
    };
    if c.is_null() {
        let messages = log.lock().unwrap().clone();
        Err(messages)
    } else {
        Ok(Instance {
            c,
            log,
            _callbacks: callbacks,
        })
    }
}

/// Instantiate with correct arguments.
pub fn instantiate() -> Instance {
    try_instantiate(Args::default()).unwrap_or_else(|log| panic!("instantiate failed: {log:?}"))
}

impl Instance {
    /// The messages so far.
    pub fn messages(&self) -> Vec<Message> {
        self.log.lock().unwrap().clone()
    }
    /// The last message (panics if none).
    pub fn last(&self) -> Message {
        self.messages().last().cloned().expect("a logged message")
    }
    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }
    pub fn setup(&self, start: f64) -> fmi2Status {
        unsafe { (api().setup_experiment)(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (api().enter_initialization_mode)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (api().exit_initialization_mode)(self.c) }
    }
    /// setup(0) + enter + exit, asserting OK.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0), OK, "{:?}", self.messages());
        assert_eq!(self.enter_init(), OK, "{:?}", self.messages());
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (api().do_step)(self.c, t, h, 0) }
    }
    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe { (api().set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn get_reals_vr(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { (api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_reals(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let (s, out) = self.get_reals_vr(&vrs);
        assert!(
            s <= WARNING,
            "fmi2GetReal returned {s}: {:?}",
            self.messages()
        );
        out
    }
    pub fn terminated(&self) -> (fmi2Status, bool) {
        let mut b = -1;
        let s = unsafe { (api().get_boolean_status)(self.c, 3, &mut b) };
        (s, b == 1)
    }
    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { (api().get_real_status)(self.c, 2, &mut t) };
        (s, t)
    }
    /// Save the FMU state.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { (api().get_fmu_state)(self.c, &mut s) },
            OK,
            "{:?}",
            self.messages()
        );
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (api().set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { (api().free_fmu_state)(self.c, &mut s) }, OK);
        assert!(s.is_null());
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { (api().serialized_size)(self.c, s, &mut n) },
            OK,
            "{:?}",
            self.messages()
        );
        let mut bytes = vec![0u8; n];
        assert_eq!(
            unsafe { (api().serialize)(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, n) },
            OK
        );
        bytes
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe {
            (api().deserialize)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        (st, s)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { (api().free_instance)(self.c) }
    }
}

/// Every output name of the FMU, in value-reference order.
pub fn output_vrs() -> Vec<u32> {
    description()
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == fmi_export::Causality::Output)
        .map(|(i, _)| i as u32)
        .collect()
}

/// Ten activation names in muscle order.
pub fn activation_names() -> Vec<String> {
    fmu_plant::names::MUSCLE_NAMES
        .iter()
        .map(|m| format!("muscle.{m}.activation"))
        .collect()
}

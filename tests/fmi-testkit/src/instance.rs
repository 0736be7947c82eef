//! An FMU (its functions and layout) and its instances, driven through the raw FMI 2.0 calls with a
//! recording logger. Every method is one FMI call (or a fixed sequence of them) and returns the status,
//! so a test asserts what the standard says the FMU must return.

use crate::api::{Api, library_path};
use crate::layout::Layout;
use crate::log::{Log, Message, recording_logger};
use fmi_export::Model;
use fmi_export::abi::*;
use std::ffi::{CStr, CString};
use std::sync::Mutex;

/// fmi2OK.
pub const OK: fmi2Status = 0;
/// fmi2Warning.
pub const WARNING: fmi2Status = 1;
/// fmi2Discard.
pub const DISCARD: fmi2Status = 2;
/// fmi2Error.
pub const ERROR: fmi2Status = 3;
/// fmi2ModelExchange.
pub const MODEL_EXCHANGE: fmi2Type = 0;
/// fmi2CoSimulation.
pub const CO_SIMULATION: fmi2Type = 1;
/// fmi2StatusKind fmi2DoStepStatus.
pub const DO_STEP_STATUS: fmi2StatusKind = 0;
/// fmi2StatusKind fmi2LastSuccessfulTime.
pub const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// fmi2StatusKind fmi2Terminated.
pub const TERMINATED: fmi2StatusKind = 3;

/// An FMU state handle (`fmi2FMUstate`) as the FMU returned it; NULL when there is none.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FmuState(pub fmi2FMUstate);

impl FmuState {
    /// NULL: no state (what `fmi2GetFMUstate` is given to allocate a new one).
    pub fn null() -> FmuState {
        FmuState(std::ptr::null_mut())
    }

    /// Whether the handle is NULL.
    pub fn is_null(self) -> bool {
        self.0.is_null()
    }
}

/// One FMU under test: its functions and what its modelDescription declares.
pub struct Fmu {
    /// The functions.
    pub api: Api,
    /// The variables and identity.
    pub layout: Layout,
}

impl Fmu {
    /// The built shared library of crate `crate_name` (underscored) whose model is `M`.
    pub fn load<M: Model>(crate_name: &str) -> Fmu {
        Fmu {
            api: Api::load(&library_path(crate_name)),
            layout: Layout::of::<M>(),
        }
    }

    /// `api` (e.g. [`crate::linked_api!`]) with the layout of model `M`.
    pub fn with_api<M: Model>(api: Api) -> Fmu {
        Fmu {
            api,
            layout: Layout::of::<M>(),
        }
    }

    /// Value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.layout.vr(name)
    }

    /// `fmi2Instantiate` with `args`; `Err` with the logged messages when it returned NULL.
    pub fn try_instantiate(&self, args: Args) -> Result<Instance<'_>, Vec<Message>> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: recording_logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const Log as *mut _,
        });
        let name = CString::new(args.name).expect("name without NUL");
        let guid = CString::new(args.guid.unwrap_or_else(|| self.layout.guid.clone()))
            .expect("GUID without NUL");
        let resources = args
            .resources
            .map(|r| CString::new(r).expect("URI without NUL"));
        // SAFETY: valid NUL-terminated strings and callbacks; `log` and `callbacks` live as long as the
        // instance (they move into it).
        let c = unsafe {
            (self.api.instantiate)(
                name.as_ptr(),
                args.fmu_type,
                guid.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                FMI2_FALSE,
                fmi2Boolean::from(args.logging_on),
            )
        };
        if c.is_null() {
            Err(log.lock().expect("log").clone())
        } else {
            Ok(Instance {
                fmu: self,
                c,
                log,
                _callbacks: callbacks,
            })
        }
    }

    /// `fmi2Instantiate` with correct arguments; panics with the log if it returned NULL.
    pub fn instantiate(&self) -> Instance<'_> {
        self.try_instantiate(Args::default())
            .unwrap_or_else(|log| panic!("fmi2Instantiate returned NULL: {log:?}"))
    }

    /// An instance set up, initialised with `parameters` (value reference, value) set before
    /// initialisation; panics with the log on a failure.
    pub fn initialised(&self, parameters: &[(u32, f64)]) -> Instance<'_> {
        let i = self.instantiate();
        assert_eq!(i.setup(0.0), OK, "{:?}", i.messages());
        for &(vr, value) in parameters {
            assert_eq!(i.set_real(vr, value), OK, "{:?}", i.messages());
        }
        assert_eq!(i.enter_init(), OK, "{:?}", i.messages());
        assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
        i
    }
}

/// Arguments of `fmi2Instantiate`; the default is what a correct importer passes.
#[derive(Clone, Debug)]
pub struct Args {
    /// instanceName.
    pub name: String,
    /// fmuType.
    pub fmu_type: fmi2Type,
    /// fmuGUID (None: the FMU's own).
    pub guid: Option<String>,
    /// fmuResourceLocation (None: NULL).
    pub resources: Option<String>,
    /// loggingOn.
    pub logging_on: bool,
}

impl Default for Args {
    fn default() -> Self {
        Args {
            name: "test".into(),
            fmu_type: CO_SIMULATION,
            guid: None,
            resources: Some("file:///tmp/fmi-testkit/resources".into()),
            logging_on: false,
        }
    }
}

/// One instance with its recorded log; freed on drop.
pub struct Instance<'a> {
    /// The FMU it belongs to.
    pub fmu: &'a Fmu,
    /// The component pointer `fmi2Instantiate` returned.
    pub c: fmi2Component,
    log: Box<Log>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: an FMI 2.0 instance may be driven from any one thread at a time (canBeInstantiatedOnlyOnce
// PerProcess = false, and the export layer keeps no global mutable state).
unsafe impl Send for Instance<'_> {}

impl Instance<'_> {
    fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// The messages logged so far.
    pub fn messages(&self) -> Vec<Message> {
        self.log.lock().expect("log").clone()
    }

    /// The last message; panics if there is none.
    pub fn last(&self) -> Message {
        self.messages().last().cloned().expect("a logged message")
    }

    /// Forgets the messages so far.
    pub fn clear_log(&self) {
        self.log.lock().expect("log").clear();
    }

    /// Asserts that the last message has `status` and contains `needle`.
    pub fn assert_logged(&self, status: fmi2Status, needle: &str) {
        let m = self.last();
        assert_eq!(m.status, status, "{m:?}");
        assert!(m.text.contains(needle), "expected \"{needle}\" in {m:?}");
    }

    /// `fmi2SetupExperiment` without tolerance and stop time.
    pub fn setup(&self, start_s: f64) -> fmi2Status {
        // SAFETY: `c` is a live instance of this FMU (here and in every method below).
        unsafe { (self.api().setup_experiment)(self.c, 0, 0.0, start_s, 0, 0.0) }
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (self.api().enter_initialization_mode)(self.c) }
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (self.api().exit_initialization_mode)(self.c) }
    }

    /// SetupExperiment(0), Enter- and ExitInitializationMode: the three statuses.
    pub fn initialise(&self) -> [fmi2Status; 3] {
        [self.setup(0.0), self.enter_init(), self.exit_init()]
    }

    /// [`Instance::initialise`], asserting OK with the log.
    pub fn initialize(&self) {
        assert_eq!(self.initialise(), [OK; 3], "{:?}", self.messages());
    }

    /// `fmi2DoStep` (noSetFMUStatePriorToCurrentPoint = false).
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api().do_step)(self.c, t, h, FMI2_FALSE) }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (self.api().terminate)(self.c) }
    }

    /// `fmi2Reset`.
    pub fn reset(&self) -> fmi2Status {
        unsafe { (self.api().reset)(self.c) }
    }

    /// `fmi2SetReal` of several variables.
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.api().set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    /// `fmi2SetReal` of one variable.
    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        self.set_reals(&[vr], &[value])
    }

    /// `fmi2SetReal` of the variables named `names`.
    pub fn set_named(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        self.set_reals(&self.fmu.layout.vrs(names), values)
    }

    /// `fmi2GetReal` of several variables: the status and the values.
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { (self.api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// `fmi2GetReal` of the variables named `names`, asserting at most fmi2Warning.
    pub fn get_named(&self, names: &[&str]) -> Vec<f64> {
        let (s, out) = self.get_reals(&self.fmu.layout.vrs(names));
        assert!(
            s <= WARNING,
            "fmi2GetReal returned {s}: {:?}",
            self.messages()
        );
        out
    }

    /// `fmi2SetInteger` of one variable.
    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        unsafe { (self.api().set_integer)(self.c, &vr, 1, &value) }
    }

    /// `fmi2GetInteger` of one variable.
    pub fn get_integer(&self, vr: u32) -> (fmi2Status, i32) {
        let mut v = i32::MIN;
        let s = unsafe { (self.api().get_integer)(self.c, &vr, 1, &mut v) };
        (s, v)
    }

    /// `fmi2SetBoolean` of one variable.
    pub fn set_boolean(&self, vr: u32, value: bool) -> fmi2Status {
        let v = fmi2Boolean::from(value);
        unsafe { (self.api().set_boolean)(self.c, &vr, 1, &v) }
    }

    /// `fmi2GetBoolean` of one variable.
    pub fn get_boolean(&self, vr: u32) -> (fmi2Status, bool) {
        let mut v = -1;
        let s = unsafe { (self.api().get_boolean)(self.c, &vr, 1, &mut v) };
        (s, v != FMI2_FALSE)
    }

    /// `fmi2SetString` of one variable.
    pub fn set_string(&self, vr: u32, value: &str) -> fmi2Status {
        let v = CString::new(value).expect("string without NUL");
        let p = v.as_ptr();
        unsafe { (self.api().set_string)(self.c, &vr, 1, &p) }
    }

    /// `fmi2GetString` of one variable (copied out).
    pub fn get_string(&self, vr: u32) -> (fmi2Status, Option<String>) {
        let mut p: fmi2String = std::ptr::null();
        let s = unsafe { (self.api().get_string)(self.c, &vr, 1, &mut p) };
        // SAFETY: on success the FMU returns a NUL-terminated string valid until the next call.
        let text = (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into());
        (s, text)
    }

    /// `fmi2SetDebugLogging` with the categories `categories`.
    pub fn set_debug_logging(&self, on: bool, categories: &[&CStr]) -> fmi2Status {
        let ptrs: Vec<fmi2String> = categories.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            (self.api().set_debug_logging)(self.c, fmi2Boolean::from(on), ptrs.len(), ptrs.as_ptr())
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: the status and the flag.
    pub fn terminated(&self) -> (fmi2Status, bool) {
        let mut b = -1;
        let s = unsafe { (self.api().get_boolean_status)(self.c, TERMINATED, &mut b) };
        (s, b == FMI2_TRUE)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the status and the time (s).
    pub fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { (self.api().get_real_status)(self.c, LAST_SUCCESSFUL_TIME, &mut t) };
        (s, t)
    }

    /// `fmi2GetFMUstate` into a new state: the status and the state.
    pub fn get_state(&self) -> (fmi2Status, FmuState) {
        let mut s = FmuState::null();
        let status = self.get_state_into(&mut s);
        (status, s)
    }

    /// `fmi2GetFMUstate` overwriting the existing state `slot` (or allocating one if it is NULL).
    pub fn get_state_into(&self, slot: &mut FmuState) -> fmi2Status {
        unsafe { (self.api().get_fmu_state)(self.c, &mut slot.0) }
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&self, s: FmuState) -> fmi2Status {
        unsafe { (self.api().set_fmu_state)(self.c, s.0) }
    }

    /// `fmi2FreeFMUstate`: the status and whether the FMU set the handle to NULL.
    pub fn free_state(&self, mut s: FmuState) -> (fmi2Status, bool) {
        let status = unsafe { (self.api().free_fmu_state)(self.c, &mut s.0) };
        (status, s.is_null())
    }

    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`: the status and the bytes.
    pub fn serialize(&self, s: FmuState) -> (fmi2Status, Vec<u8>) {
        let mut size = 0usize;
        let st = unsafe { (self.api().serialized_fmu_state_size)(self.c, s.0, &mut size) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        let st = unsafe {
            (self.api().serialize_fmu_state)(self.c, s.0, bytes.as_mut_ptr().cast(), size)
        };
        (st, bytes)
    }

    /// `fmi2SerializeFMUstate` into a buffer of `size` bytes (to test a wrong size).
    pub fn serialize_into(&self, s: FmuState, size: usize) -> fmi2Status {
        let mut bytes = vec![0u8; size];
        unsafe { (self.api().serialize_fmu_state)(self.c, s.0, bytes.as_mut_ptr().cast(), size) }
    }

    /// `fmi2DeSerializeFMUstate` into a new state: the status and the state.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, FmuState) {
        let mut s = FmuState::null();
        let st = unsafe {
            (self.api().deserialize_fmu_state)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s.0)
        };
        (st, s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: freed exactly once; the log and callbacks it points to are dropped after this.
        unsafe { (self.api().free_instance)(self.c) }
    }
}

impl crate::driver::Importer for Fmu {
    type Instance<'a> = Instance<'a>;

    fn layout(&self) -> &Layout {
        &self.layout
    }

    fn instantiate(&self) -> Instance<'_> {
        Fmu::instantiate(self)
    }

    fn c_name(&self, fmi2_name: &str) -> &'static str {
        crate::driver::c_names(fmi2_name).0
    }

    fn state_name(&self, state: fmi_export::lifecycle::Lifecycle) -> &'static str {
        state.name()
    }
}

impl crate::driver::Session for Instance<'_> {
    fn layout(&self) -> &Layout {
        &self.fmu.layout
    }
    fn messages(&self) -> Vec<Message> {
        Instance::messages(self)
    }
    fn setup(&self, start_s: f64) -> fmi2Status {
        Instance::setup(self, start_s)
    }
    fn enter_init(&self) -> fmi2Status {
        Instance::enter_init(self)
    }
    fn exit_init(&self) -> fmi2Status {
        Instance::exit_init(self)
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        Instance::step(self, t, h)
    }
    fn terminate(&self) -> fmi2Status {
        Instance::terminate(self)
    }
    fn reset(&self) -> fmi2Status {
        Instance::reset(self)
    }
    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        Instance::set_reals(self, vrs, values)
    }
    fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        Instance::get_reals(self, vrs)
    }
    fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        Instance::set_integer(self, vr, value)
    }
    fn get_integer(&self, vr: u32) -> (fmi2Status, i32) {
        Instance::get_integer(self, vr)
    }
    fn get_state_into(&self, slot: &mut FmuState) -> fmi2Status {
        Instance::get_state_into(self, slot)
    }
    fn set_state(&self, s: FmuState) -> fmi2Status {
        Instance::set_state(self, s)
    }
    fn free_state(&self, s: FmuState) -> (fmi2Status, bool) {
        Instance::free_state(self, s)
    }
    fn serialize(&self, s: FmuState) -> (fmi2Status, Vec<u8>) {
        Instance::serialize(self, s)
    }
    fn serialize_into(&self, s: FmuState, size: usize) -> fmi2Status {
        Instance::serialize_into(self, s, size)
    }
    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, FmuState) {
        Instance::deserialize(self, bytes)
    }
}

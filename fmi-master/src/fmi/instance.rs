//! A safe handle on one FMI 2.0 or FMI 3.0 co-simulation instance: the same calls for both, each
//! made through the functions of the FMU's standard.
//!
//! Every call checks the FMU's status: OK and Warning are success (`Ok(status)`), Discard is
//! returned as a status where it is meaningful ([`Instance::do_step`], [`Instance::step`]) and an
//! error elsewhere, Error / Fatal are [`FmiError::Call`] with the FMU's last logged message. The
//! instance is freed (with any saved states) on drop.
//!
//! FMI 3.0 has no fmi2SetupExperiment: [`Instance::setup_experiment`] keeps the tolerance and
//! times, and [`Instance::enter_initialization_mode`] passes them to fmi3EnterInitializationMode.
//! FMI 3.0 instances are made without event mode and without early return allowed; an early
//! return all the same is reported by [`Instance::step`].

use std::ffi::{CStr, CString, c_char, c_int};
use std::sync::Arc;

use super::binary::{Api, CallbackFunctions, Component, FmuStatePtr, ValueReference};
use super::logger::{self, LogEnvironment, LogMessage, LogSink};
use super::model_description::{ModelDescription, ScalarVariable, Value, VariableType};
use super::{FmiError, FmiVersion, Fmu, FmuInner, Status};

/// A state saved by [`Instance::get_state`]; only valid with the instance that made it.
#[derive(Debug)]
pub struct FmuState {
    pointer: FmuStatePtr,
    owner: usize,
}

/// What one fmi2DoStep / fmi3DoStep returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// The status of the call.
    pub status: Status,
    /// FMI 3.0 `earlyReturn`: the FMU stopped before the end of the step (always false for
    /// FMI 2.0).
    pub early_return: bool,
    /// FMI 3.0 `terminateSimulation`: the FMU asks the importer to end the simulation (always
    /// false for FMI 2.0).
    pub terminate_simulation: bool,
    /// FMI 3.0 `eventHandlingNeeded` (meaningless without event mode, which this master does not
    /// use; always false for FMI 2.0).
    pub event_handling_needed: bool,
    /// FMI 3.0 `lastSuccessfulTime` (s): how far the FMU got. For FMI 2.0, the end of the step
    /// when it succeeded, else `None` (FMI 2.0 says it only through fmi2GetRealStatus).
    pub last_successful_time: Option<f64>,
}

impl StepReport {
    /// True if the FMU completed the whole step and asks for nothing: status OK or Warning, no
    /// early return, no request to terminate.
    pub fn is_complete(&self) -> bool {
        self.status.is_success() && !self.early_return && !self.terminate_simulation
    }
}

/// Tolerance and times kept for fmi3EnterInitializationMode.
#[derive(Debug, Clone, Copy, Default)]
struct ExperimentSetup {
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
}

/// One instance of an FMU (fmi2Instantiate with fmuType = fmi2CoSimulation, or
/// fmi3InstantiateCoSimulation).
///
/// `Send`: FMI 2.0 and 3.0 allow an instance to be called from any thread, one call at a time,
/// which `&mut self` guarantees.
pub struct Instance {
    component: Component,
    name: String,
    fmu: Arc<FmuInner>,
    environment: Box<LogEnvironment>,
    _callbacks: Option<Box<CallbackFunctions>>,
    live_states: Vec<FmuStatePtr>,
    setup: ExperimentSetup,
}

// SAFETY: see the type's documentation; the raw pointers are owned by this value alone.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("model", &self.fmu.description.model_name)
            .finish()
    }
}

const CHUNK: usize = 64;

fn c_string(text: &str, what: &str) -> Result<CString, FmiError> {
    CString::new(text).map_err(|_| FmiError::UnknownVariable {
        model: String::new(),
        what: format!("{what} \"{text}\" (contains a NUL byte)"),
    })
}

impl Fmu {
    /// Instantiates the FMU for co-simulation as `name`; the FMU's log messages go to `sink`.
    /// `logging_on` is passed as the instantiation's loggingOn.
    pub fn instantiate(
        &self,
        name: &str,
        sink: Arc<dyn LogSink>,
        logging_on: bool,
    ) -> Result<Instance, FmiError> {
        let description = &self.inner.description;
        let instance_name = c_string(name, "instance name")?;
        let token = c_string(&description.guid, "guid")?;
        let resources = c_string(&self.inner.resource_location, "resource location")?;
        let environment = LogEnvironment::new(sink, name);
        let environment_pointer = &*environment as *const LogEnvironment as *mut _;
        let (component, callbacks) = match &self.inner.library.api {
            Api::Fmi2(functions) => {
                let (allocate, free) = logger::memory_functions();
                let callbacks = Box::new(CallbackFunctions {
                    logger: Some(logger::logger_function()),
                    allocate_memory: Some(allocate),
                    free_memory: Some(free),
                    step_finished: None,
                    component_environment: environment_pointer,
                });
                // SAFETY: all strings are NUL-terminated and live across the call; the callbacks
                // and their environment are boxed and outlive the instance (freed after
                // fmi2FreeInstance).
                let component = unsafe {
                    (functions.instantiate)(
                        instance_name.as_ptr(),
                        1, // fmi2CoSimulation
                        token.as_ptr(),
                        resources.as_ptr(),
                        &*callbacks,
                        0,
                        c_int::from(logging_on),
                    )
                };
                (component, Some(callbacks))
            }
            Api::Fmi3(functions) => {
                // SAFETY: as above; no intermediate variables (NULL, 0) and no intermediate
                // update callback; the environment outlives the instance (freed after
                // fmi3FreeInstance).
                let component = unsafe {
                    (functions.instantiate_co_simulation)(
                        instance_name.as_ptr(),
                        token.as_ptr(),
                        resources.as_ptr(),
                        false, // visible
                        logging_on,
                        false, // eventModeUsed
                        false, // earlyReturnAllowed
                        std::ptr::null(),
                        0,
                        environment_pointer,
                        Some(logger::log_message3_function()),
                        None,
                    )
                };
                (component, None)
            }
        };
        if component.is_null() {
            let reason = environment
                .last_message()
                .map(|m| format!(": {}", m.message))
                .unwrap_or_default();
            return Err(FmiError::InstantiateFailed {
                instance: name.to_string(),
                function: match self.fmi_version() {
                    FmiVersion::Fmi2 => "fmi2Instantiate",
                    FmiVersion::Fmi3 => "fmi3InstantiateCoSimulation",
                },
                reason,
            });
        }
        Ok(Instance {
            component,
            name: name.to_string(),
            fmu: Arc::clone(&self.inner),
            environment,
            _callbacks: callbacks,
            live_states: Vec::new(),
            setup: ExperimentSetup::default(),
        })
    }
}

/// Calls the FMI 2.0 or 3.0 function of the instance's standard: `call!(self, f => fmi2 call,
/// f => fmi3 call)` with the function's name for each, returning `(name, raw status)`.
macro_rules! call {
    ($self:ident, $name2:literal, $f2:ident => $call2:expr, $name3:literal, $f3:ident => $call3:expr) => {
        match &$self.fmu.library.api {
            // SAFETY (both arms): the component is valid while `self` is; the caller's
            // arguments satisfy the function's contract (stated at each use).
            Api::Fmi2($f2) => ($name2, unsafe { $call2 }),
            Api::Fmi3($f3) => ($name3, unsafe { $call3 }),
        }
    };
}

impl Instance {
    /// The standard of the instance's FMU.
    pub fn fmi_version(&self) -> FmiVersion {
        self.fmu.library.api.version()
    }

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU's model description.
    pub fn description(&self) -> &ModelDescription {
        &self.fmu.description
    }

    /// The last message the FMU logged with a status other than OK (else the last message).
    pub fn last_message(&self) -> Option<LogMessage> {
        self.environment.last_message()
    }

    fn status_of(&self, raw: c_int) -> Status {
        match self.fmi_version() {
            FmiVersion::Fmi2 => Status::from_raw(raw),
            FmiVersion::Fmi3 => Status::from_raw3(raw),
        }
    }

    fn check(&self, (function, raw): (&'static str, c_int)) -> Result<Status, FmiError> {
        let status = self.status_of(raw);
        if status.is_success() {
            Ok(status)
        } else {
            Err(self.call_error(function, status))
        }
    }

    /// The error for `function` having returned `status`, with the FMU's last message.
    pub fn call_error(&self, function: &'static str, status: Status) -> FmiError {
        FmiError::Call {
            instance: self.name.clone(),
            function,
            status,
            reason: self
                .last_message()
                .map(|m| format!(": {}", m.message))
                .unwrap_or_default(),
        }
    }

    /// fmi2SetupExperiment: optional relative tolerance, start time (s), optional stop time (s).
    /// For FMI 3.0 the values are kept and passed by [`Instance::enter_initialization_mode`]
    /// (always `Ok(Status::Ok)`).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, FmiError> {
        let Api::Fmi2(functions) = &self.fmu.library.api else {
            self.setup = ExperimentSetup {
                tolerance,
                start_time,
                stop_time,
            };
            return Ok(Status::Ok);
        };
        // SAFETY: valid component, plain values.
        let raw = unsafe {
            (functions.setup_experiment)(
                self.component,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                c_int::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check(("fmi2SetupExperiment", raw))
    }

    /// fmi2EnterInitializationMode, or fmi3EnterInitializationMode with the tolerance and times
    /// of [`Instance::setup_experiment`] (start 0 s, no tolerance, no stop time if it was not
    /// called).
    pub fn enter_initialization_mode(&mut self) -> Result<Status, FmiError> {
        let c = self.component;
        let s = self.setup;
        // fmi2: valid component. fmi3: valid component, plain values.
        let result = call!(self,
        "fmi2EnterInitializationMode", f => (f.enter_initialization_mode)(c),
        "fmi3EnterInitializationMode", f => (f.enter_initialization_mode)(
            c,
            s.tolerance.is_some(),
            s.tolerance.unwrap_or(0.0),
            s.start_time,
            s.stop_time.is_some(),
            s.stop_time.unwrap_or(0.0),
        ));
        self.check(result)
    }

    /// fmi2ExitInitializationMode / fmi3ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<Status, FmiError> {
        let c = self.component;
        // Valid component.
        let result = call!(self,
            "fmi2ExitInitializationMode", f => (f.exit_initialization_mode)(c),
            "fmi3ExitInitializationMode", f => (f.exit_initialization_mode)(c));
        self.check(result)
    }

    /// fmi2Terminate / fmi3Terminate.
    pub fn terminate(&mut self) -> Result<Status, FmiError> {
        let c = self.component;
        // Valid component.
        let result = call!(self,
            "fmi2Terminate", f => (f.terminate)(c),
            "fmi3Terminate", f => (f.terminate)(c));
        self.check(result)
    }

    /// fmi2Reset / fmi3Reset: back to the instantiated state.
    pub fn reset(&mut self) -> Result<Status, FmiError> {
        let c = self.component;
        // Valid component.
        let result = call!(self,
            "fmi2Reset", f => (f.reset)(c),
            "fmi3Reset", f => (f.reset)(c));
        self.check(result)
    }

    /// The step from `current_time` (s) over `step` (s): fmi2DoStep, or fmi3DoStep with what it
    /// reports besides its status. Returns the FMU's answer as is (Discard, Error and Fatal
    /// included); see [`Instance::last_message`] for its reason.
    pub fn step(&mut self, current_time: f64, step: f64, no_set_state_prior: bool) -> StepReport {
        match &self.fmu.library.api {
            Api::Fmi2(f) => {
                // SAFETY: valid component, plain values.
                let raw = unsafe {
                    (f.do_step)(
                        self.component,
                        current_time,
                        step,
                        c_int::from(no_set_state_prior),
                    )
                };
                let status = Status::from_raw(raw);
                StepReport {
                    status,
                    early_return: false,
                    terminate_simulation: false,
                    event_handling_needed: false,
                    last_successful_time: status.is_success().then_some(current_time + step),
                }
            }
            Api::Fmi3(f) => {
                let mut event_handling_needed = false;
                let mut terminate_simulation = false;
                let mut early_return = false;
                let mut last_successful_time = f64::NAN;
                // SAFETY: valid component, plain values, four output locations on the stack.
                let raw = unsafe {
                    (f.do_step)(
                        self.component,
                        current_time,
                        step,
                        no_set_state_prior,
                        &mut event_handling_needed,
                        &mut terminate_simulation,
                        &mut early_return,
                        &mut last_successful_time,
                    )
                };
                StepReport {
                    status: Status::from_raw3(raw),
                    early_return,
                    terminate_simulation,
                    event_handling_needed,
                    last_successful_time: Some(last_successful_time),
                }
            }
        }
    }

    /// The status of [`Instance::step`] alone (what fmi2DoStep returns; for FMI 3.0 the
    /// early-return and termination flags are dropped: use `step` to see them).
    pub fn do_step(&mut self, current_time: f64, step: f64, no_set_state_prior: bool) -> Status {
        self.step(current_time, step, no_set_state_prior).status
    }

    /// fmi2SetReal / fmi3SetFloat64: `values[i]` to `references[i]`.
    pub fn set_real(&mut self, references: &[u32], values: &[f64]) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let (c, n, r, v) = (
            self.component,
            references.len(),
            references.as_ptr(),
            values.as_ptr(),
        );
        // Both arrays have `n` elements.
        let result = call!(self,
            "fmi2SetReal", f => (f.set_real)(c, r as *const ValueReference, n, v),
            "fmi3SetFloat64", f => (f.set_float64)(c, r as *const ValueReference, n, v, n));
        self.check(result)
    }

    /// fmi2GetReal / fmi3GetFloat64 into `values`.
    pub fn get_real(&mut self, references: &[u32], values: &mut [f64]) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let (c, n, r, v) = (
            self.component,
            references.len(),
            references.as_ptr(),
            values.as_mut_ptr(),
        );
        // Both arrays have `n` elements.
        let result = call!(self,
            "fmi2GetReal", f => (f.get_real)(c, r as *const ValueReference, n, v),
            "fmi3GetFloat64", f => (f.get_float64)(c, r as *const ValueReference, n, v, n));
        self.check(result)
    }

    /// fmi2SetInteger / fmi3SetInt32.
    pub fn set_integer(&mut self, references: &[u32], values: &[i32]) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let (c, n, r, v) = (
            self.component,
            references.len(),
            references.as_ptr(),
            values.as_ptr(),
        );
        // Both arrays have `n` elements.
        let result = call!(self,
            "fmi2SetInteger", f => (f.set_integer)(c, r as *const ValueReference, n, v),
            "fmi3SetInt32", f => (f.set_int32)(c, r as *const ValueReference, n, v, n));
        self.check(result)
    }

    /// fmi2GetInteger / fmi3GetInt32 into `values`.
    pub fn get_integer(
        &mut self,
        references: &[u32],
        values: &mut [i32],
    ) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let (c, n, r, v) = (
            self.component,
            references.len(),
            references.as_ptr(),
            values.as_mut_ptr(),
        );
        // Both arrays have `n` elements.
        let result = call!(self,
            "fmi2GetInteger", f => (f.get_integer)(c, r as *const ValueReference, n, v),
            "fmi3GetInt32", f => (f.get_int32)(c, r as *const ValueReference, n, v, n));
        self.check(result)
    }

    /// fmi2SetBoolean / fmi3SetBoolean (converted in chunks on the stack: no allocation).
    pub fn set_boolean(&mut self, references: &[u32], values: &[bool]) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let mut worst = Status::Ok;
        for (refs, vals) in references.chunks(CHUNK).zip(values.chunks(CHUNK)) {
            let mut buffer = [0 as c_int; CHUNK];
            for (b, v) in buffer.iter_mut().zip(vals) {
                *b = c_int::from(*v);
            }
            let (c, n, r) = (
                self.component,
                refs.len(),
                refs.as_ptr() as *const ValueReference,
            );
            // `n` elements in every array (an fmi3Boolean is a C `bool`, as a Rust `bool` is).
            let result = call!(self,
                "fmi2SetBoolean", f => (f.set_boolean)(c, r, n, buffer.as_ptr()),
                "fmi3SetBoolean", f => (f.set_boolean)(c, r, n, vals.as_ptr(), n));
            worst = worst.max(self.check(result)?);
        }
        Ok(worst)
    }

    /// fmi2GetBoolean / fmi3GetBoolean into `values` (converted in chunks on the stack: no
    /// allocation).
    pub fn get_boolean(
        &mut self,
        references: &[u32],
        values: &mut [bool],
    ) -> Result<Status, FmiError> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        let mut worst = Status::Ok;
        for (refs, vals) in references.chunks(CHUNK).zip(values.chunks_mut(CHUNK)) {
            let mut buffer = [0 as c_int; CHUNK];
            let mut bytes = [0u8; CHUNK];
            let (c, n, r) = (
                self.component,
                refs.len(),
                refs.as_ptr() as *const ValueReference,
            );
            // `n` elements in every array.
            let result = call!(self,
                "fmi2GetBoolean", f => (f.get_boolean)(c, r, n, buffer.as_mut_ptr()),
                "fmi3GetBoolean", f => (f.get_boolean)(c, r, n, bytes.as_mut_ptr(), n));
            worst = worst.max(self.check(result)?);
            for ((v, b), byte) in vals.iter_mut().zip(buffer).zip(bytes) {
                *v = b != 0 || byte != 0;
            }
        }
        Ok(worst)
    }

    /// fmi2SetString / fmi3SetString for one variable.
    pub fn set_string(&mut self, reference: u32, value: &str) -> Result<Status, FmiError> {
        let text = c_string(value, "string value")?;
        let pointer = text.as_ptr();
        let (c, r, p) = (
            self.component,
            &reference as *const u32 as *const ValueReference,
            &pointer as *const *const c_char,
        );
        // One reference, one NUL-terminated string alive across the call.
        let result = call!(self,
            "fmi2SetString", f => (f.set_string)(c, r, 1, p),
            "fmi3SetString", f => (f.set_string)(c, r, 1, p, 1));
        self.check(result)
    }

    /// fmi2GetString / fmi3GetString for one variable (copied out at once, as the FMU owns the
    /// text).
    pub fn get_string(&mut self, reference: u32) -> Result<String, FmiError> {
        let mut pointer: *const c_char = std::ptr::null();
        let (c, r, p) = (
            self.component,
            &reference as *const u32 as *const ValueReference,
            &mut pointer as *mut *const c_char,
        );
        // One reference, one output pointer.
        let result = call!(self,
            "fmi2GetString", f => (f.get_string)(c, r, 1, p),
            "fmi3GetString", f => (f.get_string)(c, r, 1, p, 1));
        self.check(result)?;
        if pointer.is_null() {
            return Ok(String::new());
        }
        // SAFETY: the FMU returns a NUL-terminated string valid until its next call.
        Ok(unsafe { CStr::from_ptr(pointer) }
            .to_string_lossy()
            .into_owned())
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmiError> {
        self.fmu
            .description
            .variable(name)
            .ok_or_else(|| FmiError::UnknownVariable {
                model: self.fmu.description.model_name.clone(),
                what: format!("called `{name}`"),
            })
    }

    /// Sets the variable `name` to `value`; the value's type must be the variable's (a Real
    /// variable also accepts an Integer value).
    pub fn set_by_name(&mut self, name: &str, value: &Value) -> Result<Status, FmiError> {
        let variable = self.variable(name)?;
        let reference = variable.value_reference;
        let kind = variable.kind.access_type();
        let wrong = |expected: &str| FmiError::WrongType {
            model: self.fmu.description.model_name.clone(),
            name: name.to_string(),
            actual: kind.to_string(),
            expected: expected.to_string(),
        };
        match (kind, value) {
            (VariableType::Real, Value::Real(v)) => self.set_real(&[reference], &[*v]),
            (VariableType::Real, Value::Integer(v)) => self.set_real(&[reference], &[*v as f64]),
            (VariableType::Integer, Value::Integer(v)) => self.set_integer(&[reference], &[*v]),
            (VariableType::Boolean, Value::Boolean(v)) => self.set_boolean(&[reference], &[*v]),
            (VariableType::String, Value::String(v)) => self.set_string(reference, v),
            (VariableType::Unsupported(_), _) => Err(wrong("a type this master can set")),
            (_, Value::Real(_)) => Err(wrong("Real")),
            (_, Value::Integer(_)) => Err(wrong("Integer")),
            (_, Value::Boolean(_)) => Err(wrong("Boolean")),
            (_, Value::String(_)) => Err(wrong("String")),
        }
    }

    /// The current value of the variable `name`.
    pub fn get_by_name(&mut self, name: &str) -> Result<Value, FmiError> {
        let variable = self.variable(name)?;
        let reference = variable.value_reference;
        match variable.kind.access_type() {
            VariableType::Real => {
                let mut v = [0.0];
                self.get_real(&[reference], &mut v)?;
                Ok(Value::Real(v[0]))
            }
            VariableType::Integer | VariableType::Enumeration => {
                let mut v = [0];
                self.get_integer(&[reference], &mut v)?;
                Ok(Value::Integer(v[0]))
            }
            VariableType::Boolean => {
                let mut v = [false];
                self.get_boolean(&[reference], &mut v)?;
                Ok(Value::Boolean(v[0]))
            }
            VariableType::String => Ok(Value::String(self.get_string(reference)?)),
            kind @ VariableType::Unsupported(_) => Err(FmiError::WrongType {
                model: self.fmu.description.model_name.clone(),
                name: name.to_string(),
                actual: kind.to_string(),
                expected:
                    "a type this master can get (Real/Float64, Integer/Int32, Boolean, String)"
                        .into(),
            }),
        }
    }

    fn owner_id(&self) -> usize {
        self.component as usize
    }

    /// The master's refusal to pass a state saved by another instance to `function` (the FMU is
    /// not called, so no message of its own is quoted).
    fn foreign_state(&self, function: &'static str) -> FmiError {
        FmiError::Call {
            instance: self.name.clone(),
            function,
            status: Status::Error,
            reason: ": the state was saved by another instance (not called: a state is only valid with the instance that saved it)".into(),
        }
    }

    /// fmi2GetFMUstate / fmi3GetFMUState: saves the instance's state (needs
    /// canGetAndSetFMUstate).
    pub fn get_state(&mut self) -> Result<FmuState, FmiError> {
        let mut pointer: FmuStatePtr = std::ptr::null_mut();
        let (c, p) = (self.component, &mut pointer as *mut FmuStatePtr);
        // Valid component, one output pointer.
        let result = call!(self,
            "fmi2GetFMUstate", f => (f.get_fmu_state)(c, p),
            "fmi3GetFMUState", f => (f.get_fmu_state)(c, p));
        self.check(result)?;
        self.live_states.push(pointer);
        Ok(FmuState {
            pointer,
            owner: self.owner_id(),
        })
    }

    /// fmi2SetFMUstate / fmi3SetFMUState: restores a state saved from this instance.
    pub fn set_state(&mut self, state: &FmuState) -> Result<Status, FmiError> {
        if state.owner != self.owner_id() {
            let function = match self.fmi_version() {
                FmiVersion::Fmi2 => "fmi2SetFMUstate",
                FmiVersion::Fmi3 => "fmi3SetFMUState",
            };
            return Err(self.foreign_state(function));
        }
        let (c, p) = (self.component, state.pointer);
        // The state was made by this instance and not freed (it is owned by `state`).
        let result = call!(self,
            "fmi2SetFMUstate", f => (f.set_fmu_state)(c, p),
            "fmi3SetFMUState", f => (f.set_fmu_state)(c, p));
        self.check(result)
    }

    /// fmi2FreeFMUstate / fmi3FreeFMUState.
    pub fn free_state(&mut self, state: FmuState) -> Result<Status, FmiError> {
        if state.owner != self.owner_id() {
            let function = match self.fmi_version() {
                FmiVersion::Fmi2 => "fmi2FreeFMUstate",
                FmiVersion::Fmi3 => "fmi3FreeFMUState",
            };
            return Err(self.foreign_state(function));
        }
        self.live_states.retain(|p| *p != state.pointer);
        let mut pointer = state.pointer;
        let (c, p) = (self.component, &mut pointer as *mut FmuStatePtr);
        // As for `set_state`; the pointer is not used afterwards.
        let result = call!(self,
            "fmi2FreeFMUstate", f => (f.free_fmu_state)(c, p),
            "fmi3FreeFMUState", f => (f.free_fmu_state)(c, p));
        self.check(result)
    }

    /// Serialises a saved state to bytes (needs canSerializeFMUstate).
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, FmiError> {
        let mut size = 0usize;
        let (c, s, out) = (self.component, state.pointer, &mut size as *mut usize);
        // A state of this instance, one output value.
        let result = call!(self,
            "fmi2SerializedFMUstateSize", f => (f.serialized_fmu_state_size)(c, s, out),
            "fmi3SerializedFMUStateSize", f => (f.serialized_fmu_state_size)(c, s, out));
        self.check(result)?;
        let mut bytes = vec![0u8; size];
        let b = bytes.as_mut_ptr();
        // `bytes` has `size` elements.
        let result = call!(self,
            "fmi2SerializeFMUstate", f => (f.serialize_fmu_state)(c, s, b as *mut c_char, size),
            "fmi3SerializeFMUState", f => (f.serialize_fmu_state)(c, s, b, size));
        self.check(result)?;
        Ok(bytes)
    }

    /// Makes a saved state from serialised bytes.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, FmiError> {
        let mut pointer: FmuStatePtr = std::ptr::null_mut();
        let (c, b, n, p) = (
            self.component,
            bytes.as_ptr(),
            bytes.len(),
            &mut pointer as *mut FmuStatePtr,
        );
        // `bytes` has `n` elements; one output pointer.
        let result = call!(self,
            "fmi2DeSerializeFMUstate", f => (f.deserialize_fmu_state)(c, b as *const c_char, n, p),
            "fmi3DeserializeFMUState", f => (f.deserialize_fmu_state)(c, b, n, p));
        self.check(result)?;
        self.live_states.push(pointer);
        Ok(FmuState {
            pointer,
            owner: self.owner_id(),
        })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        let c = self.component;
        for mut pointer in std::mem::take(&mut self.live_states) {
            let p = &mut pointer as *mut FmuStatePtr;
            // States made by this instance and not yet freed.
            let _ = call!(self,
                "fmi2FreeFMUstate", f => (f.free_fmu_state)(c, p),
                "fmi3FreeFMUState", f => (f.free_fmu_state)(c, p));
        }
        // The component is valid and not used afterwards; the environment and callbacks are
        // dropped after this call.
        match &self.fmu.library.api {
            // SAFETY: see above.
            Api::Fmi2(f) => unsafe { (f.free_instance)(c) },
            // SAFETY: see above.
            Api::Fmi3(f) => unsafe { (f.free_instance)(c) },
        }
    }
}

//! The FMI 2.0 driver: executes a sequence of [`Op`]s on a [`Target`] through the kit's raw calls
//! and checks every answer against a shadow of each instance (its lifecycle state, time and
//! FMU states, updated from the statuses the FMU returned):
//!
//! - every status is one of the five of `fmi2Status`;
//! - a call the standard's state table (`fmi_export::lifecycle`) does not allow in the shadow state,
//!   a call on a NULL instance, and a call with an argument the standard or the FMU's declarations
//!   rule out (NaN, a parameter outside its declared range, an unknown or mistyped value reference,
//!   a variable that may not be set in that state, a NULL array of non-zero length, a step that is
//!   not finite and > 0 or beyond the declared maximum, a communication point that is not the
//!   instance's time, a state handle of another instance or freed, a buffer of the wrong size, bytes
//!   that are not a serialised state of this FMU, an undeclared capability) is refused with
//!   fmi2Error, and `fmi2Instantiate` with wrong arguments returns NULL;
//! - an fmi2Error comes with a logged reason (while the error category is switched on), and no
//!   message says the model panicked;
//! - a value `fmi2GetReal` returns under fmi2OK or fmi2Warning is never NaN, and never infinite for
//!   an output; `fmi2LastSuccessfulTime` is finite; a Boolean is fmi2True or fmi2False;
//! - the FMU never returns fmi2Fatal (none of the workspace's FMUs has a fatal condition).
//!
//! A crash or a hang is caught by the process running the sequence ([`crate::campaign`]).

use crate::ops::{
    BufferSize, Corruption, Instantiation, NullArray, Op, StateRef, StatusFunction, StepTime,
    Unsupported,
};
use crate::rng::Rng;
use crate::target::Target;
use fmi_export::abi::*;
use fmi_export::fmu_state::{self, AdapterState};
use fmi_export::lifecycle::{Call, Lifecycle};
use fmi_export::variables::ScalarType;
use fmi_export::{Causality, Variability};
use fmi_testkit::layout::Variable;
use fmi_testkit::log::{Log, recording_logger};
use fmi_testkit::{Args, CO_SIMULATION, ERROR, FmuState, Instance, MODEL_EXCHANGE, WARNING};
use std::ffi::CString;
use std::sync::Mutex;

/// Environment variable that makes the driver print every call, its status and what the FMU
/// logged, to stderr (for reading a finding's sequence).
pub const TRACE: &str = "FMI_FUZZ_TRACE";

/// fmi2Fatal.
const FATAL: fmi2Status = 4;

/// A broken promise: which operation, and what was wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    /// Index of the operation in the sequence.
    pub op: usize,
    /// What the FMU did and what it should have done.
    pub what: String,
}

/// What one sequence did: how many calls returned each status, and how many steps succeeded.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Calls returning fmi2OK, fmi2Warning, fmi2Discard, fmi2Error (in that order).
    pub statuses: [u64; 4],
    /// `fmi2DoStep` calls that returned fmi2OK or fmi2Warning.
    pub steps: u64,
}

/// Relative difference between a communication point and the instance's time beyond which the
/// step must be refused (the FMU's own tolerance, 1e-9, is tighter; a point between the two may go
/// either way).
const TIME_MISMATCH: f64 = 1e-6;

/// What the driver knows of one instance.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Shadow {
    /// The lifecycle state, `None` when it cannot be known.
    lifecycle: Option<Lifecycle>,
    /// The instance's time (s), `None` when it cannot be known.
    time_s: Option<f64>,
}

impl Shadow {
    fn of(adapter: &AdapterState) -> Shadow {
        Shadow {
            lifecycle: Some(adapter.lifecycle),
            time_s: Some(adapter.time),
        }
    }
}

/// One live instance and its shadow.
struct Slot<'a> {
    instance: Instance<'a>,
    /// Unique per instantiation in the sequence: FMU states belong to one.
    id: usize,
    shadow: Shadow,
    /// Whether fmi2Error messages are switched on (logStatusError).
    errors_logged: bool,
}

/// One FMU state the sequence obtained.
struct Obtained {
    handle: FmuState,
    /// The instance (by [`Slot::id`]) that made it.
    owner: usize,
    /// Freed (or its instance freed) since.
    live: bool,
    /// The instance's shadow when the state was taken.
    shadow: Shadow,
}

/// What a handle argument resolves to.
#[derive(Clone, Copy)]
enum Handle {
    Null,
    /// A live state of this instance (index into the obtained states).
    Own(usize),
    /// Another instance's, or freed.
    Foreign(FmuState),
}

/// The execution of one sequence.
pub struct Driver<'a> {
    target: &'a Target,
    slots: Vec<Option<Slot<'a>>>,
    next_id: usize,
    obtained: Vec<Obtained>,
    /// The serialised states the sequence kept (their shadows are decoded from the bytes).
    buffers: Vec<Vec<u8>>,
    /// The operation being executed.
    at: usize,
    stats: Stats,
}

/// Runs `ops` on `target`: what the calls returned, or the first violation. Every instance is
/// freed at the end.
pub fn run(target: &Target, ops: &[Op]) -> Result<Stats, Violation> {
    let mut driver = Driver {
        target,
        slots: (0..crate::generate::MAX_INSTANCES).map(|_| None).collect(),
        next_id: 0,
        obtained: Vec::new(),
        buffers: Vec::new(),
        at: 0,
        stats: Stats::default(),
    };
    for (k, op) in ops.iter().enumerate() {
        driver.at = k;
        driver
            .execute(op)
            .map_err(|what| Violation { op: k, what })?;
    }
    driver.at = ops.len();
    driver.free_all().map_err(|what| Violation {
        op: ops.len(),
        what,
    })?;
    Ok(driver.stats)
}

type Checked = Result<(), String>;

/// What to do with the driver's shadows after a call that was not refused, given its status.
type Update<'a> = Box<dyn FnOnce(&mut Driver<'a>, fmi2Status) -> Checked + 'a>;

fn status_name(s: fmi2Status) -> String {
    match s {
        0 => "fmi2OK".into(),
        1 => "fmi2Warning".into(),
        2 => "fmi2Discard".into(),
        3 => "fmi2Error".into(),
        4 => "fmi2Fatal".into(),
        other => format!("status {other} (not an fmi2Status)"),
    }
}

impl<'a> Driver<'a> {
    fn variable(&self, vr: u32) -> Option<&'a Variable> {
        let layout = &self.target.fmu.layout;
        layout.variables.iter().find(|v| v.vr == vr)
    }

    /// Frees every instance (and with them their states), checking the logs one last time.
    fn free_all(&mut self) -> Checked {
        for slot in 0..self.slots.len() {
            if let Some(s) = self.slots[slot].take() {
                check_log(&s.instance.messages())?;
                self.forget_states_of(s.id);
            }
        }
        Ok(())
    }

    fn forget_states_of(&mut self, id: usize) {
        for o in self.obtained.iter_mut().filter(|o| o.owner == id) {
            o.live = false;
        }
    }

    fn execute(&mut self, op: &Op) -> Checked {
        let slot = op.slot();
        if let Op::Instantiate { how, .. } = op {
            return self.instantiate(slot, *how);
        }
        if self.slots[slot].is_none() {
            return self.on_null_instance(op);
        }
        if let Op::FreeInstance { .. } = op {
            let s = self.slots[slot].take().expect("live slot");
            check_log(&s.instance.messages())?;
            self.forget_states_of(s.id);
            return Ok(());
        }
        let call = call_of(op);
        let (status, refuse, update) = self.call(op)?;
        if std::env::var_os(TRACE).is_some() {
            let messages = self.slots[slot].as_ref().map(|s| s.instance.messages());
            eprintln!("{op} -> {} {messages:?}", status_name(status));
        }
        if !(0..=FATAL).contains(&status) {
            return Err(format!("{op} returned {}", status_name(status)));
        }
        if status == FATAL {
            return Err(format!("{op} returned fmi2Fatal"));
        }
        self.stats.statuses[status as usize] += 1;
        if matches!(op, Op::DoStep { .. }) && status <= WARNING {
            self.stats.steps += 1;
        }
        let s = self.slots[slot].as_mut().expect("live slot");
        let messages = s.instance.messages();
        s.instance.clear_log();
        check_log(&messages)?;
        let illegal = s.shadow.lifecycle.and_then(|l| call.check(l).err());
        if let Some(why) = illegal.as_ref().or(refuse.as_ref())
            && status != ERROR
        {
            return Err(format!(
                "{op} returned {} where it must be refused with fmi2Error: {why}",
                status_name(status)
            ));
        }
        if status == ERROR {
            if s.errors_logged && !messages.iter().any(|m| m.status >= ERROR) {
                return Err(format!(
                    "{op} returned fmi2Error without logging a reason: {messages:?}"
                ));
            }
            s.shadow.lifecycle = Some(Lifecycle::Error);
            return Ok(());
        }
        update(self, status)
    }

    /// An operation on an empty slot: the function called with a NULL instance must return
    /// fmi2Error (`fmi2FreeInstance(NULL)` returns nothing and must not crash).
    fn on_null_instance(&mut self, op: &Op) -> Checked {
        let api = &self.target.fmu.api;
        let null: fmi2Component = std::ptr::null_mut();
        let vr = 0u32;
        let mut x = 0.0;
        // SAFETY: a NULL instance must be rejected, not dereferenced.
        let status = unsafe {
            match op {
                Op::FreeInstance { .. } => {
                    (api.free_instance)(null);
                    return Ok(());
                }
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
        if status != ERROR {
            return Err(format!(
                "{op} on a NULL instance returned {}",
                status_name(status)
            ));
        }
        Ok(())
    }

    fn instantiate(&mut self, slot: usize, how: Instantiation) -> Checked {
        if let Some(old) = self.slots[slot].take() {
            check_log(&old.instance.messages())?;
            self.forget_states_of(old.id);
        }
        let fmu = &self.target.fmu;
        let refused = |log: &[fmi_testkit::Message], needs_reason: bool| -> Checked {
            check_log(log)?;
            if needs_reason && !log.iter().any(|m| m.status >= ERROR) {
                return Err(format!(
                    "fmi2Instantiate ({how:?}) returned NULL without logging a reason"
                ));
            }
            Ok(())
        };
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
        };
        let must_fail = matches!(how, Instantiation::WrongGuid | Instantiation::ModelExchange);
        match fmu.try_instantiate(args) {
            Ok(instance) => {
                if must_fail {
                    return Err(format!(
                        "fmi2Instantiate ({how:?}) returned an instance where it must return NULL"
                    ));
                }
                let messages = instance.messages();
                instance.clear_log();
                check_log(&messages)?;
                self.next_id += 1;
                self.slots[slot] = Some(Slot {
                    instance,
                    id: self.next_id,
                    shadow: Shadow {
                        lifecycle: Some(Lifecycle::Instantiated),
                        time_s: Some(0.0),
                    },
                    errors_logged: true,
                });
                Ok(())
            }
            Err(log) if must_fail => refused(&log, true),
            Err(log) => Err(format!(
                "fmi2Instantiate ({how:?}) returned NULL for correct arguments: {log:?}"
            )),
        }
    }

    /// `fmi2Instantiate` with a NULL callback struct, name or GUID: must return NULL.
    fn instantiate_with_null(&mut self, how: Instantiation) -> Checked {
        let fmu = &self.target.fmu;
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
            // SAFETY: the instance just made; freed once.
            unsafe { (fmu.api.free_instance)(c) };
            return Err(format!(
                "fmi2Instantiate ({how:?}) returned an instance where it must return NULL"
            ));
        }
        check_log(&log.lock().expect("log"))
    }

    /// The state handle `r` stands for, seen from the instance `id`.
    fn resolve(&self, r: StateRef, id: usize) -> Handle {
        let StateRef::Obtained(k) = r else {
            return Handle::Null;
        };
        if self.obtained.is_empty() {
            return Handle::Null;
        }
        let k = k % self.obtained.len();
        let o = &self.obtained[k];
        // A freed state's address may have been reused by a live one: it is that one then.
        let live = if o.live {
            Some(k)
        } else {
            self.obtained
                .iter()
                .position(|x| x.live && x.handle == o.handle)
        };
        match live {
            Some(k) if self.obtained[k].owner == id => Handle::Own(k),
            Some(k) => Handle::Foreign(self.obtained[k].handle),
            None => Handle::Foreign(o.handle),
        }
    }

    /// The slot to overwrite for `overwrite` (an obtained index), or a new one.
    fn overwrite_target(&self, overwrite: Option<usize>, id: usize) -> Handle {
        match overwrite {
            None => Handle::Null,
            Some(k) => self.resolve(StateRef::Obtained(k), id),
        }
    }

    /// Performs `op` on its live instance: the status, why it must be refused (if it must), and
    /// what to do with the shadow if it was not refused.
    fn call(&mut self, op: &Op) -> Result<(fmi2Status, Option<String>, Update<'a>), String> {
        let slot_index = op.slot();
        let s = self.slots[slot_index].as_ref().expect("live slot");
        let inst = &s.instance;
        let api = &inst.fmu.api;
        let c = inst.c;
        let id = s.id;
        let shadow = s.shadow;
        let lifecycle = shadow.lifecycle;
        let nothing = || -> Update<'a> { Box::new(|_, _| Ok(())) };
        let set_lifecycle = move |l: Lifecycle| -> Update<'a> {
            Box::new(move |d, _| {
                d.shadow_mut(slot_index).lifecycle = Some(l);
                Ok(())
            })
        };
        Ok(match op {
            Op::Instantiate { .. } | Op::FreeInstance { .. } => unreachable!("handled before"),
            Op::SetupExperiment {
                tolerance,
                start_s,
                stop_s,
                ..
            } => {
                // SAFETY: live instance.
                let status = unsafe {
                    (api.setup_experiment)(
                        c,
                        fmi2Boolean::from(tolerance.is_some()),
                        tolerance.unwrap_or(0.0),
                        *start_s,
                        fmi2Boolean::from(stop_s.is_some()),
                        stop_s.unwrap_or(0.0),
                    )
                };
                let refuse = if !start_s.is_finite() {
                    Some(format!("startTime {start_s} is not finite"))
                } else if let Some(stop) = stop_s
                    && (stop.is_nan() || *stop < *start_s)
                {
                    Some(format!("stopTime {stop} is not after startTime {start_s}"))
                } else {
                    None
                };
                let start = *start_s;
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        d.shadow_mut(slot_index).time_s = Some(start);
                        Ok(())
                    }),
                )
            }
            Op::EnterInitializationMode { .. } => (
                inst.enter_init(),
                None,
                set_lifecycle(Lifecycle::InitializationMode),
            ),
            Op::ExitInitializationMode { .. } => (
                inst.exit_init(),
                None,
                set_lifecycle(Lifecycle::StepComplete),
            ),
            Op::Terminate { .. } => (inst.terminate(), None, set_lifecycle(Lifecycle::Terminated)),
            Op::Reset { .. } => (
                inst.reset(),
                None,
                Box::new(move |d: &mut Driver<'a>, _| {
                    *d.shadow_mut(slot_index) = Shadow {
                        lifecycle: Some(Lifecycle::Instantiated),
                        time_s: Some(0.0),
                    };
                    Ok(())
                }),
            ),
            Op::SetReal { vrs, values, .. } => {
                let refuse = vrs.iter().zip(values).find_map(|(vr, x)| {
                    self.refuse_set(*vr, ScalarType::Real, Some(*x), lifecycle)
                });
                (inst.set_reals(vrs, values), refuse, nothing())
            }
            Op::GetReal { vrs, .. } => {
                let refuse = vrs
                    .iter()
                    .find_map(|vr| self.refuse_get(*vr, ScalarType::Real));
                let (status, values) = inst.get_reals(vrs);
                if status <= WARNING {
                    for (vr, x) in vrs.iter().zip(&values) {
                        let v = self.variable(*vr);
                        let output = v.is_some_and(|v| v.causality == Causality::Output);
                        if x.is_nan() || (output && !x.is_finite()) {
                            let name = v.map_or("?", |v| v.name.as_str());
                            return Err(format!(
                                "{op} returned {} with \"{name}\" = {x}",
                                status_name(status)
                            ));
                        }
                    }
                }
                (status, refuse, nothing())
            }
            Op::SetInteger { vr, value, .. } => (
                inst.set_integer(*vr, *value),
                self.refuse_set(*vr, ScalarType::Integer, Some(f64::from(*value)), lifecycle),
                nothing(),
            ),
            Op::GetInteger { vr, .. } => (
                inst.get_integer(*vr).0,
                self.refuse_get(*vr, ScalarType::Integer),
                nothing(),
            ),
            Op::SetBoolean { vr, value, .. } => (
                inst.set_boolean(*vr, *value),
                self.refuse_set(*vr, ScalarType::Boolean, None, lifecycle),
                nothing(),
            ),
            Op::GetBoolean { vr, .. } => {
                let mut b: fmi2Boolean = -7;
                // SAFETY: live instance, one value reference, one writable value.
                let status = unsafe { (api.get_boolean)(c, vr, 1, &mut b) };
                if status <= WARNING && b != FMI2_TRUE && b != FMI2_FALSE {
                    return Err(format!(
                        "{op} returned {} with the Boolean {b}",
                        status_name(status)
                    ));
                }
                (status, self.refuse_get(*vr, ScalarType::Boolean), nothing())
            }
            Op::SetString { vr, value, .. } => (
                inst.set_string(*vr, value),
                self.refuse_set(*vr, ScalarType::String, None, lifecycle),
                nothing(),
            ),
            Op::GetString { vr, .. } => {
                let (status, text) = inst.get_string(*vr);
                if status <= WARNING && text.is_none() {
                    return Err(format!(
                        "{op} returned {} with a NULL string",
                        status_name(status)
                    ));
                }
                (status, self.refuse_get(*vr, ScalarType::String), nothing())
            }
            Op::NullArray { call, .. } => (
                self.null_array(inst, *call),
                Some(format!("{call:?}: a NULL array of non-zero length")),
                nothing(),
            ),
            Op::DoStep {
                time,
                h_s,
                no_set_prior,
                ..
            } => {
                let current = match (time, shadow.time_s) {
                    (StepTime::Current, t) => t.unwrap_or(0.0),
                    (StepTime::Offset(dt), t) => t.unwrap_or(0.0) + dt,
                    (StepTime::Absolute(t), _) => *t,
                };
                let h = *h_s;
                let refuse = self.refuse_step(current, h, shadow.time_s);
                // SAFETY: live instance.
                let status =
                    unsafe { (api.do_step)(c, current, h, fmi2Boolean::from(*no_set_prior)) };
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, status| {
                        let shadow = d.shadow_mut(slot_index);
                        if status == fmi_testkit::DISCARD {
                            shadow.lifecycle = Some(Lifecycle::StepFailed);
                        } else {
                            shadow.time_s = Some(current + h);
                        }
                        Ok(())
                    }),
                )
            }
            Op::GetFmuState { overwrite, .. } => {
                let target = self.overwrite_target(*overwrite, id);
                let (mut handle, refuse) = match target {
                    Handle::Null => (FmuState::null(), None),
                    Handle::Own(k) => (self.obtained[k].handle, None),
                    Handle::Foreign(h) => (
                        h,
                        Some("overwrites a state of another instance or a freed one".to_string()),
                    ),
                };
                let status = inst.get_state_into(&mut handle);
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        d.keep_state(target, handle, id, shadow);
                        Ok(())
                    }),
                )
            }
            Op::SetFmuState { state, .. } => {
                let target = self.resolve(*state, id);
                let (handle, refuse, restored) = match target {
                    Handle::Null => (FmuState::null(), Some("a NULL FMU state".to_string()), None),
                    Handle::Own(k) => {
                        (self.obtained[k].handle, None, Some(self.obtained[k].shadow))
                    }
                    Handle::Foreign(h) => (
                        h,
                        Some("a state of another instance or a freed one".into()),
                        None,
                    ),
                };
                (
                    inst.set_state(handle),
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        if let Some(restored) = restored {
                            *d.shadow_mut(slot_index) = restored;
                        }
                        Ok(())
                    }),
                )
            }
            Op::FreeFmuState { state, .. } => {
                let target = self.resolve(*state, id);
                let (handle, refuse) = match target {
                    Handle::Null => (FmuState::null(), None),
                    Handle::Own(k) => (self.obtained[k].handle, None),
                    Handle::Foreign(h) => {
                        (h, Some("a state of another instance or a freed one".into()))
                    }
                };
                let (status, nulled) = inst.free_state(handle);
                if status <= WARNING && !nulled {
                    return Err(format!(
                        "{op} returned {} but left the handle non-NULL",
                        status_name(status)
                    ));
                }
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        if let Handle::Own(k) = target {
                            d.obtained[k].live = false;
                        }
                        Ok(())
                    }),
                )
            }
            Op::SerializeFmuState { state, size, .. } => {
                let target = self.resolve(*state, id);
                let (handle, mut refuse, of) = match target {
                    Handle::Null => (FmuState::null(), Some("a NULL FMU state".to_string()), None),
                    Handle::Own(k) => {
                        (self.obtained[k].handle, None, Some(self.obtained[k].shadow))
                    }
                    Handle::Foreign(h) => (
                        h,
                        Some("a state of another instance or a freed one".into()),
                        None,
                    ),
                };
                let mut n = 0usize;
                // SAFETY: live instance; the size is written to a local.
                let status = unsafe { (api.serialized_fmu_state_size)(c, handle.0, &mut n) };
                if status != fmi_testkit::OK {
                    return Ok((status, refuse, nothing()));
                }
                let mut bytes = vec![0u8; n + 1];
                let (pointer, len) = match size {
                    BufferSize::Exact => (bytes.as_mut_ptr(), n),
                    BufferSize::Short => (bytes.as_mut_ptr(), n.saturating_sub(1)),
                    BufferSize::Long => (bytes.as_mut_ptr(), n + 1),
                    BufferSize::Null => (std::ptr::null_mut(), n),
                };
                if *size != BufferSize::Exact && refuse.is_none() {
                    refuse = Some(format!("buffer {size:?} for a state of {n} bytes"));
                }
                // SAFETY: `bytes` holds n + 1 bytes; NULL is passed only to be refused.
                let status = unsafe { (api.serialize_fmu_state)(c, handle.0, pointer.cast(), len) };
                bytes.truncate(n);
                let keep = *size == BufferSize::Exact && of.is_some();
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, status| {
                        if keep && status <= WARNING {
                            d.buffers.push(bytes);
                        }
                        Ok(())
                    }),
                )
            }
            Op::DeSerializeFmuState {
                buffer,
                corruption,
                overwrite,
                ..
            } => {
                let guid = &self.target.fmu.layout.guid;
                let source =
                    (!self.buffers.is_empty()).then(|| &self.buffers[buffer % self.buffers.len()]);
                let (bytes, null) =
                    corrupt(source.map_or(&[][..], |b| b.as_slice()), corruption, guid);
                let decoded = fmu_state::decode(guid, &bytes);
                let target = self.overwrite_target(*overwrite, id);
                let mut handle = match target {
                    Handle::Null => FmuState::null(),
                    Handle::Own(k) => self.obtained[k].handle,
                    Handle::Foreign(h) => h,
                };
                let refuse = if null && !bytes.is_empty() {
                    Some("a NULL buffer of non-zero length".to_string())
                } else if let Err(e) = &decoded {
                    Some(format!("not a serialised state of this FMU: {e}"))
                } else if matches!(target, Handle::Foreign(_)) {
                    Some("overwrites a state of another instance or a freed one".into())
                } else {
                    None
                };
                let pointer = if null {
                    std::ptr::null()
                } else {
                    bytes.as_ptr()
                };
                // SAFETY: live instance; `bytes` is valid for its length (NULL only to be refused).
                let status = unsafe {
                    (api.deserialize_fmu_state)(c, pointer.cast(), bytes.len(), &mut handle.0)
                };
                let restored = decoded.ok().map(|(adapter, _)| Shadow::of(&adapter));
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        let shadow = restored.unwrap_or(Shadow {
                            lifecycle: None,
                            time_s: None,
                        });
                        d.keep_state(target, handle, id, shadow);
                        Ok(())
                    }),
                )
            }
            Op::GetStatus { function, kind, .. } => {
                let kind = *kind as fmi2StatusKind;
                // SAFETY: live instance; each value is written to a local.
                let status = unsafe {
                    match function {
                        StatusFunction::Status => {
                            let mut v: fmi2Status = 0;
                            (api.get_status)(c, kind, &mut v)
                        }
                        StatusFunction::Real => {
                            let mut v = f64::NAN;
                            let s = (api.get_real_status)(c, kind, &mut v);
                            if s <= WARNING && !v.is_finite() {
                                return Err(format!("{op} returned {} with {v}", status_name(s)));
                            }
                            s
                        }
                        StatusFunction::Integer => {
                            let mut v = 0;
                            (api.get_integer_status)(c, kind, &mut v)
                        }
                        StatusFunction::Boolean => {
                            let mut v: fmi2Boolean = -7;
                            let s = (api.get_boolean_status)(c, kind, &mut v);
                            if s <= WARNING && v != FMI2_TRUE && v != FMI2_FALSE {
                                return Err(format!(
                                    "{op} returned {} with the Boolean {v}",
                                    status_name(s)
                                ));
                            }
                            s
                        }
                        StatusFunction::String => {
                            let mut v: fmi2String = std::ptr::null();
                            (api.get_string_status)(c, kind, &mut v)
                        }
                    }
                };
                (status, None, nothing())
            }
            Op::SetDebugLogging { on, categories, .. } => {
                let names: Vec<CString> = categories
                    .iter()
                    .map(|c| CString::new(c.as_str()).expect("category without NUL"))
                    .collect();
                let refs: Vec<&std::ffi::CStr> = names.iter().map(|c| c.as_c_str()).collect();
                let status = inst.set_debug_logging(*on, &refs);
                let touches_errors = categories.is_empty()
                    || categories
                        .iter()
                        .any(|c| c == "logAll" || c == "logStatusError");
                let on = *on;
                (
                    status,
                    None,
                    Box::new(move |d: &mut Driver<'a>, _| {
                        if touches_errors {
                            d.slots[slot_index]
                                .as_mut()
                                .expect("live slot")
                                .errors_logged = on;
                        }
                        Ok(())
                    }),
                )
            }
            Op::Unsupported { function, .. } => (
                self.unsupported(inst, *function),
                Some(format!("{function:?}: not provided, as the FMU declares")),
                nothing(),
            ),
        })
    }

    fn shadow_mut(&mut self, slot: usize) -> &mut Shadow {
        &mut self.slots[slot].as_mut().expect("live slot").shadow
    }

    /// Records a state `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate` made or overwrote.
    fn keep_state(&mut self, target: Handle, handle: FmuState, owner: usize, shadow: Shadow) {
        match target {
            Handle::Own(k) => self.obtained[k].shadow = shadow,
            _ if handle.is_null() => {}
            _ => self.obtained.push(Obtained {
                handle,
                owner,
                live: true,
                shadow,
            }),
        }
    }

    /// Why `fmi2Set<ty>` of `vr` (to `value`, for numbers) must be refused in `lifecycle`, if it
    /// must: the standard's rules (FMI 2.0 section 4.2.4) and the declared range of a parameter.
    fn refuse_set(
        &self,
        vr: u32,
        ty: ScalarType,
        value: Option<f64>,
        lifecycle: Option<Lifecycle>,
    ) -> Option<String> {
        let Some(v) = self.variable(vr) else {
            return Some(format!("unknown value reference {vr}"));
        };
        if v.ty != ty {
            return Some(format!("\"{}\" is not a {ty:?} variable", v.name));
        }
        if value.is_some_and(f64::is_nan) {
            return Some(format!("\"{}\" set to NaN", v.name));
        }
        let numeric = matches!(ty, ScalarType::Real | ScalarType::Integer);
        if numeric
            && (v.causality == Causality::Parameter || ty == ScalarType::Integer)
            && let Some(x) = value
            && (v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi))
        {
            return Some(format!(
                "\"{}\" = {x} outside its declared range [{:?}, {:?}]",
                v.name, v.min, v.max
            ));
        }
        let allowed = match lifecycle? {
            Lifecycle::Instantiated | Lifecycle::InitializationMode => {
                v.variability != Variability::Constant
                    && (v.start.is_some() || v.causality == Causality::Input)
            }
            Lifecycle::StepComplete => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter
                        && v.variability == Variability::Tunable)
            }
            _ => return None,
        };
        (!allowed).then(|| {
            format!(
                "\"{}\" (causality {:?}, variability {:?}) may not be set in state {}",
                v.name,
                v.causality,
                v.variability,
                lifecycle.map_or("?", Lifecycle::name)
            )
        })
    }

    /// Why `fmi2Get<ty>` of `vr` must be refused, if it must.
    fn refuse_get(&self, vr: u32, ty: ScalarType) -> Option<String> {
        match self.variable(vr) {
            None => Some(format!("unknown value reference {vr}")),
            Some(v) if v.ty != ty => Some(format!("\"{}\" is not a {ty:?} variable", v.name)),
            Some(_) => None,
        }
    }

    /// Why `fmi2DoStep(current, h)` must be refused, if it must, for an instance at `time_s`.
    fn refuse_step(&self, current: f64, h: f64, time_s: Option<f64>) -> Option<String> {
        if !h.is_finite() || h <= 0.0 {
            return Some(format!("communicationStepSize {h} is not finite and > 0"));
        }
        if let Some(max) = self.target.declared.max_step_s
            && h > max
        {
            return Some(format!(
                "communicationStepSize {h} exceeds the declared maximum {max}"
            ));
        }
        if !current.is_finite() {
            return Some(format!("currentCommunicationPoint {current} is not finite"));
        }
        let time = time_s?;
        if !(time + h).is_finite() || time + h <= time {
            return Some(format!(
                "time {time:e} s + step {h:e} s is not a later time"
            ));
        }
        ((current - time).abs() > TIME_MISMATCH * time.abs().max(h)).then(|| {
            format!("currentCommunicationPoint {current} differs from the instance's time {time}")
        })
    }

    fn null_array(&self, inst: &Instance, call: NullArray) -> fmi2Status {
        let api = &inst.fmu.api;
        let c = inst.c;
        let vr = [self.target.fmu.layout.variables[0].vr; 2];
        let null_vr: *const fmi2ValueReference = std::ptr::null();
        let first_state = self
            .obtained
            .first()
            .map_or(std::ptr::null_mut(), |o| o.handle.0);
        let mut x = [0.0; 2];
        // SAFETY: each call passes one NULL array of length 2 to be refused; the others are valid.
        unsafe {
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
                    (api.serialized_fmu_state_size)(c, first_state, std::ptr::null_mut())
                }
            }
        }
    }

    fn unsupported(&self, inst: &Instance, function: Unsupported) -> fmi2Status {
        let api = &inst.fmu.api;
        let c = inst.c;
        let layout = &self.target.fmu.layout;
        let output = layout.real_outputs().first().copied().unwrap_or(0);
        let input = layout
            .select(Causality::Input, ScalarType::Real)
            .first()
            .map_or(0, |v| v.vr);
        let order: fmi2Integer = 1;
        let mut x = 0.0;
        let dv = 1.0;
        // SAFETY: live instance; one valid element in every array.
        unsafe {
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
            }
        }
    }
}

/// The FMI function an operation on a live instance calls (for the state table).
fn call_of(op: &Op) -> Call {
    match op {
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
        },
    }
}

/// No logged message may say that the model panicked (a caught panic is a bug, not a reason).
fn check_log(messages: &[fmi_testkit::Message]) -> Checked {
    match messages.iter().find(|m| m.text.contains("panicked")) {
        Some(m) => Err(format!("the FMU logged a caught panic: {m:?}")),
        None => Ok(()),
    }
}

/// The bytes to deserialise: `source` after `corruption`, and whether a NULL pointer is passed.
fn corrupt(source: &[u8], corruption: &Corruption, guid: &str) -> (Vec<u8>, bool) {
    let mut bytes = source.to_vec();
    let reencode = |edit: &dyn Fn(&mut AdapterState, &mut Vec<u8>)| -> Vec<u8> {
        match fmu_state::decode(guid, source) {
            Ok((mut adapter, payload)) => {
                let mut payload = payload.to_vec();
                edit(&mut adapter, &mut payload);
                fmu_state::encode(guid, &adapter, &payload)
            }
            Err(_) => source.to_vec(),
        }
    };
    match corruption {
        Corruption::Intact => {}
        Corruption::Truncate(fraction) => {
            bytes.truncate((bytes.len() as f64 * fraction.clamp(0.0, 1.0)) as usize)
        }
        Corruption::FlipBit(at) => {
            if !bytes.is_empty() {
                let bit = (*at % (bytes.len() as u64 * 8)) as usize;
                bytes[bit / 8] ^= 1 << (bit % 8);
            }
        }
        Corruption::Append(extra) => bytes.extend_from_slice(extra),
        Corruption::Empty => return (Vec::new(), true),
        Corruption::NullBuffer => return (bytes, true),
        Corruption::Random { len, seed } => {
            let mut rng = Rng::for_sequence(*seed, "bytes", 0);
            bytes = (0..*len).map(|_| rng.next_u64() as u8).collect();
        }
        Corruption::EditPayload { at, value } => {
            bytes = reencode(&|_, payload| {
                if payload.len() >= 8 {
                    let start = (*at % (payload.len() as u64 - 7)) as usize;
                    payload[start..start + 8].copy_from_slice(&value.to_le_bytes());
                }
            })
        }
        Corruption::EditTime {
            time_s,
            last_successful_s,
        } => {
            bytes = reencode(&|adapter, _| {
                adapter.time = *time_s;
                adapter.last_successful_time = *last_successful_s;
            })
        }
        Corruption::EditLifecycle(code) => {
            let lifecycle = Lifecycle::ALL.get(usize::from(*code)).copied();
            bytes = match lifecycle {
                Some(l) => reencode(&|adapter, _| adapter.lifecycle = l),
                // A code past the last state: written by hand after the GUID (see fmu_state).
                None => {
                    let mut b = reencode(&|_, _| {});
                    let at = 8 + 4 + 4 + guid.len();
                    if b.len() > at + 8 {
                        b[at] = *code;
                        let body = b.len() - 8;
                        let sum = fnv1a(&b[..body]);
                        b[body..].copy_from_slice(&sum.to_le_bytes());
                    }
                    b
                }
            }
        }
        Corruption::WrongGuid => {
            if let Ok((adapter, payload)) = fmu_state::decode(guid, source) {
                bytes = fmu_state::encode("{not-this-fmu}", &adapter, payload);
            }
        }
    }
    (bytes, false)
}

/// FNV-1a-64, the checksum of a serialised state.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

//! The driver: executes a sequence of [`Op`]s on a [`Target`] through the functions of its FMI
//! version ([`Functions`], [`FmuInstance`]: [`crate::fmi2`], [`crate::fmi3`]) and checks every
//! answer against a shadow of each instance (its lifecycle state, time and FMU states, updated from
//! the statuses the FMU returned). The checks are the same for both versions:
//!
//! - every status is one of the five of the version's status enum;
//! - a call the version's state table (`fmi_export::lifecycle`, `fmi_export::fmi3::lifecycle`) does
//!   not allow in the shadow state, a call on a NULL instance, and a call with an argument the
//!   standard or the FMU's declarations rule out (NaN, a parameter outside its declared range, an
//!   unknown or mistyped value reference, a variable that may not be set in that state, FMI 3.0's
//!   `time`, a NULL array of non-zero length, a step that is not finite and > 0 or beyond the
//!   declared maximum, a communication point that is not the instance's time, a state handle of
//!   another instance or freed, a buffer of the wrong size, bytes that are not a serialised state
//!   of this FMU, an undeclared capability, dependencies of a variable that is not an output) is
//!   refused with an error status, and an instantiation with wrong arguments returns NULL;
//! - an error comes with a logged reason (while the error category is switched on), and no message
//!   says the model panicked;
//! - a value read under OK or Warning is never NaN, and never infinite for an output; FMI 3.0's
//!   `time` is the instance's time; a last successful time is finite; a Boolean is true or false;
//!   a step's flags are booleans, and after OK they say: no termination, no early return, no event;
//! - the FMU never returns Fatal (none of the workspace's FMUs has a fatal condition).
//!
//! A crash or a hang is caught by the process running the sequence ([`crate::campaign`]).

use crate::ops::{
    BufferSize, Corruption, DependencyCount, Instantiation, NullArray, Op, StateRef,
    StatusFunction, StepTime, Unsupported,
};
use crate::rng::Rng;
use crate::target::{Target, Version};
use fmi_export::fmu_state::{self, AdapterState};
use fmi_export::lifecycle::Lifecycle;
use fmi_export::variables::ScalarType;
use fmi_export::{Causality, Variability};
use fmi_testkit::layout::Variable;
use fmi_testkit::{FmuState, Message};
use std::ffi::{CStr, CString};

/// Environment variable that makes the driver print every call, its status and what the FMU
/// logged, to stderr (for reading a finding's sequence).
pub const TRACE: &str = "FMI_FUZZ_TRACE";

/// A status as the C functions of both versions return it (`fmi2Status`, `fmi3Status`: C enums
/// of the same size, read as unsigned, so that a negative value is out of range too).
pub type Status = fmi_export::abi::fmi2Status;

/// OK.
pub const OK: Status = 0;
/// Warning.
pub const WARNING: Status = 1;
/// Discard.
pub const DISCARD: Status = 2;
/// Error.
pub const ERROR: Status = 3;
/// Fatal.
pub const FATAL: Status = 4;

/// The experiment of an instance: FMI 2.0 passes it to `fmi2SetupExperiment`, FMI 3.0 to
/// `fmi3EnterInitializationMode`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// The tolerance, if defined.
    pub tolerance: Option<f64>,
    /// The start time, s.
    pub start_s: f64,
    /// The stop time, if defined, s.
    pub stop_s: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            tolerance: None,
            start_s: 0.0,
            stop_s: None,
        }
    }
}

/// What a step function returned besides its status (FMI 3.0's output arguments, as the bytes
/// the FMU wrote).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepFlags {
    /// `terminateSimulation`.
    pub terminate: u8,
    /// `earlyReturn`.
    pub early_return: u8,
    /// `eventHandlingNeeded`.
    pub event_handling: u8,
    /// `lastSuccessfulTime`, s.
    pub last_successful_s: f64,
}

/// The result of an instantiation.
pub enum Made<'a> {
    /// An instance.
    Instance(Box<dyn FmuInstance + 'a>),
    /// NULL, with what was logged.
    Null(Vec<Message>),
    /// An instance, which the binding had to free at once (its arguments did not outlive the
    /// call).
    Freed,
}

/// The instance-free functions of one FMI version.
pub trait Functions {
    /// The FMI version.
    fn version(&self) -> Version;
    /// The instantiation `how` says.
    fn instantiate(&self, how: Instantiation) -> Made<'_>;
    /// The function of `op` called with a NULL instance: its status; `None` for the free
    /// function, which returns nothing (and must not crash), and for an operation without a
    /// function in this version.
    fn on_null_instance(&self, op: &Op) -> Option<Status>;
    /// Why the version's state table does not allow the function of `op` in `lifecycle`, if it
    /// does not.
    fn illegal(&self, op: &Op, lifecycle: Lifecycle) -> Option<String>;
}

/// The functions on one live instance, one method per FMI function (or fixed call sequence);
/// `None` where the version has no such function. The instance is freed on drop.
#[allow(missing_docs)] // each method is the function of the same name
pub trait FmuInstance {
    /// The messages logged since the last [`FmuInstance::clear_log`].
    fn messages(&self) -> Vec<Message>;
    fn clear_log(&self);
    /// Whether the instance has a logger that records (FMI 3.0 allows a NULL one).
    fn records_log(&self) -> bool;
    /// `fmi2SetupExperiment`; `None` in FMI 3.0, which passes the experiment on entering
    /// initialisation.
    fn setup_experiment(&self, experiment: &Experiment) -> Option<Status>;
    /// Enters initialisation; FMI 3.0 passes `experiment`.
    fn enter_initialization_mode(&self, experiment: &Experiment) -> Status;
    fn exit_initialization_mode(&self) -> Status;
    fn terminate(&self) -> Status;
    fn reset(&self) -> Status;
    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status;
    fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>);
    fn set_integer(&self, vr: u32, value: i32) -> Status;
    fn get_integer(&self, vr: u32) -> Status;
    fn set_boolean(&self, vr: u32, value: bool) -> Status;
    /// The status and the value as the FMU wrote it, `Err` with its raw value if it is not a
    /// Boolean of the version.
    fn get_boolean(&self, vr: u32) -> (Status, Result<bool, String>);
    fn set_string(&self, vr: u32, value: &str) -> Status;
    fn get_string(&self, vr: u32) -> (Status, Option<String>);
    /// The call `call` with its NULL array (`vr`: a valid value reference; `state`: a valid or
    /// NULL state); `None` if the version has no such call.
    fn null_array(&self, call: NullArray, vr: u32, state: FmuState) -> Option<Status>;
    /// The step, and FMI 3.0's output arguments.
    fn do_step(&self, current_s: f64, h_s: f64, no_set_prior: bool) -> (Status, Option<StepFlags>);
    fn get_state_into(&self, state: &mut FmuState) -> Status;
    fn set_state(&self, state: FmuState) -> Status;
    /// The status and whether the handle was set to NULL.
    fn free_state(&self, state: FmuState) -> (Status, bool);
    fn serialized_state_size(&self, state: FmuState) -> (Status, usize);
    /// Serialises into `len` bytes at `bytes` (NULL only to be refused).
    fn serialize_state(&self, state: FmuState, bytes: *mut u8, len: usize) -> Status;
    /// Deserialises `len` bytes at `bytes` (NULL only to be refused) into `state`.
    fn deserialize_state(&self, bytes: *const u8, len: usize, state: &mut FmuState) -> Status;
    /// FMI 2.0's status queries: the status, `Err` naming a value that may not come with it.
    fn status_query(&self, function: StatusFunction, kind: i32) -> Option<Result<Status, String>>;
    /// FMI 3.0's dependencies of `vr`: the status and the independents returned under OK, `Err`
    /// naming an answer that cannot be right.
    fn dependencies(
        &self,
        vr: u32,
        count: DependencyCount,
    ) -> Option<Result<(Status, Vec<u32>), String>>;
    fn set_debug_logging(&self, on: bool, categories: &[&CStr]) -> Status;
    /// The unsupported function `function` on the first output and input.
    fn unsupported(&self, function: Unsupported, output: u32, input: u32) -> Option<Status>;
}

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
    /// Calls returning OK, Warning, Discard, Error (in that order).
    pub statuses: [u64; 4],
    /// Step calls that returned OK or Warning.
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

    fn fresh() -> Shadow {
        Shadow {
            lifecycle: Some(Lifecycle::Instantiated),
            time_s: Some(0.0),
        }
    }
}

/// One live instance and its shadow.
struct Slot<'a> {
    instance: Box<dyn FmuInstance + 'a>,
    /// Unique per instantiation in the sequence: FMU states belong to one.
    id: usize,
    shadow: Shadow,
    /// Whether error messages are switched on (logStatusError) and recorded.
    errors_logged: bool,
    /// The experiment FMI 3.0 passes on entering initialisation.
    experiment: Experiment,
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
struct Driver<'a> {
    target: &'a Target,
    functions: &'a dyn Functions,
    slots: Vec<Option<Slot<'a>>>,
    next_id: usize,
    obtained: Vec<Obtained>,
    /// The serialised states the sequence kept (their shadows are decoded from the bytes).
    buffers: Vec<Vec<u8>>,
    stats: Stats,
}

/// Runs `ops` on `target`: what the calls returned, or the first violation. Every instance is
/// freed at the end.
pub fn run(target: &Target, ops: &[Op]) -> Result<Stats, Violation> {
    let mut driver = Driver {
        target,
        functions: target.functions(),
        slots: (0..crate::generate::MAX_INSTANCES).map(|_| None).collect(),
        next_id: 0,
        obtained: Vec::new(),
        buffers: Vec::new(),
        stats: Stats::default(),
    };
    for (k, op) in ops.iter().enumerate() {
        driver
            .execute(op)
            .map_err(|what| Violation { op: k, what })?;
    }
    driver.free_all().map_err(|what| Violation {
        op: ops.len(),
        what,
    })?;
    Ok(driver.stats)
}

type Checked = Result<(), String>;

/// What to do with the driver's shadows after a call that was not refused, given its status.
type Update<'a> = Box<dyn FnOnce(&mut Driver<'a>, Status) -> Checked + 'a>;

/// What a call returned: its status, why it must be refused (if it must), and the update.
type Called<'a> = (Status, Option<String>, Update<'a>);

/// The name of status `s` in FMI `version` (`fmi2OK`, `fmi3Discard`, ...).
pub fn status_name(version: Version, s: Status) -> String {
    let v = match version {
        Version::Fmi2 => 2,
        Version::Fmi3 => 3,
    };
    match s {
        OK => format!("fmi{v}OK"),
        WARNING => format!("fmi{v}Warning"),
        DISCARD => format!("fmi{v}Discard"),
        ERROR => format!("fmi{v}Error"),
        FATAL => format!("fmi{v}Fatal"),
        other => format!("status {other} (not an fmi{v}Status)"),
    }
}

/// Why the experiment must be refused, if it must.
fn refuse_experiment(e: &Experiment) -> Option<String> {
    if !e.start_s.is_finite() {
        Some(format!("startTime {} is not finite", e.start_s))
    } else if let Some(stop) = e.stop_s
        && (stop.is_nan() || stop < e.start_s)
    {
        Some(format!(
            "stopTime {stop} is not after startTime {}",
            e.start_s
        ))
    } else {
        None
    }
}

impl<'a> Driver<'a> {
    fn name(&self, s: Status) -> String {
        status_name(self.functions.version(), s)
    }

    fn variable(&self, vr: u32) -> Option<&'a Variable> {
        let layout = &self.target.layout;
        layout.variables.iter().find(|v| v.vr == vr)
    }

    fn is_time(&self, vr: u32) -> bool {
        self.target.declared.time_vr == Some(vr)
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
        let traced = std::env::var_os(TRACE).is_some();
        if let Op::Instantiate { how, .. } = op {
            let made = self.instantiate(slot, *how);
            if traced {
                let what = if self.slots[slot].is_some() {
                    "an instance"
                } else {
                    "NULL"
                };
                eprintln!("{op} -> {what}");
            }
            return made;
        }
        if self.slots[slot].is_none() {
            if traced {
                eprintln!("{op} -> called with a NULL instance");
            }
            return self.on_null_instance(op);
        }
        if let Op::FreeInstance { .. } = op {
            if traced {
                eprintln!("{op}");
            }
            let s = self.slots[slot].take().expect("live slot");
            check_log(&s.instance.messages())?;
            self.forget_states_of(s.id);
            return Ok(());
        }
        let Some((status, refuse, update)) = self.call(op)? else {
            if traced {
                eprintln!("{op} -> no function in this FMI version");
            }
            return Ok(());
        };
        if traced {
            let messages = self.slots[slot].as_ref().map(|s| s.instance.messages());
            eprintln!("{op} -> {} {messages:?}", self.name(status));
        }
        if !(OK..=FATAL).contains(&status) {
            return Err(format!("{op} returned {}", self.name(status)));
        }
        if status == FATAL {
            return Err(format!("{op} returned {}", self.name(status)));
        }
        self.stats.statuses[status as usize] += 1;
        if matches!(op, Op::DoStep { .. }) && status <= WARNING {
            self.stats.steps += 1;
        }
        let s = self.slots[slot].as_mut().expect("live slot");
        let messages = s.instance.messages();
        s.instance.clear_log();
        check_log(&messages)?;
        let illegal = s
            .shadow
            .lifecycle
            .and_then(|l| self.functions.illegal(op, l));
        if let Some(why) = illegal.as_ref().or(refuse.as_ref())
            && status != ERROR
        {
            return Err(format!(
                "{op} returned {} where it must be refused with {}: {why}",
                status_name(self.functions.version(), status),
                status_name(self.functions.version(), ERROR)
            ));
        }
        if status == ERROR {
            if s.errors_logged && !messages.iter().any(|m| m.status >= ERROR) {
                return Err(format!(
                    "{op} returned {} without logging a reason: {messages:?}",
                    status_name(self.functions.version(), status)
                ));
            }
            s.shadow.lifecycle = Some(Lifecycle::Error);
            return Ok(());
        }
        update(self, status)
    }

    /// An operation on an empty slot: the function called with a NULL instance must return an
    /// error (the free function returns nothing and must not crash).
    fn on_null_instance(&mut self, op: &Op) -> Checked {
        match self.functions.on_null_instance(op) {
            Some(status) if status != ERROR => Err(format!(
                "{op} on a NULL instance returned {}",
                self.name(status)
            )),
            _ => Ok(()),
        }
    }

    fn instantiate(&mut self, slot: usize, how: Instantiation) -> Checked {
        if let Some(old) = self.slots[slot].take() {
            check_log(&old.instance.messages())?;
            self.forget_states_of(old.id);
        }
        let version = self.functions.version();
        // NULL is the only right answer to these; a reason must be logged where a logger and a
        // name were given.
        let (must_fail, needs_reason) = match how {
            Instantiation::Correct
            | Instantiation::LoggingOn
            | Instantiation::NoResources
            | Instantiation::ForeignResources => (false, false),
            Instantiation::WrongGuid
            | Instantiation::ModelExchange
            | Instantiation::EventMode
            | Instantiation::ScheduledExecution => (true, true),
            Instantiation::NullName | Instantiation::NullGuid => (true, false),
            // FMI 3.0 allows a NULL logMessage (the FMU then logs nothing); FMI 2.0 requires the
            // callback functions.
            Instantiation::NullCallbacks => (version == Version::Fmi2, false),
        };
        match self.functions.instantiate(how) {
            Made::Instance(instance) => {
                let messages = instance.messages();
                instance.clear_log();
                check_log(&messages)?;
                if must_fail {
                    return Err(format!(
                        "instantiation ({how:?}) returned an instance where it must return NULL"
                    ));
                }
                self.next_id += 1;
                let errors_logged = instance.records_log();
                self.slots[slot] = Some(Slot {
                    instance,
                    id: self.next_id,
                    shadow: Shadow::fresh(),
                    errors_logged,
                    experiment: Experiment::default(),
                });
                Ok(())
            }
            Made::Freed if must_fail => Err(format!(
                "instantiation ({how:?}) returned an instance where it must return NULL"
            )),
            Made::Freed => Ok(()),
            Made::Null(log) => {
                check_log(&log)?;
                if !must_fail && how != Instantiation::NullCallbacks {
                    return Err(format!(
                        "instantiation ({how:?}) returned NULL for correct arguments: {log:?}"
                    ));
                }
                if needs_reason && !log.iter().any(|m| m.status >= ERROR) {
                    return Err(format!(
                        "instantiation ({how:?}) returned NULL without logging a reason"
                    ));
                }
                Ok(())
            }
        }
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
    /// what to do with the shadow if it was not refused; `None` if the operation calls no function
    /// (FMI 3.0's experiment, or an operation of the other version).
    fn call(&mut self, op: &Op) -> Result<Option<Called<'a>>, String> {
        let slot_index = op.slot();
        let version = self.functions.version();
        let s = self.slots[slot_index].as_mut().expect("live slot");
        let id = s.id;
        let shadow = s.shadow;
        let experiment = s.experiment;
        let lifecycle = shadow.lifecycle;
        let s = self.slots[slot_index].as_ref().expect("live slot");
        let inst = &*s.instance;
        let name = |st: Status| status_name(version, st);
        let nothing = || -> Update<'a> { Box::new(|_, _| Ok(())) };
        let set_lifecycle = move |l: Lifecycle| -> Update<'a> {
            Box::new(move |d, _| {
                d.shadow_mut(slot_index).lifecycle = Some(l);
                Ok(())
            })
        };
        Ok(Some(match op {
            Op::Instantiate { .. } | Op::FreeInstance { .. } => unreachable!("handled before"),
            Op::SetupExperiment {
                tolerance,
                start_s,
                stop_s,
                ..
            } => {
                let e = Experiment {
                    tolerance: *tolerance,
                    start_s: *start_s,
                    stop_s: *stop_s,
                };
                let Some(status) = inst.setup_experiment(&e) else {
                    self.slots[slot_index]
                        .as_mut()
                        .expect("live slot")
                        .experiment = e;
                    return Ok(None);
                };
                (
                    status,
                    refuse_experiment(&e),
                    Box::new(move |d: &mut Driver<'a>, _| {
                        d.shadow_mut(slot_index).time_s = Some(e.start_s);
                        Ok(())
                    }),
                )
            }
            Op::EnterInitializationMode { .. } => {
                let status = inst.enter_initialization_mode(&experiment);
                // FMI 3.0 passes the experiment here.
                let passes = version == Version::Fmi3;
                (
                    status,
                    passes.then(|| refuse_experiment(&experiment)).flatten(),
                    Box::new(move |d: &mut Driver<'a>, _| {
                        let shadow = d.shadow_mut(slot_index);
                        shadow.lifecycle = Some(Lifecycle::InitializationMode);
                        if passes {
                            shadow.time_s = Some(experiment.start_s);
                        }
                        Ok(())
                    }),
                )
            }
            Op::ExitInitializationMode { .. } => (
                inst.exit_initialization_mode(),
                None,
                set_lifecycle(Lifecycle::StepComplete),
            ),
            Op::Terminate { .. } => (inst.terminate(), None, set_lifecycle(Lifecycle::Terminated)),
            Op::Reset { .. } => (
                inst.reset(),
                None,
                Box::new(move |d: &mut Driver<'a>, _| {
                    *d.shadow_mut(slot_index) = Shadow::fresh();
                    d.slots[slot_index].as_mut().expect("live slot").experiment =
                        Experiment::default();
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
                        self.check_real(op, status, *vr, *x, shadow)?;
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
                inst.get_integer(*vr),
                self.refuse_get(*vr, ScalarType::Integer),
                nothing(),
            ),
            Op::SetBoolean { vr, value, .. } => (
                inst.set_boolean(*vr, *value),
                self.refuse_set(*vr, ScalarType::Boolean, None, lifecycle),
                nothing(),
            ),
            Op::GetBoolean { vr, .. } => {
                let (status, value) = inst.get_boolean(*vr);
                if status <= WARNING
                    && let Err(raw) = value
                {
                    return Err(format!(
                        "{op} returned {} with the Boolean {raw}",
                        name(status)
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
                    return Err(format!("{op} returned {} with a NULL string", name(status)));
                }
                (status, self.refuse_get(*vr, ScalarType::String), nothing())
            }
            Op::NullArray { call, .. } => {
                let vr = self.target.layout.variables[0].vr;
                let first_state = self.obtained.first().map_or(FmuState::null(), |o| o.handle);
                let Some(status) = inst.null_array(*call, vr, first_state) else {
                    return Ok(None);
                };
                (
                    status,
                    Some(format!("{call:?}: a NULL array of non-zero length")),
                    nothing(),
                )
            }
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
                let (status, flags) = inst.do_step(current, h, *no_set_prior);
                let mut terminate = true;
                if let Some(f) = flags
                    && status <= DISCARD
                {
                    check_step_flags(op, &name(status), status, &f, current + h)?;
                    terminate = f.terminate == 1;
                }
                (
                    status,
                    refuse,
                    Box::new(move |d: &mut Driver<'a>, status| {
                        let shadow = d.shadow_mut(slot_index);
                        if status == DISCARD {
                            // FMI 3.0: a discarded step that does not ask to terminate leaves
                            // the instance in a state this driver does not model.
                            shadow.lifecycle = terminate.then_some(Lifecycle::StepFailed);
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
                        name(status)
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
                let (status, n) = inst.serialized_state_size(handle);
                if status != OK {
                    return Ok(Some((status, refuse, nothing())));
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
                let status = inst.serialize_state(handle, pointer, len);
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
                let guid = &self.target.layout.guid;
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
                let status = inst.deserialize_state(pointer, bytes.len(), &mut handle);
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
                let Some(answer) = inst.status_query(*function, *kind) else {
                    return Ok(None);
                };
                let status = answer.map_err(|what| format!("{op} returned {what}"))?;
                (status, None, nothing())
            }
            Op::VariableDependencies { vr, count, .. } => {
                let Some(answer) = inst.dependencies(*vr, *count) else {
                    return Ok(None);
                };
                let (status, independents) =
                    answer.map_err(|what| format!("{op} returned {what}"))?;
                let refuse = match self.variable(*vr) {
                    Some(v) if v.causality == Causality::Output => None,
                    Some(v) => Some(format!(
                        "\"{}\" (causality {:?}) is not an output",
                        v.name, v.causality
                    )),
                    None => Some(format!("{vr} is not the value reference of an output")),
                };
                let refuse = refuse.or_else(|| {
                    (*count == DependencyCount::OneMore)
                        .then(|| "one dependency more than the FMU reported".to_string())
                });
                if status <= WARNING {
                    for k in &independents {
                        match self.variable(*k) {
                            Some(v)
                                if matches!(
                                    v.causality,
                                    Causality::Input | Causality::Parameter
                                ) => {}
                            _ => {
                                return Err(format!(
                                    "{op} returned {} with the independent {k}, which is not an \
                                     input or a parameter",
                                    name(status)
                                ));
                            }
                        }
                    }
                }
                (status, refuse, nothing())
            }
            Op::SetDebugLogging { on, categories, .. } => {
                let names: Vec<CString> = categories
                    .iter()
                    .map(|c| CString::new(c.as_str()).expect("category without NUL"))
                    .collect();
                let refs: Vec<&CStr> = names.iter().map(|c| c.as_c_str()).collect();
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
                            let s = d.slots[slot_index].as_mut().expect("live slot");
                            s.errors_logged = on && s.instance.records_log();
                        }
                        Ok(())
                    }),
                )
            }
            Op::Unsupported { function, .. } => {
                let layout = &self.target.layout;
                let output = layout.real_outputs().first().copied().unwrap_or(0);
                let input = layout
                    .select(Causality::Input, ScalarType::Real)
                    .first()
                    .map_or(0, |v| v.vr);
                let Some(status) = inst.unsupported(*function, output, input) else {
                    return Ok(None);
                };
                (
                    status,
                    Some(format!("{function:?}: not provided, as the FMU declares")),
                    nothing(),
                )
            }
        }))
    }

    /// A Real value read under OK or Warning: never NaN, finite for an output, and FMI 3.0's
    /// `time` the instance's time.
    fn check_real(&self, op: &Op, status: Status, vr: u32, x: f64, shadow: Shadow) -> Checked {
        let v = self.variable(vr);
        let output = v.is_some_and(|v| v.causality == Causality::Output);
        let name = if self.is_time(vr) {
            "time"
        } else {
            v.map_or("?", |v| v.name.as_str())
        };
        if x.is_nan() || ((output || self.is_time(vr)) && !x.is_finite()) {
            return Err(format!(
                "{op} returned {} with \"{name}\" = {x}",
                self.name(status)
            ));
        }
        if self.is_time(vr)
            && matches!(
                shadow.lifecycle,
                Some(Lifecycle::InitializationMode | Lifecycle::StepComplete)
            )
            && let Some(t) = shadow.time_s
            && (x - t).abs() > TIME_MISMATCH * t.abs().max(f64::MIN_POSITIVE)
        {
            return Err(format!(
                "{op} returned {} with time = {x} s, but the instance's time is {t} s",
                self.name(status)
            ));
        }
        Ok(())
    }

    fn shadow_mut(&mut self, slot: usize) -> &mut Shadow {
        &mut self.slots[slot].as_mut().expect("live slot").shadow
    }

    /// Records a state the get or deserialise function made or overwrote.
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

    /// Why setting `vr` of type `ty` (to `value`, for numbers) must be refused in `lifecycle`, if
    /// it must: the standard's rules (FMI 2.0 section 4.2.4, FMI 3.0 section 2.2.4) and the
    /// declared range of a parameter.
    fn refuse_set(
        &self,
        vr: u32,
        ty: ScalarType,
        value: Option<f64>,
        lifecycle: Option<Lifecycle>,
    ) -> Option<String> {
        if self.is_time(vr) {
            return Some("the independent variable time cannot be set".into());
        }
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

    /// Why getting `vr` of type `ty` must be refused, if it must.
    fn refuse_get(&self, vr: u32, ty: ScalarType) -> Option<String> {
        if self.is_time(vr) {
            return (ty != ScalarType::Real).then(|| format!("time is not a {ty:?} variable"));
        }
        match self.variable(vr) {
            None => Some(format!("unknown value reference {vr}")),
            Some(v) if v.ty != ty => Some(format!("\"{}\" is not a {ty:?} variable", v.name)),
            Some(_) => None,
        }
    }

    /// Why a step `(current, h)` must be refused, if it must, for an instance at `time_s`.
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
}

/// FMI 3.0's step flags under OK, Warning or Discard: booleans, a finite last successful time,
/// and after a complete step (OK or Warning) no termination, early return or event, at `end_s`.
fn check_step_flags(op: &Op, name: &str, status: Status, f: &StepFlags, end_s: f64) -> Checked {
    for (flag, value) in [
        ("terminateSimulation", f.terminate),
        ("earlyReturn", f.early_return),
        ("eventHandlingNeeded", f.event_handling),
    ] {
        if value > 1 {
            return Err(format!(
                "{op} returned {name} with {flag} = {value} (not a bool)"
            ));
        }
        if status <= WARNING && value != 0 {
            return Err(format!("{op} returned {name} with {flag} = true"));
        }
    }
    if !f.last_successful_s.is_finite() {
        return Err(format!(
            "{op} returned {name} with lastSuccessfulTime = {}",
            f.last_successful_s
        ));
    }
    if status <= WARNING
        && (f.last_successful_s - end_s).abs() > TIME_MISMATCH * end_s.abs().max(f64::MIN_POSITIVE)
    {
        return Err(format!(
            "{op} returned {name} with lastSuccessfulTime = {} s, not the end of the step {end_s} s",
            f.last_successful_s
        ));
    }
    Ok(())
}

/// No logged message may say that the model panicked (a caught panic is a bug, not a reason).
pub fn check_log(messages: &[Message]) -> Checked {
    match messages.iter().find(|m| m.text.contains("panicked")) {
        Some(m) => Err(format!("the FMU logged a caught panic: {m:?}")),
        None => Ok(()),
    }
}

/// The bytes to deserialise: `source` after `corruption`, and whether a NULL pointer is passed.
/// Both versions serialise a state in `fmi_export::fmu_state`'s format.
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

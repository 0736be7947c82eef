//! One FMU instance: the model, the adapter's state (lifecycle, time, termination), the logger, and the
//! safe Rust side of every instance function. Pointers and slices are handled in [`crate::adapter`].

use crate::abi::fmi2StatusKind;
use crate::description::Described;
use crate::fmu_state::{self, AdapterState, Snapshot};
use crate::lifecycle::{Call, Lifecycle};
use crate::logging::Logger;
use crate::model::{Context, Experiment, Finiteness, Model, ModelError};
use crate::status::Status;
use crate::variables::{Causality, Kind, ScalarType, Variable};
use std::collections::HashSet;
use std::ffi::CString;
use std::path::PathBuf;

/// Marks a live instance in memory (guards against foreign or freed pointers).
pub(crate) const INSTANCE_MAGIC: u64 = 0x464d_4958_494e_5354; // "FMIXINST"

/// Relative tolerance of the check of `currentCommunicationPoint` against the instance's time: 1e-9 of
/// max(|time|, step). A master that computes t0 + n·h in f64 is off by a few ulp (~1e-15 relative);
/// a master that skipped or repeated a step is off by a whole step (≥ 1e-9 relative to any time it
/// can reach with steps it can represent).
pub const TIME_RELATIVE_TOLERANCE: f64 = 1e-9;

/// fmi2StatusKind values.
const DO_STEP_STATUS: fmi2StatusKind = 0;
const PENDING_STATUS: fmi2StatusKind = 1;
const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const TERMINATED: fmi2StatusKind = 3;

/// Result of an instance function: the status to return, or the failure to log and return.
pub type CallResult = Result<Status, ModelError>;

/// One instance, boxed by `fmi2Instantiate`; the `fmi2Component` points to it.
#[repr(C)]
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) description: &'static Described<M>,
    pub(crate) model: M,
    pub(crate) adapter: AdapterState,
    pub(crate) logger: Logger,
    resource_dir: Option<PathBuf>,
    strings: Vec<CString>,
    /// The FMU states this instance made and has not freed, by address: a state pointer an importer
    /// passes is read through only if it is one of these.
    pub(crate) fmu_states: HashSet<usize>,
}

impl<M: Model> Drop for Instance<M> {
    /// Frees the FMU states the importer did not free: they die with their instance.
    fn drop(&mut self) {
        for address in self.fmu_states.drain() {
            // SAFETY: every registered address came from Box::into_raw of a Snapshot<M> in the
            // adapter and is removed from the set when freed, so each is live and freed once.
            drop(unsafe { Box::from_raw(address as *mut Snapshot<M>) });
        }
    }
}

impl<M: Model> Instance<M> {
    /// A new instance (state instantiated) with the model's defaults and resources attached.
    pub(crate) fn new(
        description: &'static Described<M>,
        logger: Logger,
        resource_dir: Option<PathBuf>,
    ) -> Result<(Self, Status), ModelError> {
        let mut instance = Instance {
            magic: INSTANCE_MAGIC,
            description,
            model: M::new(),
            adapter: fresh_adapter_state(0.0),
            logger,
            resource_dir,
            strings: Vec::new(),
            fmu_states: HashSet::new(),
        };
        let status = instance.attach()?;
        Ok((instance, status))
    }

    fn attach(&mut self) -> CallResult {
        let mut ctx = Context::new(&self.logger);
        self.model
            .attach_resources(self.resource_dir.as_deref(), &mut ctx)?;
        Ok(ctx.status())
    }

    /// The lifecycle state.
    pub fn lifecycle(&self) -> Lifecycle {
        self.adapter.lifecycle
    }

    /// Log a failure of `call`, move to the error/fatal state where the status demands it, and return
    /// the status.
    pub(crate) fn fail(&mut self, call: Call, failure: &ModelError) -> Status {
        self.fail_in(call.c_name(), failure)
    }

    /// [`Instance::fail`] for the C function `function` (of either FMI version).
    pub(crate) fn fail_in(&mut self, function: &str, failure: &ModelError) -> Status {
        let message = if failure.message.starts_with("fmi2") || failure.message.starts_with("fmi3")
        {
            failure.message.clone()
        } else {
            format!("{function}: {}", failure.message)
        };
        self.logger.log(failure.status, &message);
        match failure.status {
            Status::Fatal => self.adapter.lifecycle = Lifecycle::Fatal,
            Status::Error if self.adapter.lifecycle != Lifecycle::Fatal => {
                self.adapter.lifecycle = Lifecycle::Error
            }
            _ => {}
        }
        failure.status
    }

    /// `fmi2SetDebugLogging`.
    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.logger
            .filter
            .set(on, categories)
            .map_err(ModelError::error)?;
        Ok(Status::Ok)
    }

    /// `fmi2SetupExperiment`.
    pub(crate) fn setup_experiment(&mut self, experiment: Experiment) -> CallResult {
        if !experiment.start_time.is_finite() {
            return Err(ModelError::error(format!(
                "startTime {} is not finite",
                experiment.start_time
            )));
        }
        if let Some(stop) = experiment.stop_time
            && (stop.is_nan() || stop < experiment.start_time)
        {
            return Err(ModelError::error(format!(
                "stopTime {stop} s is before startTime {} s",
                experiment.start_time
            )));
        }
        let mut ctx = Context::new(&self.logger);
        self.model.setup_experiment(&experiment, &mut ctx)?;
        self.adapter = fresh_adapter_state(experiment.start_time);
        Ok(ctx.status())
    }

    /// `fmi2EnterInitializationMode`.
    pub(crate) fn enter_initialization(&mut self) -> CallResult {
        let mut ctx = Context::new(&self.logger);
        self.model.enter_initialization(&mut ctx)?;
        self.adapter.lifecycle = Lifecycle::InitializationMode;
        Ok(ctx.status())
    }

    /// `fmi2ExitInitializationMode`.
    pub(crate) fn exit_initialization(&mut self) -> CallResult {
        let mut ctx = Context::new(&self.logger);
        self.model.exit_initialization(&mut ctx)?;
        self.check_outputs_finite(|| "at the end of initialisation".to_string())?;
        self.adapter.lifecycle = Lifecycle::StepComplete;
        ctx.event(&format!("initialised at t = {} s", self.adapter.time));
        Ok(ctx.status())
    }

    /// `fmi2DoStep`.
    pub(crate) fn do_step(&mut self, current: f64, step: f64) -> CallResult {
        self.check_step_size(step)?;
        let time = self.adapter.time;
        let tolerance = TIME_RELATIVE_TOLERANCE * time.abs().max(step);
        if !current.is_finite() || (current - time).abs() > tolerance {
            return Err(ModelError::error(format!(
                "currentCommunicationPoint {current} s differs from the instance's time {time} s by more \
                 than {tolerance:e} s (relative tolerance {TIME_RELATIVE_TOLERANCE:e}); steps must follow \
                 each other without gaps (or restore a saved FMU state first)"
            )));
        }
        let mut ctx = Context::new(&self.logger);
        match self.model.do_step(current, step, &mut ctx) {
            Ok(()) => {
                let when = || format!("after the step from t = {current} s by {step} s");
                match self.model.finiteness_after_step() {
                    Finiteness::Vouched => {}
                    Finiteness::NotFinite { quantity, value } => {
                        return Err(non_finite_state(&quantity, value, &when()));
                    }
                    Finiteness::Unchecked => self.check_outputs_finite(when)?,
                }
                self.adapter.time = current + step;
                self.adapter.last_successful_time = self.adapter.time;
                Ok(ctx.status())
            }
            Err(e) if e.status == Status::Discard => {
                self.adapter.lifecycle = Lifecycle::StepFailed;
                self.adapter.terminated = true;
                Err(e)
            }
            Err(e) => Err(e),
        }
    }

    /// The step size checks of `fmi2DoStep`, before the time check: finite, > 0, within the declared
    /// maximum, and long enough to change the time it is added to.
    fn check_step_size(&self, step: f64) -> Result<(), ModelError> {
        if !step.is_finite() || step <= 0.0 {
            return Err(ModelError::error(format!(
                "communicationStepSize must be finite and > 0 s, got {step:e}"
            )));
        }
        let h_max = self.description.info.max_communication_step_size_s;
        if step > h_max {
            return Err(ModelError::error(format!(
                "communicationStepSize {step:e} s exceeds the largest communication step this FMU \
                 supports, {h_max:e} s (modelDescription: maxCommunicationStepSize of the \
                 fmi-export annotation's StepSizeLimits); split it into shorter steps"
            )));
        }
        let time = self.adapter.time;
        let end = time + step;
        if !end.is_finite() || end <= time {
            return Err(ModelError::error(format!(
                "time {time:e} s + communicationStepSize {step:e} s is not representable as a time \
                 after {time:e} s (the step is below the resolution of f64 there, or the sum \
                 overflows); take a longer step or start the experiment nearer 0 s"
            )));
        }
        Ok(())
    }

    /// An output that is not a finite number is an error, never a value: the first such Real output
    /// of the model as it is now, named, with `when` saying at which point it was found (built only
    /// then: the check runs after every step of a model that does not vouch for its state, which
    /// allocates nothing).
    fn check_outputs_finite(&self, when: impl FnOnce() -> String) -> Result<(), ModelError> {
        for v in &self.description.variables {
            if v.causality != Causality::Output {
                continue;
            }
            if let Kind::Real { get, .. } = &v.kind {
                let x = get(&self.model);
                if !x.is_finite() {
                    return Err(non_finite(&v.name, x, &when()));
                }
            }
        }
        Ok(())
    }

    /// `fmi2Terminate`.
    pub(crate) fn terminate(&mut self) -> CallResult {
        let mut ctx = Context::new(&self.logger);
        self.model.terminate(&mut ctx)?;
        self.adapter.lifecycle = Lifecycle::Terminated;
        Ok(ctx.status())
    }

    /// `fmi2Reset`: back to the state after `fmi2Instantiate` (logging settings are kept).
    pub(crate) fn reset(&mut self) -> CallResult {
        self.model = M::new();
        self.adapter = fresh_adapter_state(0.0);
        self.strings.clear();
        self.attach()
    }

    #[inline]
    fn variable(&self, vr: u32, expected: ScalarType) -> Result<&'static Variable<M>, ModelError> {
        let description: &'static Described<M> = self.description;
        match description.variable(vr) {
            Some(v) if v.kind.scalar_type() == expected => Ok(v),
            found => Err(Self::wrong_reference(description, vr, found, expected)),
        }
    }

    /// Why [`Instance::variable`] refuses `vr` (off the per-call path).
    #[cold]
    #[inline(never)]
    fn wrong_reference(
        description: &Described<M>,
        vr: u32,
        found: Option<&Variable<M>>,
        expected: ScalarType,
    ) -> ModelError {
        match found {
            None => ModelError::error(format!(
                "unknown value reference {vr}; this FMU has value references 0..={}",
                description.variables.len().saturating_sub(1)
            )),
            Some(v) => ModelError::error(format!(
                "value reference {vr} is the {} variable \"{}\", not a {} variable",
                v.kind.scalar_type().name(),
                v.name,
                expected.name()
            )),
        }
    }

    fn prepare_get(&mut self) -> CallResult {
        let mut ctx = Context::new(&self.logger);
        self.model.prepare_outputs(&mut ctx)?;
        Ok(ctx.status())
    }

    /// `fmi2GetReal`: a value that is NaN, or an output that is not finite, is an error naming the
    /// variable, never a value.
    pub(crate) fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> CallResult {
        let status = self.prepare_get()?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            let v = self.variable(*r, ScalarType::Real)?;
            if let Kind::Real { get, .. } = &v.kind {
                let x = get(&self.model);
                if x.is_nan() || (v.causality == Causality::Output && !x.is_finite()) {
                    return Err(non_finite(&v.name, x, "when read"));
                }
                *o = x;
            }
        }
        Ok(status)
    }

    /// `fmi2GetInteger`.
    pub(crate) fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> CallResult {
        let status = self.prepare_get()?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            if let Kind::Integer { get, .. } = &self.variable(*r, ScalarType::Integer)?.kind {
                *o = get(&self.model);
            }
        }
        Ok(status)
    }

    /// `fmi2GetBoolean`.
    pub(crate) fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> CallResult {
        let status = self.prepare_get()?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            if let Kind::Boolean { get, .. } = &self.variable(*r, ScalarType::Boolean)?.kind {
                *o = get(&self.model);
            }
        }
        Ok(status)
    }

    /// `fmi2GetString`: the returned pointers stay valid until the next `fmi2GetString` on this
    /// instance (or its end).
    pub(crate) fn get_string(
        &mut self,
        vr: &[u32],
    ) -> Result<(Status, Vec<*const std::ffi::c_char>), ModelError> {
        let status = self.prepare_get()?;
        let mut strings = Vec::with_capacity(vr.len());
        for r in vr {
            if let Kind::String { get, .. } = &self.variable(*r, ScalarType::String)?.kind {
                strings.push(CString::new(get(&self.model).replace('\0', " ")).unwrap_or_default());
            }
        }
        self.strings = strings;
        Ok((status, self.strings.iter().map(|s| s.as_ptr()).collect()))
    }

    #[inline]
    fn settable(&self, vr: u32, ty: ScalarType) -> Result<&'static Variable<M>, ModelError> {
        let description: &'static Described<M> = self.description;
        match description.settable_variable(vr, self.adapter.lifecycle) {
            Some(v) if v.kind.scalar_type() == ty => Ok(v),
            _ => Err(self.not_settable(vr, ty)),
        }
    }

    /// Why [`Instance::settable`] refuses `vr` (off the per-call path).
    #[cold]
    #[inline(never)]
    fn not_settable(&self, vr: u32, ty: ScalarType) -> ModelError {
        match self.variable(vr, ty) {
            Err(e) => e,
            Ok(v) => match v.settable_in(self.adapter.lifecycle) {
                Err(message) => ModelError::error(message),
                Ok(()) => ModelError::error(format!(
                    "value reference {vr}: internal error, the settable table disagrees with the \
                     variable \"{}\"",
                    v.name
                )),
            },
        }
    }

    /// `fmi2SetReal`: NaN is rejected for every variable, values outside [min, max] for parameters.
    pub(crate) fn set_real(&mut self, vr: &[u32], values: &[f64]) -> CallResult {
        for (r, x) in vr.iter().zip(values) {
            let v = self.settable(*r, ScalarType::Real)?;
            if let Kind::Real {
                set: Some(set),
                min,
                max,
                unit,
                ..
            } = &v.kind
            {
                let unit = unit.map(|u| u.name).unwrap_or("");
                if x.is_nan() {
                    return Err(ModelError::error(format!(
                        "\"{}\" cannot be set to NaN",
                        v.name
                    )));
                }
                if v.causality == Causality::Parameter
                    && (min.is_some_and(|lo| *x < lo) || max.is_some_and(|hi| *x > hi))
                {
                    return Err(ModelError::error(format!(
                        "\"{}\" = {x} {unit} is outside its range [{}, {}] {unit}",
                        v.name,
                        min.map_or("-inf".into(), |m| m.to_string()),
                        max.map_or("inf".into(), |m| m.to_string())
                    )));
                }
                set(&mut self.model, *x)
                    .map_err(|e| ModelError::error(format!("\"{}\": {e}", v.name)))?;
            }
        }
        Ok(Status::Ok)
    }

    /// `fmi2SetInteger`: values outside [min, max] are rejected.
    pub(crate) fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> CallResult {
        for (r, x) in vr.iter().zip(values) {
            let v = self.settable(*r, ScalarType::Integer)?;
            if let Kind::Integer {
                set: Some(set),
                min,
                max,
                ..
            } = &v.kind
            {
                if min.is_some_and(|lo| *x < lo) || max.is_some_and(|hi| *x > hi) {
                    return Err(ModelError::error(format!(
                        "\"{}\" = {x} is outside its range [{}, {}]",
                        v.name,
                        min.map_or("-inf".into(), |m| m.to_string()),
                        max.map_or("inf".into(), |m| m.to_string())
                    )));
                }
                set(&mut self.model, *x)
                    .map_err(|e| ModelError::error(format!("\"{}\": {e}", v.name)))?;
            }
        }
        Ok(Status::Ok)
    }

    /// `fmi2SetBoolean`.
    pub(crate) fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> CallResult {
        for (r, x) in vr.iter().zip(values) {
            let v = self.settable(*r, ScalarType::Boolean)?;
            if let Kind::Boolean { set: Some(set), .. } = &v.kind {
                set(&mut self.model, *x)
                    .map_err(|e| ModelError::error(format!("\"{}\": {e}", v.name)))?;
            }
        }
        Ok(Status::Ok)
    }

    /// `fmi2SetString`.
    pub(crate) fn set_string(&mut self, vr: &[u32], values: Vec<String>) -> CallResult {
        for (r, x) in vr.iter().zip(values) {
            let v = self.settable(*r, ScalarType::String)?;
            if let Kind::String { set: Some(set), .. } = &v.kind {
                set(&mut self.model, x)
                    .map_err(|e| ModelError::error(format!("\"{}\": {e}", v.name)))?;
            }
        }
        Ok(Status::Ok)
    }

    /// A snapshot of the instance (`fmi2GetFMUstate`).
    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot::new(self.model.clone(), self.adapter)
    }

    /// Restore a snapshot (`fmi2SetFMUstate`).
    pub(crate) fn restore(&mut self, snapshot: &Snapshot<M>) {
        self.model = snapshot.model.clone();
        self.adapter = snapshot.adapter;
    }

    /// The bytes of a snapshot (`fmi2SerializeFMUstate`).
    pub(crate) fn serialize(&self, snapshot: &Snapshot<M>) -> Vec<u8> {
        let mut payload = Vec::new();
        snapshot.model.write_state(&mut payload);
        fmu_state::encode(self.description.guid(), &snapshot.adapter, &payload)
    }

    /// A snapshot from bytes (`fmi2DeSerializeFMUstate`): this instance's model with the saved state.
    pub(crate) fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, ModelError> {
        let (adapter, payload) =
            fmu_state::decode(self.description.guid(), bytes).map_err(ModelError::error)?;
        let mut model = self.model.clone();
        model.read_state(payload).map_err(|e| {
            ModelError::error(format!("serialized FMU state rejected by the model: {e}"))
        })?;
        Ok(Snapshot::new(model, adapter))
    }

    /// `fmi2GetStatus`.
    pub(crate) fn status_status(&self, kind: fmi2StatusKind) -> Result<Status, ModelError> {
        match kind {
            DO_STEP_STATUS => Err(ModelError::discard(
                "fmi2GetStatus(fmi2DoStepStatus): no asynchronous step is pending; this FMU steps synchronously \
                 (canRunAsynchronuously=false)",
            )),
            other => Err(wrong_kind("fmi2GetStatus", other, "fmi2DoStepStatus")),
        }
    }

    /// `fmi2GetRealStatus`.
    pub(crate) fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, ModelError> {
        match kind {
            LAST_SUCCESSFUL_TIME => Ok(self.adapter.last_successful_time),
            other => Err(wrong_kind(
                "fmi2GetRealStatus",
                other,
                "fmi2LastSuccessfulTime",
            )),
        }
    }

    /// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status.
    pub(crate) fn integer_status(&self, kind: fmi2StatusKind) -> Result<i32, ModelError> {
        Err(ModelError::error(format!(
            "fmi2GetIntegerStatus: FMI 2.0 defines no Integer status (kind {kind} given)"
        )))
    }

    /// `fmi2GetBooleanStatus`.
    pub(crate) fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, ModelError> {
        match kind {
            TERMINATED => Ok(self.adapter.terminated),
            other => Err(wrong_kind("fmi2GetBooleanStatus", other, "fmi2Terminated")),
        }
    }

    /// `fmi2GetStringStatus`.
    pub(crate) fn string_status(&self, kind: fmi2StatusKind) -> Result<(), ModelError> {
        match kind {
            PENDING_STATUS => Err(ModelError::discard(
                "fmi2GetStringStatus(fmi2PendingStatus): no asynchronous step is pending",
            )),
            other => Err(wrong_kind(
                "fmi2GetStringStatus",
                other,
                "fmi2PendingStatus",
            )),
        }
    }
}

fn fresh_adapter_state(start_time: f64) -> AdapterState {
    AdapterState {
        lifecycle: Lifecycle::Instantiated,
        time: start_time,
        last_successful_time: start_time,
        terminated: false,
    }
}

fn non_finite(name: &str, value: f64, when: &str) -> ModelError {
    ModelError::error(format!(
        "\"{name}\" would be {value} {when}: a value that is not a finite number is an \
         error, never a value (the instance is in the error state; restore a saved FMU state or \
         reset it)"
    ))
}

fn non_finite_state(quantity: &str, value: f64, when: &str) -> ModelError {
    ModelError::error(format!(
        "the model's {quantity} is {value} {when}: the outputs computed from it would not be finite \
         numbers, which is an error, never a value (the instance is in the error state; restore a \
         saved FMU state or reset it)"
    ))
}

fn wrong_kind(function: &str, kind: fmi2StatusKind, allowed: &str) -> ModelError {
    let name = match kind {
        DO_STEP_STATUS => "fmi2DoStepStatus",
        PENDING_STATUS => "fmi2PendingStatus",
        LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime",
        TERMINATED => "fmi2Terminated",
        _ => "an unknown fmi2StatusKind",
    };
    ModelError::error(format!(
        "{function}: status kind {kind} ({name}) is not valid here; it takes {allowed}"
    ))
}

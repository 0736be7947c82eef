//! The trait a model implements to become an FMI 2.0 co-simulation FMU, and what the adapter hands it.

use crate::logging::{Category, Logger};
use crate::status::Status;
use crate::variables::Variable;
use std::path::Path;

/// Identity and capabilities written into the modelDescription.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier`: the name of the shared library (`binaries/linux64/<id>.so`).
    pub model_identifier: &'static str,
    /// `description`.
    pub description: &'static str,
    /// `author`.
    pub author: &'static str,
    /// `version` of the model.
    pub version: &'static str,
    /// `license`.
    pub license: &'static str,
    /// `<DefaultExperiment>`.
    pub default_experiment: DefaultExperiment,
    /// `canHandleVariableCommunicationStepSize`: true when `do_step` accepts any positive step.
    pub can_handle_variable_communication_step_size: bool,
    /// The largest communication step (s) the model supports: `fmi2DoStep` and `fmi3DoStep` refuse a
    /// longer one with an error before the model sees it. Neither standard has an attribute for it,
    /// so the modelDescription states it as `<StepSizeLimits maxCommunicationStepSize>` in the
    /// `fmi-export` annotation (FMI 2.0: `<VendorAnnotations><Tool name="fmi-export">`; FMI 3.0:
    /// `<Annotations><Annotation type="fmi-export">`).
    pub max_communication_step_size_s: f64,
}

/// `<DefaultExperiment>` (times in s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    /// startTime, s.
    pub start_time: f64,
    /// stopTime, s.
    pub stop_time: f64,
    /// tolerance (relative), if any.
    pub tolerance: Option<f64>,
    /// stepSize, s, if any.
    pub step_size: Option<f64>,
}

/// The arguments of `fmi2SetupExperiment` (times in s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// Relative tolerance, if the importer defined one.
    pub tolerance: Option<f64>,
    /// Start time, s.
    pub start_time: f64,
    /// Stop time, s, if the importer defined one.
    pub stop_time: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        }
    }
}

/// Why a model call did not succeed: the status to return (Discard, Error or Fatal) and the reason,
/// which the adapter logs under the category of the status.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    /// fmi2Discard, fmi2Error or fmi2Fatal.
    pub status: Status,
    /// One readable line: what went wrong and, where it applies, what is allowed.
    pub message: String,
}

impl ModelError {
    /// fmi2Discard: the step could not be done (e.g. an instability); the instance stays usable for
    /// reading outputs, `fmi2Terminate` and restoring a saved state.
    pub fn discard(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Discard,
            message: message.into(),
        }
    }
    /// fmi2Error: the call failed; only the calls the standard allows after an error remain possible.
    pub fn error(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Error,
            message: message.into(),
        }
    }
    /// fmi2Fatal: the instance can no longer be used at all.
    pub fn fatal(message: impl Into<String>) -> Self {
        ModelError {
            status: Status::Fatal,
            message: message.into(),
        }
    }
}

/// What a model says, after a successful step, about the quantities its outputs are computed from.
#[derive(Clone, Debug, PartialEq)]
pub enum Finiteness {
    /// Every quantity the outputs are computed from is finite, and so is every output the step
    /// computed. An output computed later from them that is still not a finite number (an overflow)
    /// is refused where it is read: `fmi2GetReal` returns fmi2Error naming it, never the value.
    Vouched,
    /// `quantity` (named for a reader, e.g. "displacement of dof 7") is `value`, not a finite
    /// number: the step is an fmi2Error naming it.
    NotFinite {
        /// What is not finite.
        quantity: String,
        /// Its value (NaN or ±inf).
        value: f64,
    },
    /// The model does not vouch for its state: the adapter computes every Real output after the
    /// step and checks that it is finite.
    Unchecked,
}

/// What a model call can say besides its result: messages through the importer's logger. A warning
/// makes the call return fmi2Warning.
pub struct Context<'a> {
    logger: &'a Logger,
    worst: Status,
}

impl<'a> Context<'a> {
    /// A context logging through `logger`.
    pub fn new(logger: &'a Logger) -> Self {
        Context {
            logger,
            worst: Status::Ok,
        }
    }
    /// An informational message (category logEvents).
    pub fn event(&mut self, message: &str) {
        self.logger.log_in(Category::Events, Status::Ok, message);
    }
    /// A warning (category logStatusWarning); the call then returns fmi2Warning.
    pub fn warning(&mut self, message: &str) {
        self.logger.log(Status::Warning, message);
        self.worst = self.worst.max(Status::Warning);
    }
    /// The most severe status logged so far (Ok or Warning).
    pub fn status(&self) -> Status {
        self.worst
    }
}

/// A model that the adapter exports as an FMI 2.0 co-simulation FMU.
///
/// The adapter owns the state machine, the checks, the logging and the time; the model only sees calls
/// that are legal in the current state. `Clone` is the FMU state: `fmi2GetFMUstate` stores a clone,
/// `fmi2SetFMUstate` puts a clone back. `Send` because importers may drive an instance from any thread.
pub trait Model: Clone + Send + 'static {
    /// Identity and capabilities.
    fn info() -> ModelInfo;

    /// The variable table (value reference = position). Start values are read from [`Model::new`].
    fn variables() -> Vec<Variable<Self>>;

    /// A model with every parameter and input at its default (the start values of the table).
    fn new() -> Self;

    /// Called once by `fmi2Instantiate` (and again after `fmi2Reset`) with the resource folder of the
    /// unzipped FMU if the importer gave a `file:` URI.
    fn attach_resources(
        &mut self,
        _resource_dir: Option<&Path>,
        _ctx: &mut Context,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2SetupExperiment`.
    fn setup_experiment(
        &mut self,
        _experiment: &Experiment,
        _ctx: &mut Context,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    fn enter_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }

    /// Called before every `fmi2Get*` batch, so that outputs that depend on parameters or inputs set
    /// since the last call can be brought up to date (e.g. in initialisation mode).
    fn prepare_outputs(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: the parameters are final; build what the steps need.
    fn exit_initialization(&mut self, ctx: &mut Context) -> Result<(), ModelError>;

    /// `fmi2DoStep`: advance from `current_time` (s, already checked against the instance's time) by
    /// `step` (s, > 0). Return `ModelError::discard` when the step cannot be done and the simulation
    /// must stop (the adapter then reports fmi2Terminated = true); on any error the model must leave its
    /// state as it was before the call.
    fn do_step(
        &mut self,
        current_time: f64,
        step: f64,
        ctx: &mut Context,
    ) -> Result<(), ModelError>;

    /// Called after every successful [`Model::do_step`]: whether the state the outputs are computed
    /// from is finite. The default, [`Finiteness::Unchecked`], makes the adapter compute and check
    /// every Real output after every step; a model whose outputs are computed lazily overrides it
    /// with a check of its state, so that a step costs no output nobody reads. Must not allocate
    /// unless it reports [`Finiteness::NotFinite`].
    fn finiteness_after_step(&self) -> Finiteness {
        Finiteness::Unchecked
    }

    /// `fmi2Terminate`.
    fn terminate(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }

    /// Append the model's complete state (everything `Clone` copies that is not rebuilt from
    /// parameters) to `out`, for `fmi2SerializeFMUstate`. Must be restorable in another process.
    fn write_state(&self, out: &mut Vec<u8>);

    /// Replace this model's state by one written by [`Model::write_state`] (possibly in another
    /// process). `Err` names what is wrong with the bytes; the model must then be unchanged.
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String>;
}

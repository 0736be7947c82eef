//! Errors of setting up or running a co-simulation.

use crate::fmi::{FmiError, FmiVersion, Status};
use crate::ssp::SystemError;

/// Why a co-simulation could not be set up or run.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// The system (files, connections, parameters) is wrong.
    #[error(transparent)]
    System(#[from] SystemError),
    /// An FMU call failed outside the stepping loop (instantiation, initialisation, ...).
    #[error(transparent)]
    Fmi(#[from] FmiError),
    /// The experiment's times or settings are invalid.
    #[error("invalid experiment: {0}")]
    Experiment(String),
    /// A communication step was not completed (see [`StepFailure`]); the simulation cannot step
    /// further.
    #[error(transparent)]
    Step(StepFailure),
    /// Writing results failed.
    #[error("{path}: cannot write results: {error}")]
    Results {
        /// The results file.
        path: String,
        /// The reason (shown in the message, not chained).
        error: std::io::Error,
    },
}

/// A step that an FMU did not complete: the run stopped there.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure {
    /// The instance whose fmi2DoStep / fmi3DoStep failed (or whose output could not be read).
    pub instance: String,
    /// The communication point the step started from (s).
    pub time: f64,
    /// What the FMU returned.
    pub status: Status,
    /// The FMU's last logged message, or the master's description.
    pub reason: String,
    /// How the step fell short.
    pub stop: StepStop,
    /// The standard of the instance (names the status: `fmi2Discard`, `fmi3Discard`).
    pub version: FmiVersion,
}

/// How a step fell short of its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepStop {
    /// The step, or a value read or set around it, returned a status other than OK or Warning
    /// ([`StepFailure::status`]).
    Failed,
    /// fmi3DoStep returned OK or Warning with `earlyReturn`: the FMU stopped at
    /// `last_successful_time` (s), before the end of the step (this master does not allow early
    /// returns, so this is the FMU's own decision).
    EarlyReturn {
        /// How far the FMU got (s).
        last_successful_time: f64,
    },
    /// fmi3DoStep set `terminateSimulation`: the FMU asks for the simulation to end, having got
    /// to `last_successful_time` (s).
    TerminateRequested {
        /// How far the FMU got (s).
        last_successful_time: f64,
    },
}

impl std::error::Error for StepFailure {}

/// Communication points are n·h: shown rounded to 1e-9 s so that 350 · 0.001 reads 0.35.
fn shown(time: f64) -> f64 {
    (time * 1e9).round() / 1e9
}

impl std::fmt::Display for StepFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let time = shown(self.time);
        let status = self.status.name_in(self.version);
        match self.stop {
            StepStop::Failed => write!(
                f,
                "{} stopped the run at t = {time} s with {status}: {}",
                self.instance, self.reason
            ),
            StepStop::EarlyReturn {
                last_successful_time,
            } => write!(
                f,
                "{} stopped the run at t = {time} s: fmi3DoStep returned {status} early (earlyReturn) at t = {} s: {}",
                self.instance,
                shown(last_successful_time),
                self.reason
            ),
            StepStop::TerminateRequested {
                last_successful_time,
            } => write!(
                f,
                "{} stopped the run at t = {time} s: fmi3DoStep returned {status} asking to end the simulation (terminateSimulation) at t = {} s: {}",
                self.instance,
                shown(last_successful_time),
                self.reason
            ),
        }
    }
}

//! The FMI 2.0 co-simulation state machine as one declarative table: which lifecycle states allow which
//! call (the standard's section 4.2.4, in the style of the Reference FMUs' `MASK_fmi2Xxx`), and one guard.
//! Models never see this machine.

use std::fmt;

/// Lifecycle state of one instance (FMI 2.0 co-simulation state machine).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lifecycle {
    /// After `fmi2Instantiate` or `fmi2Reset`: parameters and start values may be set.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialised, ready for `fmi2DoStep`.
    StepComplete,
    /// Inside `fmi2DoStep` (only observable from another thread; this layer steps synchronously).
    StepInProgress,
    /// `fmi2DoStep` returned fmi2Discard: outputs may be read, then Terminate, Reset or a saved state.
    StepFailed,
    /// An asynchronous step was cancelled (never reached: this layer steps synchronously).
    StepCanceled,
    /// After `fmi2Terminate`.
    Terminated,
    /// After any call returned fmi2Error.
    Error,
    /// After a call returned fmi2Fatal: nothing more is allowed.
    Fatal,
}

impl Lifecycle {
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// Name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            Lifecycle::Instantiated => "instantiated",
            Lifecycle::InitializationMode => "initializationMode",
            Lifecycle::StepComplete => "stepComplete",
            Lifecycle::StepInProgress => "stepInProgress",
            Lifecycle::StepFailed => "stepFailed",
            Lifecycle::StepCanceled => "stepCanceled",
            Lifecycle::Terminated => "terminated",
            Lifecycle::Error => "error",
            Lifecycle::Fatal => "fatal",
        }
    }

    /// All states, in declaration order.
    pub const ALL: [Lifecycle; 9] = [
        Lifecycle::Instantiated,
        Lifecycle::InitializationMode,
        Lifecycle::StepComplete,
        Lifecycle::StepInProgress,
        Lifecycle::StepFailed,
        Lifecycle::StepCanceled,
        Lifecycle::Terminated,
        Lifecycle::Error,
        Lifecycle::Fatal,
    ];
}

impl fmt::Display for Lifecycle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of lifecycle states (bit mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateMask(u16);

impl StateMask {
    /// Whether `state` is in the set.
    pub const fn contains(self, state: Lifecycle) -> bool {
        self.0 & state.bit() != 0
    }
    /// The states of `ALL` for which `test` holds.
    pub(crate) fn filter(test: impl Fn(Lifecycle) -> bool) -> StateMask {
        StateMask(
            Lifecycle::ALL
                .iter()
                .filter(|s| test(**s))
                .fold(0, |bits, s| bits | s.bit()),
        )
    }
    pub(crate) const fn of(states: &[Lifecycle]) -> StateMask {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        StateMask(bits)
    }
    /// Names of the states in the set, for "allowed in ..." messages.
    pub fn names(self) -> String {
        let names: Vec<&str> = Lifecycle::ALL
            .iter()
            .filter(|s| self.contains(**s))
            .map(|s| s.name())
            .collect();
        names.join(", ")
    }
}

use Lifecycle::*;

const ANY_LIVE: StateMask = StateMask::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// FreeInstance, Reset and the FMU-state functions: every state but stepInProgress and fatal.
const LIFETIME: StateMask = StateMask::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const GETTERS: StateMask = StateMask::of(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
const SETTERS: StateMask = StateMask::of(&[Instantiated, InitializationMode, StepComplete]);

/// Every FMI 2.0 co-simulation call that depends on an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)] // each variant is the function of the same name
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The states in which the standard allows this call: THE table.
    pub const fn allowed(self) -> StateMask {
        match self {
            Call::SetDebugLogging => ANY_LIVE,
            Call::FreeInstance | Call::Reset => LIFETIME,
            Call::SetupExperiment | Call::EnterInitializationMode => StateMask::of(&[Instantiated]),
            Call::ExitInitializationMode => StateMask::of(&[InitializationMode]),
            Call::Terminate => StateMask::of(&[StepComplete, StepFailed]),
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => GETTERS,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => SETTERS,
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => LIFETIME,
            Call::GetDirectionalDerivative => GETTERS,
            Call::SetRealInputDerivatives => SETTERS,
            Call::GetRealOutputDerivatives => {
                StateMask::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error])
            }
            Call::DoStep => StateMask::of(&[StepComplete]),
            Call::CancelStep => StateMask::of(&[StepInProgress]),
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => {
                StateMask::of(&[StepComplete, StepInProgress, StepFailed, Terminated])
            }
        }
    }

    /// The C name of the function.
    pub fn c_name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The one guard: `Ok` when `state` allows this call, else the message that names the call, the
    /// current state and the states that would allow it.
    #[inline]
    pub fn check(self, state: Lifecycle) -> Result<(), String> {
        if self.allowed().contains(state) {
            Ok(())
        } else {
            Err(self.refusal(state))
        }
    }

    /// The message of [`Call::check`] refusing `state` (off the per-call path).
    #[cold]
    #[inline(never)]
    fn refusal(self, state: Lifecycle) -> String {
        format!(
            "{} is not allowed in state {}; it is allowed in: {}",
            self.c_name(),
            state,
            self.allowed().names()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_when_step_complete() {
        for state in Lifecycle::ALL {
            assert_eq!(
                Call::DoStep.check(state).is_ok(),
                state == StepComplete,
                "{state}"
            );
        }
    }

    #[test]
    fn after_error_only_getters_reset_free_and_state_functions() {
        let allowed_after_error: Vec<Call> = [
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::GetReal,
            Call::SetReal,
            Call::SetInteger,
            Call::SetBoolean,
            Call::SetString,
            Call::GetFMUstate,
            Call::SetFMUstate,
            Call::DoStep,
            Call::GetStatus,
        ]
        .into_iter()
        .filter(|c| c.check(Error).is_ok())
        .collect();
        assert_eq!(
            allowed_after_error,
            vec![
                Call::SetDebugLogging,
                Call::FreeInstance,
                Call::Reset,
                Call::GetReal,
                Call::GetFMUstate,
                Call::SetFMUstate
            ]
        );
    }

    #[test]
    fn nothing_after_fatal() {
        for call in [
            Call::FreeInstance,
            Call::Reset,
            Call::GetReal,
            Call::SetDebugLogging,
        ] {
            assert!(call.check(Fatal).is_err());
        }
    }

    #[test]
    fn message_names_call_state_and_allowed_states() {
        let msg = Call::SetReal.check(Terminated).unwrap_err();
        assert!(msg.contains("fmi2SetReal"), "{msg}");
        assert!(msg.contains("terminated"), "{msg}");
        assert!(
            msg.contains("instantiated, initializationMode, stepComplete"),
            "{msg}"
        );
    }
}

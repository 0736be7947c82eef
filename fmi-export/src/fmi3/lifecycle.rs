//! The FMI 3.0 co-simulation state machine (without event mode) as one declarative table over the
//! same lifecycle states as FMI 2.0: Instantiated, Initialization Mode, Step Mode (`StepComplete`),
//! Terminated, and the adapter's refinements: Step Mode after a step that asked to terminate
//! (`StepFailed`), and the states after fmi3Error and fmi3Fatal.

use crate::lifecycle::{Lifecycle, Lifecycle::*, StateMask};

const ANY_LIVE: StateMask = StateMask::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
/// FreeInstance, Reset and the FMU-state functions.
const LIFETIME: StateMask = ANY_LIVE;
/// The getters: every state but Fatal (FMI 3.0 allows them in Instantiated too).
const GETTERS: StateMask = ANY_LIVE;
/// The setters; which variable may be set in which state is the variable's rule.
const SETTERS: StateMask = StateMask::of(&[Instantiated, InitializationMode, StepComplete]);

/// Every FMI 3.0 call that depends on an instance and that this layer implements (the unsupported
/// ones fail with their reason in any state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)] // each variant is the function of the same name
pub enum Call3 {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetFloat64,
    GetInt32,
    GetBoolean,
    GetString,
    SetFloat64,
    SetInt32,
    SetBoolean,
    SetString,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    DoStep,
    /// Any function this FMU does not support: allowed in every live state, it then fails with
    /// the reason.
    Unsupported(&'static str),
}

impl Call3 {
    /// The states in which the standard allows this call: THE table.
    pub const fn allowed(self) -> StateMask {
        match self {
            Call3::SetDebugLogging
            | Call3::GetNumberOfVariableDependencies
            | Call3::GetVariableDependencies
            | Call3::Unsupported(_) => ANY_LIVE,
            Call3::FreeInstance | Call3::Reset => LIFETIME,
            Call3::EnterInitializationMode => StateMask::of(&[Instantiated]),
            Call3::ExitInitializationMode => StateMask::of(&[InitializationMode]),
            Call3::Terminate => StateMask::of(&[StepComplete, StepFailed]),
            Call3::GetFloat64 | Call3::GetInt32 | Call3::GetBoolean | Call3::GetString => GETTERS,
            Call3::SetFloat64 | Call3::SetInt32 | Call3::SetBoolean | Call3::SetString => SETTERS,
            Call3::GetFMUState
            | Call3::SetFMUState
            | Call3::FreeFMUState
            | Call3::SerializedFMUStateSize
            | Call3::SerializeFMUState
            | Call3::DeserializeFMUState => LIFETIME,
            Call3::DoStep => StateMask::of(&[StepComplete]),
        }
    }

    /// The C name of the function.
    pub fn c_name(self) -> &'static str {
        match self {
            Call3::SetDebugLogging => "fmi3SetDebugLogging",
            Call3::FreeInstance => "fmi3FreeInstance",
            Call3::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call3::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call3::Terminate => "fmi3Terminate",
            Call3::Reset => "fmi3Reset",
            Call3::GetFloat64 => "fmi3GetFloat64",
            Call3::GetInt32 => "fmi3GetInt32",
            Call3::GetBoolean => "fmi3GetBoolean",
            Call3::GetString => "fmi3GetString",
            Call3::SetFloat64 => "fmi3SetFloat64",
            Call3::SetInt32 => "fmi3SetInt32",
            Call3::SetBoolean => "fmi3SetBoolean",
            Call3::SetString => "fmi3SetString",
            Call3::GetNumberOfVariableDependencies => "fmi3GetNumberOfVariableDependencies",
            Call3::GetVariableDependencies => "fmi3GetVariableDependencies",
            Call3::GetFMUState => "fmi3GetFMUState",
            Call3::SetFMUState => "fmi3SetFMUState",
            Call3::FreeFMUState => "fmi3FreeFMUState",
            Call3::SerializedFMUStateSize => "fmi3SerializedFMUStateSize",
            Call3::SerializeFMUState => "fmi3SerializeFMUState",
            Call3::DeserializeFMUState => "fmi3DeserializeFMUState",
            Call3::DoStep => "fmi3DoStep",
            Call3::Unsupported(name) => name,
        }
    }

    /// `Ok` when `state` allows this call, else the message naming the call, the state (by its
    /// FMI 3.0 name) and the states that would allow it.
    pub fn check(self, state: Lifecycle) -> Result<(), String> {
        let allowed = self.allowed();
        if allowed.contains(state) {
            return Ok(());
        }
        let names: Vec<&str> = Lifecycle::ALL
            .iter()
            .filter(|s| allowed.contains(**s))
            .map(|s| state_name(*s))
            .collect();
        Err(format!(
            "{} is not allowed in state {}; it is allowed in: {}",
            self.c_name(),
            state_name(state),
            names.join(", ")
        ))
    }
}

/// The FMI 3.0 name of a lifecycle state.
pub fn state_name(state: Lifecycle) -> &'static str {
    match state {
        Instantiated => "Instantiated",
        InitializationMode => "Initialization Mode",
        StepComplete => "Step Mode",
        StepFailed => "Step Mode after a step that ended with terminateSimulation",
        StepInProgress | StepCanceled => "Step Mode (inside fmi3DoStep)",
        Terminated => "Terminated",
        Error => "the state after fmi3Error",
        Fatal => "the state after fmi3Fatal",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequence_rules() {
        assert!(Call3::DoStep.check(Instantiated).is_err());
        assert!(Call3::DoStep.check(StepComplete).is_ok());
        let e = Call3::DoStep.check(StepFailed).unwrap_err();
        assert!(
            e.contains("fmi3DoStep") && e.contains("terminateSimulation"),
            "{e}"
        );
        assert!(Call3::Terminate.check(StepFailed).is_ok());
        assert!(Call3::Terminate.check(Instantiated).is_err());
        assert!(Call3::GetFloat64.check(Error).is_ok());
        assert!(Call3::SetFloat64.check(Terminated).is_err());
        for call in [Call3::GetFloat64, Call3::Reset, Call3::FreeInstance] {
            assert!(call.check(Fatal).is_err());
        }
    }
}

//! One call of a fuzzed sequence, independent of what the FMU answers: concrete value references and
//! values, instances by slot, FMU states and serialised buffers by the order in which the sequence
//! obtained them. A sequence is a `Vec<Op>`, regenerated from its seed (see [`crate::generate`]); it
//! prints as the call list of a finding. The driver ([`crate::driver`]) executes it through the
//! functions of the FMU's FMI version ([`crate::fmi2`], [`crate::fmi3`]); the few operations one
//! version has no function for are generated only for the other.

use std::fmt;

/// How the FMU is instantiated (`fmi2Instantiate`, `fmi3InstantiateCoSimulation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Instantiation {
    /// As a correct importer does.
    Correct,
    /// With logging on (every category).
    LoggingOn,
    /// Without a resource location (NULL).
    NoResources,
    /// With a resource location that is not a file URI.
    ForeignResources,
    /// With another GUID: must give NULL.
    WrongGuid,
    /// As model exchange: must give NULL (co-simulation only).
    ModelExchange,
    /// NULL callback functions: must give NULL.
    NullCallbacks,
    /// NULL instance name: must give NULL.
    NullName,
    /// NULL GUID (instantiationToken): must give NULL.
    NullGuid,
    /// FMI 3.0 only: `eventModeUsed = true`, which an FMU without event mode must refuse (NULL).
    EventMode,
    /// FMI 3.0 only: `fmi3InstantiateScheduledExecution`: must give NULL (co-simulation only).
    ScheduledExecution,
}

/// The communication point a `fmi2DoStep` passes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepTime {
    /// The instance's time (as the sequence tracked it).
    Current,
    /// The instance's time plus this many seconds.
    Offset(f64),
    /// This time, s.
    Absolute(f64),
}

/// An FMU state passed to a state function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StateRef {
    /// NULL.
    Null,
    /// The k-th state the sequence obtained (modulo how many it has; NULL if none), whichever
    /// instance made it and whether or not it was freed since.
    Obtained(usize),
}

/// What `fmi2SerializeFMUstate` is given as the buffer size.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferSize {
    /// What `fmi2SerializedFMUstateSize` returned.
    Exact,
    /// That minus one byte: must be refused.
    Short,
    /// That plus one byte: must be refused.
    Long,
    /// A NULL buffer of the right size: must be refused.
    Null,
}

/// What is done to a serialised state before `fmi2DeSerializeFMUstate`.
#[derive(Clone, Debug, PartialEq)]
pub enum Corruption {
    /// Nothing.
    Intact,
    /// Only the first fraction of the bytes.
    Truncate(f64),
    /// One bit flipped at this bit position (modulo the length in bits).
    FlipBit(u64),
    /// These bytes appended.
    Append(Vec<u8>),
    /// No bytes (a NULL buffer of length 0).
    Empty,
    /// A NULL buffer with the buffer's length: must be refused.
    NullBuffer,
    /// Random bytes of this length, from this seed, instead of a state.
    Random { len: usize, seed: u64 },
    /// The 8 bytes at this position of the model's payload (modulo its length) replaced by this
    /// value, and the checksum recomputed (which anyone can do).
    EditPayload { at: u64, value: f64 },
    /// The adapter's times replaced (checksum recomputed).
    EditTime { time_s: f64, last_successful_s: f64 },
    /// The lifecycle code replaced (checksum recomputed).
    EditLifecycle(u8),
    /// Re-encoded for another GUID: must be refused.
    WrongGuid,
}

/// A status query.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusFunction {
    /// `fmi2GetStatus`.
    Status,
    /// `fmi2GetRealStatus`.
    Real,
    /// `fmi2GetIntegerStatus`.
    Integer,
    /// `fmi2GetBooleanStatus`.
    Boolean,
    /// `fmi2GetStringStatus`.
    String,
}

/// A call with a NULL array and a non-zero length: must be refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NullArray {
    /// `fmi2GetReal` with NULL value references.
    GetRealReferences,
    /// `fmi2GetReal` with a NULL value array.
    GetRealValues,
    /// `fmi2SetReal` with a NULL value array.
    SetRealValues,
    /// `fmi2GetInteger` with a NULL value array.
    GetIntegerValues,
    /// `fmi2SetBoolean` with NULL value references.
    SetBooleanReferences,
    /// `fmi2GetString` with a NULL value array.
    GetStringValues,
    /// `fmi2GetFMUstate` with a NULL `FMUstate*`.
    GetFmuState,
    /// `fmi2SerializedFMUstateSize` with a NULL `size*` (of the first obtained state).
    SerializedSize,
    /// FMI 3.0 only: `fmi3DoStep` with NULL output flags (`terminateSimulation` and the others).
    StepFlags,
    /// FMI 3.0 only: `fmi3GetNumberOfVariableDependencies` with a NULL `nDependencies*`.
    DependencyCount,
}

/// A function the FMUs declare they do not provide, or cannot be in the state to accept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unsupported {
    /// `fmi2GetDirectionalDerivative` of the first output by the first input.
    DirectionalDerivative,
    /// `fmi2SetRealInputDerivatives` of the first input, order 1.
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives` of the first output, order 1.
    GetOutputDerivatives,
    /// `fmi2CancelStep` (no asynchronous step is ever in progress).
    CancelStep,
    /// FMI 3.0 only: `fmi3EnterEventMode` (no event mode).
    EnterEventMode,
    /// FMI 3.0 only: `fmi3EnterConfigurationMode` (no structural parameters).
    EnterConfigurationMode,
    /// FMI 3.0 only: `fmi3UpdateDiscreteStates` (no event mode).
    UpdateDiscreteStates,
    /// FMI 3.0 only: `fmi3GetAdjointDerivative` of the first output by the first input.
    AdjointDerivative,
    /// FMI 3.0 only: `fmi3GetFloat32` of the first variable (the FMUs have no Float32 variable).
    GetFloat32,
    /// FMI 3.0 only: `fmi3GetClock` of the first variable (the FMUs have no clock).
    GetClock,
}

/// How many dependencies `fmi3GetVariableDependencies` is asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DependencyCount {
    /// Only `fmi3GetNumberOfVariableDependencies`.
    Number,
    /// That number, then `fmi3GetVariableDependencies` with it.
    Exact,
    /// That number plus one: must be refused.
    OneMore,
}

/// One operation of a sequence, on the instance in `slot`.
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)] // each field is the argument of the same name of the FMI function
pub enum Op {
    /// `fmi2Instantiate` into `slot` (freeing what was there first).
    Instantiate {
        slot: usize,
        how: Instantiation,
    },
    /// `fmi2FreeInstance` (or, on an empty slot, a call with a NULL instance).
    FreeInstance {
        slot: usize,
    },
    /// `fmi2SetupExperiment`; for FMI 3.0, which has no such function, the experiment the next
    /// `fmi3EnterInitializationMode` of the instance passes.
    SetupExperiment {
        slot: usize,
        tolerance: Option<f64>,
        start_s: f64,
        stop_s: Option<f64>,
    },
    EnterInitializationMode {
        slot: usize,
    },
    ExitInitializationMode {
        slot: usize,
    },
    Terminate {
        slot: usize,
    },
    Reset {
        slot: usize,
    },
    SetReal {
        slot: usize,
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    GetReal {
        slot: usize,
        vrs: Vec<u32>,
    },
    SetInteger {
        slot: usize,
        vr: u32,
        value: i32,
    },
    GetInteger {
        slot: usize,
        vr: u32,
    },
    SetBoolean {
        slot: usize,
        vr: u32,
        value: bool,
    },
    GetBoolean {
        slot: usize,
        vr: u32,
    },
    SetString {
        slot: usize,
        vr: u32,
        value: String,
    },
    GetString {
        slot: usize,
        vr: u32,
    },
    NullArray {
        slot: usize,
        call: NullArray,
    },
    DoStep {
        slot: usize,
        time: StepTime,
        h_s: f64,
        no_set_prior: bool,
    },
    /// `fmi2GetFMUstate` into a new state, or overwriting obtained state k.
    GetFmuState {
        slot: usize,
        overwrite: Option<usize>,
    },
    SetFmuState {
        slot: usize,
        state: StateRef,
    },
    FreeFmuState {
        slot: usize,
        state: StateRef,
    },
    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate`; the bytes are kept for
    /// [`Op::DeSerializeFmuState`].
    SerializeFmuState {
        slot: usize,
        state: StateRef,
        size: BufferSize,
    },
    /// `fmi2DeSerializeFMUstate` of the k-th kept buffer (modulo how many; an empty buffer if none)
    /// after `corruption`, into a new state or overwriting obtained state `overwrite`.
    DeSerializeFmuState {
        slot: usize,
        buffer: usize,
        corruption: Corruption,
        overwrite: Option<usize>,
    },
    GetStatus {
        slot: usize,
        function: StatusFunction,
        kind: i32,
    },
    SetDebugLogging {
        slot: usize,
        on: bool,
        categories: Vec<String>,
    },
    Unsupported {
        slot: usize,
        function: Unsupported,
    },
    /// FMI 3.0 only: the dependencies of the variable `vr` (which must be an output).
    VariableDependencies {
        slot: usize,
        vr: u32,
        count: DependencyCount,
    },
}

impl Op {
    /// The instance slot the operation is on.
    pub fn slot(&self) -> usize {
        match self {
            Op::Instantiate { slot, .. }
            | Op::FreeInstance { slot }
            | Op::SetupExperiment { slot, .. }
            | Op::EnterInitializationMode { slot }
            | Op::ExitInitializationMode { slot }
            | Op::Terminate { slot }
            | Op::Reset { slot }
            | Op::SetReal { slot, .. }
            | Op::GetReal { slot, .. }
            | Op::SetInteger { slot, .. }
            | Op::GetInteger { slot, .. }
            | Op::SetBoolean { slot, .. }
            | Op::GetBoolean { slot, .. }
            | Op::SetString { slot, .. }
            | Op::GetString { slot, .. }
            | Op::NullArray { slot, .. }
            | Op::DoStep { slot, .. }
            | Op::GetFmuState { slot, .. }
            | Op::SetFmuState { slot, .. }
            | Op::FreeFmuState { slot, .. }
            | Op::SerializeFmuState { slot, .. }
            | Op::DeSerializeFmuState { slot, .. }
            | Op::GetStatus { slot, .. }
            | Op::SetDebugLogging { slot, .. }
            | Op::Unsupported { slot, .. }
            | Op::VariableDependencies { slot, .. } => *slot,
        }
    }
}

impl fmt::Display for Op {
    /// The call as a line of a call list: `#slot Function(arguments)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{} {self:?}", self.slot())
    }
}

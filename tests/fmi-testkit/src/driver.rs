//! What the generic batteries need of an FMU and of its instances, in either FMI version: an
//! [`Importer`] makes instances, a [`Session`] is one instance driven through the calls both
//! versions have (set and get reals, step, save and restore states, reset), with its recorded log.
//! [`crate::Fmu`] / [`crate::Instance`] implement them over the FMI 2.0 functions,
//! [`crate::fmi3::Fmu3`] / [`crate::fmi3::Instance3`] over the FMI 3.0 ones.

use crate::instance::{FmuState, OK};
use crate::layout::Layout;
use crate::log::Message;
use fmi_export::lifecycle::Lifecycle;

/// A status of either version: `fmi2Status` and `fmi3Status` are both C enums of `unsigned int`
/// with the same values for OK, Warning, Discard and Error.
pub type Status = u32;

/// One FMU under test, in one FMI version.
pub trait Importer: Sync {
    /// Its instances.
    type Instance<'a>: Session
    where
        Self: 'a;

    /// The variables and identity.
    fn layout(&self) -> &Layout;

    /// An instance made with correct arguments; panics with the log if the FMU refused.
    fn instantiate(&self) -> Self::Instance<'_>;

    /// An instance set up, initialised with `parameters` (value reference, value) set before
    /// initialisation; panics with the log on a failure.
    fn initialised(&self, parameters: &[(u32, f64)]) -> Self::Instance<'_> {
        let i = self.instantiate();
        assert_eq!(i.setup(0.0), OK, "{:?}", i.messages());
        for &(vr, value) in parameters {
            assert_eq!(i.set_real(vr, value), OK, "{:?}", i.messages());
        }
        assert_eq!(i.enter_init(), OK, "{:?}", i.messages());
        assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
        i
    }

    /// The C name in this version of the FMI 2.0 function `fmi2_name` (`fmi2DoStep` is
    /// `fmi3DoStep`, `fmi2SetReal` is `fmi3SetFloat64`); panics for one the kit does not map.
    fn c_name(&self, fmi2_name: &str) -> &'static str;

    /// The name this version's export layer gives `state` in its messages.
    fn state_name(&self, state: Lifecycle) -> &'static str;
}

/// One instance of an FMU, freed when dropped. Every method is one FMI call (or a fixed sequence
/// of them) and returns the status, so a battery asserts what the standard says.
pub trait Session: Send {
    /// The FMU's variables and identity.
    fn layout(&self) -> &Layout;

    /// The messages logged so far.
    fn messages(&self) -> Vec<Message>;

    /// The last message; panics if there is none.
    fn last(&self) -> Message {
        self.messages().last().cloned().expect("a logged message")
    }

    /// Asserts that the last message has `status` and contains `needle`.
    fn assert_logged(&self, status: Status, needle: &str) {
        let m = self.last();
        assert_eq!(m.status, status, "{m:?}");
        assert!(m.text.contains(needle), "expected \"{needle}\" in {m:?}");
    }

    /// The experiment's start time (s): `fmi2SetupExperiment`, or the start time the next
    /// `fmi3EnterInitializationMode` passes.
    fn setup(&self, start_s: f64) -> Status;

    /// Enter initialisation mode.
    fn enter_init(&self) -> Status;

    /// Exit initialisation mode.
    fn exit_init(&self) -> Status;

    /// Setup at 0 s, enter and exit initialisation: the three statuses.
    fn initialise(&self) -> [Status; 3] {
        [self.setup(0.0), self.enter_init(), self.exit_init()]
    }

    /// [`Session::initialise`], asserting OK with the log.
    fn initialize(&self) {
        assert_eq!(self.initialise(), [OK; 3], "{:?}", self.messages());
    }

    /// One communication step from `t` (s) of length `h` (s).
    fn step(&self, t: f64, h: f64) -> Status;

    /// Terminate.
    fn terminate(&self) -> Status;

    /// Reset.
    fn reset(&self) -> Status;

    /// Sets the Real (Float64) variables `vrs` to `values`.
    fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Status;

    /// Sets one Real (Float64) variable.
    fn set_real(&self, vr: u32, value: f64) -> Status {
        self.set_reals(&[vr], &[value])
    }

    /// Reads the Real (Float64) variables `vrs`: the status and the values.
    fn get_reals(&self, vrs: &[u32]) -> (Status, Vec<f64>);

    /// Sets one Integer (Int32) variable.
    fn set_integer(&self, vr: u32, value: i32) -> Status;

    /// Reads one Integer (Int32) variable.
    fn get_integer(&self, vr: u32) -> (Status, i32);

    /// Saves the state into `slot` (a new state if it is NULL, else overwriting that one).
    fn get_state_into(&self, slot: &mut FmuState) -> Status;

    /// Saves the state into a new one: the status and the state.
    fn get_state(&self) -> (Status, FmuState) {
        let mut s = FmuState::null();
        let status = self.get_state_into(&mut s);
        (status, s)
    }

    /// Restores the state `s`.
    fn set_state(&self, s: FmuState) -> Status;

    /// Frees the state `s`: the status and whether the FMU set the handle to NULL.
    fn free_state(&self, s: FmuState) -> (Status, bool);

    /// The serialised size, then the bytes of `s`: the status and the bytes.
    fn serialize(&self, s: FmuState) -> (Status, Vec<u8>);

    /// Serialises `s` into a buffer of `size` bytes (to test a wrong size).
    fn serialize_into(&self, s: FmuState, size: usize) -> Status;

    /// Deserialises `bytes` into a new state: the status and the state.
    fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState);
}

/// The functions the batteries name in their expected messages: (FMI 2.0 name, FMI 3.0 name).
const NAMES: [(&str, &str); 6] = [
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
];

/// The FMI 2.0 and FMI 3.0 names of the FMI 2.0 function `fmi2_name`; panics for one the kit
/// does not map.
pub fn c_names(fmi2_name: &str) -> (&'static str, &'static str) {
    NAMES
        .iter()
        .copied()
        .find(|(two, _)| *two == fmi2_name)
        .unwrap_or_else(|| panic!("the test kit maps no FMI 3.0 name for {fmi2_name}"))
}

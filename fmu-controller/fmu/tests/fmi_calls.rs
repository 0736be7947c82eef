//! The export layer's bad-call, thread and state checks on the built NeuroFuzzyController cdylib.

#[path = "support/checks.rs"]
mod checks;
#[path = "support/ffi.rs"]
mod ffi;

use neuro_fuzzy_controller_fmu::NeuroFuzzyControllerFmu as Fmu;

const LIB: &str = "neuro_fuzzy_controller_fmu";

#[test]
fn bad_calls_return_errors_and_reset_recovers() {
    checks::bad_calls(LIB, &checks::Layout::of::<Fmu>());
}

#[test]
fn instances_in_threads_do_not_interfere() {
    checks::threads(LIB, &checks::Layout::of::<Fmu>());
}

#[test]
fn saved_states_continue_bit_identically() {
    checks::states(LIB, &checks::Layout::of::<Fmu>());
}

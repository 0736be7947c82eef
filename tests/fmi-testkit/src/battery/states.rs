//! FMU states: after fmi2SetFMUstate (in the same instance, or deserialised into a fresh one) a run
//! continues bit-identically; an existing state is overwritten in place; corrupt serialised bytes and
//! wrong buffer sizes are refused with the reason, and refused bytes give no state.

use super::Scenario;
use crate::driver::{Importer, Session};
use crate::instance::{ERROR, OK};

/// Runs every check of this module.
pub fn states<F: Importer>(fmu: &F, scenario: &Scenario) {
    let continued = restored_in_the_same_instance(fmu, scenario);
    deserialised_into_a_fresh_instance(fmu, scenario, &continued);
}

/// Steps of the run before the state is saved, and after.
fn halves(scenario: &Scenario) -> (usize, usize) {
    (scenario.steps / 2, scenario.steps - scenario.steps / 2)
}

const PHASE: f64 = 0.3;

/// Save at half-time, run on, restore and run again: bit-identical; an existing state is then
/// overwritten in place and restores as well. Returns the outputs of the second half.
fn restored_in_the_same_instance<F: Importer>(fmu: &F, scenario: &Scenario) -> Vec<u64> {
    let n = scenario.steps;
    let (half, rest) = halves(scenario);
    let a = scenario.start(fmu);
    scenario.run(&a, 0, half, PHASE);
    let (s, saved) = a.get_state();
    assert_eq!(s, OK, "{:?}", a.messages());
    let continued = scenario.run(&a, half, rest, PHASE);
    assert_eq!(a.set_state(saved), OK);
    assert!(
        scenario.run(&a, half, rest, PHASE) == continued,
        "SetFMUstate in the same instance continues bit-identically"
    );
    let mut slot = saved;
    assert_eq!(a.get_state_into(&mut slot), OK);
    assert_eq!(slot, saved, "an existing FMU state is overwritten in place");
    let after = scenario.run(&a, n, 2, PHASE);
    assert_eq!(a.set_state(saved), OK);
    assert!(scenario.run(&a, n, 2, PHASE) == after, "after an overwrite");
    assert_eq!(
        a.free_state(saved),
        (OK, true),
        "freeing sets the pointer to NULL"
    );
    continued
}

/// The half-time state serialised and deserialised into a fresh instance with default parameters (the
/// state carries the parameters too) continues as `continued`; corrupt bytes and a wrong buffer size
/// are refused.
fn deserialised_into_a_fresh_instance<F: Importer>(
    fmu: &F,
    scenario: &Scenario,
    continued: &[u64],
) {
    let (half, rest) = halves(scenario);
    let a = scenario.start(fmu);
    scenario.run(&a, 0, half, PHASE);
    let (_, saved) = a.get_state();
    let (s, bytes) = a.serialize(saved);
    assert_eq!(s, OK, "{:?}", a.messages());
    assert!(!bytes.is_empty());
    let b = fmu.instantiate();
    b.initialize();
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, OK, "{:?}", b.messages());
    assert_eq!(b.set_state(restored), OK);
    assert!(
        scenario.run(&b, half, rest, PHASE) == continued,
        "deserialised into another instance continues bit-identically"
    );
    assert_eq!(b.free_state(restored), (OK, true));

    for (what, corrupt) in [
        ("truncated", bytes[..bytes.len() - 3].to_vec()),
        ("cut in half", bytes[..bytes.len() / 2].to_vec()),
        ("garbage", vec![0x5au8; bytes.len()]),
        ("empty", Vec::new()),
    ] {
        let c = fmu.instantiate();
        let (s, state) = c.deserialize(&corrupt);
        assert_eq!(s, ERROR, "{what} state bytes");
        assert!(state.is_null(), "{what}: no state");
        c.assert_logged(ERROR, "serialized FMU state");
    }
    assert_eq!(a.serialize_into(saved, bytes.len() - 1), ERROR);
    a.assert_logged(ERROR, "differs from the serialized size");
    assert_eq!(a.reset(), OK);
    assert_eq!(a.free_state(saved), (OK, true));
}

/// The environment variable that makes [`restored_in_another_process`] the child: the path of the
/// serialised state to restore.
const CHILD_STATE: &str = "FMI_TESTKIT_RESTORE_STATE";

/// The half-time state serialised to a file and restored by another process (this test binary run
/// again with only the test `test_name`, which must be the test calling this function) into a
/// fresh instance continues bit-identically to this process's run.
pub fn restored_in_another_process<F: Importer>(fmu: &F, scenario: &Scenario, test_name: &str) {
    let (half, rest) = halves(scenario);
    if let Ok(path) = std::env::var(CHILD_STATE) {
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let b = fmu.instantiate();
        b.initialize();
        let (s, restored) = b.deserialize(&bytes);
        assert_eq!(s, OK, "{:?}", b.messages());
        assert_eq!(b.set_state(restored), OK, "{:?}", b.messages());
        let bits = scenario.run(&b, half, rest, PHASE);
        let text: Vec<String> = bits.iter().map(|x| format!("{x:016x}")).collect();
        std::fs::write(format!("{path}.bits"), text.join("\n")).expect("child writes its bits");
        return;
    }
    let a = scenario.start(fmu);
    scenario.run(&a, 0, half, PHASE);
    let (s, saved) = a.get_state();
    assert_eq!(s, OK, "{:?}", a.messages());
    let (s, bytes) = a.serialize(saved);
    assert_eq!(s, OK, "{:?}", a.messages());
    let here = scenario.run(&a, half, rest, PHASE);
    assert_eq!(a.free_state(saved), (OK, true));

    let dir = std::env::temp_dir().join(format!(
        "fmi-testkit-{}-{}",
        fmu.layout().model_identifier,
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let path = dir.join("state.bin");
    std::fs::write(&path, &bytes).expect("state file");
    let exe = std::env::current_exe().expect("test executable");
    let out = std::process::Command::new(&exe)
        .args([test_name, "--exact", "--test-threads=1", "--nocapture"])
        .env(CHILD_STATE, &path)
        .output()
        .expect("the test binary runs again");
    let bits = std::fs::read_to_string(dir.join("state.bin.bits"));
    std::fs::remove_dir_all(&dir).ok();
    assert!(
        out.status.success(),
        "the restoring process failed: {}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let there: Vec<u64> = bits
        .unwrap_or_else(|e| {
            panic!("the restoring process wrote no bits ({e}); did it run {test_name}?")
        })
        .lines()
        .map(|l| u64::from_str_radix(l, 16).expect("hex bits"))
        .collect();
    assert_eq!(there.len(), here.len(), "outputs of the restoring process");
    assert!(
        there == here,
        "restored in another process, the run differs from this process's"
    );
}

//! Behaviour of the loaded library that an importer relies on: instances in threads, no leaks,
//! bit-identical rollback and restore, and the instability ending.

mod support;

use support::*;

/// Activations that change every step, so the runs exercise the muscles (deterministic pattern).
fn activations(step: usize) -> Vec<f64> {
    (0..10)
        .map(|m| 0.02 * (((step * 7 + m * 3) % 11) as f64) / 10.0)
        .collect()
}

/// Run `steps` communication steps of `h` s from t = 0, returning every output after every step.
fn run(i: &Instance, from_step: usize, steps: usize, h: f64) -> Vec<f64> {
    let names = activation_names();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let outs = output_vrs();
    let mut trace = Vec::new();
    for n in from_step..from_step + steps {
        assert_eq!(i.set_reals(&names, &activations(n)), OK);
        let s = i.step(n as f64 * h, h);
        assert!(s <= WARNING, "step {n}: {s} {:?}", i.messages());
        let (s, values) = i.get_reals_vr(&outs);
        assert_eq!(s, OK);
        trace.extend(values);
    }
    trace
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Case 3 loads (stable enough for short runs with the activation pattern above).
fn case_params(i: &Instance) {
    let p = fmu_plant::PlantParams::case(3).unwrap();
    let names = [
        "load.L1.P",
        "load.L2.P",
        "load.L3.P",
        "load.L4.P",
        "load.L5.P",
        "muscle.origin_distance",
    ];
    let mut values = p.loads_n.to_vec();
    values.push(p.origin_distance_mm);
    assert_eq!(i.set_reals(&names, &values), OK);
}

fn initialised() -> Instance {
    let i = instantiate();
    assert_eq!(i.setup(0.0), OK);
    case_params(&i);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    i
}

const H: f64 = 0.01;
const STEPS: usize = 15;

#[test]
fn eight_instances_in_eight_threads_match_one_alone() {
    let alone = run(&initialised(), 0, STEPS, H);
    let traces: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|_| s.spawn(|| run(&initialised(), 0, STEPS, H)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    for (k, t) in traces.iter().enumerate() {
        assert_eq!(
            bits(t),
            bits(&alone),
            "thread {k} differs from the lone instance"
        );
    }
    assert!(
        alone.iter().any(|x| *x != 0.0),
        "the outputs are not trivial"
    );
}

#[test]
fn rolled_back_step_redone_is_bit_identical() {
    let i = initialised();
    run(&i, 0, 5, H);
    let saved = i.get_state();
    let first = run(&i, 5, 5, H);
    assert_eq!(i.set_state(saved), OK);
    let again = run(&i, 5, 5, H);
    assert_eq!(bits(&first), bits(&again));
    // Overwriting an existing state in place, then restoring it, also works.
    let mut slot = saved;
    assert_eq!(unsafe { (api().get_fmu_state)(i.c, &mut slot) }, OK);
    assert_eq!(slot, saved, "an existing FMU state is overwritten in place");
    let after = run(&i, 10, 2, H);
    assert_eq!(i.set_state(saved), OK);
    assert_eq!(bits(&run(&i, 10, 2, H)), bits(&after));
    i.free_state(saved);
}

#[test]
fn serialized_state_restored_into_a_fresh_instance_continues_bit_identically() {
    let i = initialised();
    run(&i, 0, 5, H);
    let saved = i.get_state();
    let bytes = i.serialize(saved);
    i.free_state(saved);
    let reference = run(&i, 5, 5, H);

    // A fresh instance with default parameters (case 1): the state carries the parameters too.
    let fresh = instantiate();
    fresh.initialize();
    let (st, state) = fresh.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", fresh.messages());
    assert_eq!(fresh.set_state(state), OK);
    fresh.free_state(state);
    assert_eq!(bits(&run(&fresh, 5, 5, H)), bits(&reference));
}

#[test]
fn case_one_with_zero_activations_stops_with_discard_and_terminated() {
    let i = instantiate(); // default parameters = case 1, activations start at 0
    i.initialize();
    let mut t = 0.0;
    let mut status = OK;
    for n in 0..2000 {
        t = n as f64 * H;
        status = i.step(t, H);
        if status != OK {
            break;
        }
    }
    assert_eq!(status, DISCARD, "{:?}", i.messages());
    let m = i.last();
    assert_eq!(m.category, "logStatusDiscard");
    assert!(m.text.contains("unstable"), "{m:?}");
    assert_eq!(i.terminated(), (OK, true));
    let (s, last) = i.last_successful_time();
    assert_eq!(s, OK);
    assert!(
        (last - t).abs() < 1e-12,
        "last successful time {last} s, failed step started at {t} s"
    );
    // Outputs at the last good state can still be read, then the importer terminates.
    let z = i.get_reals(&["node.L1.z"]);
    assert!(z[0].is_finite());
    assert_eq!(
        unsafe { (api().terminate)(i.c) },
        OK,
        "terminate is allowed after a discarded step"
    );
    assert_eq!(i.step(t, H), ERROR, "no step after terminate");
    assert!(
        i.last().text.contains("not allowed in state terminated"),
        "{:?}",
        i.last()
    );
}

//! The TransportDelay library through its C functions, as an importer drives it: the delay is exact
//! for a multiple of the step, the initial output is held, other delays hold the input one delay
//! earlier, bad delays are refused with a reason, and a restored state resumes the same history.

use fmi_testkit::{ERROR, Fmu, OK};
use transport_delay_fmu::{CHANNELS, TransportDelay};

fn fmu() -> Fmu {
    Fmu::load::<TransportDelay>("transport_delay_fmu")
}

fn names(prefix: &str) -> Vec<String> {
    (1..=CHANNELS).map(|k| format!("{prefix}[{k}]")).collect()
}

/// Input n of channel k at step n.
fn input(n: usize) -> Vec<f64> {
    (0..CHANNELS).map(|k| n as f64 + 0.01 * k as f64).collect()
}

/// Runs `steps` steps of `h` with the delay `delay_s` and initial outputs −1; the outputs after each.
fn run(fmu: &Fmu, delay_s: f64, h: f64, steps: usize) -> Vec<Vec<f64>> {
    let mut parameters = vec![(fmu.vr("delay"), delay_s)];
    parameters.extend(names("y_start").iter().map(|n| (fmu.vr(n), -1.0)));
    let inst = fmu.initialised(&parameters);
    let u: Vec<u32> = names("u").iter().map(|n| fmu.vr(n)).collect();
    let y: Vec<u32> = names("y").iter().map(|n| fmu.vr(n)).collect();
    let (s, at_start) = inst.get_reals(&y);
    assert_eq!(s, OK);
    assert_eq!(
        at_start,
        vec![-1.0; CHANNELS],
        "the initial output at the start"
    );
    (0..steps)
        .map(|n| {
            assert_eq!(inst.set_reals(&u, &input(n)), OK);
            assert_eq!(inst.step(n as f64 * h, h), OK, "{:?}", inst.messages());
            let (s, values) = inst.get_reals(&y);
            assert_eq!(s, OK);
            values
        })
        .collect()
}

#[test]
fn a_delay_of_k_steps_gives_the_input_k_steps_earlier_and_the_initial_output_before() {
    let fmu = fmu();
    for (k, h) in [(1usize, 1e-4), (4, 1e-4), (30, 1e-4), (5, 1e-3)] {
        let out = run(&fmu, k as f64 * h, h, 400);
        for (n, y) in out.iter().enumerate() {
            let expected = if n + 1 >= k {
                input(n + 1 - k)
            } else {
                vec![-1.0; CHANNELS]
            };
            assert_eq!(*y, expected, "k = {k}, h = {h} s, after step {n}");
        }
    }
}

#[test]
fn a_delay_between_multiples_holds_the_input_held_one_delay_earlier() {
    // d = 3.4 h: at t_{n+1}, t − d lies inside step n − 3, so y = u_{n−3}.
    let fmu = fmu();
    let h = 1e-3;
    let out = run(&fmu, 3.4 * h, h, 100);
    for (n, y) in out.iter().enumerate() {
        let expected = if n >= 3 {
            input(n - 3)
        } else {
            vec![-1.0; CHANNELS]
        };
        assert_eq!(*y, expected, "after step {n}");
    }
}

#[test]
fn bad_delays_are_refused_with_the_allowed_range() {
    let fmu = fmu();
    for d in [0.0, -1e-3, 11.0] {
        let inst = fmu.instantiate();
        assert_eq!(inst.setup(0.0), OK);
        assert_eq!(inst.set_real(fmu.vr("delay"), d), ERROR, "delay {d}");
        inst.assert_logged(ERROR, "delay");
    }
}

#[test]
fn a_restored_state_resumes_with_the_same_history() {
    let fmu = fmu();
    let h = 1e-3;
    let inst = fmu.initialised(&[(fmu.vr("delay"), 7.0 * h)]);
    let u: Vec<u32> = names("u").iter().map(|n| fmu.vr(n)).collect();
    let y: Vec<u32> = names("y").iter().map(|n| fmu.vr(n)).collect();
    let mut step = |n: usize| {
        assert_eq!(inst.set_reals(&u, &input(n)), OK);
        assert_eq!(inst.step(n as f64 * h, h), OK);
        inst.get_reals(&y).1
    };
    for n in 0..20 {
        step(n);
    }
    let (s, saved) = inst.get_state();
    assert_eq!(s, OK);
    let first: Vec<Vec<f64>> = (20..40).map(&mut step).collect();
    assert_eq!(inst.set_state(saved), OK);
    let again: Vec<Vec<f64>> = (20..40).map(&mut step).collect();
    assert_eq!(first, again);
    assert_eq!(
        first[0],
        input(14),
        "after step 20 the output is the input of step 14"
    );
}

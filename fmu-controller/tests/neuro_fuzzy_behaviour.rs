//! Behaviour of the neuro-fuzzy core: decay without error, determinism, state round trips, bad input.
// Indexing by muscle number mirrors the equations (muscle k, rule i) more plainly than iterators.
#![allow(clippy::needless_range_loop)]

mod common;

use common::{Rng, random_measurement, randomise_state};
use fmu_controller::Parameters;
use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::neuro_fuzzy::NeuroFuzzyState;
use fmu_controller::{
    Controller, ControllerError, Measurement, NeuroFuzzyController, NeuroFuzzyParams,
};

#[test]
fn initial_activation_is_zero() {
    let c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut rng = Rng(7);
    assert_eq!(
        c.activations(&random_measurement(&mut rng)).unwrap(),
        [0.0; 10]
    );
}

#[test]
fn pre_activation_starts_each_muscle_at_its_activation_whatever_the_measurement() {
    let a0 = [0.3, 0.0, 0.12, 0.0, 0.0, 0.05, 0.9, 0.0, 0.0, 1.0];
    let mut params = NeuroFuzzyParams {
        initial_activation: a0,
        ..NeuroFuzzyParams::default()
    };
    let mut c = NeuroFuzzyController::new(params.clone()).unwrap();
    let mut rng = Rng(11);
    // Every weight at a0 and the firing strengths sum to 1: α = a0 Σ φ, a0 to rounding (the sum of
    // four strengths is 1 within a few ulps; 1e-15 allows them).
    for _ in 0..20 {
        let a = c.activations(&random_measurement(&mut rng)).unwrap();
        for k in 0..10 {
            assert!(
                (a[k] - a0[k]).abs() <= 1e-15,
                "muscle {k}: {} for {}",
                a[k],
                a0[k]
            );
        }
    }
    // A reset returns to the pre-activated state, and setting other pre-activations restarts
    // from them.
    c.step(&random_measurement(&mut rng), 0.01).unwrap();
    c.reset();
    let at_target = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    assert!((c.activations(&at_target).unwrap()[0] - 0.3).abs() <= 1e-15);
    params.initial_activation = [0.5; 10];
    c.set_params(params).unwrap();
    assert!((c.activations(&at_target).unwrap()[3] - 0.5).abs() <= 1e-15);
    // Out of [0, 1] is refused by the parameter's name.
    let mut bad = NeuroFuzzyParams::default();
    bad.initial_activation[4] = 1.5;
    let e = NeuroFuzzyController::new(bad).unwrap_err().to_string();
    assert!(e.contains("controller.L3_left.initial_activation"), "{e}");
}

#[test]
fn zero_pre_activation_is_the_default_state_bit_for_bit() {
    let stated = NeuroFuzzyParams {
        initial_activation: [0.0; 10],
        ..NeuroFuzzyParams::default()
    };
    assert_eq!(stated, NeuroFuzzyParams::default());
    let c = NeuroFuzzyController::new(stated).unwrap();
    assert_eq!(
        *c.state(),
        NeuroFuzzyState::initial(NeuroFuzzyParams::default().rule_count())
    );
}

/// Runs `c` on target and at rest for `seconds` (s) with steps of 0.1 s (the rule is integrated exactly), asserting that no activation
/// ever rises; returns the activations at the end.
fn decay_on_target(c: &mut NeuroFuzzyController, seconds: f64) -> [f64; 10] {
    let m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    let mut previous = c.activations(&m).unwrap();
    for _ in 0..(seconds / 0.1).round() as usize {
        c.step(&m, 0.1).unwrap();
        let a = c.activations(&m).unwrap();
        for k in 0..10 {
            assert!(
                a[k] <= previous[k],
                "muscle {k} rose from {} to {}",
                previous[k],
                a[k]
            );
        }
        previous = a;
    }
    assert!(
        c.state()
            .muscles
            .iter()
            .all(|m| m.error_integral_mm_s == 0.0)
    );
    previous
}

#[test]
fn with_zero_error_and_zero_integral_the_activation_decays_to_zero() {
    // Learn first (every node 0.4 mm off target, alternating sides, for 3 s), then put every node on
    // target, at rest, with ∫e = 0: r_e = 0, so ẇ_i = −η k_α α φ_i and the activation must fall
    // monotonically toward zero. Its rate is η k_α Σφ_i² over the rules still holding weight: 0.05 /s
    // while the central rules do, 3e-3 /s once only the neighbours of the centre do (φ ≈ 0.11 on
    // target), less for the outer rules, whose share of α is small (their φ on target is ≤ 0.02).
    // So: monotone, and below 10 % of the learned activation after 1000 s.
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    for level in 0..5 {
        m.z_mm[level] += if level % 2 == 1 { -0.4 } else { 0.4 };
    }
    for _ in 0..300 {
        c.step(&m, 0.01).unwrap();
    }
    let mut state = c.state().clone();
    state
        .muscles
        .iter_mut()
        .for_each(|u| u.error_integral_mm_s = 0.0);
    c.set_state(state).unwrap();
    let learned = c
        .activations(&Measurement::at_rest(TABLE2_TARGET_Z_MM))
        .unwrap();
    let peak = learned.iter().cloned().fold(0.0, f64::max);
    assert!(
        peak > 0.05,
        "the controller must have learned something: {learned:?}"
    );
    let end = decay_on_target(&mut c, 1000.0);
    assert!(
        end.iter().all(|a| *a < 0.1 * peak),
        "activations after 1000 s: {end:?} (peak {peak})"
    );
}

#[test]
fn decay_from_saturated_weights_is_monotone_but_slow_in_the_tail() {
    // With every weight at 1 the central rules clip at 0 first; the rest then unlearn at the rate their
    // small on-target firing strengths allow (this is the network's, not a bug). Documented: monotone,
    // and below 10 % within 600 s.
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut state = c.state().clone();
    state
        .muscles
        .iter_mut()
        .for_each(|u| u.weights.iter_mut().for_each(|w| *w = 1.0));
    c.set_state(state).unwrap();
    let end = decay_on_target(&mut c, 600.0);
    assert!(
        end.iter().all(|a| *a < 0.1),
        "activations after 600 s: {end:?}"
    );
}

#[test]
fn initial_decay_rate_is_eta_k_alpha_sum_phi_squared() {
    // Weights proportional to φ stay unclipped for a short while: α(t) = α₀ exp(−η k_α S t) exactly.
    let params = NeuroFuzzyParams::default();
    let mut c = NeuroFuzzyController::new(params.clone()).unwrap();
    let m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    let phi = c.firing_strengths(&m, 0);
    let s: f64 = phi.iter().map(|p| p * p).sum();
    let peak = phi.iter().cloned().fold(0.0, f64::max);
    let mut state = c.state().clone();
    for unit in &mut state.muscles {
        unit.weights = phi.iter().map(|p| p / peak).collect();
    }
    c.set_state(state).unwrap();
    let a0 = c.activations(&m).unwrap()[0];
    let t = 2.0;
    for _ in 0..200 {
        c.step(&m, t / 200.0).unwrap();
    }
    let expected = a0 * (-params.eta_per_s * params.k_alpha * s * t).exp();
    let got = c.activations(&m).unwrap()[0];
    // exact integration; only round-off over 200 steps remains
    assert!((got - expected).abs() < 1e-13, "{got} vs {expected}");
}

#[test]
fn identical_inputs_give_bit_identical_outputs() {
    let run = || {
        let mut rng = Rng(42);
        let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
        let mut bits = Vec::new();
        for _ in 0..500 {
            let m = random_measurement(&mut rng);
            bits.extend(c.activations(&m).unwrap().map(f64::to_bits));
            c.step(&m, 1e-3).unwrap();
        }
        (bits, c.state().clone())
    };
    let (a, sa) = run();
    let (b, sb) = run();
    assert_eq!(a, b);
    assert_eq!(
        serde_json::to_string(&sa).unwrap(),
        serde_json::to_string(&sb).unwrap()
    );
    assert!(
        a.iter().any(|x| f64::from_bits(*x) > 0.0),
        "the run must actually learn something"
    );
}

#[test]
fn serialised_state_restores_bit_identically_in_a_fresh_controller() {
    let mut rng = Rng(3);
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    randomise_state(&mut c, &mut rng, 0.0, 1.0);
    let json = serde_json::to_string(c.state()).unwrap();
    let mut restored = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    restored
        .set_state(serde_json::from_str::<NeuroFuzzyState>(&json).unwrap())
        .unwrap();
    for _ in 0..100 {
        let m = random_measurement(&mut rng);
        let (a, b) = (
            c.activations(&m).unwrap(),
            restored.activations(&m).unwrap(),
        );
        assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
        c.step(&m, 1e-3).unwrap();
        restored.step(&m, 1e-3).unwrap();
    }
}

#[test]
fn bad_inputs_are_rejected_and_leave_the_state_unchanged() {
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    m.z_mm[0] -= 1.0;
    c.step(&m, 0.01).unwrap();
    let before = c.state().clone();
    let mut bad = m;
    bad.z_dot_mm_per_s[3] = f64::NAN;
    let err = c.step(&bad, 0.01).unwrap_err();
    assert!(err.to_string().contains("node.L4.z_dot"), "{err}");
    assert!(matches!(
        c.step(&m, 0.0),
        Err(ControllerError::InvalidInput { .. })
    ));
    assert!(matches!(
        c.step(&m, f64::INFINITY),
        Err(ControllerError::InvalidInput { .. })
    ));
    assert_eq!(c.state(), &before);
}

#[test]
fn parameters_are_named_ranged_and_checked() {
    let mut p = NeuroFuzzyParams::default();
    assert_eq!(p.get("controller.membership_count").unwrap(), 2.0);
    p.set("controller.eta", 5.0).unwrap();
    assert_eq!(p.eta_per_s, 5.0);
    p.set("controller.k_e.L3", 4.0).unwrap();
    assert_eq!(p.k_e_per_mm2[2], 4.0);
    let err = p.set("controller.eta", -1.0).unwrap_err();
    assert!(
        err.to_string().contains("controller.eta") && err.to_string().contains("[0,"),
        "{err}"
    );
    assert!(p.set("controller.membership_count", 4.5).is_err());
    assert!(p.set("controller.nope", 1.0).is_err());
    p.set("controller.membership_count", 3.0).unwrap();
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    c.set_params(p).unwrap();
    assert_eq!(c.state().muscles[0].weights.len(), 9);
    // a state for 5 x 5 rules no longer fits
    assert!(c.set_state(NeuroFuzzyState::initial(25)).is_err());
}

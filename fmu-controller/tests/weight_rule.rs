//! The implemented weight rule is steepest descent on the cost of Eq. 5 (Eqs. 7-10) on the critic's
//! saturated signals, checked by finite differences through the network.
// Indexing by muscle number mirrors the equations (muscle k, rule i) more plainly than iterators.
#![allow(clippy::needless_range_loop)]

mod common;

use common::{Rng, random_measurement, randomise_state};
use fmu_controller::names::{N_MUSCLES, Side, level_of_muscle};
use fmu_controller::neuro_fuzzy::network::activation;
use fmu_controller::{Controller, NeuroFuzzyController, NeuroFuzzyParams};

/// E(w) of Eq. 5 for one muscle, written out from the paper, on the critic's saturated signals, with the
/// plant modelled by its Jacobian sign (Eq. 6): the critic's error is ē₀ − j (α(w) − α₀), where
/// ē₀ = clip(Z_target − Z₀, ±e_c) is what the critic sees at the current weights (Eq. 8's
/// ∂r_e/∂Z = −h1 is kept at the saturated point: the rule moves the weights as the unsaturated critic
/// would at the clipped error, it does not switch learning off beyond e_c); ė̄ = clip(ė, ±ė_s) and ∫ē
/// held; α(w) = Σ w_i φ_i through the network.
struct CostModel {
    phi: Vec<f64>,
    alpha0: f64,
    z0_mm: f64,
    target_mm: f64,
    critic_error_limit_mm: f64,
    error_rate_scale: f64,
    e_dot: f64,
    integral: f64,
    j: f64,
    h: [f64; 3],
    k_e: f64,
    k_alpha: f64,
}

impl CostModel {
    fn cost(&self, w: &[f64]) -> f64 {
        let alpha: f64 = w.iter().zip(&self.phi).map(|(w, p)| w * p).sum();
        let limit = self.critic_error_limit_mm;
        let e_seen = (self.target_mm - self.z0_mm).clamp(-limit, limit);
        let e = e_seen - self.j * (alpha - self.alpha0);
        let rate = self
            .e_dot
            .clamp(-self.error_rate_scale, self.error_rate_scale);
        let r_e = self.h[0] * e + self.h[1] * rate + self.h[2] * self.integral;
        0.5 * self.k_e * r_e * r_e + 0.5 * self.k_alpha * alpha.abs() * alpha.abs()
    }
}

fn random_params(rng: &mut Rng) -> NeuroFuzzyParams {
    NeuroFuzzyParams {
        eta_per_s: rng.uniform(0.1, 10.0),
        k_alpha: rng.uniform(0.05, 1.0),
        membership_width: rng.uniform(0.15, 0.6),
        // below and above the random errors (±3 mm), so both the linear and the saturated critic occur
        critic_error_limit_mm: rng.uniform(0.2, 4.0),
        // the default 2 x 2 network and larger ones
        membership_count: [2, 3, 5][(rng.uniform(0.0, 3.0) as usize).min(2)],
        ..NeuroFuzzyParams::default()
    }
}

#[test]
fn weight_rate_is_minus_eta_times_central_difference_gradient_of_eq5() {
    let mut rng = Rng(0x5EED_0001);
    let mut checked = 0;
    let mut expected = 0;
    for _trial in 0..40 {
        let params = random_params(&mut rng);
        expected += 10 * params.rule_count();
        let mut c = NeuroFuzzyController::new(params.clone()).unwrap();
        randomise_state(&mut c, &mut rng, 0.0, 1.0);
        let m = random_measurement(&mut rng);
        let diag = c.diagnostics(&m).unwrap();
        for muscle in 0..N_MUSCLES {
            let level = level_of_muscle(muscle);
            let phi = c.firing_strengths(&m, muscle);
            let w0 = c.state().muscles[muscle].weights.clone();
            let model = CostModel {
                alpha0: activation(&w0, &phi),
                phi: phi.clone(),
                z0_mm: m.z_mm[level],
                target_mm: params.target_z_mm[level],
                critic_error_limit_mm: params.critic_error_limit_mm,
                error_rate_scale: params.error_rate_scale_mm_per_s,
                e_dot: -m.z_dot_mm_per_s[level],
                integral: c.state().muscles[muscle].error_integral_mm_s,
                j: Side::of_muscle(muscle).jacobian_sign(),
                h: [params.h1, params.h2_s, params.h3_per_s],
                k_e: params.k_e_per_mm2[level],
                k_alpha: params.k_alpha,
            };
            // The diagnostic E is the same Eq. 5 at the current weights (a few ulps of the larger term).
            let e0 = model.cost(&w0);
            assert!((diag[muscle].cost - e0).abs() <= 1e-13 * e0.abs().max(1.0));
            let rates = c.weight_rates(&m, muscle).unwrap();
            let r_e = diag[muscle].r_e_mm;
            for i in 0..w0.len() {
                // E is exactly quadratic in w_i, so the central difference has no truncation error for any
                // step; the step is chosen so that α moves by 0.1, which makes the round-off of the
                // difference (≈ eps·E / 0.1) the same relative size for tiny and large φ_i.
                let delta = 0.1 / phi[i];
                let (mut wp, mut wm) = (w0.clone(), w0.clone());
                wp[i] += delta;
                wm[i] -= delta;
                let gradient = (model.cost(&wp) - model.cost(&wm)) / (2.0 * delta);
                let expected = -params.eta_per_s * gradient;
                // Relative to the size of the two terms of Eq. 10, η (k_e h1 |r_e| + k_α α) φ_i, which is
                // what both round-off errors scale with (their difference may cancel).
                let scale = params.eta_per_s
                    * (model.k_e * params.h1 * r_e.abs() + params.k_alpha * model.alpha0.abs())
                    * phi[i];
                assert!(
                    (rates[i] - expected).abs() <= 1e-9 * scale,
                    "muscle {muscle} rule {i}: implemented {} vs -eta dE/dw {expected} (scale {scale})",
                    rates[i]
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, expected);
}

#[test]
fn one_step_changes_weights_by_the_rate_times_the_step_for_short_steps() {
    // Interior weights (no projection) and a 1 µs step: Δw = φ ∫g dt differs from h·ẇ(0) only through
    // the change of α and ∫e within the step, O(h²·rates); 1e-4 relative bounds that for |rates| ≤ 1e3/s.
    let mut rng = Rng(0x5EED_0002);
    for _ in 0..20 {
        let mut c = NeuroFuzzyController::new(random_params(&mut rng)).unwrap();
        randomise_state(&mut c, &mut rng, 0.3, 0.7);
        let m = random_measurement(&mut rng);
        let before = c.state().clone();
        let rates: Vec<Vec<f64>> = (0..N_MUSCLES)
            .map(|k| c.weight_rates(&m, k).unwrap())
            .collect();
        let h = 1e-6;
        c.step(&m, h).unwrap();
        for muscle in 0..N_MUSCLES {
            for (i, rate) in rates[muscle].iter().enumerate() {
                let dw = c.state().muscles[muscle].weights[i] - before.muscles[muscle].weights[i];
                assert!(
                    (dw / h - rate).abs() <= 1e-4 * rate.abs() + 1e-9,
                    "muscle {muscle} rule {i}: dw/h {} vs rate {rate}",
                    dw / h
                );
            }
        }
    }
}

#[test]
fn jacobian_sign_makes_the_right_muscle_learn_when_the_node_is_left_of_target() {
    // Z below target (e > 0): the right muscle (j = +1, pulls toward +Z) must gain activation, the left
    // one (j = −1) must stay at 0.
    let mut c = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut m = fmu_controller::Measurement::at_rest(fmu_controller::names::TABLE2_TARGET_Z_MM);
    m.z_mm[2] -= 0.5;
    for _ in 0..100 {
        c.step(&m, 1e-3).unwrap();
    }
    let a = c.activations(&m).unwrap();
    assert!(a[5] > 0.0, "L3_right activation {}", a[5]);
    assert_eq!(a[4], 0.0, "L3_left must stay off");
    for (k, act) in a.iter().enumerate() {
        if k / 2 != 2 {
            assert_eq!(*act, 0.0, "muscle {k} of an on-target level");
        }
    }
}

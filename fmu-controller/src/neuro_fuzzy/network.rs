//! The zero-order Takagi-Sugeno fuzzy network of one SISO controller (decided design, model spec).
//!
//! Inputs ê = clip(e / e_s, −1, 1) and ė̂ = clip(ė / ė_s, −1, 1); n Gaussian membership functions per input,
//! μ_k(x) = exp(−(x − c_k)² / (2σ²)) with centres c_k = −1 + 2k/(n − 1); rule (a, b) fires with the product
//! μ_a(ê)·μ_b(ė̂); φ are the firing strengths normalised to sum 1; the output is α = Σ w_i φ_i,
//! so ∂α/∂w_i = φ_i.

use serde::{Deserialize, Serialize};

/// Geometry of the fuzzy partition: input scales, centres and width.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FuzzyNetwork {
    error_scale_mm: f64,
    error_rate_scale_mm_per_s: f64,
    centres: Vec<f64>,
    width: f64,
}

impl FuzzyNetwork {
    /// A network with `n` ≥ 2 membership functions per input of width `width` (> 0), error scale
    /// `error_scale_mm` (mm, > 0) and error-rate scale `error_rate_scale_mm_per_s` (mm/s, > 0).
    /// Ranges are checked by the parameter specs before this is called.
    pub fn new(n: usize, width: f64, error_scale_mm: f64, error_rate_scale_mm_per_s: f64) -> Self {
        let centres = (0..n)
            .map(|k| -1.0 + 2.0 * k as f64 / (n - 1) as f64)
            .collect();
        FuzzyNetwork {
            error_scale_mm,
            error_rate_scale_mm_per_s,
            centres,
            width,
        }
    }

    /// Number of rules (= weights), n².
    pub fn rule_count(&self) -> usize {
        self.centres.len() * self.centres.len()
    }

    /// Normalised inputs (ê, ė̂), each clipped to [−1, 1].
    pub fn normalised_inputs(&self, error_mm: f64, error_rate_mm_per_s: f64) -> (f64, f64) {
        (
            (error_mm / self.error_scale_mm).clamp(-1.0, 1.0),
            (error_rate_mm_per_s / self.error_rate_scale_mm_per_s).clamp(-1.0, 1.0),
        )
    }

    /// Membership grades of `x` normalised to sum 1, written to `out` (length n).
    ///
    /// Computed relative to the nearest centre (the largest grade is exp(0) = 1 before normalising), so no
    /// grade underflows to an all-zero row even for a narrow σ.
    fn normalised_grades(&self, x: f64, out: &mut [f64]) {
        let two_var = 2.0 * self.width * self.width;
        let nearest = self
            .centres
            .iter()
            .map(|c| (x - c) * (x - c))
            .fold(f64::INFINITY, f64::min);
        let mut sum = 0.0;
        for (o, c) in out.iter_mut().zip(&self.centres) {
            let d2 = (x - c) * (x - c);
            *o = (-(d2 - nearest) / two_var).exp();
            sum += *o;
        }
        for o in out.iter_mut() {
            *o /= sum;
        }
    }

    /// Normalised firing strengths φ (length n², rule (a, b) at index a·n + b, a for ê, b for ė̂), which sum
    /// to 1, for error `error_mm` (mm) and error rate `error_rate_mm_per_s` (mm/s).
    ///
    /// With the product t-norm the normalising sum factorises, so φ_(a,b) = φ_a(ê) φ_b(ė̂).
    pub fn firing_strengths(&self, error_mm: f64, error_rate_mm_per_s: f64) -> Vec<f64> {
        let n = self.centres.len();
        let (e_hat, e_dot_hat) = self.normalised_inputs(error_mm, error_rate_mm_per_s);
        let mut grade_e = vec![0.0; n];
        let mut grade_e_dot = vec![0.0; n];
        self.normalised_grades(e_hat, &mut grade_e);
        self.normalised_grades(e_dot_hat, &mut grade_e_dot);
        let mut phi = Vec::with_capacity(n * n);
        for ga in &grade_e {
            for gb in &grade_e_dot {
                phi.push(ga * gb);
            }
        }
        phi
    }
}

/// The network output α = Σ w_i φ_i (1) for weights `weights` (each in [0, 1]) and firing strengths `phi`.
///
/// Clamped to [0, 1]: with weights in [0, 1] the sum lies there exactly, but Σ φ_i = 1 holds only to an
/// ulp or so in floating point, so the clamp removes round-off, never a real excess.
pub fn activation(weights: &[f64], phi: &[f64]) -> f64 {
    weights
        .iter()
        .zip(phi)
        .map(|(w, p)| w * p)
        .sum::<f64>()
        .clamp(0.0, 1.0)
}

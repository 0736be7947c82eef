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
    /// Ranges are checked by the parameter specs before this is called; `n` above
    /// [`MAX_MEMBERSHIP_COUNT`] panics.
    pub fn new(n: usize, width: f64, error_scale_mm: f64, error_rate_scale_mm_per_s: f64) -> Self {
        assert!(
            (2..=MAX_MEMBERSHIP_COUNT).contains(&n),
            "{n} membership functions per input; a network has 2 to {MAX_MEMBERSHIP_COUNT}"
        );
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

    /// Number of membership functions per input, n.
    pub fn membership_count(&self) -> usize {
        self.centres.len()
    }

    /// Membership grades of `x` normalised to sum 1, written to `out[..n]`, for `n` = the
    /// network's n membership functions.
    ///
    /// Computed relative to the nearest centre (the largest grade is exp(0) = 1 before normalising), so no
    /// grade underflows to an all-zero row even for a narrow σ. The nearest centre's grade is that 1 exactly,
    /// so it costs no exponential.
    #[inline]
    fn normalised_grades_with(&self, x: f64, out: &mut [f64], n: impl MembershipCount) {
        let (centres, out) = (&self.centres[..n.get()], &mut out[..n.get()]);
        let two_var = 2.0 * self.width * self.width;
        let nearest = centres
            .iter()
            .map(|c| (x - c) * (x - c))
            .fold(f64::INFINITY, f64::min);
        let mut sum = 0.0;
        for (o, c) in out.iter_mut().zip(centres) {
            let d2 = (x - c) * (x - c);
            *o = if d2 == nearest {
                1.0
            } else {
                (-(d2 - nearest) / two_var).exp()
            };
            sum += *o;
        }
        for o in out.iter_mut() {
            *o /= sum;
        }
    }

    /// The normalised grades of both inputs for error `error_mm` (mm) and error rate `error_rate_mm_per_s`
    /// (mm/s), from which every firing strength follows as a product ([`InputGrades::strengths`]).
    pub fn input_grades(&self, error_mm: f64, error_rate_mm_per_s: f64) -> InputGrades {
        let mut grades = InputGrades::EMPTY;
        self.grade_inputs(error_mm, error_rate_mm_per_s, &mut grades);
        grades
    }

    /// [`FuzzyNetwork::input_grades`] written into `grades` in place (no copy of the arrays).
    pub fn grade_inputs(&self, error_mm: f64, error_rate_mm_per_s: f64, grades: &mut InputGrades) {
        let n = Runtime(self.centres.len());
        self.grade_inputs_with(error_mm, error_rate_mm_per_s, grades, n);
    }

    /// [`FuzzyNetwork::grade_inputs`] for `n` = the network's n membership functions per input.
    #[inline]
    pub(crate) fn grade_inputs_with(
        &self,
        error_mm: f64,
        error_rate_mm_per_s: f64,
        grades: &mut InputGrades,
        n: impl MembershipCount,
    ) {
        debug_assert_eq!(n.get(), self.centres.len());
        let (e_hat, e_dot_hat) = self.normalised_inputs(error_mm, error_rate_mm_per_s);
        grades.n = n.get();
        self.normalised_grades_with(e_hat, &mut grades.error, n);
        self.normalised_grades_with(e_dot_hat, &mut grades.error_rate, n);
    }

    /// Normalised firing strengths φ (length n², rule (a, b) at index a·n + b, a for ê, b for ė̂), which sum
    /// to 1, for error `error_mm` (mm) and error rate `error_rate_mm_per_s` (mm/s).
    ///
    /// With the product t-norm the normalising sum factorises, so φ_(a,b) = φ_a(ê) φ_b(ė̂).
    pub fn firing_strengths(&self, error_mm: f64, error_rate_mm_per_s: f64) -> Vec<f64> {
        let grades = self.input_grades(error_mm, error_rate_mm_per_s);
        grades.strengths().collect()
    }
}

/// The number n of membership functions per input, as a constant of the type ([`Fixed`]) or a
/// value ([`Runtime`]): code generic over it runs the same arithmetic, with loops of known length
/// for a constant.
pub(crate) trait MembershipCount: Copy {
    /// n.
    fn get(self) -> usize;
}

/// n known when compiling.
#[derive(Clone, Copy)]
pub(crate) struct Fixed<const N: usize>;

impl<const N: usize> MembershipCount for Fixed<N> {
    #[inline(always)]
    fn get(self) -> usize {
        N
    }
}

/// n known when running.
#[derive(Clone, Copy)]
pub(crate) struct Runtime(pub(crate) usize);

impl MembershipCount for Runtime {
    #[inline(always)]
    fn get(self) -> usize {
        self.0
    }
}

/// The largest number of membership functions per input a network can have (the range of
/// `controller.membership_count`); the grades live in fixed arrays of this size, so evaluating the
/// network allocates nothing.
pub const MAX_MEMBERSHIP_COUNT: usize = 15;

/// The normalised membership grades φ_a(ê) and φ_b(ė̂) of one measurement (1, each set sums to 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputGrades {
    n: usize,
    error: [f64; MAX_MEMBERSHIP_COUNT],
    error_rate: [f64; MAX_MEMBERSHIP_COUNT],
}

impl InputGrades {
    /// Grades of a network without membership functions, to be filled by
    /// [`FuzzyNetwork::grade_inputs`].
    pub const EMPTY: InputGrades = InputGrades {
        n: 0,
        error: [0.0; MAX_MEMBERSHIP_COUNT],
        error_rate: [0.0; MAX_MEMBERSHIP_COUNT],
    };

    /// Every firing strength φ_i in rule order i = a·n + b (the rows a of ê's grades, each over ė̂'s).
    #[inline]
    pub fn strengths(&self) -> impl Iterator<Item = f64> + '_ {
        let rate = &self.error_rate[..self.n];
        self.error[..self.n]
            .iter()
            .flat_map(move |ga| rate.iter().map(move |gb| ga * gb))
    }

    /// Writes every firing strength φ_i to `out` (n² of them), as [`InputGrades::strengths`]
    /// yields them, for `n` = the grades' n.
    #[inline]
    pub(crate) fn write_strengths_with(&self, out: &mut [f64], n: impl MembershipCount) {
        let n = n.get();
        debug_assert_eq!(n, self.n);
        let rate = &self.error_rate[..n];
        for (row, ga) in out[..n * n].chunks_exact_mut(n).zip(&self.error[..n]) {
            for (o, gb) in row.iter_mut().zip(rate) {
                *o = ga * gb;
            }
        }
    }

    /// The activation α = Σ w_i φ_i (1) for weights `weights` (n² of them, each in [0, 1]), clamped as
    /// [`activation`] does: the same sum, term by term in rule order from −0.0 as `f64`'s `Sum`, so
    /// the same value bit for bit.
    pub fn activation(&self, weights: &[f64]) -> f64 {
        let n = self.n;
        let mut sum = -0.0;
        for (row, ga) in weights.chunks_exact(n).zip(&self.error[..n]) {
            for (w, gb) in row.iter().zip(&self.error_rate[..n]) {
                sum += w * (ga * gb);
            }
        }
        sum.clamp(0.0, 1.0)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grade_loop_gives_the_iterator_sum_bit_for_bit() {
        for n in [2, 3, 7, MAX_MEMBERSHIP_COUNT] {
            let network = FuzzyNetwork::new(n, 0.2, 2.0, 20.0);
            for (k, (e, e_dot)) in [(0.0, 0.0), (0.3, -4.0), (-1.7, 25.0), (5.0, 0.01)]
                .into_iter()
                .enumerate()
            {
                let grades = network.input_grades(e, e_dot);
                let phi = network.firing_strengths(e, e_dot);
                let weights: Vec<f64> = (0..n * n)
                    .map(|i| {
                        if (i + k) % 3 == 0 {
                            0.0
                        } else {
                            1.0 / (1 + i) as f64
                        }
                    })
                    .collect();
                assert_eq!(
                    grades.activation(&weights).to_bits(),
                    activation(&weights, &phi).to_bits(),
                    "n = {n}, e = {e}, e_dot = {e_dot}"
                );
            }
        }
    }
}

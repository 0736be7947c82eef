//! The paper's controller: ten SISO fuzzy neuro-controllers with emotional-learning critics (Eqs. 5-10).
//!
//! For the muscle at node L_i on side s: e = Z_target − Z (mm), ė = −Ż (mm/s), ∫e (mm·s);
//! r_e = h1 ē + h2 ė̄ + h3 ∫ē with the critic's saturated signals ē = clip(e, ±e_c), ė̄ = clip(ė, ±ė_s)
//! ([`critic::ErrorSignals::saturated`]); r_α = |α|; α = Σ w_i φ_i(ê, ė̂) from a zero-order Takagi-Sugeno network
//! ([`network`]); the weights follow ẇ_i = η (k_e h1 r_e j − k_α α) φ_i ([`learning`]), are projected onto
//! [0, 1] after every step, and start at 0 (or, with pre-activation, every weight of a muscle at its
//! initial activation, so that it starts there). j = +1 for `_right`, −1 for `_left`
//! ([`crate::names::Side::jacobian_sign`]).
//!
//! Deterministic: plain sequential f64 arithmetic, no hashing, no threads; identical inputs and state give
//! bit-identical outputs.

pub mod critic;
pub mod learning;
pub mod network;
mod params;

pub use params::NeuroFuzzyParams;

use crate::controller::Controller;
use crate::error::ControllerError;
use crate::measurement::{Measurement, validate_step};
use crate::names::{N_LEVELS, N_MUSCLES, Side, level_of_muscle};
use crate::parameters::Parameters;
use critic::{CriticGains, ErrorSignals};
use learning::WeightRule;
use network::{Fixed, FuzzyNetwork, InputGrades, MembershipCount, Runtime, activation};
use serde::{Deserialize, Serialize};

/// The learned state of one SISO controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MuscleState {
    /// Rule weights w_i (1, each in [0, 1]), rule (a, b) at index a·n + b.
    pub weights: Vec<f64>,
    /// ∫ē dt of the muscle's node, ē = clip(e, ±e_c) the critic's saturated error (mm·s).
    pub error_integral_mm_s: f64,
}

/// The state of all ten controllers, in [`crate::names::MUSCLE_NAMES`] order; serialisable by value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NeuroFuzzyState {
    /// One state per muscle.
    pub muscles: Vec<MuscleState>,
}

impl NeuroFuzzyState {
    /// The initial state: zero weights (so α = 0, the paper's zero initial activation), zero integrals.
    pub fn initial(rule_count: usize) -> Self {
        Self::preactivated(rule_count, &[0.0; N_MUSCLES])
    }

    /// The initial state with every weight of muscle m at `activation[m]` (in [0, 1]): the firing
    /// strengths sum to 1, so the muscle starts at α = activation[m] whatever the measurement; zero
    /// integrals.
    pub fn preactivated(rule_count: usize, activation: &[f64; N_MUSCLES]) -> Self {
        NeuroFuzzyState {
            muscles: activation
                .iter()
                .map(|&a| MuscleState {
                    weights: vec![a; rule_count],
                    error_integral_mm_s: 0.0,
                })
                .collect(),
        }
    }

    /// The initial state of controllers with parameters `p`.
    fn of(p: &NeuroFuzzyParams) -> Self {
        Self::preactivated(p.rule_count(), &p.initial_activation)
    }
}

/// Diagnostic signals of one muscle's controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MuscleDiagnostics {
    /// The critic r_e = h1 ē + h2 ė̄ + h3 ∫ē on the saturated signals (mm).
    pub r_e_mm: f64,
    /// ∫ē, the integral of the critic's saturated error (mm·s).
    pub error_integral_mm_s: f64,
    /// The cost E of Eq. 5 (1).
    pub cost: f64,
    /// The activation α (1).
    pub activation: f64,
}

/// The ten controllers' outputs for one measurement at the current state, kept after a step for the
/// measurement the step held: an FMU reads its outputs after every step and before the next input change,
/// and those reads then cost nothing.
#[derive(Clone, Copy, Debug)]
struct Evaluated {
    /// False while a step writes the outputs.
    valid: bool,
    measurement: Measurement,
    diagnostics: [MuscleDiagnostics; N_MUSCLES],
}

impl Evaluated {
    /// Whether this evaluation is of exactly `m` (bit for bit, so that ±0 and every value match).
    fn is_of(&self, m: &Measurement) -> bool {
        let same =
            |a: &[f64; 5], b: &[f64; 5]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        self.valid
            && same(&self.measurement.z_mm, &m.z_mm)
            && same(&self.measurement.z_dot_mm_per_s, &m.z_dot_mm_per_s)
    }
}

impl MuscleDiagnostics {
    /// All signals zero, to be overwritten.
    const ZERO: MuscleDiagnostics = MuscleDiagnostics {
        r_e_mm: 0.0,
        error_integral_mm_s: 0.0,
        cost: 0.0,
        activation: 0.0,
    };
}

/// Ten SISO neuro-fuzzy controllers with their parameters and learned state.
#[derive(Clone, Debug)]
pub struct NeuroFuzzyController {
    params: NeuroFuzzyParams,
    network: FuzzyNetwork,
    state: NeuroFuzzyState,
    /// The outputs after the last step (None after any other change of the state or parameters).
    evaluated: Option<Evaluated>,
    /// Scratch storage of [`Controller::step`]: the firing strengths φ of every level (n² each, level
    /// after level), sized with the parameters so that a step allocates nothing.
    strengths: Vec<f64>,
}

/// Two controllers are equal when their parameters and learned state are (the kept outputs follow from them).
impl PartialEq for NeuroFuzzyController {
    fn eq(&self, other: &Self) -> bool {
        self.params == other.params && self.network == other.network && self.state == other.state
    }
}

impl NeuroFuzzyController {
    /// Controllers with parameters `params` (checked against their ranges) in the initial state.
    pub fn new(params: NeuroFuzzyParams) -> Result<Self, ControllerError> {
        params.validate()?;
        let network = Self::network_of(&params);
        let state = NeuroFuzzyState::of(&params);
        Ok(NeuroFuzzyController {
            strengths: vec![0.0; N_LEVELS * params.rule_count()],
            params,
            network,
            state,
            evaluated: None,
        })
    }

    fn network_of(p: &NeuroFuzzyParams) -> FuzzyNetwork {
        FuzzyNetwork::new(
            p.membership_count,
            p.membership_width,
            p.error_scale_mm,
            p.error_rate_scale_mm_per_s,
        )
    }

    /// The parameters.
    pub fn params(&self) -> &NeuroFuzzyParams {
        &self.params
    }

    /// Replaces the parameters (checked). The learned state is kept if the number of rules and the
    /// initial activations are unchanged, otherwise it returns to the initial state.
    pub fn set_params(&mut self, params: NeuroFuzzyParams) -> Result<(), ControllerError> {
        params.validate()?;
        if params.rule_count() != self.params.rule_count()
            || params.initial_activation != self.params.initial_activation
        {
            self.state = NeuroFuzzyState::of(&params);
        }
        self.network = Self::network_of(&params);
        self.strengths = vec![0.0; N_LEVELS * params.rule_count()];
        self.params = params;
        self.evaluated = None;
        Ok(())
    }

    /// The learned state.
    pub fn state(&self) -> &NeuroFuzzyState {
        &self.state
    }

    /// Restores a state; it must have ten muscles, n² weights each in [0, 1], finite integrals.
    pub fn set_state(&mut self, state: NeuroFuzzyState) -> Result<(), ControllerError> {
        let rules = self.params.rule_count();
        if state.muscles.len() != N_MUSCLES {
            return Err(ControllerError::InvalidState {
                reason: format!("{} muscles, expected {N_MUSCLES}", state.muscles.len()),
            });
        }
        for (m, s) in state.muscles.iter().enumerate() {
            if s.weights.len() != rules {
                return Err(ControllerError::InvalidState {
                    reason: format!(
                        "muscle {m} has {} weights, expected n² = {rules}",
                        s.weights.len()
                    ),
                });
            }
            if s.weights.iter().any(|w| !(0.0..=1.0).contains(w))
                || !s.error_integral_mm_s.is_finite()
            {
                return Err(ControllerError::InvalidState {
                    reason: format!(
                        "muscle {m}: weights must be in [0, 1] and the integral finite"
                    ),
                });
            }
        }
        self.state = state;
        self.evaluated = None;
        Ok(())
    }

    /// The weight rule's constants for muscle `muscle`.
    pub fn weight_rule(&self, muscle: usize) -> WeightRule {
        let p = &self.params;
        rule_of(
            p,
            p.k_e_per_mm2[level_of_muscle(muscle)],
            Side::of_muscle(muscle),
        )
    }

    /// The critic gains h1, h2, h3.
    pub fn critic_gains(&self) -> CriticGains {
        CriticGains {
            h1: self.params.h1,
            h2_s: self.params.h2_s,
            h3_per_s: self.params.h3_per_s,
        }
    }

    /// The fuzzy network shared by the ten controllers.
    pub fn network(&self) -> &FuzzyNetwork {
        &self.network
    }

    /// The critic's view of e and ė for muscle `muscle`: [`Self::error_signals`] clipped to the critic's
    /// error limit ±e_c (mm) and the network's rate scale ±ė_s (mm/s) ([`ErrorSignals::saturated`]).
    pub fn critic_signals(&self, m: &Measurement, muscle: usize) -> ErrorSignals {
        self.error_signals(m, muscle).saturated(
            self.params.critic_error_limit_mm,
            self.params.error_rate_scale_mm_per_s,
        )
    }

    /// e and ė of muscle `muscle`'s node for measurement `m`.
    pub fn error_signals(&self, m: &Measurement, muscle: usize) -> ErrorSignals {
        let level = level_of_muscle(muscle);
        ErrorSignals::new(
            self.params.target_z_mm[level],
            m.z_mm[level],
            m.z_dot_mm_per_s[level],
        )
    }

    /// Normalised firing strengths φ of muscle `muscle`'s (< 10) network for measurement `m`.
    pub fn firing_strengths(&self, m: &Measurement, muscle: usize) -> Vec<f64> {
        let s = self.error_signals(m, muscle);
        self.network
            .firing_strengths(s.error_mm, s.error_rate_mm_per_s)
    }

    /// The diagnostics of all ten controllers (r_e, ∫e, E of Eq. 5, α) for measurement `m`.
    pub fn diagnostics(&self, m: &Measurement) -> Result<[MuscleDiagnostics; 10], ControllerError> {
        self.with_diagnostics(m, |diagnostics| *diagnostics)
    }

    /// `read` applied to [`Self::diagnostics`] of `m`, without copying those the last step kept.
    pub(crate) fn with_diagnostics<R>(
        &self,
        m: &Measurement,
        read: impl FnOnce(&[MuscleDiagnostics; N_MUSCLES]) -> R,
    ) -> Result<R, ControllerError> {
        // The kept measurement was validated by the step, and `is_of` compares bit for bit.
        if let Some(evaluated) = &self.evaluated
            && evaluated.is_of(m)
        {
            return Ok(read(&evaluated.diagnostics));
        }
        m.validate()?;
        let mut grades = [InputGrades::EMPTY; N_LEVELS];
        for (level, grades) in grades.iter_mut().enumerate() {
            self.grade_inputs(m, level, grades);
        }
        Ok(read(&self.evaluate(m, |muscle| {
            grades[level_of_muscle(muscle)].activation(&self.state.muscles[muscle].weights)
        })))
    }

    /// The normalised membership grades of level `level`'s network inputs for measurement `m`, into
    /// `grades` (the two muscles of a level see the same e and ė).
    fn grade_inputs(&self, m: &Measurement, level: usize, grades: &mut InputGrades) {
        let s = self.error_signals(m, 2 * level);
        self.network
            .grade_inputs(s.error_mm, s.error_rate_mm_per_s, grades);
    }

    /// The diagnostics for measurement `m` at the current state, with `activation_of(muscle)` the
    /// muscle's activation at `m`.
    fn evaluate(
        &self,
        m: &Measurement,
        activation_of: impl Fn(usize) -> f64,
    ) -> [MuscleDiagnostics; N_MUSCLES] {
        let gains = self.critic_gains();
        let mut diagnostics = [MuscleDiagnostics::ZERO; N_MUSCLES];
        for (muscle, d) in diagnostics.iter_mut().enumerate() {
            let level = level_of_muscle(muscle);
            let unit = &self.state.muscles[muscle];
            let alpha = activation_of(muscle);
            let r_e = gains.error_critic(&self.critic_signals(m, muscle), unit.error_integral_mm_s);
            *d = MuscleDiagnostics {
                r_e_mm: r_e,
                error_integral_mm_s: unit.error_integral_mm_s,
                cost: critic::cost(
                    self.params.k_e_per_mm2[level],
                    r_e,
                    self.params.k_alpha,
                    alpha,
                ),
                activation: alpha,
            };
        }
        diagnostics
    }

    /// ẇ = −η ∂E/∂w (1/s) of muscle `muscle` (< 10, else panics) at the current state and measurement `m`.
    pub fn weight_rates(
        &self,
        m: &Measurement,
        muscle: usize,
    ) -> Result<Vec<f64>, ControllerError> {
        m.validate()?;
        let s = self.error_signals(m, muscle);
        let unit = &self.state.muscles[muscle];
        let phi = self
            .network
            .firing_strengths(s.error_mm, s.error_rate_mm_per_s);
        let alpha = activation(&unit.weights, &phi);
        let r_e = self
            .critic_gains()
            .error_critic(&self.critic_signals(m, muscle), unit.error_integral_mm_s);
        Ok(self.weight_rule(muscle).weight_rates(r_e, alpha, &phi))
    }
}

/// The weight rule of parameters `p` for a muscle on `side` of a level with gain k_e = `k_e_per_mm2`.
fn rule_of(p: &NeuroFuzzyParams, k_e_per_mm2: f64, side: Side) -> WeightRule {
    WeightRule {
        eta_per_s: p.eta_per_s,
        k_e_per_mm2,
        h1: p.h1,
        h3_per_s: p.h3_per_s,
        k_alpha: p.k_alpha,
        jacobian_mm: side.jacobian_sign(),
    }
}

impl NeuroFuzzyController {
    /// [`Controller::step`] after its checks, with `n` membership functions per input.
    fn step_levels(&mut self, m: &Measurement, h_s: f64, n: impl MembershipCount) {
        let gains = self.critic_gains();
        let p = &self.params;
        let rules = n.get() * n.get();
        let mut grades = InputGrades::EMPTY;
        // The kept outputs are written in place, valid again once the step is complete.
        let evaluated = self.evaluated.get_or_insert(Evaluated {
            valid: false,
            measurement: *m,
            diagnostics: [MuscleDiagnostics::ZERO; N_MUSCLES],
        });
        evaluated.valid = false;
        let muscles = self.state.muscles.chunks_exact_mut(2);
        let levels = self.strengths.chunks_exact_mut(rules).zip(muscles);
        for (level, (phi, units)) in levels.enumerate().take(N_LEVELS) {
            let phi = &mut phi[..rules];
            // Both muscles of a level see the same e and ė, so the same φ and critic signals.
            let signals =
                ErrorSignals::new(p.target_z_mm[level], m.z_mm[level], m.z_dot_mm_per_s[level]);
            self.network.grade_inputs_with(
                signals.error_mm,
                signals.error_rate_mm_per_s,
                &mut grades,
                n,
            );
            grades.write_strengths_with(phi, n);
            let phi_norm2: f64 = phi.iter().map(|p| p * p).sum();
            let seen = signals.saturated(p.critic_error_limit_mm, p.error_rate_scale_mm_per_s);
            let k_e = p.k_e_per_mm2[level];
            // The step factors depend on η, k_α, S and h, which the level's two muscles share.
            let factors = rule_of(p, k_e, Side::Left).step_factors(phi_norm2, h_s);
            let sides = [Side::Left, Side::Right];
            let outputs = evaluated.diagnostics[2 * level..2 * level + 2].iter_mut();
            for ((unit, side), d) in units.iter_mut().zip(sides).zip(outputs) {
                let weights = &mut unit.weights[..rules];
                let rule = rule_of(p, k_e, side);
                let alpha = activation(weights, phi);
                let r_e = gains.error_critic(&seen, unit.error_integral_mm_s);
                let g = rule.displacement(&factors, r_e, alpha, seen.error_mm);
                // The projected weights' activation, summed as `activation` does (from −0.0, in
                // rule order), as the weights are written.
                let mut alpha_after = -0.0;
                for (w, p) in weights.iter_mut().zip(&*phi) {
                    *w = (*w + g * p).clamp(0.0, 1.0);
                    alpha_after += *w * p;
                }
                let alpha_after = alpha_after.clamp(0.0, 1.0);
                unit.error_integral_mm_s += seen.error_mm * h_s;
                let r_e_after = gains.error_critic(&seen, unit.error_integral_mm_s);
                *d = MuscleDiagnostics {
                    r_e_mm: r_e_after,
                    error_integral_mm_s: unit.error_integral_mm_s,
                    cost: critic::cost(k_e, r_e_after, p.k_alpha, alpha_after),
                    activation: alpha_after,
                };
            }
        }
        evaluated.measurement = *m;
        evaluated.valid = true;
    }
}

impl Controller for NeuroFuzzyController {
    fn activations(&self, m: &Measurement) -> Result<[f64; 10], ControllerError> {
        self.with_diagnostics(m, |diagnostics| {
            std::array::from_fn(|muscle| diagnostics[muscle].activation)
        })
    }

    fn step(&mut self, m: &Measurement, h_s: f64) -> Result<(), ControllerError> {
        m.validate()?;
        validate_step(h_s)?;
        // The usual partitions with their count as a constant (loops of known length), any
        // other with it as a value: the same arithmetic either way.
        match self.network.membership_count() {
            2 => self.step_levels(m, h_s, Fixed::<2>),
            3 => self.step_levels(m, h_s, Fixed::<3>),
            n => self.step_levels(m, h_s, Runtime(n)),
        }
        Ok(())
    }

    fn reset(&mut self) {
        self.state = NeuroFuzzyState::of(&self.params);
        self.evaluated = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step's kept outputs (loops of constant length for n = 2, 3; of run-time length
    /// otherwise) equal, bit for bit, those evaluated afresh from the state it leaves.
    #[test]
    fn the_kept_outputs_of_a_step_are_those_evaluated_afresh() {
        for n in [2, 3, 4] {
            let params = NeuroFuzzyParams {
                membership_count: n,
                ..NeuroFuzzyParams::default()
            };
            let mut controller = NeuroFuzzyController::new(params).unwrap();
            let mut m = Measurement::at_rest(crate::names::TABLE2_TARGET_Z_MM);
            for k in 0..50 {
                for level in 0..N_LEVELS {
                    let phase = (k * (level + 1)) as f64 * 0.37;
                    m.z_mm[level] += 0.8 * phase.sin();
                    m.z_dot_mm_per_s[level] = 30.0 * phase.cos();
                }
                controller.step(&m, 1e-3).unwrap();
                let kept = controller.diagnostics(&m).unwrap();
                let mut afresh = controller.clone();
                afresh.evaluated = None;
                let fresh = afresh.diagnostics(&m).unwrap();
                for (a, b) in kept.iter().zip(&fresh) {
                    for (x, y) in [
                        (a.r_e_mm, b.r_e_mm),
                        (a.error_integral_mm_s, b.error_integral_mm_s),
                        (a.cost, b.cost),
                        (a.activation, b.activation),
                    ] {
                        assert_eq!(x.to_bits(), y.to_bits(), "n = {n}, step {k}");
                    }
                }
            }
            assert!(
                controller
                    .state()
                    .muscles
                    .iter()
                    .any(|u| u.weights.iter().any(|w| *w > 0.0)),
                "n = {n}: the weights never moved, so the test compared nothing"
            );
        }
    }
}

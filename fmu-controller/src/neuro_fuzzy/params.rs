//! Parameters of the neuro-fuzzy controller: the paper's constants (Eqs. 5-10) and our decided ones.

use crate::error::ControllerError;
use crate::names::TABLE2_TARGET_Z_MM;
use crate::param_spec::{ParamKind, ParamSpec, ParameterSet};
use serde::{Deserialize, Serialize};

/// Every constant of the ten SISO neuro-fuzzy controllers.
///
/// Paper (Eq. 10 and the text below it): h1 = h2 = h3 = 2, k_α = 0.2, k_e = 15, 7, 2.5, 1, 0.1 for L1..L5,
/// errors in mm. Decided (the network design is unpublished): η, e_s, ė_s, n, σ, the critic's error limit;
/// targets = Table 2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NeuroFuzzyParams {
    /// Target Z of L1..L5 (mm); default Table 2.
    pub target_z_mm: [f64; 5],
    /// h1, weight of the error e in r_e (1).
    pub h1: f64,
    /// h2, weight of the error rate ė in r_e (s).
    pub h2_s: f64,
    /// h3, weight of the error integral ∫e in r_e (1/s).
    pub h3_per_s: f64,
    /// k_e of L1..L5, weight of the kinematic cost E_e (1/mm²).
    pub k_e_per_mm2: [f64; 5],
    /// k_α, weight of the activation cost E_α (1).
    pub k_alpha: f64,
    /// η, learning rate of the continuous-time weight rule (1/s).
    pub eta_per_s: f64,
    /// e_s, error scale: ê = clip(e / e_s, −1, 1) (mm).
    pub error_scale_mm: f64,
    /// ė_s, error-rate scale: ė̂ = clip(ė / ė_s, −1, 1) (mm/s).
    pub error_rate_scale_mm_per_s: f64,
    /// The critic's error limit e_c (mm): the critic r_e = h1 ē + h2 ė̄ + h3 ∫ē and the integral use
    /// ē = clip(e, ±e_c) and ė̄ = clip(ė, ±ė_s), so one sample with a large error (a master that starts
    /// every connector at 0.0 shows the L1 controller e = 10 mm) moves the weights by at most
    /// η k_e h1 (h1 e_c + h2 ė_s + h3 |∫e|) φ per second. Default 0.5 mm (decided, by
    /// `examples/search_defaults.rs`): above the closed-loop transients (peak |e| 0.086 mm, so they are
    /// unchanged) and small enough that a zero-input first step leaves no co-activation (raw error:
    /// a limit cycle of the L1 pair, ~840 N peak to peak; e_c = e_s = 2 mm: co-activation 2.4e-3 at 20 s
    /// in case 5; 1 mm: 4.0e-4; 0.5 mm: 1.9e-4).
    pub critic_error_limit_mm: f64,
    /// n, membership functions per input (n × n rules). Default 2 (decided): centres at −1 and +1, see
    /// `membership_width`.
    pub membership_count: usize,
    /// σ, width (standard deviation) of the Gaussian membership functions on the normalised inputs (1).
    /// Default 0.2 (decided, with n = 2, by the search in `examples/search_defaults.rs`): near the target
    /// the firing strengths of the two centres ±1 vary as a logistic of slope 1/σ² in the input, which
    /// gives the network its learned velocity feedback, while all four rules fire (φ ≈ 1/4) at the
    /// target, so weights learned in the transient are unlearned there and the inactive muscle of a level
    /// returns to zero. With n = 5, σ = 0.3 (the model spec's starting point) the outer rules keep their
    /// transient weights and a level stays co-activated (case 5: L1_left 0.10 with L1_right 0.05 at 20 s).
    pub membership_width: f64,
}

impl Default for NeuroFuzzyParams {
    fn default() -> Self {
        NeuroFuzzyParams {
            target_z_mm: TABLE2_TARGET_Z_MM,
            h1: 2.0,
            h2_s: 2.0,
            h3_per_s: 2.0,
            k_e_per_mm2: [15.0, 7.0, 2.5, 1.0, 0.1],
            k_alpha: 0.2,
            eta_per_s: 1.0,
            error_scale_mm: 2.0,
            error_rate_scale_mm_per_s: 20.0,
            critic_error_limit_mm: 0.5,
            membership_count: 2,
            membership_width: 0.2,
        }
    }
}

const fn real(
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    default: f64,
    description: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        min,
        max,
        default,
        kind: ParamKind::Real,
        tunable: true,
        description,
    }
}

const TARGET_DOC: &str =
    "target lateral coordinate Z of the node (decided: Table 2, the paper's target posture)";
const K_E_DOC: &str = "k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5)";

static SPECS: [ParamSpec; 20] = [
    real("target.L1.z", "mm", -100.0, 100.0, 10.0, TARGET_DOC),
    real("target.L2.z", "mm", -100.0, 100.0, 6.2, TARGET_DOC),
    real("target.L3.z", "mm", -100.0, 100.0, 3.0, TARGET_DOC),
    real("target.L4.z", "mm", -100.0, 100.0, 1.7, TARGET_DOC),
    real("target.L5.z", "mm", -100.0, 100.0, 0.4, TARGET_DOC),
    real(
        "controller.h1",
        "1",
        0.0,
        1000.0,
        2.0,
        "h1, weight of e in the critic r_e = h1 e + h2 de/dt + h3 int(e) (paper: 2)",
    ),
    real(
        "controller.h2",
        "s",
        0.0,
        1000.0,
        2.0,
        "h2, weight of de/dt in the critic r_e (paper: 2)",
    ),
    real(
        "controller.h3",
        "1/s",
        0.0,
        1000.0,
        2.0,
        "h3, weight of int(e) in the critic r_e (paper: 2)",
    ),
    real("controller.k_e.L1", "1/mm2", 0.0, 1.0e4, 15.0, K_E_DOC),
    real("controller.k_e.L2", "1/mm2", 0.0, 1.0e4, 7.0, K_E_DOC),
    real("controller.k_e.L3", "1/mm2", 0.0, 1.0e4, 2.5, K_E_DOC),
    real("controller.k_e.L4", "1/mm2", 0.0, 1.0e4, 1.0, K_E_DOC),
    real("controller.k_e.L5", "1/mm2", 0.0, 1.0e4, 0.1, K_E_DOC),
    real(
        "controller.k_alpha",
        "1",
        0.0,
        1000.0,
        0.2,
        "k_alpha, weight of the activation cost E_alpha = k_alpha alpha^2 / 2 of Eq. 5 (paper: 0.2)",
    ),
    real(
        "controller.eta",
        "1/s",
        0.0,
        1.0e6,
        1.0,
        "eta, learning rate of the weight rule dw/dt = -eta dE/dw, Eq. 7/10 in continuous time (decided)",
    ),
    real(
        "controller.error_scale",
        "mm",
        1.0e-6,
        1.0e3,
        2.0,
        "e_s, the error e maps to the network input clip(e / e_s, -1, 1) (decided)",
    ),
    real(
        "controller.error_rate_scale",
        "mm/s",
        1.0e-6,
        1.0e6,
        20.0,
        "de/dt scale: the error rate maps to the network input clip(de/dt / scale, -1, 1) (decided)",
    ),
    real(
        "controller.critic_error_limit",
        "mm",
        1.0e-6,
        1.0e3,
        0.5,
        "e_c, the critic r_e = h1 e + h2 de/dt + h3 int(e) and its integral see e clipped to +-e_c and de/dt clipped to +-error_rate_scale, so one sample with a large error (e.g. connectors starting at 0.0) cannot make a large weight step (decided 0.5: above the closed-loop transients, no co-activation after a zero-input first step)",
    ),
    ParamSpec {
        name: "controller.membership_count",
        unit: "1",
        min: 2.0,
        max: 15.0,
        default: 2.0,
        kind: ParamKind::Integer,
        tunable: false,
        description: "n, Gaussian membership functions per network input, centres evenly on [-1, 1]; n x n rules (decided 2: centres -1 and +1, four rules that all fire at the target)",
    },
    real(
        "controller.membership_width",
        "1",
        0.01,
        10.0,
        0.2,
        "sigma, standard deviation of the Gaussian membership functions on the normalised inputs (decided 0.2 with n = 2: every rule fires at the target, so weights learned in the transient unlearn there)",
    ),
];

fn level_of(name: &str, prefix: &str, suffix: &str) -> Option<usize> {
    let rest = name.strip_prefix(prefix)?.strip_suffix(suffix)?;
    match rest {
        "L1" => Some(0),
        "L2" => Some(1),
        "L3" => Some(2),
        "L4" => Some(3),
        "L5" => Some(4),
        _ => None,
    }
}

impl NeuroFuzzyParams {
    fn slot(&mut self, name: &str) -> Result<&mut f64, ControllerError> {
        if let Some(level) = level_of(name, "target.", ".z") {
            return Ok(&mut self.target_z_mm[level]);
        }
        if let Some(level) = level_of(name, "controller.k_e.", "") {
            return Ok(&mut self.k_e_per_mm2[level]);
        }
        Ok(match name {
            "controller.h1" => &mut self.h1,
            "controller.h2" => &mut self.h2_s,
            "controller.h3" => &mut self.h3_per_s,
            "controller.k_alpha" => &mut self.k_alpha,
            "controller.eta" => &mut self.eta_per_s,
            "controller.error_scale" => &mut self.error_scale_mm,
            "controller.error_rate_scale" => &mut self.error_rate_scale_mm_per_s,
            "controller.critic_error_limit" => &mut self.critic_error_limit_mm,
            "controller.membership_width" => &mut self.membership_width,
            _ => return Err(ControllerError::UnknownParameter { name: name.into() }),
        })
    }

    /// Number of rules (weights) per muscle, n².
    pub fn rule_count(&self) -> usize {
        self.membership_count * self.membership_count
    }
}

impl ParameterSet for NeuroFuzzyParams {
    fn specs() -> &'static [ParamSpec] {
        &SPECS
    }

    fn get(&self, name: &str) -> Result<f64, ControllerError> {
        if name == "controller.membership_count" {
            return Ok(self.membership_count as f64);
        }
        let mut copy = self.clone();
        copy.slot(name).map(|v| *v)
    }

    fn set(&mut self, name: &str, value: f64) -> Result<(), ControllerError> {
        Self::spec(name)?.check(value)?;
        if name == "controller.membership_count" {
            // checked above: an integer in [2, 15]
            self.membership_count = value as usize;
            return Ok(());
        }
        *self.slot(name)? = value;
        Ok(())
    }
}

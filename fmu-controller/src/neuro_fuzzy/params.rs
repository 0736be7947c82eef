//! Parameters of the neuro-fuzzy controller: the paper's constants (Eqs. 5-10) and our decided ones.

use crate::names::{LEVEL_NAMES, MUSCLE_NAMES, TABLE2_TARGET_Z_MM};
use crate::parameters::{Parameter, Parameters, real};
use crate::units::PER_MM2;
use fmi_export::units;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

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
    /// Pre-activation: the activation each muscle starts at (1, in [0, 1], [`crate::names::MUSCLE_NAMES`]
    /// order); every rule weight of the muscle starts there. Default 0 for all (the paper: zero initial
    /// activation). The paper's Limitations suggest a non-zero pre-activation "could subdue the
    /// fluctuations" of the transient; the report's envelope tests it.
    #[serde(default)]
    pub initial_activation: [f64; 10],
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
            initial_activation: [0.0; 10],
        }
    }
}

const TARGET_DOC: &str =
    "target lateral coordinate Z of the node (decided: Table 2, the paper's target posture)";
const K_E_DOC: &str = "k_e, weight of the kinematic cost E_e = k_e r_e^2 / 2 of Eq. 5 (paper: 15, 7, 2.5, 1, 0.1 for L1..L5)";

fn table() -> Vec<Parameter<NeuroFuzzyParams>> {
    type P = NeuroFuzzyParams;
    let mut t = Vec::new();
    for (level, node) in LEVEL_NAMES.iter().enumerate() {
        t.push(real!(
            P,
            format!("target.{node}.z"),
            units::MM,
            (-100.0, 100.0),
            TARGET_DOC,
            |p| p.target_z_mm[level]
        ));
    }
    t.extend([
        real!(
            P,
            "controller.h1",
            units::ONE,
            (0.0, 1000.0),
            "h1, weight of e in the critic r_e = h1 e + h2 de/dt + h3 int(e) (paper: 2)",
            |p| p.h1
        ),
        real!(
            P,
            "controller.h2",
            units::S,
            (0.0, 1000.0),
            "h2, weight of de/dt in the critic r_e (paper: 2)",
            |p| p.h2_s
        ),
        real!(
            P,
            "controller.h3",
            units::PER_S,
            (0.0, 1000.0),
            "h3, weight of int(e) in the critic r_e (paper: 2)",
            |p| p.h3_per_s
        ),
    ]);
    for (level, node) in LEVEL_NAMES.iter().enumerate() {
        t.push(real!(
            P,
            format!("controller.k_e.{node}"),
            PER_MM2,
            (0.0, 1.0e4),
            K_E_DOC,
            |p| p.k_e_per_mm2[level]
        ));
    }
    t.extend([
        real!(
            P,
            "controller.k_alpha",
            units::ONE,
            (0.0, 1000.0),
            "k_alpha, weight of the activation cost E_alpha = k_alpha alpha^2 / 2 of Eq. 5 (paper: 0.2)",
            |p| p.k_alpha
        ),
        real!(
            P,
            "controller.eta",
            units::PER_S,
            (0.0, 1.0e6),
            "eta, learning rate of the weight rule dw/dt = -eta dE/dw, Eq. 7/10 in continuous time (decided)",
            |p| p.eta_per_s
        ),
        real!(
            P,
            "controller.error_scale",
            units::MM,
            (1.0e-6, 1.0e3),
            "e_s, the error e maps to the network input clip(e / e_s, -1, 1) (decided)",
            |p| p.error_scale_mm
        ),
        real!(
            P,
            "controller.error_rate_scale",
            units::MM_PER_S,
            (1.0e-6, 1.0e6),
            "de/dt scale: the error rate maps to the network input clip(de/dt / scale, -1, 1) (decided)",
            |p| p.error_rate_scale_mm_per_s
        ),
        real!(
            P,
            "controller.critic_error_limit",
            units::MM,
            (1.0e-6, 1.0e3),
            "e_c, the critic r_e = h1 e + h2 de/dt + h3 int(e) and its integral see e clipped to +-e_c and de/dt clipped to +-error_rate_scale, so one sample with a large error (e.g. connectors starting at 0.0) cannot make a large weight step (decided 0.5: above the closed-loop transients, no co-activation after a zero-input first step)",
            |p| p.critic_error_limit_mm
        ),
        Parameter::count(
            "controller.membership_count",
            (2, 15),
            "n, Gaussian membership functions per network input, centres evenly on [-1, 1]; n x n rules (decided 2: centres -1 and +1, four rules that all fire at the target)",
            |p: &P| p.membership_count,
            |p, n| p.membership_count = n,
        ),
        real!(
            P,
            "controller.membership_width",
            units::ONE,
            (0.01, 10.0),
            "sigma, standard deviation of the Gaussian membership functions on the normalised inputs (decided 0.2 with n = 2: every rule fires at the target, so weights learned in the transient unlearn there)",
            |p| p.membership_width
        ),
    ]);
    for (muscle, name) in MUSCLE_NAMES.iter().enumerate() {
        t.push(
            real!(
                P,
                format!("controller.{name}.initial_activation"),
                units::ONE,
                (0.0, 1.0),
                "pre-activation: the activation the muscle starts at (every rule weight starts there; the firing strengths sum to 1); fixed, default 0 (the paper: zero initial activation)",
                |p| p.initial_activation[muscle]
            )
            .fixed(),
        );
    }
    t
}

impl NeuroFuzzyParams {
    /// Number of rules (weights) per muscle, n².
    pub fn rule_count(&self) -> usize {
        self.membership_count * self.membership_count
    }
}

impl Parameters for NeuroFuzzyParams {
    fn table() -> &'static [Parameter<Self>] {
        static TABLE: OnceLock<Vec<Parameter<NeuroFuzzyParams>>> = OnceLock::new();
        TABLE.get_or_init(table)
    }
}

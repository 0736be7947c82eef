//! The critics of the paper's Fig. 2 and the cost of Eq. 5.

/// The error signals of one node: e = Z_target − Z (mm), ė = −Ż (mm/s) (the target is constant).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorSignals {
    /// e (mm).
    pub error_mm: f64,
    /// ė (mm/s).
    pub error_rate_mm_per_s: f64,
}

impl ErrorSignals {
    /// The error signals for target `target_z_mm` (mm), position `z_mm` (mm) and velocity `z_dot_mm_per_s` (mm/s).
    pub fn new(target_z_mm: f64, z_mm: f64, z_dot_mm_per_s: f64) -> Self {
        ErrorSignals {
            error_mm: target_z_mm - z_mm,
            error_rate_mm_per_s: -z_dot_mm_per_s,
        }
    }

    /// The signals the critic sees (decided): e clipped to ±`error_limit_mm` (e_c, mm) and ė to
    /// ±`error_rate_scale_mm_per_s` (ė_s, the network's rate scale, mm/s). One sample with a large error
    /// (e.g. a master that starts every connector at 0.0) then moves the weights by at most
    /// η k_e h1 (h1 e_c + h2 ė_s + h3 |∫ē|) φ per second instead of a rate proportional to the raw error.
    pub fn saturated(&self, error_limit_mm: f64, error_rate_scale_mm_per_s: f64) -> Self {
        ErrorSignals {
            error_mm: self.error_mm.clamp(-error_limit_mm, error_limit_mm),
            error_rate_mm_per_s: self
                .error_rate_mm_per_s
                .clamp(-error_rate_scale_mm_per_s, error_rate_scale_mm_per_s),
        }
    }
}

/// Weights of the critic r_e = h1 e + h2 ė + h3 ∫e (the controller passes the saturated signals).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CriticGains {
    /// h1 (1).
    pub h1: f64,
    /// h2 (s).
    pub h2_s: f64,
    /// h3 (1/s).
    pub h3_per_s: f64,
}

impl CriticGains {
    /// Critic C1: r_e = h1 e + h2 ė + h3 ∫e (mm), for the signals `s` and the error integral
    /// `error_integral_mm_s` (mm·s).
    pub fn error_critic(&self, s: &ErrorSignals, error_integral_mm_s: f64) -> f64 {
        self.h1 * s.error_mm
            + self.h2_s * s.error_rate_mm_per_s
            + self.h3_per_s * error_integral_mm_s
    }
}

/// Critic C2: r_α = |α| (1).
pub fn activation_critic(activation: f64) -> f64 {
    activation.abs()
}

/// The cost of Eq. 5, E = ½ k_e r_e² + ½ k_α r_α² (1), for k_e (1/mm²), r_e (mm), k_α (1) and α (1).
pub fn cost(k_e_per_mm2: f64, r_e_mm: f64, k_alpha: f64, activation: f64) -> f64 {
    let r_alpha = activation_critic(activation);
    0.5 * k_e_per_mm2 * r_e_mm * r_e_mm + 0.5 * k_alpha * r_alpha * r_alpha
}

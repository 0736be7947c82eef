//! Shared helpers of the core tests: a small deterministic random generator and random states.
#![allow(dead_code)]

use fmu_controller::neuro_fuzzy::NeuroFuzzyState;
use fmu_controller::{Measurement, NeuroFuzzyController};

/// SplitMix64: a tiny deterministic generator, so that "random states" are reproducible.
pub struct Rng(pub u64);

impl Rng {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A random measurement: Z within ±3 mm of Table 2 (so that some errors saturate ê at e_s = 2 mm),
/// Ż within ±30 mm/s (some saturate ė̂ at 20 mm/s).
pub fn random_measurement(rng: &mut Rng) -> Measurement {
    let target = fmu_controller::names::TABLE2_TARGET_Z_MM;
    Measurement {
        z_mm: std::array::from_fn(|l| target[l] + rng.uniform(-3.0, 3.0)),
        z_dot_mm_per_s: std::array::from_fn(|_| rng.uniform(-30.0, 30.0)),
    }
}

/// Gives `c` random weights in [lo, hi] and random integrals in ±1 mm·s.
pub fn randomise_state(c: &mut NeuroFuzzyController, rng: &mut Rng, lo: f64, hi: f64) {
    let mut state: NeuroFuzzyState = c.state().clone();
    for m in &mut state.muscles {
        for w in &mut m.weights {
            *w = rng.uniform(lo, hi);
        }
        m.error_integral_mm_s = rng.uniform(-1.0, 1.0);
    }
    c.set_state(state).expect("random state in range");
}

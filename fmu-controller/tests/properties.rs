//! Invariants under random inputs: weights and activations stay in [0, 1], the PID never co-activates.

use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::{
    Controller, Measurement, NeuroFuzzyController, NeuroFuzzyParams, PidController, PidParams,
};
use proptest::prelude::*;

/// Measurements from far off target (±50 mm, ±500 mm/s) to on target, and steps from 1 µs to 1 s.
fn measurement_and_step() -> impl Strategy<Value = (Measurement, f64)> {
    (
        prop::array::uniform5(-50.0f64..50.0),
        prop::array::uniform5(-500.0f64..500.0),
        1e-6f64..1.0,
    )
        .prop_map(|(dz, z_dot, h)| {
            let z = std::array::from_fn(|l| TABLE2_TARGET_Z_MM[l] + dz[l]);
            (
                Measurement {
                    z_mm: z,
                    z_dot_mm_per_s: z_dot,
                },
                h,
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn neuro_fuzzy_weights_and_activations_stay_in_unit_interval(
        steps in prop::collection::vec(measurement_and_step(), 1..60),
        eta in 0.0f64..100.0,
        k_alpha in 0.0f64..2.0,
        width in 0.05f64..2.0,
    ) {
        let params = NeuroFuzzyParams { eta_per_s: eta, k_alpha, membership_width: width, ..Default::default() };
        let mut c = NeuroFuzzyController::new(params).unwrap();
        for (m, h) in &steps {
            let a = c.activations(m).unwrap();
            prop_assert!(a.iter().all(|x| (0.0..=1.0).contains(x)), "activations {:?}", a);
            c.step(m, *h).unwrap();
            for unit in &c.state().muscles {
                prop_assert!(unit.weights.iter().all(|w| (0.0..=1.0).contains(w)));
            }
        }
    }

    #[test]
    fn pid_activations_stay_in_unit_interval_and_never_co_activate(
        steps in prop::collection::vec(measurement_and_step(), 1..60),
        kp in 0.0f64..10.0, ki in 0.0f64..50.0, kd in 0.0f64..1.0,
    ) {
        let params = PidParams { kp_per_mm: [kp; 5], ki_per_mm_s: [ki; 5], kd_s_per_mm: [kd; 5], ..Default::default() };
        let mut c = PidController::new(params).unwrap();
        for (m, h) in &steps {
            let a = c.activations(m).unwrap();
            prop_assert!(a.iter().all(|x| (0.0..=1.0).contains(x)), "activations {:?}", a);
            for level in 0..5 {
                prop_assert!(a[2 * level] == 0.0 || a[2 * level + 1] == 0.0, "level {} co-activates", level);
            }
            c.step(m, *h).unwrap();
        }
    }
}

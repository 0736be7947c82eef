//! Follower-load equilibrium (Patwardhan's premise) against the model spec's figures.

use fmu_plant::PlantParams;
use fmu_plant::statics;

#[test]
fn l1_l2_compression_matches_the_model_spec() {
    // Model spec: with the published geometry, L1-L2 compression ~158 N in case 3 and ~228 N in
    // case 4 (Patwardhan published 175 and 423). 0.5 N covers the spec's rounding to 1 N.
    let c3 = statics::follower_load(&PlantParams::case(3).unwrap()).unwrap();
    let c4 = statics::follower_load(&PlantParams::case(4).unwrap()).unwrap();
    assert!(
        (c3.segments[0].compression_n - 158.0).abs() < 0.5,
        "{:?}",
        c3.segments
    );
    assert!(
        (c4.segments[0].compression_n - 228.0).abs() < 0.5,
        "{:?}",
        c4.segments
    );
}

#[test]
fn every_case_has_no_shear_and_one_muscle_per_level() {
    for case in 1..=5 {
        let s = statics::follower_load(&PlantParams::case(case).unwrap()).unwrap();
        for seg in &s.segments {
            // Zero by construction; 1e-9 N allows rounding on O(1e3) N.
            assert!(seg.shear_n.abs() < 1e-9, "case {case}: {seg:?}");
            assert!(seg.follower_angle_deg.abs() < 1e-9);
            assert!(seg.compression_n > 0.0);
            // Loads and muscles act at the nodes only, so a resultant along every chord passes
            // through every lower node: the moment vanishes too (an identity; checks the sums).
            assert!(seg.moment_nmm.abs() < 1e-6, "case {case}: {seg:?}");
        }
        for level in 0..5 {
            let active = s.activation[2 * level..2 * level + 2]
                .iter()
                .filter(|&&a| a > 0.0)
                .count();
            assert!(active <= 1, "case {case} level {level}: {:?}", s.activation);
        }
        // Compression grows downward: every level adds load and a tensile muscle.
        assert!(
            s.segments
                .windows(2)
                .all(|w| w[1].compression_n > w[0].compression_n)
        );
    }
}

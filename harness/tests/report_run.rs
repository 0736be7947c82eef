//! The statics part of the reproduction on the real plant: every analysis that needs no FMU.

use harness::report::data::Reproduction;
use harness::report::run::{MESH_REFINEMENT, run_statics};
use harness::report::write_report;

#[test]
fn statics_fill_cases_variations_and_decisions() {
    let mut rep = Reproduction::default();
    run_statics(&mut rep);
    assert_eq!(
        rep.statics.iter().map(|s| s.case).collect::<Vec<_>>(),
        [1, 2, 3, 4, 5]
    );
    for s in &rep.statics {
        let si = s
            .static_inverse
            .as_ref()
            .unwrap_or_else(|e| panic!("case {}: {e}", s.case));
        // The static inverse holds every node at its Table 2 Z; 1e-6 mm is far below anything the
        // report prints (it prints 0.01 mm at best) yet well above the solver's tolerance.
        let z = [10.0, 6.2, 3.0, 1.7, 0.4];
        for (a, b) in si.node_z_mm.iter().zip(z) {
            assert!((a - b).abs() < 1e-6, "case {}: z {a} vs {b}", s.case);
        }
        assert!(s.follower_load.is_ok(), "case {}", s.case);
        let st = s.stability.as_ref().unwrap();
        assert_eq!(
            st.negative_count,
            st.eigenvalues.iter().filter(|v| **v < 0.0).count()
        );
    }
    // Model spec: the follower load on the published geometry gives 158 N (not Patwardhan's 175 N)
    // at L1-L2 in case 3 and 228 N (not 423 N) in case 4; the spec rounds to 1 N.
    let fl = |c: usize| {
        rep.statics[c - 1]
            .follower_load
            .as_ref()
            .unwrap()
            .compression_n[0]
    };
    assert!((fl(3) - 158.0).abs() < 1.0, "case 3 FL L1-L2 {}", fl(3));
    assert!((fl(4) - 228.0).abs() < 1.0, "case 4 FL L1-L2 {}", fl(4));
    assert_eq!(rep.mesh_refinement.len(), MESH_REFINEMENT.len());
    assert_eq!(rep.passive.len(), 2);
    assert_eq!(
        rep.mesh_refinement.iter().filter(|v| v.is_default).count(),
        1
    );
    assert!(
        rep.decisions
            .iter()
            .any(|d| d.name == "ei_nmm2" && d.unit == "N·mm²")
    );
    // SPINE_REPORT_KEEP=/some/dir keeps the statics-only report for looking at.
    let tmp = tempfile::tempdir().unwrap();
    let dir = std::env::var_os("SPINE_REPORT_KEEP").map_or_else(
        || tmp.path().to_path_buf(),
        |d| std::path::Path::new(&d).join("statics"),
    );
    let written = write_report(&rep, &dir).unwrap();
    let md = std::fs::read_to_string(written.report).unwrap();
    assert!(md.contains("| elements_per_segment | source |"));
}

//! `spine-cosim statics`, run as the real binary: JSON output, tables, help and bad input.

use std::process::{Command, Output};

use harness::summary::{CaseSummary, Source};

fn spine_cosim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(args)
        .output()
        .expect("spine-cosim runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A bad command line must fail with one readable line on stderr and no panic.
fn assert_one_line_error(out: &Output, mentions: &str) {
    assert_eq!(
        out.status.code(),
        Some(1),
        "must fail with exit code 1: {out:?}"
    );
    let err = stderr(out);
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err:?}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains(mentions), "{err:?} should mention {mentions}");
    assert!(out.stdout.is_empty(), "nothing on stdout");
}

#[test]
fn static_inverse_json_parses_and_follows_the_schema() {
    let out = spine_cosim(&["statics", "--case", "3", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    let s: CaseSummary = serde_json::from_str(&text).unwrap();
    assert_eq!(s.case, 3);
    assert_eq!(s.source, Source::StaticInverse);
    assert_eq!(s.muscles.len(), 10);
    assert_eq!(s.muscles[0].name, "L1_left");
    assert_eq!(s.segments.len(), 5);
    assert_eq!(s.segments[4].name, "L5-S1");
    assert_eq!(s.nodes.len(), 5);
    // Statics omit the run-only fields (documented decision).
    assert!(!text.contains("max_abs_error") && !text.contains("\"time\""));
    // The static inverse holds the Table 2 Z of L1 (10.0 mm) and is in equilibrium.
    assert!((s.nodes[0].z - 10.0).abs() < 1e-9, "{:?}", s.nodes[0]);
    assert!(s.residual.unwrap() <= 1e-8);
    let stability = s.stability.unwrap();
    assert_eq!(
        stability.negative_count,
        stability.eigenvalues.iter().filter(|&&l| l < 0.0).count()
    );
}

#[test]
fn follower_load_json_gives_the_model_spec_compression() {
    let out = spine_cosim(&[
        "statics",
        "--case",
        "4",
        "--json",
        "--method",
        "follower-load",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let s: CaseSummary = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s.source, Source::FollowerLoad);
    // Model spec: ~228 N at L1-L2 in case 4; 0.5 N covers its rounding.
    assert!(
        (s.segments[0].compression - 228.0).abs() < 0.5,
        "{:?}",
        s.segments[0]
    );
    assert!(s.residual.is_none() && s.stability.is_none());
}

#[test]
fn tables_without_json_name_every_muscle_and_segment() {
    let out = spine_cosim(&[
        "statics",
        "--case",
        "1",
        "--passive",
        "--elements-per-segment",
        "2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    for name in [
        "L1_left",
        "L5_right",
        "L1-L2",
        "L5-S1",
        "negative eigenvalue",
    ] {
        assert!(text.contains(name), "{name} missing in\n{text}");
    }
    assert!(text.contains("passive force on"), "{text}");
}

#[test]
fn bad_case_is_one_readable_line_and_a_failure() {
    for case in ["0", "6"] {
        let out = spine_cosim(&["statics", "--case", case]);
        assert_one_line_error(&out, "case");
    }
    let out = spine_cosim(&["statics", "--case", "three"]);
    assert_one_line_error(&out, "--case");
}

#[test]
fn zero_elements_per_segment_is_one_readable_line_and_a_failure() {
    let out = spine_cosim(&["statics", "--case", "2", "--elements-per-segment", "0"]);
    assert_one_line_error(&out, "elements_per_segment");
}

#[test]
fn help_is_available_everywhere() {
    for args in [
        &["--help"][..],
        &["statics", "--help"][..],
        &["help", "statics"][..],
    ] {
        let out = spine_cosim(args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("Usage"), "{args:?}: {text}");
    }
    let out = spine_cosim(&["statics", "--help"]);
    let text = String::from_utf8(out.stdout).unwrap();
    for flag in [
        "--case",
        "--json",
        "--passive",
        "--elements-per-segment",
        "--method",
    ] {
        assert!(text.contains(flag), "{flag} in {text}");
    }
}

#[test]
fn set_and_target_offsets_change_the_plant_and_the_posture_held() {
    let nominal: CaseSummary =
        serde_json::from_slice(&spine_cosim(&["statics", "--case", "3", "--json"]).stdout).unwrap();
    let out = spine_cosim(&[
        "statics",
        "--case",
        "3",
        "--json",
        "--set",
        "plant.beam.EI=2.2e6",
        "--set",
        "controller.target.L2.z=6.3",
        "--target-offset",
        "L2=0.05",
        "--target-offset",
        "L5=-0.2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let s: CaseSummary = serde_json::from_slice(&out.stdout).unwrap();
    // Held at the targets (Table 2 but L2 and L5); x0 + u rounds at 1e-15 of 10 mm.
    for (node, z) in s.nodes.iter().zip([10.0, 6.35, 3.0, 1.7, 0.2]) {
        assert!((node.z - z).abs() < 1e-9, "{node:?} should be at {z} mm");
    }
    assert!(s.residual.unwrap() <= 1e-8);
    assert!((s.segments[4].compression - nominal.segments[4].compression).abs() > 1.0);
}

#[test]
fn bad_overrides_are_one_readable_line_and_a_failure() {
    for (args, mentions) in [
        (&["--set", "plant.beam.EJ=1"][..], "beam.EJ"),
        (&["--set", "plant.beam.EI=-1"][..], "ei_nmm2"),
        (
            &["--set", "controller.controller.eta=2"][..],
            "targets only",
        ),
        (&["--target-offset", "L7=0.1"][..], "L7"),
        (
            &["--target-offset", "L1=0.1", "--method", "follower-load"][..],
            "follower-load",
        ),
    ] {
        let mut full = vec!["statics", "--case", "1"];
        full.extend_from_slice(args);
        assert_one_line_error(&spine_cosim(&full), mentions);
    }
}

//! `spine-cosim reproduce` as a user runs it (the real binary): without FMUs it runs the statics
//! only and says so; with the packaged FMUs it runs every experiment, and its verdicts are those
//! of the checked-in `results/summary.json`. The long campaigns' sections are read from the
//! directories given.

use std::path::PathBuf;
use std::process::Command;

use harness::report::figures::FIGURES;
use test_support::{dist, repo_root};

#[test]
fn reproduce_without_fmus_writes_the_statics_report_and_says_what_did_not_run() {
    let out = tempfile::tempdir().unwrap();
    let dist = out.path().join("no-fmus-here");
    let run = Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(["reproduce", "--out"])
        .arg(out.path())
        .arg("--dist")
        .arg(&dist)
        .arg("--envelope")
        .arg(repo_root().join("results/envelope"))
        .arg("--studies")
        .arg(out.path().join("no-studies-here"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(stdout.contains("report:"), "{stdout}");
    assert!(
        stdout.contains("FAIL steady_error: no controlled run completed"),
        "{stdout}"
    );
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    assert!(
        md.contains("co-simulations not run: missing"),
        "provenance names the missing FMUs"
    );
    assert!(
        md.contains("| 1 | NeuroFuzzyController | jacobi | "),
        "the envelope campaign's tables are read from --envelope"
    );
    assert!(
        md.contains("no-studies-here/report.md` is missing (run `cargo xtask study`)"),
        "a missing studies directory is one line"
    );
    assert!(out.path().join("summary.json").is_file());
    assert!(
        out.path().join("fig4-muscle-forces.png").is_file(),
        "statics alone draw Fig. 4"
    );
}

#[test]
fn a_malformed_plant_parameter_is_refused_with_the_expected_form() {
    let run = Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(["reproduce", "--plant-param", "mass.vertebra"])
        .output()
        .unwrap();
    assert!(!run.status.success());
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("NAME=VALUE"), "{stderr}");
}

/// Each verdict of a summary.json as (id, status, measured).
fn verdicts(summary: &serde_json::Value) -> Vec<(String, String, String)> {
    summary["verdicts"]
        .as_array()
        .expect("summary.json has verdicts")
        .iter()
        .map(|v| {
            let field = |name: &str| v[name].as_str().unwrap_or_default().to_string();
            (field("id"), field("status"), field("measured"))
        })
        .collect()
}

#[test]
fn reproduce_with_the_fmus_runs_every_experiment_and_matches_the_checked_in_results() {
    let Some(plant) = dist::fmu("SpinePlant") else {
        return;
    };
    if dist::fmu("NeuroFuzzyController").is_none() || dist::fmu("PidController").is_none() {
        return;
    }
    // The release build when `cargo xtask test` made one (seconds instead of minutes).
    let binary = std::env::var_os("SPINE_COSIM")
        .map_or_else(|| env!("CARGO_BIN_EXE_spine-cosim").into(), PathBuf::from);
    let out = tempfile::tempdir().unwrap();
    let run = Command::new(binary)
        .args(["reproduce", "--out"])
        .arg(out.path())
        .arg("--dist")
        .arg(plant.parent().unwrap())
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    for absent in ["not run", "could not run", "co-simulations not run"] {
        assert!(!md.contains(absent), "report.md says {absent:?}");
    }
    for figure in FIGURES {
        assert!(
            out.path().join(figure.file).is_file(),
            "{} was not drawn",
            figure.file
        );
    }
    let read = |path: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    };
    let summary = read(&out.path().join("summary.json"));
    assert_eq!(summary["cases"].as_array().map(Vec::len), Some(5));
    assert_eq!(summary["missing"], serde_json::json!([]));
    // The claims and their measured values (rounded as the report prints them) are those of
    // the checked-in reproduction: a change that moves a result must regenerate results/.
    let checked_in = read(&repo_root().join("results/summary.json"));
    assert_eq!(verdicts(&summary), verdicts(&checked_in));
}

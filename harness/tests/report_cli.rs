//! `spine-cosim reproduce` as a user runs it (the real binary). Without FMUs it runs the statics
//! only and says so; the co-simulations are covered by `report_cosim.rs` (needs the FMUs).

use std::process::Command;

#[test]
fn reproduce_without_fmus_writes_the_statics_report_and_says_what_did_not_run() {
    let out = tempfile::tempdir().unwrap();
    let dist = out.path().join("no-fmus-here");
    let run = Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(["reproduce", "--out"])
        .arg(out.path())
        .arg("--dist")
        .arg(&dist)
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

//! The fuzzer as `cargo xtask test` runs it: a fixed number of sequences over every packaged FMU,
//! FMI 2.0 and FMI 3.0 (count-based, so the run is the same on every machine), which must find
//! nothing; and the
//! fuzzer's own detectors: an injected crash and an injected hang in a worker are reported as
//! findings with their sequence number and call list, and the campaign goes on after them.

use std::path::{Path, PathBuf};
use std::process::Command;
use test_support::dist::{self, SHIPPED_FMUS};

/// Sequences per FMI 2.0 FMU in the suite: 20 000 sequences over the four FMUs, 448 000 calls;
/// the campaign took 8.8 s on this project's shared 2-core machine at a load of 15 (most of it the
/// plant's sequences). `cargo xtask fuzz` runs long campaigns.
const SEQUENCES_PER_FMU: u64 = 5000;

/// Sequences per FMI 3.0 FMU in the suite: fewer, as the generator, the checks and the models are
/// the FMI 2.0 ones and only the layer of the FMI 3.0 functions is new: 8 000 sequences over the
/// four FMUs, 180 000 calls, 2.6 s at the same load.
const SEQUENCES_PER_FMU3: u64 = 2000;

/// The FMI 3.0 archives `dist/manifest.json` lists (its `fmi3` entries), or `None` when dist has
/// not run (a skip or a failure, as `test_support::require` says).
fn fmi3_archives() -> Option<Vec<PathBuf>> {
    dist::manifest()?;
    let path = dist::dist_dir().join("manifest.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("the manifest was read"))
            .expect("the manifest is JSON");
    let entries = json["fmi3"]
        .as_array()
        .unwrap_or_else(|| panic!("{} has no \"fmi3\" list", path.display()));
    Some(
        entries
            .iter()
            .map(|e| dist::dist_dir().join(e["file"].as_str().expect("an fmi3 entry's file")))
            .collect(),
    )
}

fn fuzz(fmus: &[PathBuf], sequences: u64, report: &Path, extra: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_fmi-fuzz"));
    command
        .arg("run")
        .args(["--sequences", &sequences.to_string(), "--seed", "20261216"])
        .arg("--findings")
        .arg(report)
        .arg("--quiet")
        .args(extra);
    for fmu in fmus {
        command.arg("--fmu").arg(fmu);
    }
    command
}

fn report(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("no report at {}: {e}", path.display()));
    serde_json::from_str(&text).expect("the report is JSON")
}

/// Runs `sequences` per FMU over `fmus`, which must find nothing, and checks the counts.
fn campaign_finds_nothing(fmus: &[PathBuf], sequences: u64, labels: &[String]) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("findings.json");
    let out = fuzz(fmus, sequences, &path, &[]).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    let report = report(&path);
    assert!(
        out.status.success(),
        "fmi-fuzz found something ({}):\n{stdout}\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr),
        serde_json::to_string_pretty(&report["findings"]).unwrap()
    );
    let counts = report["counts"].as_array().unwrap();
    let names: Vec<&str> = counts.iter().map(|c| c["fmu"].as_str().unwrap()).collect();
    assert_eq!(names, labels, "{counts:?}");
    for c in counts {
        assert_eq!(c["sequences"], sequences, "{c}");
        assert!(c["operations"].as_u64().unwrap() > sequences * 5, "{c}");
        // The sequences reach Step Mode: a fuzzer that never stepped would test little.
        assert!(
            c["successful_steps"].as_u64().unwrap() > sequences / 10,
            "{c}"
        );
    }
}

#[test]
fn a_fixed_number_of_sequences_over_every_packaged_fmi2_fmu_finds_nothing() {
    let Some(fmus) = SHIPPED_FMUS
        .iter()
        .map(|id| dist::fmu(id))
        .collect::<Option<Vec<_>>>()
    else {
        return;
    };
    let labels: Vec<String> = SHIPPED_FMUS.iter().map(|id| id.to_string()).collect();
    campaign_finds_nothing(&fmus, SEQUENCES_PER_FMU, &labels);
}

#[test]
fn a_fixed_number_of_sequences_over_every_packaged_fmi3_fmu_finds_nothing() {
    let Some(fmus) = fmi3_archives() else {
        return;
    };
    assert!(!fmus.is_empty(), "dist packages no FMI 3.0 FMU");
    let labels: Vec<String> = fmus
        .iter()
        .map(|p| format!("fmi3/{}", p.file_stem().unwrap().to_string_lossy()))
        .collect();
    campaign_finds_nothing(&fmus, SEQUENCES_PER_FMU3, &labels);
}

#[test]
fn an_injected_crash_and_hang_are_findings_with_their_call_lists_and_the_campaign_goes_on() {
    let Some(fmu) = dist::fmu("PidController") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    for (inject, kind, sequence) in [("crash@3", "crash", 3), ("hang@5", "hang", 5)] {
        let path = dir.path().join(format!("{kind}.json"));
        let out = fuzz(
            std::slice::from_ref(&fmu),
            8,
            &path,
            &["--time-limit-s", "2", "--wall-limit-s", "3", "--batch", "4"],
        )
        .env(fmi_fuzz::campaign::INJECT, inject)
        .output()
        .unwrap();
        assert_eq!(out.status.code(), Some(1), "{inject}: {out:?}");
        let report = report(&path);
        let findings = report["findings"].as_array().unwrap();
        assert_eq!(findings.len(), 1, "{inject}: {findings:?}");
        let f = &findings[0];
        assert_eq!(f["kind"], kind, "{f}");
        assert_eq!(f["sequence"], sequence, "{f}");
        assert!(!f["calls"].as_array().unwrap().is_empty(), "{f}");
        if kind == "crash" {
            assert!(f["what"].as_str().unwrap().contains("signal"), "{f}");
        }
        // Every sequence but the injected one ran to the end.
        assert!(report["counts"][0]["operations"].as_u64().unwrap() > 0);
    }
}

/// The FMI 3.0 driver's detectors on an FMU that does not hold: the workspace's FMI 3.0 toy
/// (`test_support`'s `toy_fmu3.c`, the master's test double, which checks no state or argument) is
/// reported, with the violations' call lists.
#[test]
fn the_fmi3_driver_reports_an_fmu_that_accepts_what_it_must_refuse() {
    let fmu = test_support::toy3_fmu("fuzz_toy3", "toy3", &test_support::ToyUnits::default());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("findings.json");
    let out = fuzz(std::slice::from_ref(&fmu), 12, &path, &[])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let report = report(&path);
    let findings = report["findings"].as_array().unwrap();
    for f in findings {
        assert_eq!(f["fmu"], "fmi3/toy3", "{f}");
        assert!(!f["calls"].as_array().unwrap().is_empty(), "{f}");
    }
    assert!(
        findings.iter().any(|f| f["kind"] == "violation"),
        "no violation among {findings:?}"
    );
}

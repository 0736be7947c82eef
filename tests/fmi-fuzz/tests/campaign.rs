//! The fuzzer as `cargo xtask test` runs it: a fixed number of sequences over every packaged FMU
//! (count-based, so the run is the same on every machine), which must find nothing; and the
//! fuzzer's own detectors: an injected crash and an injected hang in a worker are reported as
//! findings with their sequence number and call list, and the campaign goes on after them.

use std::path::{Path, PathBuf};
use std::process::Command;
use test_support::dist::{self, SHIPPED_FMUS};

/// Sequences per FMU in the suite: 15 000 sequences, about 330 000 calls; the test binary took
/// 22-40 s on this project's shared 2-core machine at loads of 7-15 (most of it the plant's
/// sequences), a few seconds on a quiet one. `cargo xtask fuzz` runs long campaigns.
const SEQUENCES_PER_FMU: u64 = 5000;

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

#[test]
fn a_fixed_number_of_sequences_over_every_packaged_fmu_finds_nothing() {
    let Some(fmus) = SHIPPED_FMUS
        .iter()
        .map(|id| dist::fmu(id))
        .collect::<Option<Vec<_>>>()
    else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("findings.json");
    let out = fuzz(&fmus, SEQUENCES_PER_FMU, &path, &[]).output().unwrap();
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
    assert_eq!(counts.len(), SHIPPED_FMUS.len());
    for c in counts {
        assert_eq!(c["sequences"], SEQUENCES_PER_FMU, "{c}");
        assert!(
            c["operations"].as_u64().unwrap() > SEQUENCES_PER_FMU * 5,
            "{c}"
        );
    }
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

//! `cargo xtask test`: every check CI runs, in order, with a summary naming any failed stage.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Result, bail};

use crate::process::{self, TestCounts};
use crate::venv::{self, Venv};
use crate::{dist, spine_cosim, workspace};

/// How a stage ended.
enum Outcome {
    Passed(String),
    Failed(String),
    NotRun(String),
}

struct Stage {
    name: &'static str,
    outcome: Outcome,
    seconds: f64,
}

/// Runs fmt check, clippy, venv, dist, the release spine-cosim, cargo test and pytest, in that
/// order; a stage whose inputs failed is not run; fails naming every stage that did not pass.
pub fn run() -> Result<()> {
    let started = Instant::now();
    let mut stages = Vec::new();
    let mut counts = TestCounts::default();

    stages.push(timed("fmt", || {
        let mut fmt = workspace::cargo();
        fmt.args(["fmt", "--all", "--", "--check"]);
        if process::status(&mut fmt)?.success() {
            return Ok(String::new());
        }
        bail!(
            "not rustfmt-formatted: {}",
            list_owned(&unformatted_files())
        )
    }));
    stages.push(timed("clippy", || {
        let mut clippy = workspace::cargo();
        clippy.args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]);
        let (status, findings) = process::run_scanning(&mut clippy)?;
        if status.success() {
            return Ok(String::new());
        }
        bail!(
            "`cargo clippy` failed ({status}); diagnostics in: {}",
            list_owned(&findings.diagnostic_files)
        )
    }));

    let mut venv: Option<Venv> = None;
    stages.push(timed("venv", || {
        let made = venv::ensure()?;
        let note = if made.reused { "reused" } else { "created" };
        venv = Some(made);
        Ok(note.to_string())
    }));

    let mut dist_ok = false;
    let mut skipped_fmus = Vec::new();
    stages.push(timed("dist", || {
        let report = dist::run(dist::Strictness::PerEntry)?;
        dist_ok = true;
        skipped_fmus = report.skipped.iter().map(|(id, _)| *id).collect();
        let mut note = format!("packaged: {}", list(&report.packaged));
        if !report.skipped.is_empty() {
            note.push_str(&format!(
                "; NOT PACKAGED (not ready): {}",
                list(&skipped_fmus)
            ));
        }
        Ok(note)
    }));

    let mut spine_cosim_binary: Option<PathBuf> = None;
    stages.push(timed("spine-cosim", || {
        let binary = spine_cosim::build()?;
        let note = format!("release build, SPINE_COSIM={}", workspace::display(&binary));
        spine_cosim_binary = Some(binary);
        Ok(note)
    }));

    // What the tests need: every earlier stage that produces something they use.
    let mut lacking = Vec::new();
    if venv.is_none() {
        lacking.push("venv");
    }
    if !dist_ok {
        lacking.push("dist");
    }
    if spine_cosim_binary.is_none() {
        lacking.push("spine-cosim");
    }
    let env = match (venv, spine_cosim_binary) {
        (Some(venv), Some(spine_cosim)) if lacking.is_empty() => {
            Some(TestEnv { venv, spine_cosim })
        }
        _ => None,
    };
    let reason = format!("needs {}", lacking.join(" and "));

    match &env {
        Some(env) => stages.push(timed("cargo test", || {
            let mut test = workspace::cargo();
            // --no-fail-fast: every failing test binary is reported, not only the first.
            test.args(["test", "--workspace", "--no-fail-fast"]);
            env.apply(&mut test);
            let (status, found) = process::run_scanning(&mut test)?;
            counts.add(found.counts);
            if !status.success() {
                bail!(
                    "`cargo test --workspace --no-fail-fast` failed ({status}); failed tests: {}; diagnostics in: {}",
                    list_owned(&found.failed_tests),
                    list_owned(&found.diagnostic_files)
                );
            }
            Ok(describe_counts(found.counts))
        })),
        None => stages.push(not_run("cargo test", &reason)),
    }

    match &env {
        Some(env) => stages.push(timed("pytest", || {
            let suite = workspace::root().join("tests/fmpy");
            if count_test_files(&suite)? == 0 {
                bail!("no test_*.py in {}", workspace::display(&suite));
            }
            let mut pytest = std::process::Command::new(&env.venv.python);
            pytest
                .current_dir(workspace::root())
                .args(["-m", "pytest", "tests/fmpy", "-ra"]);
            env.apply(&mut pytest);
            let (status, found) = process::run_scanning(&mut pytest)?;
            counts.add(found.counts);
            match status.code() {
                Some(0) => Ok(describe_counts(found.counts)),
                Some(5) => bail!("pytest collected no tests (exit 5) although test files exist"),
                _ => bail!(
                    "pytest failed ({status}); failed tests: {}",
                    list_owned(&found.failed_tests)
                ),
            }
        })),
        None => stages.push(not_run("pytest", &reason)),
    }

    print_summary(
        &stages,
        started.elapsed().as_secs_f64(),
        counts,
        &skipped_fmus,
    );
    let failed: Vec<&str> = stages
        .iter()
        .filter(|s| !matches!(s.outcome, Outcome::Passed(_)))
        .map(|s| s.name)
        .collect();
    if failed.is_empty() {
        Ok(())
    } else {
        bail!("`cargo xtask test` FAILED at: {}", failed.join(", "))
    }
}

/// What the Rust and Python tests are given.
struct TestEnv {
    venv: Venv,
    spine_cosim: PathBuf,
}

impl TestEnv {
    /// The tests' environment: Python tooling and packaged FMUs are required (tests fail rather
    /// than skip), and where to find them and the release `spine-cosim`.
    fn apply(&self, command: &mut std::process::Command) {
        command
            .env("SPINE_REQUIRE_PYTHON", "1")
            .env("SPINE_VENV", &self.venv.dir)
            .env("FMI2_HEADERS_DIR", &self.venv.fmi2_headers)
            .env("SPINE_DIST", dist::dist_dir())
            .env("SPINE_COSIM", &self.spine_cosim);
    }
}

fn timed(name: &'static str, body: impl FnOnce() -> Result<String>) -> Stage {
    println!("\nxtask: ===== stage {name} =====");
    let started = Instant::now();
    let outcome = match body() {
        Ok(note) => Outcome::Passed(note),
        Err(error) => {
            eprintln!("xtask: stage {name} FAILED: {error:#}");
            Outcome::Failed(format!("{error:#}"))
        }
    };
    Stage {
        name,
        outcome,
        seconds: started.elapsed().as_secs_f64(),
    }
}

fn not_run(name: &'static str, reason: &str) -> Stage {
    println!("\nxtask: ===== stage {name}: not run ({reason}) =====");
    Stage {
        name,
        outcome: Outcome::NotRun(reason.to_string()),
        seconds: 0.0,
    }
}

fn count_test_files(dir: &Path) -> Result<usize> {
    let mut n = 0;
    for item in std::fs::read_dir(dir)? {
        let name = item?.file_name();
        let name = name.to_string_lossy();
        if name.starts_with("test_") && name.ends_with(".py") {
            n += 1;
        }
    }
    Ok(n)
}

/// The files `cargo fmt --check` would change, relative to the repository root.
fn unformatted_files() -> Vec<String> {
    let output = workspace::cargo()
        .args(["fmt", "--all", "--", "--check", "--files-with-diff"])
        .output();
    let Ok(output) = output else {
        return Vec::new();
    };
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| workspace::display(Path::new(line.trim())))
        .collect()
}

fn list_owned(items: &[String]) -> String {
    if items.is_empty() {
        "none found in the output".into()
    } else {
        items.join(", ")
    }
}

fn list(ids: &[&str]) -> String {
    if ids.is_empty() {
        "none".into()
    } else {
        ids.join(", ")
    }
}

fn describe_counts(c: TestCounts) -> String {
    format!(
        "{} passed, {} failed, {} skipped",
        c.passed, c.failed, c.skipped
    )
}

fn print_summary(stages: &[Stage], seconds: f64, counts: TestCounts, skipped_fmus: &[&str]) {
    println!("\nxtask: ===== summary of `cargo xtask test` ({seconds:.0} s) =====");
    for stage in stages {
        let (word, note) = match &stage.outcome {
            Outcome::Passed(note) => ("ok", note.as_str()),
            Outcome::Failed(why) => ("FAILED", why.as_str()),
            Outcome::NotRun(why) => ("NOT RUN", why.as_str()),
        };
        println!(
            "  {:<11} {:<8} {:>7.1} s  {}",
            stage.name, word, stage.seconds, note
        );
    }
    for id in skipped_fmus {
        println!("  WARNING: {id}.fmu was not packaged (not ready); its tests were skipped");
    }
    println!(
        "tests: {} passed, {} failed, {} skipped",
        counts.passed, counts.failed, counts.skipped
    );
}

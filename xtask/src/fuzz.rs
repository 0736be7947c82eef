//! `cargo xtask fuzz --sequences N [--seed S] [--jobs J] [--time-limit-s T]`: packages the FMUs
//! (dist), builds the fuzzer (package fmi-fuzz) in release, and runs a campaign of N sequences
//! over every packaged FMU, FMI 2.0 (`dist/<id>.fmu`) and FMI 3.0 (`dist/fmi3/<id>.fmu`), with a
//! progress bar on a terminal. The report (counts, and the seed and
//! call list of every finding) goes to `target/fuzz/findings.json`; a finding makes it fail.

use anyhow::{Context, Result, bail, ensure};

use crate::fmus::FMUS;
use crate::{dist, process, workspace};

/// Runs the campaign `args` describe.
pub fn run(args: &[&str]) -> Result<()> {
    let mut passed: Vec<String> = Vec::new();
    let mut sequences = None;
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        let mut value = |name: &str| -> Result<String> {
            rest.next()
                .map(|v| v.to_string())
                .with_context(|| format!("{name} needs a value"))
        };
        match *arg {
            "--sequences" => {
                let n = value("--sequences")?;
                n.parse::<u64>()
                    .with_context(|| format!("--sequences {n}: not a whole number"))?;
                sequences = Some(n);
            }
            flag @ ("--seed" | "--jobs" | "--time-limit-s" | "--wall-limit-s" | "--batch") => {
                let v = value(flag)?;
                passed.extend([flag.to_string(), v]);
            }
            other => bail!(
                "unknown argument {other}; usage: cargo xtask fuzz --sequences N [--seed S] [--jobs J] [--time-limit-s T] [--wall-limit-s W] [--batch B]"
            ),
        }
    }
    let sequences = sequences.context("--sequences N is required (sequences per FMU)")?;
    dist::run()?;
    let mut build = workspace::cargo();
    build.args([
        "build",
        "--release",
        "--package",
        "fmi-fuzz",
        "--bin",
        "fmi-fuzz",
    ]);
    process::run(&mut build)?;
    let target = workspace::target_dir()?;
    let binary = target.join("release/fmi-fuzz");
    ensure!(binary.is_file(), "the build left no {}", binary.display());
    let report = target.join("fuzz/findings.json");
    let mut fuzz = std::process::Command::new(&binary);
    fuzz.args(["run", "--sequences", &sequences])
        .args(&passed)
        .arg("--findings")
        .arg(&report);
    for fmu in FMUS {
        fuzz.arg("--fmu")
            .arg(dist::dist_dir().join(format!("{}.fmu", fmu.id)));
    }
    for fmu in FMUS.iter().filter(|fmu| fmu.fmi3.is_some()) {
        fuzz.arg("--fmu")
            .arg(dist::dist3_dir().join(format!("{}.fmu", fmu.id)));
    }
    let status = process::status(&mut fuzz)?;
    if !status.success() {
        bail!(
            "the fuzz campaign failed ({status}); seeds and call lists in {}",
            workspace::display(&report)
        );
    }
    Ok(())
}

//! `cargo xtask reproduce`: build everything, run the paper's experiments, write the report.
//!
//! When `spine-cosim` has its `reproduce` subcommand (issue 6) this only builds and calls it.
//! Until then it runs what exists (`spine-cosim statics --case N --json`, N = 1..5) and writes
//! `results/report.md` saying plainly which experiments are not implemented yet.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};
use serde_json::Value;

use crate::{dist, process, spine_cosim, workspace};

/// The paper's experiments (issue 6) that the fallback report lists as not implemented.
const EXPERIMENTS: &[&str] = &[
    "cases 1-5 with the NeuroFuzzyController (20 s, 1 ms steps)",
    "cases 1-5 with the PidController",
    "cases 1-5 uncontrolled (instability time and node)",
    "follower-load equilibrium and stability eigenvalues per case",
    "load sweep: case 2, P at L1 from 150 to 750 N",
    "perturbation of Fig. 7: +100 N at L1 for 0.5 s",
    "mesh refinement and passive force on/off for case 3",
    "figures (Figs. 3-7) and the verdict line of each claim",
];

/// Builds the FMUs and the CLI, runs the experiments, and prints where the report is.
pub fn run() -> Result<()> {
    let report = dist::run(dist::Strictness::PerEntry)?;
    let cli = spine_cosim::build()?;
    let results = workspace::root().join("results");
    std::fs::create_dir_all(&results).with_context(|| format!("creating {}", results.display()))?;
    let report_path = results.join("report.md");

    if spine_cosim::has_subcommand(&cli, "reproduce") {
        let mut reproduce = Command::new(&cli);
        reproduce
            .current_dir(workspace::root())
            .args(["reproduce", "--out"])
            .arg(&results);
        process::run(&mut reproduce)?;
        if !report_path.is_file() {
            bail!(
                "`spine-cosim reproduce` succeeded but wrote no {}",
                report_path.display()
            );
        }
        let summary = results.join("summary.json");
        if !summary.is_file() {
            eprintln!(
                "xtask: WARNING: `spine-cosim reproduce` wrote no {} (issue 6 asks for it)",
                summary.display()
            );
        }
    } else {
        let statics = if spine_cosim::has_subcommand(&cli, "statics") {
            Some(run_statics(&cli, &results)?)
        } else {
            None
        };
        let text = fallback_report(statics.as_deref(), &report.skipped);
        let temporary = results.join("report.md.tmp");
        std::fs::write(&temporary, text)
            .with_context(|| format!("writing {}", temporary.display()))?;
        std::fs::rename(&temporary, &report_path)
            .with_context(|| format!("writing {}", report_path.display()))?;
    }
    println!("xtask: report written to {}", report_path.display());
    Ok(())
}

/// Runs the static inverse of cases 1..5, keeps each JSON under `results/`, and returns them.
fn run_statics(cli: &Path, results: &Path) -> Result<Vec<Value>> {
    let mut all = Vec::new();
    for case in 1..=5 {
        let mut command = Command::new(cli);
        command.args(["statics", "--case", &case.to_string(), "--json"]);
        let shown = process::describe(&command);
        let output = command
            .output()
            .with_context(|| format!("could not start `{shown}`"))?;
        if !output.status.success() {
            let stderr = String::from_utf8_lossy(&output.stderr);
            let first = stderr.lines().next().unwrap_or("(no message)");
            bail!("`{shown}` failed ({}): {first}", output.status);
        }
        let json: Value = serde_json::from_slice(&output.stdout)
            .with_context(|| format!("`{shown}` did not print JSON"))?;
        let path: PathBuf = results.join(format!("statics-case-{case}.json"));
        std::fs::write(&path, serde_json::to_string_pretty(&json)? + "\n")
            .with_context(|| format!("writing {}", path.display()))?;
        all.push(json);
    }
    Ok(all)
}

/// The interim report: what ran, its tables, and what is not implemented yet.
fn fallback_report(statics: Option<&[Value]>, skipped: &[(&str, Vec<String>)]) -> String {
    let mut md = String::new();
    md.push_str("# Reproduction report (interim)\n\n");
    md.push_str(
        "`spine-cosim reproduce` does not exist yet, so `cargo xtask reproduce` ran only what \
         exists. This is NOT the full reproduction of the paper.\n\n",
    );
    md.push_str("## Not implemented yet\n\n");
    for experiment in EXPERIMENTS {
        let _ = writeln!(md, "- {experiment}");
    }
    if statics.is_none() {
        md.push_str("- static inverse of cases 1-5 (`spine-cosim statics` does not exist yet)\n");
    }
    for (id, missing) in skipped {
        let _ = writeln!(
            md,
            "- {id}.fmu is not packaged: missing {}",
            missing.join(" and ")
        );
    }
    if let Some(cases) = statics {
        md.push_str("\n## Static inverse, cases 1-5 (`spine-cosim statics --case N --json`)\n\n");
        md.push_str("Active muscle forces (N) and activations (1) that hold every node at its target Z; the raw JSON is in `results/statics-case-N.json`.\n\n");
        for json in cases {
            render_case(&mut md, json);
        }
    }
    md
}

fn render_case(md: &mut String, json: &Value) {
    let _ = writeln!(
        md,
        "### Case {} ({})\n",
        json["case"],
        json["source"].as_str().unwrap_or("?")
    );
    md.push_str("| muscle | force (N) | activation |\n|---|---:|---:|\n");
    for m in json["muscles"].as_array().into_iter().flatten() {
        let _ = writeln!(
            md,
            "| {} | {} | {} |",
            m["name"].as_str().unwrap_or("?"),
            number(&m["force"], 2),
            number(&m["activation"], 4)
        );
    }
    md.push_str(
        "\n| segment | compression (N) | shear (N) | follower angle (deg) |\n|---|---:|---:|---:|\n",
    );
    for s in json["segments"].as_array().into_iter().flatten() {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} |",
            s["name"].as_str().unwrap_or("?"),
            number(&s["compression"], 2),
            number(&s["shear"], 2),
            number(&s["follower_angle"], 3)
        );
    }
    md.push_str("\n| node | x (mm) | z (mm) |\n|---|---:|---:|\n");
    for n in json["nodes"].as_array().into_iter().flatten() {
        let _ = writeln!(
            md,
            "| {} | {} | {} |",
            n["name"].as_str().unwrap_or("?"),
            number(&n["x"], 3),
            number(&n["z"], 3)
        );
    }
    md.push('\n');
}

fn number(value: &Value, decimals: usize) -> String {
    value
        .as_f64()
        .map_or_else(|| "?".into(), |x| format!("{x:.decimals$}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fallback_report_says_what_is_missing_and_renders_statics() {
        let case: Value = serde_json::json!({
            "case": 3, "source": "static-inverse",
            "muscles": [{"name": "L1_left", "force": 51.0, "activation": 0.058}],
            "segments": [{"name": "L1-L2", "compression": 159.3, "shear": 0.5, "follower_angle": 0.2}],
            "nodes": [{"name": "L1", "x": 189.9, "z": 10.0}]
        });
        let text = fallback_report(Some(&[case]), &[("PidController", vec!["x".into()])]);
        assert!(text.contains("NOT the full reproduction"));
        assert!(text.contains("| L1_left | 51.00 | 0.0580 |"), "{text}");
        assert!(text.contains("| L1-L2 | 159.30 | 0.50 | 0.200 |"), "{text}");
        assert!(text.contains("PidController.fmu is not packaged"));
        let without = fallback_report(None, &[]);
        assert!(without.contains("`spine-cosim statics` does not exist yet"));
    }
}

//! `cargo xtask envelope [--order jacobi|gauss-seidel]`: the robustness envelope campaign (long,
//! not part of `reproduce`) into `results/envelope/`.
//!
//! Builds the FMUs and the release `spine-cosim`, runs `results/envelope/campaign.sh` (every
//! bound for cases 1-5 × both controllers) for each exchange order asked for (both by default),
//! the pre-activation sweep of both controllers (`preactivation.py`), and draws the campaign's
//! figure (`tables.py`). `spine-cosim reproduce` reads these files into the report.

use std::process::Command;

use anyhow::{Result, bail};

use crate::{dist, process, spine_cosim, venv, workspace};

/// The exchange orders of the campaign.
const ORDERS: [&str; 2] = ["jacobi", "gauss-seidel"];
/// The controllers whose pre-activation is swept.
const CONTROLLERS: [&str; 2] = ["NeuroFuzzyController", "PidController"];

/// Runs the campaign; `args` are the command's own arguments.
pub fn run(args: &[&str]) -> Result<()> {
    let orders: Vec<&str> = match args {
        [] => ORDERS.to_vec(),
        ["--order", order] if ORDERS.contains(order) => vec![*order],
        _ => bail!("envelope: unknown arguments {args:?} (allowed: --order jacobi|gauss-seidel)"),
    };
    let venv = venv::ensure()?;
    dist::run()?;
    let binary = spine_cosim::build()?;
    let root = workspace::root();
    for order in orders {
        let mut campaign = Command::new("sh");
        campaign
            .current_dir(&root)
            .env("SPINE_COSIM", &binary)
            .args(["results/envelope/campaign.sh", order]);
        process::run(&mut campaign)?;
    }
    for controller in CONTROLLERS {
        let mut sweep = Command::new(&venv.python);
        sweep
            .current_dir(&root)
            .arg("results/envelope/preactivation.py")
            .args(["--controller", controller, "--binary"])
            .arg(&binary);
        process::run(&mut sweep)?;
    }
    let mut figure = Command::new(&venv.python);
    figure.current_dir(&root).arg("results/envelope/tables.py");
    process::run(&mut figure)?;
    println!(
        "xtask: envelope campaign written to {}; `cargo xtask reproduce` puts it in the report",
        workspace::display(&root.join("results/envelope"))
    );
    Ok(())
}

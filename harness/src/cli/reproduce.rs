//! `spine-cosim reproduce`: every experiment of the paper, then `report.md`, `summary.json` and
//! the figures in the output directory.
//!
//! Runs the analyses that need no FMU (statics of cases 1-5 with stability eigenvalues, mesh
//! refinement and passive force of case 3), then, when the FMUs are in `--dist`, the
//! co-simulations (cases 1-5 with both controllers, uncontrolled runs, the case-2 load sweep, the
//! Fig. 7 perturbation). The long campaigns (the robustness envelope, the parameter studies) are
//! not run: their results are read from their directories into the report.

use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Context;
use clap::Args;

use crate::report::campaign::Campaigns;
use crate::report::cosim::{
    CosimSettings, DETAILED_RECORD_INTERVAL_S, FmuPaths, RECORD_INTERVAL_S, run_cosim, steps_per,
};
use crate::report::data::Reproduction;
use crate::report::{Status, run, write_report};

/// Arguments of `spine-cosim reproduce`.
#[derive(Args, Debug, Clone)]
pub struct ReproduceArgs {
    /// Output directory for report.md, summary.json and the PNG figures (created if missing).
    #[arg(long, value_name = "DIR", default_value = "results")]
    pub out: PathBuf,
    /// Directory holding SpinePlant.fmu, NeuroFuzzyController.fmu and PidController.fmu
    /// (`cargo xtask dist` writes them to dist/).
    #[arg(long, value_name = "DIR", default_value = "dist")]
    pub dist: PathBuf,
    /// Stop time of every co-simulation, s (the paper: 20 s).
    #[arg(long, value_name = "S", default_value_t = 20.0)]
    pub stop: f64,
    /// Communication step, s.
    #[arg(long, value_name = "H", default_value_t = super::run::DEFAULT_STEP_S)]
    pub step: f64,
    /// A plant FMU parameter over its default for every co-simulation, e.g.
    /// `--plant-param mass.vertebra=0.05` (repeatable; listed in the report's decisions).
    #[arg(long = "plant-param", value_name = "NAME=VALUE", value_parser = parse_binding)]
    pub plant_params: Vec<(String, String)>,
    /// Leave out the vertebra mass × exchange step study (case 1 at 0.1, 1, 2 and 50 kg per
    /// level over a few steps, each settling and then perturbed: convergence, peak |e|, time to
    /// |e| < 0.01 mm, peak muscle force and the perturbation verdict per cell).
    #[arg(long)]
    pub skip_mass_step_study: bool,
    /// Directory of the robustness envelope campaign (`cargo xtask envelope`), read into the
    /// report's "Robustness envelope" section; nothing there is run.
    #[arg(long, value_name = "DIR", default_value = "results/envelope")]
    pub envelope: PathBuf,
    /// Directory of the shipped parameter studies (`cargo xtask study`), whose `report.md` is
    /// the report's "Parameter studies" section.
    #[arg(long, value_name = "DIR", default_value = "results/studies")]
    pub studies: PathBuf,
}

/// `NAME=VALUE` → (name, value).
fn parse_binding(text: &str) -> Result<(String, String), String> {
    match text.split_once('=') {
        Some((n, v)) if !n.trim().is_empty() && !v.trim().is_empty() => {
            Ok((n.trim().to_string(), v.trim().to_string()))
        }
        _ => Err(format!(
            "`{text}` is not NAME=VALUE (e.g. mass.vertebra=0.05)"
        )),
    }
}

/// Runs every wired experiment, writes the report, and prints where it is and the verdicts.
pub fn run(args: &ReproduceArgs, out: &mut dyn Write) -> anyhow::Result<()> {
    let started = Instant::now();
    let mut rep = Reproduction::default();
    run::run_statics(&mut rep);
    let paths = FmuPaths::in_dir(&args.dist);
    let missing: Vec<String> = [&paths.plant, &paths.neuro_fuzzy, &paths.pid]
        .iter()
        .filter(|p| !p.is_file())
        .map(|p| p.display().to_string())
        .collect();
    if missing.is_empty() {
        let settings = CosimSettings {
            stop_s: args.stop,
            step_s: args.step,
            record_every_detailed: steps_per(DETAILED_RECORD_INTERVAL_S, args.step),
            record_every: steps_per(RECORD_INTERVAL_S, args.step),
            plant_overrides: args.plant_params.clone(),
            dynamics: (!args.skip_mass_step_study)
                .then(crate::report::dynamics::DynamicsGrid::default),
            ..Default::default()
        };
        run_cosim(&mut rep, &paths, &settings);
    } else {
        rep.info.notes.push(format!(
            "co-simulations not run: missing {} (run `cargo xtask dist`)",
            missing.join(", ")
        ));
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating the output directory {}", args.out.display()))?;
    rep.campaigns = Campaigns::read(&args.envelope, &args.studies, &args.out);
    rep.info.wall_time_s = Some(started.elapsed().as_secs_f64());
    rep.info
        .notes
        .push("wall time covers the analyses and runs, not the figure rendering".into());
    let written = write_report(&rep, &args.out)
        .with_context(|| format!("writing the report into {}", args.out.display()))?;
    writeln!(out, "report:  {}", written.report.display())?;
    writeln!(out, "summary: {}", written.summary.display())?;
    for f in &written.figures {
        match &f.result {
            Ok(()) => writeln!(out, "figure:  {}", args.out.join(f.spec.file).display())?,
            Err(e) => writeln!(out, "figure:  {} not drawn: {e}", f.spec.file)?,
        }
    }
    for v in &written.verdicts {
        writeln!(
            out,
            "{} {}: {}",
            match v.status {
                Status::Pass => "PASS",
                Status::Fail => "FAIL",
            },
            v.id,
            v.measured
        )?;
    }
    writeln!(out, "wall time {:.1} s", started.elapsed().as_secs_f64())?;
    Ok(())
}

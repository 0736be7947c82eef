//! `spine-cosim run`: a fixed-step co-simulation of the spine system (plant + controller FMUs) or
//! of any SSP system.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use fmu_plant::names::NODE_NAMES;

use fmi_master::fmi::{StderrSink, Value};
use fmi_master::master::{Algorithm, Experiment, RunOutcome, Simulation};
use fmi_master::results::{CsvResults, ResultSink, Table, Tee};
use fmi_master::ssp::{Endpoint, ParameterBinding, System, SystemFile};

use crate::spine::{self, CONTROLLER, PLANT, spine_summary, spine_system};

/// The coupling algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AlgorithmArg {
    /// Every FMU reads the others' outputs at t_n, then all step (as fmpy's simulate_ssp).
    Jacobi,
    /// FMUs step one after another, each reading the newest outputs (order from the connections,
    /// or --order).
    GaussSeidel,
}

/// Default communication step of `spine-cosim run`, `envelope` and `reproduce` (s): the spine
/// system's default exchange, `fmu_plant::DEFAULT_EXCHANGE_STEP_S`.
pub const DEFAULT_STEP_S: f64 = fmu_plant::DEFAULT_EXCHANGE_STEP_S;

/// Arguments of `spine-cosim run`.
///
/// Without --system, the spine system: `<dist>/SpinePlant.fmu` (instance `plant`) and the
/// controller FMU (instance `controller`, default `<dist>/NeuroFuzzyController.fmu`), every
/// output connected to the input of the same name. `--case N` sets the plant's loads and muscle
/// origin distance of the paper's Table 1. Outputs of every FMU are recorded (CSV columns
/// `<instance>.<variable>`). pythonfmu-built FMUs need libpython in the process: pass it with
/// --preload (or run under LD_PRELOAD).
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    /// Load case of the paper's Table 1 (1..=5); sets `plant.load.L1.P` ... `plant.load.L5.P`
    /// (N) and `plant.muscle.origin_distance` (mm).
    #[arg(long, value_name = "N")]
    pub case: Option<u8>,
    /// Controller FMU of the spine system (default: <dist>/NeuroFuzzyController.fmu).
    #[arg(long, value_name = "F.fmu")]
    pub controller: Option<PathBuf>,
    /// Plant FMU of the spine system (default: <dist>/SpinePlant.fmu).
    #[arg(long, value_name = "F.fmu")]
    pub plant: Option<PathBuf>,
    /// An SSP 1.0 system (.ssp archive or .ssd file) instead of the spine system.
    #[arg(long, value_name = "F.ssp", conflicts_with_all = ["controller", "plant"])]
    pub system: Option<PathBuf>,
    /// Folder of the FMUs built by `cargo xtask dist`.
    #[arg(long, value_name = "DIR", default_value = "dist")]
    pub dist: PathBuf,
    /// Start time (s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub start: f64,
    /// Stop time (s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 20.0,
        allow_negative_numbers = true
    )]
    pub stop: f64,
    /// Communication step (s).
    #[arg(
        long,
        value_name = "H",
        default_value_t = DEFAULT_STEP_S,
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Coupling algorithm.
    #[arg(long, value_enum, default_value_t = AlgorithmArg::Jacobi)]
    pub algorithm: AlgorithmArg,
    /// Gauss-Seidel order as instance names separated by commas (default: from the connections).
    #[arg(long, value_name = "A,B", requires = "algorithm")]
    pub order: Option<String>,
    /// Set a variable before initialisation, e.g. `plant.load.L1.P=700` (repeatable; applied
    /// after --case and the system's own parameter values).
    #[arg(long = "set", value_name = "INSTANCE.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// Write the recorded outputs as CSV (fmpy's layout). An incomplete run writes
    /// `<stem>.incomplete.csv` instead.
    #[arg(long, value_name = "F.csv")]
    pub out: Option<PathBuf>,
    /// Record every K communication steps (default: every 10 ms of simulated time).
    #[arg(long, value_name = "K")]
    pub record_every: Option<usize>,
    /// Print the JSON summary of the architecture page (spine system only).
    #[arg(long)]
    pub json: bool,
    /// Show the FMUs' fmi2OK log messages too (warnings and errors are always shown).
    #[arg(long)]
    pub verbose: bool,
    /// Shared libraries to load globally before the FMUs (e.g. libpython3.11.so for pythonfmu).
    #[arg(long, value_name = "LIB")]
    pub preload: Vec<PathBuf>,
}

pub(crate) fn parse_set(text: &str) -> anyhow::Result<ParameterBinding> {
    let (name, value) = text.split_once('=').with_context(|| {
        format!("--set {text}: expected INSTANCE.VARIABLE=VALUE, e.g. plant.load.L1.P=700")
    })?;
    let target = Endpoint::parse(name.trim()).with_context(|| {
        format!("--set {text}: `{name}` is not INSTANCE.VARIABLE, e.g. plant.load.L1.P")
    })?;
    Ok(ParameterBinding {
        target,
        value: value.trim().to_string(),
    })
}

/// The plant's parameters of `--case N`.
pub(crate) fn case_parameters(case: u8) -> anyhow::Result<Vec<ParameterBinding>> {
    if !(1..=5).contains(&case) {
        bail!("--case {case}: the paper's Table 1 has cases 1 to 5");
    }
    Ok(spine::case_parameters(case)?)
}

fn require_file(path: &Path, what: &str) -> anyhow::Result<()> {
    if !path.exists() {
        bail!(
            "{}: no such file ({what}; build the FMUs with `cargo xtask dist`, or give the path)",
            path.display()
        );
    }
    Ok(())
}

/// Shows a progress bar on a terminal once a run has taken more than a second.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    started: Instant,
    enabled: bool,
    start: f64,
    stop: f64,
}

impl Progress {
    fn new(start: f64, stop: f64, enabled: bool) -> Progress {
        Progress {
            bar: None,
            started: Instant::now(),
            enabled,
            start,
            stop,
        }
    }

    fn update(&mut self, time: f64) {
        if !self.enabled {
            return;
        }
        let permille = (((time - self.start) / (self.stop - self.start)) * 1000.0) as u64;
        if self.bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            let bar = indicatif::ProgressBar::new(1000);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {msg} (elapsed {elapsed}, eta {eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position(permille.min(1000));
            bar.set_message(format!("t = {time:.3} s"));
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// Runs the subcommand, writing the summary (JSON or one line) to `out`.
pub fn run(args: &RunArgs, out: &mut dyn Write) -> anyhow::Result<()> {
    for library in &args.preload {
        fmi_master::fmi::preload_global(library)?;
    }
    let experiment = experiment(args)?;
    let system = system(args)?;
    let log = Arc::new(StderrSink {
        verbose: args.verbose,
    });
    let mut simulation = Simulation::new(&system.system, experiment, log)?;
    let recorded = record(&mut simulation, args)?;
    if args.json {
        write_json_summary(args, &mut simulation, &recorded.table, out)
    } else {
        let saved = recorded
            .csv
            .map(|p| format!("; results in {}", p.display()))
            .unwrap_or_default();
        writeln!(
            out,
            "completed {} steps of {} s to t = {} s in {:.3} s wall time{saved}",
            recorded.outcome.steps, args.step, recorded.outcome.end_time, recorded.wall_seconds
        )?;
        Ok(())
    }
}

/// The coupling algorithm of `--algorithm` and `--order`.
fn algorithm(args: &RunArgs) -> anyhow::Result<Algorithm> {
    Ok(match args.algorithm {
        AlgorithmArg::Jacobi => {
            if args.order.is_some() {
                bail!("--order applies to --algorithm gauss-seidel only");
            }
            Algorithm::Jacobi
        }
        AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel {
            order: args
                .order
                .as_ref()
                .map(|o| o.split(',').map(|s| s.trim().to_string()).collect()),
        },
    })
}

/// The experiment of the time arguments, the algorithm and the recording interval, validated.
fn experiment(args: &RunArgs) -> anyhow::Result<Experiment> {
    let algorithm = algorithm(args)?;
    let record_every = match args.record_every {
        Some(k) => k,
        // Every 10 ms of simulated time (at least every step).
        None if args.step > 0.0 => ((0.01 / args.step).round() as usize).max(1),
        None => 1,
    };
    let experiment = Experiment {
        start: args.start,
        stop: args.stop,
        step: args.step,
        algorithm,
        record_every,
        tolerance: None,
    };
    experiment.validate()?;
    Ok(experiment)
}

/// The system to run and, for an SSP file, the file it came from (which owns the folder an
/// `.ssp` archive was unpacked into, so it lives as long as the run).
struct LoadedSystem {
    system: System,
    _file: Option<SystemFile>,
}

/// The system of `--system`, or the spine system of `--plant` and `--controller`, with the
/// parameters of `--case` and then of every `--set` appended to its own.
fn system(args: &RunArgs) -> anyhow::Result<LoadedSystem> {
    let mut parameters = match args.case {
        Some(case) => case_parameters(case)?,
        None => Vec::new(),
    };
    let mut loaded = match &args.system {
        Some(path) => {
            require_file(path, "the SSP system")?;
            let file = SystemFile::load(path)?;
            LoadedSystem {
                system: file.system.clone(),
                _file: Some(file),
            }
        }
        None => LoadedSystem {
            system: spine_system_of(args)?,
            _file: None,
        },
    };
    if args.case.is_some() && loaded.system.component(PLANT).is_none() {
        bail!("--case sets parameters of the instance `{PLANT}`, which this system does not have");
    }
    parameters.extend(
        args.set
            .iter()
            .map(|s| parse_set(s))
            .collect::<anyhow::Result<Vec<_>>>()?,
    );
    loaded.system.parameters.extend(parameters);
    Ok(loaded)
}

/// The spine system of the plant and controller FMU files (defaults in `--dist`), which must exist.
fn spine_system_of(args: &RunArgs) -> anyhow::Result<System> {
    let (plant, controller) = spine_fmu_files(
        args.plant.as_deref(),
        args.controller.as_deref(),
        &args.dist,
    )?;
    Ok(spine_system(&plant, &controller, Vec::new()))
}

/// The plant and controller FMU files of the spine system: the given ones, else
/// `SpinePlant.fmu` and `NeuroFuzzyController.fmu` in `dist`; an error names a missing one.
pub(crate) fn spine_fmu_files(
    plant: Option<&Path>,
    controller: Option<&Path>,
    dist: &Path,
) -> anyhow::Result<(PathBuf, PathBuf)> {
    let plant = plant.map_or_else(|| dist.join("SpinePlant.fmu"), Path::to_path_buf);
    let controller =
        controller.map_or_else(|| dist.join("NeuroFuzzyController.fmu"), Path::to_path_buf);
    require_file(&plant, "the plant FMU")?;
    require_file(&controller, "the controller FMU")?;
    Ok((plant, controller))
}

/// A run that reached the stop time: its outcome, the recorded rows, the CSV file written, and
/// the wall time of the run itself (s).
struct Recorded {
    outcome: RunOutcome,
    table: Table,
    csv: Option<PathBuf>,
    wall_seconds: f64,
}

/// Runs the simulation to the stop time, recording into a table and the `--out` CSV file. A run
/// an FMU stopped is an error naming the reason and where its incomplete results are.
fn record(simulation: &mut Simulation, args: &RunArgs) -> anyhow::Result<Recorded> {
    let mut table = Table::default();
    let mut csv = match &args.out {
        Some(path) => Some(
            CsvResults::create(path)
                .with_context(|| format!("{}: cannot create the results file", path.display()))?,
        ),
        None => None,
    };
    let (outcome, wall_seconds) = run_with_progress(simulation, args, &mut table, csv.as_mut())?;
    let written = csv
        .map(|csv| csv.finish(outcome.is_complete()))
        .transpose()
        .context("finishing the results file")?;
    if let Some(failure) = &outcome.failure {
        let saved = written
            .map(|p| {
                format!(
                    "; results up to t = {} s in {} (incomplete)",
                    outcome.end_time,
                    p.display()
                )
            })
            .unwrap_or_default();
        bail!("{failure}{saved}");
    }
    Ok(Recorded {
        outcome,
        table,
        csv: written,
        wall_seconds,
    })
}

/// Runs the simulation into the table and the CSV file, with a progress bar on a terminal;
/// returns the outcome and the run's wall time (s).
fn run_with_progress(
    simulation: &mut Simulation,
    args: &RunArgs,
    table: &mut Table,
    csv: Option<&mut CsvResults>,
) -> anyhow::Result<(RunOutcome, f64)> {
    let mut progress = Progress::new(args.start, args.stop, std::io::stderr().is_terminal());
    let wall = Instant::now();
    let mut sinks: Vec<&mut dyn ResultSink> = vec![table];
    if let Some(csv) = csv {
        sinks.push(csv);
    }
    let outcome = simulation.run(&mut Tee(sinks), &mut |t| progress.update(t));
    progress.finish();
    let outcome = outcome?;
    Ok((outcome, wall.elapsed().as_secs_f64()))
}

/// Writes the JSON summary of the `--case` run: the last recorded row and the controller's targets.
fn write_json_summary(
    args: &RunArgs,
    simulation: &mut Simulation,
    table: &Table,
    out: &mut dyn Write,
) -> anyhow::Result<()> {
    let case = args
        .case
        .context("--json summarises a load case: give --case N")?;
    let controller = simulation
        .instance_mut(CONTROLLER)
        .with_context(|| format!("--json needs the instance `{CONTROLLER}`"))?;
    let mut targets = [0.0; 5];
    for (target, node) in targets.iter_mut().zip(NODE_NAMES) {
        let name = format!("target.{node}.z");
        *target = match controller.get_by_name(&name)? {
            Value::Real(z) => z,
            other => bail!("controller variable `{name}` is {other:?}, expected a Real (mm)"),
        };
    }
    let summary = spine_summary(case, table, targets).map_err(anyhow::Error::msg)?;
    serde_json::to_writer_pretty(&mut *out, &summary).context("writing JSON")?;
    writeln!(out).context("writing JSON")?;
    Ok(())
}

//! `fmi-fuzz run`: a campaign of fuzzed FMI call sequences over FMU archives (see the library
//! documentation); exits non-zero on a finding, after writing the report. `fmi-fuzz worker` is
//! the child process a campaign starts.

use anyhow::Result;
use clap::{Parser, Subcommand};
use fmi_fuzz::campaign::{self, Config};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

#[derive(Parser)]
#[command(
    name = "fmi-fuzz",
    about = "Fuzz FMI 2.0 and FMI 3.0 call sequences over FMU archives"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run sequences 0..N of every FMU, each batch in a worker process.
    Run {
        /// An FMU archive (repeat for several).
        #[arg(long = "fmu", required = true)]
        fmus: Vec<PathBuf>,
        /// Sequences per FMU.
        #[arg(long)]
        sequences: u64,
        /// The campaign seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// The most CPU time one sequence may take before it is reported as a hang, s.
        #[arg(long, default_value_t = 30.0)]
        time_limit_s: f64,
        /// The most wall time one sequence may take before it is reported as a hang, s
        /// (default: ten times --time-limit-s).
        #[arg(long)]
        wall_limit_s: Option<f64>,
        /// Sequences per worker process.
        #[arg(long, default_value_t = 500)]
        batch: u64,
        /// Worker processes at once.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// The report (JSON): counts, and the seed and call list of every finding.
        #[arg(long, default_value = "fmi-fuzz-findings.json")]
        findings: PathBuf,
        /// No progress bar (there is none when stderr is not a terminal anyway).
        #[arg(long)]
        quiet: bool,
    },
    /// The child process of a campaign: runs sequences first..end of one FMU.
    #[command(hide = true)]
    Worker {
        #[arg(long)]
        fmu: PathBuf,
        #[arg(long)]
        seed: u64,
        #[arg(long)]
        first: u64,
        #[arg(long)]
        end: u64,
        /// Only these operations of the sequence (comma-separated indices), to shrink a finding.
        #[arg(long, value_delimiter = ',')]
        keep: Option<Vec<usize>>,
    },
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("fmi-fuzz: error: {e:#}");
            ExitCode::from(2)
        }
    }
}

/// Whether there was no finding.
fn run(cli: Cli) -> Result<bool> {
    match cli.command {
        Command::Worker {
            fmu,
            seed,
            first,
            end,
            keep,
        } => {
            campaign::worker(&fmu, seed, first, end, keep.as_deref())?;
            Ok(true)
        }
        Command::Run {
            fmus,
            sequences,
            seed,
            time_limit_s,
            wall_limit_s,
            batch,
            jobs,
            findings,
            quiet,
        } => {
            anyhow::ensure!(
                time_limit_s.is_finite() && time_limit_s > 0.0,
                "--time-limit-s must be a positive number of seconds, got {time_limit_s}"
            );
            let wall_limit_s = wall_limit_s.unwrap_or(10.0 * time_limit_s);
            anyhow::ensure!(
                wall_limit_s.is_finite() && wall_limit_s > 0.0,
                "--wall-limit-s must be a positive number of seconds, got {wall_limit_s}"
            );
            anyhow::ensure!(batch > 0, "--batch must be at least 1");
            let config = Config {
                fmus,
                sequences,
                seed,
                time_limit: Duration::from_secs_f64(time_limit_s),
                wall_limit: Duration::from_secs_f64(wall_limit_s),
                batch,
                jobs,
                findings: findings.clone(),
                progress: !quiet && std::io::stderr().is_terminal(),
            };
            let report = campaign::run(&config)?;
            for c in &report.counts {
                let [ok, warning, discard, error] = c.statuses;
                println!(
                    "fmi-fuzz: {:<20} {:>8} sequences {:>10} calls ({ok} OK, {warning} warning, \
                     {discard} discard, {error} error; {} steps) {:>3} findings {:>8.1} s",
                    c.fmu, c.sequences, c.operations, c.successful_steps, c.findings, c.wall_s
                );
            }
            println!(
                "fmi-fuzz: seed {seed}, {} finding(s) in {:.1} s; report: {}",
                report.findings.len(),
                report.wall_s,
                findings.display()
            );
            for f in &report.findings {
                println!(
                    "fmi-fuzz: FINDING {} sequence {} ({}): {}",
                    f.fmu, f.sequence, f.kind, f.what
                );
            }
            Ok(report.findings.is_empty())
        }
    }
}

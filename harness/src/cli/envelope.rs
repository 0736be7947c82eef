//! `spine-cosim envelope`: the largest value of the exchange step (or of any FMU parameter) at
//! which the spine system's loop converges, by bisection, for each load case and coupling order
//! asked for.
//!
//! A run passes when it reaches the stop time, the largest |e| over the five nodes at the end is
//! below `--error-limit`, and no level ends co-activated (weaker-side activation above
//! `--coactivation`). The (case, order) pairs are searched in parallel.
//!
//! With `--hold START,DURATION` the varied quantity is a plant input held at the run's value over
//! that interval (a perturbation: `plant.load.L1.extra`, `plant.load.L1.moment`), and a run passes
//! when it completes with the largest |e| from START on below `--peak-limit`. With `--delay-fmu`
//! the TransportDelay FMU sits between the plant's node outputs and the controller (vary
//! `delay.delay`). `--at V` judges one value: the one command that reproduces a run of a search.

use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use rayon::prelude::*;
use serde::Serialize;

use fmi_master::fmi::{Causality, NullSink};
use fmi_master::master::{Algorithm, Experiment, MasterError, Simulation};
use fmi_master::results::ResultSink;
use fmi_master::ssp::{Endpoint, ParameterBinding, System};

use super::run::{AlgorithmArg, case_parameters, parse_set, spine_fmu_files};
use crate::envelope::{Envelope, Finding, Scale, Search, largest_passing};
use crate::report::cosim::targets_mm;
use crate::spine::convergence::{Criteria, LoopMetrics, run_into};
use crate::spine::{delayed_spine_system, spine_system};

/// How the range is split.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ScaleArg {
    /// Geometric midpoint (steps, masses: both ends > 0).
    Log,
    /// Arithmetic midpoint.
    Linear,
}

/// Arguments of `spine-cosim envelope`.
///
/// Examples: the largest exchange step of the neuro-fuzzy loop in all five cases, both orders:
/// `spine-cosim envelope --case 1,2,3,4,5 --vary step --from 1e-5 --to 1e-2`; the smallest
/// vertebra mass is found by varying `plant.mass.vertebra` with the passing end below.
#[derive(Args, Debug, Clone)]
pub struct EnvelopeArgs {
    /// Load cases of the paper's Table 1 (comma-separated, 1..=5).
    #[arg(long, value_name = "N,..", value_delimiter = ',', required = true)]
    pub case: Vec<u8>,
    /// Coupling orders to search (comma-separated).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_values_t = [AlgorithmArg::Jacobi, AlgorithmArg::GaussSeidel]
    )]
    pub algorithm: Vec<AlgorithmArg>,
    /// What is varied: `step` (the communication step, s) or a parameter `INSTANCE.VARIABLE`
    /// (e.g. `plant.mass.vertebra`, in the FMU's unit).
    #[arg(long, value_name = "step|INSTANCE.VARIABLE")]
    pub vary: String,
    /// The end of the range expected to pass.
    #[arg(long, value_name = "A", allow_negative_numbers = true)]
    pub from: f64,
    /// The end of the range expected to fail. If it is below --from, the search looks for the
    /// smallest passing value instead (e.g. a mass).
    #[arg(long, value_name = "B", allow_negative_numbers = true)]
    pub to: f64,
    /// How the range is split.
    #[arg(long, value_enum, default_value_t = ScaleArg::Log)]
    pub scale: ScaleArg,
    /// Stop when the bracket is this narrow (relative).
    #[arg(long, value_name = "R", default_value_t = 0.05)]
    pub tolerance: f64,
    /// Runs allowed per (case, order), the two ends included.
    #[arg(long, value_name = "N", default_value_t = 24)]
    pub max_runs: usize,
    /// Stop time of every run (s).
    #[arg(long, value_name = "S", default_value_t = 20.0)]
    pub stop: f64,
    /// Communication step (s) when --vary is a parameter.
    #[arg(long, value_name = "H", default_value_t = super::run::DEFAULT_STEP_S)]
    pub step: f64,
    /// Largest |e| over the five nodes allowed at the stop time (mm).
    #[arg(long, value_name = "MM", default_value_t = Criteria::default().error_limit_mm)]
    pub error_limit: f64,
    /// A level co-activates when its weaker muscle ends above this activation.
    #[arg(long, value_name = "A", default_value_t = Criteria::default().coactivation_threshold)]
    pub coactivation: f64,
    /// Further variables set before initialisation, e.g. `plant.mass.vertebra=0.0018`
    /// (repeatable; applied after --case).
    #[arg(long = "set", value_name = "INSTANCE.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// Folder of the FMUs built by `cargo xtask dist`.
    #[arg(long, value_name = "DIR", default_value = "dist")]
    pub dist: PathBuf,
    /// Controller FMU (default: <dist>/NeuroFuzzyController.fmu).
    #[arg(long, value_name = "F.fmu")]
    pub controller: Option<PathBuf>,
    /// Plant FMU (default: <dist>/SpinePlant.fmu).
    #[arg(long, value_name = "F.fmu")]
    pub plant: Option<PathBuf>,
    /// Hold the varied quantity as a plant input (e.g. `plant.load.L1.extra`, N, or
    /// `plant.load.L1.moment`, N·mm) at the run's value from START s for DURATION s, and 0 before
    /// and after, instead of setting a parameter. A run then passes when it reaches the stop time
    /// with the largest |e| over the five nodes from START on below --peak-limit.
    #[arg(
        long,
        value_name = "START,DURATION",
        value_delimiter = ',',
        num_args = 1
    )]
    pub hold: Option<Vec<f64>>,
    /// With --hold: the largest |e| (mm) allowed from START to the stop time (the paper's 2 mm
    /// band).
    #[arg(long, value_name = "MM", default_value_t = 2.0)]
    pub peak_limit: f64,
    /// Put this TransportDelay FMU (instance `delay`) between the plant's node outputs and the
    /// controller's inputs; its delay is the parameter `delay.delay` (s), 10 ms unless set or
    /// varied, and its initial outputs are the plant's initial outputs.
    #[arg(long, value_name = "F.fmu")]
    pub delay_fmu: Option<PathBuf>,
    /// Judge one value only (every case and order given) instead of searching the range: the one
    /// command that reproduces a run of a search.
    #[arg(long, value_name = "V", allow_negative_numbers = true)]
    pub at: Option<f64>,
    /// Print the searches as JSON (every run with its figures) instead of one line each.
    #[arg(long)]
    pub json: bool,
}

/// What is varied.
#[derive(Clone, Debug, PartialEq)]
enum Varied {
    Step,
    Parameter(Endpoint),
    /// An input held at the value over [start, start + duration) s, 0 otherwise.
    HeldInput {
        target: Endpoint,
        start_s: f64,
        duration_s: f64,
    },
}

/// One (case, order) search.
#[derive(Clone, Debug, Serialize)]
pub struct CaseEnvelope {
    /// Load case.
    pub case: u8,
    /// `jacobi` or `gauss-seidel`.
    pub algorithm: &'static str,
    /// True when the range ran from a passing high end to a failing low end: then
    /// `largest_passing` is the smallest value that passed and `smallest_failing` the largest
    /// that failed (the values nearest the boundary either way).
    pub descending: bool,
    /// The search (bracket and every run).
    pub envelope: Envelope,
}

fn algorithm_name(a: AlgorithmArg) -> &'static str {
    match a {
        AlgorithmArg::Jacobi => "jacobi",
        AlgorithmArg::GaussSeidel => "gauss-seidel",
    }
}

/// Runs the subcommand, writing one line per (case, order), or JSON, to `out`.
pub fn run(args: &EnvelopeArgs, out: &mut dyn Write) -> anyhow::Result<()> {
    let plan = Plan::of(args)?;
    let pairs: Vec<(u8, AlgorithmArg)> = args
        .case
        .iter()
        .flat_map(|&c| args.algorithm.iter().map(move |&a| (c, a)))
        .collect();
    if let Some(value) = args.at {
        return judge_one_value(&plan, &pairs, value, out);
    }
    let results = pairs
        .par_iter()
        .map(|&(case, algorithm)| plan.search_case(case, algorithm))
        .collect::<Vec<anyhow::Result<CaseEnvelope>>>()
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    if args.json {
        serde_json::to_writer_pretty(&mut *out, &results).context("writing JSON")?;
        writeln!(out)?;
        return Ok(());
    }
    write_lines(args, &plan, &results, out)
}

/// `--at`: one run per (case, order) at `value`, one line each.
fn judge_one_value(
    plan: &Plan,
    pairs: &[(u8, AlgorithmArg)],
    value: f64,
    out: &mut dyn Write,
) -> anyhow::Result<()> {
    let results = pairs
        .par_iter()
        .map(|&(case, algorithm)| plan.judge(case, algorithm, value))
        .collect::<Vec<Result<(bool, String), String>>>();
    for (&(case, algorithm), r) in pairs.iter().zip(results) {
        let (passed, detail) = r.map_err(anyhow::Error::msg)?;
        writeln!(
            out,
            "case {case} {}: {value:.4e}: {} {detail}",
            algorithm_name(algorithm),
            if passed { "pass" } else { "FAIL" }
        )?;
    }
    Ok(())
}

/// The search axis, mirrored when the range runs from a passing high end to a failing low end:
/// the search finds the largest passing value on an increasing axis, so such a range is searched
/// on y = 1/x on a log scale (it keeps the geometric midpoint and the ratio tolerance) and
/// y = −x on a linear one. The mirror is its own inverse.
#[derive(Clone, Copy)]
struct Axis {
    descending: bool,
    scale: Scale,
}

impl Axis {
    fn mirror(self, x: f64) -> f64 {
        match (self.descending, self.scale) {
            (false, _) => x,
            (true, Scale::Logarithmic) => 1.0 / x,
            (true, Scale::Linear) => -x,
        }
    }
}

/// Everything the searches share, checked before the first run.
struct Plan<'a> {
    args: &'a EnvelopeArgs,
    varied: Varied,
    axis: Axis,
    search: Search,
    criteria: Criteria,
    plant: PathBuf,
    controller: PathBuf,
    /// The `--set` values, applied after the case's.
    extra: Vec<ParameterBinding>,
}

impl<'a> Plan<'a> {
    /// The plan of the arguments; an error names the first argument that is wrong.
    fn of(args: &'a EnvelopeArgs) -> anyhow::Result<Plan<'a>> {
        let varied = varied(args)?;
        for &c in &args.case {
            if !(1..=5).contains(&c) {
                bail!("--case {c}: the paper's Table 1 has cases 1 to 5");
            }
        }
        if args.algorithm.is_empty() {
            bail!("--algorithm: give jacobi, gauss-seidel or both");
        }
        let scale = match args.scale {
            ScaleArg::Log => Scale::Logarithmic,
            ScaleArg::Linear => Scale::Linear,
        };
        let axis = Axis {
            descending: args.to < args.from,
            scale,
        };
        if axis.descending && scale == Scale::Logarithmic && args.to <= 0.0 {
            bail!(
                "range {} to {}: a logarithmic search needs both ends > 0",
                args.from,
                args.to
            );
        }
        let search = Search {
            lower: axis.mirror(args.from),
            upper: axis.mirror(args.to),
            scale,
            relative_tolerance: args.tolerance,
            max_runs: args.max_runs,
        };
        search.validate().map_err(anyhow::Error::msg)?;
        let criteria = Criteria {
            error_limit_mm: args.error_limit,
            coactivation_threshold: args.coactivation,
        };
        let (plant, controller) = spine_fmu_files(
            args.plant.as_deref(),
            args.controller.as_deref(),
            &args.dist,
        )?;
        let extra = args
            .set
            .iter()
            .map(|s| parse_set(s))
            .collect::<anyhow::Result<Vec<_>>>()?;
        Ok(Plan {
            args,
            varied,
            axis,
            search,
            criteria,
            plant,
            controller,
            extra,
        })
    }

    /// The search of one (case, order), its values on the user's axis.
    fn search_case(&self, case: u8, algorithm: AlgorithmArg) -> anyhow::Result<CaseEnvelope> {
        let run_at = |x: f64| self.judge(case, algorithm, self.axis.mirror(x));
        let mut envelope = largest_passing(&self.search, run_at).map_err(anyhow::Error::msg)?;
        if self.axis.descending {
            for p in &mut envelope.probes {
                p.value = self.axis.mirror(p.value);
            }
            envelope.largest_passing = envelope.largest_passing.map(|v| self.axis.mirror(v));
            envelope.smallest_failing = envelope.smallest_failing.map(|v| self.axis.mirror(v));
        }
        Ok(CaseEnvelope {
            case,
            algorithm: algorithm_name(algorithm),
            descending: self.axis.descending,
            envelope,
        })
    }

    /// One run of `case` with the varied quantity at `value`: whether it converged, and why not.
    fn judge(
        &self,
        case: u8,
        algorithm: AlgorithmArg,
        value: f64,
    ) -> Result<(bool, String), String> {
        let mut parameters = case_parameters(case).map_err(|e| e.to_string())?;
        parameters.extend(self.extra.iter().cloned());
        let step = match &self.varied {
            Varied::Step => value,
            Varied::Parameter(target) => {
                parameters.push(ParameterBinding {
                    target: target.clone(),
                    value: value.to_string(),
                });
                self.args.step
            }
            Varied::HeldInput { .. } => self.args.step,
        };
        let system = match &self.args.delay_fmu {
            Some(delay) => delayed_spine_system(
                &self.plant,
                delay,
                &self.controller,
                DEFAULT_LOOP_DELAY_S,
                targets_mm(),
                parameters,
            ),
            None => spine_system(&self.plant, &self.controller, parameters),
        };
        let experiment = Experiment {
            start: 0.0,
            stop: self.args.stop,
            step,
            algorithm: match algorithm {
                AlgorithmArg::Jacobi => Algorithm::Jacobi,
                AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel { order: None },
            },
            // Metrics from rows 1 ms apart (every step when the step is longer).
            record_every: ((1e-3 / step).round() as usize).max(1),
            tolerance: None,
        };
        experiment.validate().map_err(|e| e.to_string())?;
        if let Varied::HeldInput {
            target,
            start_s,
            duration_s,
        } = &self.varied
        {
            let held = HeldInput {
                target,
                value,
                start_s: *start_s,
                end_s: start_s + duration_s,
            };
            let mut metrics =
                LoopMetrics::new(targets_mm(), self.criteria.error_limit_mm, *start_s);
            let completed = run_holding(&system, experiment, &held, &mut metrics)?;
            return Ok(judge_peak(&metrics, self.args.peak_limit, completed));
        }
        let mut metrics =
            LoopMetrics::new(targets_mm(), self.criteria.error_limit_mm, f64::INFINITY);
        let completed = run_into(&system, experiment, &mut metrics)?;
        Ok(metrics.judge(&self.criteria, completed))
    }
}

/// The delay of `--delay-fmu` unless `delay.delay` is set or varied (s).
const DEFAULT_LOOP_DELAY_S: f64 = 0.01;

/// A plant input held at `value` over [`start_s`, `end_s`) and 0 otherwise.
struct HeldInput<'a> {
    target: &'a Endpoint,
    value: f64,
    start_s: f64,
    end_s: f64,
}

impl HeldInput<'_> {
    /// The input's value over the step that starts at `t` (s); the ends are communication
    /// points to within 1e-9 s.
    fn at(&self, t: f64) -> f64 {
        if t >= self.start_s - 1e-9 && t < self.end_s - 1e-9 {
            self.value
        } else {
            0.0
        }
    }
}

/// Runs `system` one step at a time, setting the held input before each step and recording into
/// `metrics` every `record_every` steps (and at the end). Errors as [`run_into`].
fn run_holding(
    system: &System,
    experiment: Experiment,
    held: &HeldInput,
    metrics: &mut LoopMetrics,
) -> Result<Result<(), String>, String> {
    let record_every = experiment.record_every;
    let mut sim = Simulation::new(system, experiment, Arc::new(NullSink))
        .map_err(|e| format!("cannot set up the system: {e}"))?;
    let component = &held.target.component;
    let instance = sim.instance_mut(component).ok_or_else(|| {
        format!(
            "--vary {}: no instance `{component}`",
            held.target.qualified()
        )
    })?;
    let variable = instance
        .variable(&held.target.variable)
        .map_err(|e| format!("--vary {}: {e}", held.target.qualified()))?;
    if variable.causality != Causality::Input {
        return Err(format!(
            "--vary {} with --hold: the variable must be an input (e.g. plant.load.L1.extra)",
            held.target.qualified()
        ));
    }
    let reference = variable.value_reference;
    metrics.begin(sim.columns()).map_err(|e| e.to_string())?;
    loop {
        let t = sim.time();
        if sim.steps_done() % record_every == 0 || sim.is_finished() {
            sim.record(metrics).map_err(|e| e.to_string())?;
        }
        if sim.is_finished() {
            return Ok(Ok(()));
        }
        sim.instance_mut(component)
            .ok_or_else(|| format!("no instance `{component}`"))?
            .set_real(&[reference], &[held.at(t)])
            .map_err(|e| e.to_string())?;
        match sim.step() {
            Ok(()) => {}
            Err(MasterError::Step(f)) => return Ok(Err(f.to_string())),
            Err(e) => return Err(e.to_string()),
        }
    }
}

/// A held-input run passes when it completed and its largest |e| from the hold's start on stayed
/// below `peak_limit_mm`.
fn judge_peak(
    metrics: &LoopMetrics,
    peak_limit_mm: f64,
    completed: Result<(), String>,
) -> (bool, String) {
    let peak = metrics.peak_abs_error_after_split_mm;
    match completed {
        Err(why) => (
            false,
            format!("run stopped: {why} (peak |e| {peak:.3e} mm before)"),
        ),
        Ok(()) => (
            peak < peak_limit_mm,
            format!(
                "peak |e| {peak:.3e} mm from the hold's start (limit {peak_limit_mm}), |e| {:.3e} mm at the end, peak force {:.1} N before",
                metrics.final_abs_error_after_split_mm, metrics.peak_muscle_force_n
            ),
        ),
    }
}

/// What `--vary` names: the exchange step, a variable, or (with `--hold`) an input held.
fn varied(args: &EnvelopeArgs) -> anyhow::Result<Varied> {
    if args.vary == "step" {
        if args.hold.is_some() {
            bail!("--hold: the step cannot be held; vary a plant input, e.g. plant.load.L1.extra");
        }
        return Ok(Varied::Step);
    }
    let target = Endpoint::parse(&args.vary).with_context(|| {
        format!(
            "--vary {}: expected `step` or INSTANCE.VARIABLE, e.g. plant.mass.vertebra",
            args.vary
        )
    })?;
    match args.hold.as_deref() {
        None => Ok(Varied::Parameter(target)),
        Some(&[start_s, duration_s]) => {
            if !(start_s.is_finite()
                && start_s >= 0.0
                && duration_s.is_finite()
                && duration_s > 0.0)
            {
                bail!("--hold {start_s},{duration_s}: expected START >= 0 and DURATION > 0 (s)");
            }
            if start_s + duration_s > args.stop {
                bail!(
                    "--hold {start_s},{duration_s}: the hold must end by the stop time {} s",
                    args.stop
                );
            }
            if !(args.peak_limit.is_finite() && args.peak_limit > 0.0) {
                bail!(
                    "--peak-limit {}: must be finite and > 0 (mm)",
                    args.peak_limit
                );
            }
            Ok(Varied::HeldInput {
                target,
                start_s,
                duration_s,
            })
        }
        Some(other) => bail!(
            "--hold {}: expected START,DURATION (two numbers, s)",
            other
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
        ),
    }
}

/// One line per (case, order) with the boundary found, then one line per run.
fn write_lines(
    args: &EnvelopeArgs,
    plan: &Plan,
    results: &[CaseEnvelope],
    out: &mut dyn Write,
) -> anyhow::Result<()> {
    let what = if plan.varied == Varied::Step {
        "step (s)".to_string()
    } else {
        args.vary.clone()
    };
    let (pass_word, fail_word) = if plan.axis.descending {
        ("smallest passing", "largest failing")
    } else {
        ("largest passing", "smallest failing")
    };
    let fmt = |v: Option<f64>| v.map_or("none".to_string(), |v| format!("{v:.4e}"));
    for r in results {
        let e = &r.envelope;
        writeln!(
            out,
            "case {} {}: {what} {pass_word} {}, {fail_word} {} ({}, {} runs)",
            r.case,
            r.algorithm,
            fmt(e.largest_passing),
            fmt(e.smallest_failing),
            match e.finding {
                Finding::Bracketed => "bracketed",
                Finding::RunsExhausted => "runs exhausted",
                Finding::UpperEndPasses => "the failing end passes",
                Finding::LowerEndFails => "the passing end fails",
            },
            e.probes.len()
        )?;
        for p in &e.probes {
            writeln!(
                out,
                "    {:.4e}: {} {}",
                p.value,
                if p.passed { "pass" } else { "FAIL" },
                p.detail
            )?;
        }
    }
    Ok(())
}

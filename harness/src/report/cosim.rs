//! The co-simulation experiments of the reproduction, through the master and the built FMUs:
//! controlled runs of cases 1-5 with both controllers, uncontrolled runs (the plant alone, all
//! activations at their start value 0), and the case-2 load sweep. Runs go in parallel (rayon),
//! the longest first, with a progress bar.
//!
//! The Fig. 7 perturbation changes the plant input `load.L1.extra` during a run: [`perturbation`]
//! steps the master one communication step at a time and sets the load in between.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmu_plant::PlantParams;

use super::data::{
    CASES, ControlledFailure, ControllerKind, ModellingDecision, PerturbationRun, Reproduction,
    RunFailure, SweepPoint,
};
use super::decisions;
use super::from_table;
use super::run::progress_bar;
use fmi_master::fmi::{Causality, Fmu, NullSink};
use fmi_master::master::{Algorithm, Experiment, MasterError, Simulation};
use fmi_master::results::{ResultSink, Table};
use fmi_master::ssp::{Component, Endpoint, ParameterBinding, System, Wiring};

use crate::spine::{self, PLANT, spine_system};

/// Where the three FMUs are (`cargo xtask dist` writes them into `dist/`).
#[derive(Clone, Debug)]
pub struct FmuPaths {
    /// `SpinePlant.fmu`.
    pub plant: PathBuf,
    /// `NeuroFuzzyController.fmu`.
    pub neuro_fuzzy: PathBuf,
    /// `PidController.fmu`.
    pub pid: PathBuf,
}

impl FmuPaths {
    /// The three FMUs under `dist`.
    pub fn in_dir(dist: &Path) -> FmuPaths {
        FmuPaths {
            plant: dist.join("SpinePlant.fmu"),
            neuro_fuzzy: dist.join("NeuroFuzzyController.fmu"),
            pid: dist.join("PidController.fmu"),
        }
    }

    fn controller(&self, kind: ControllerKind) -> &Path {
        match kind {
            ControllerKind::NeuroFuzzy => &self.neuro_fuzzy,
            ControllerKind::Pid => &self.pid,
        }
    }
}

/// Times and coupling of the co-simulations.
#[derive(Clone, Debug)]
pub struct CosimSettings {
    /// Stop time, s (the paper: 20 s).
    pub stop_s: f64,
    /// Communication step, s (default: the spine system's default exchange).
    pub step_s: f64,
    /// Coupling algorithm.
    pub algorithm: Algorithm,
    /// Record every k steps for the runs whose histories are plotted over 0-0.5 s (case 1 with
    /// the NeuroFuzzyController): 1 keeps every step; default 1 ms apart.
    pub record_every_detailed: usize,
    /// Record every k steps for the other runs (only their end state and max |e| are reported);
    /// default 10 ms apart.
    pub record_every: usize,
    /// Loads P at L1 of the sweep, N (the paper's range for case 2, 150-750 N, in steps of 50 N).
    pub sweep_loads_n: Vec<f64>,
    /// Extra load at L1 of the perturbation, N (the paper's Fig. 7: 100 N).
    pub perturbation_load_n: f64,
    /// How long it is held, s (the paper: 0.5 s); it starts at `stop_s`, once case 1 settled.
    pub perturbation_duration_s: f64,
    /// Simulated time after the load is removed, s.
    pub perturbation_tail_s: f64,
    /// Plant parameters applied after the case's (e.g. `mass.vertebra` = `0.05`), as
    /// (variable, value text); empty = the FMU's defaults. Reported in the decisions.
    pub plant_overrides: Vec<(String, String)>,
    /// The vertebra mass × exchange step study ([`super::dynamics`]), or `None` to leave it out.
    pub dynamics: Option<super::dynamics::DynamicsGrid>,
}

/// Time between recorded rows of the runs whose histories are plotted (Fig. 3), s.
pub const DETAILED_RECORD_INTERVAL_S: f64 = 1e-3;
/// Time between recorded rows of the other runs, s.
pub const RECORD_INTERVAL_S: f64 = 1e-2;

/// Communication steps of `step_s` in `interval_s` (at least 1).
pub fn steps_per(interval_s: f64, step_s: f64) -> usize {
    ((interval_s / step_s).round() as usize).max(1)
}

impl Default for CosimSettings {
    fn default() -> Self {
        let step_s = crate::cli::run::DEFAULT_STEP_S;
        CosimSettings {
            stop_s: 20.0,
            step_s,
            algorithm: Algorithm::Jacobi,
            record_every_detailed: steps_per(DETAILED_RECORD_INTERVAL_S, step_s),
            record_every: steps_per(RECORD_INTERVAL_S, step_s),
            sweep_loads_n: (0..13).map(|i| 150.0 + 50.0 * f64::from(i)).collect(),
            perturbation_load_n: super::reference::PERTURBATION_LOAD_N,
            perturbation_duration_s: super::reference::PERTURBATION_DURATION_S,
            perturbation_tail_s: 2.0,
            plant_overrides: Vec::new(),
            dynamics: None,
        }
    }
}

/// The plant's parameter bindings of `case` (Table 1 loads and D), with P at L1 overridden by
/// `load_l1_n` if given, then the settings' overrides.
pub fn parameters(
    s: &CosimSettings,
    case: u8,
    load_l1_n: Option<f64>,
) -> Result<Vec<ParameterBinding>, RunFailure> {
    let mut out = case_parameters(case, load_l1_n)?;
    out.extend(
        s.plant_overrides
            .iter()
            .map(|(variable, value)| ParameterBinding {
                target: Endpoint {
                    component: PLANT.into(),
                    variable: variable.clone(),
                },
                value: value.clone(),
            }),
    );
    Ok(out)
}

/// The plant's parameter bindings of `case` (Table 1 loads and D), with P at L1 overridden by
/// `load_l1_n` if given.
pub fn case_parameters(
    case: u8,
    load_l1_n: Option<f64>,
) -> Result<Vec<ParameterBinding>, RunFailure> {
    let mut out = spine::case_parameters(case).map_err(|e| RunFailure::new(e.to_string()))?;
    if let Some(l1) = load_l1_n {
        out[0].value = l1.to_string();
    }
    Ok(out)
}

/// The target Z of the five nodes (Table 2, the plant's reference shape), mm.
pub fn targets_mm() -> [f64; 5] {
    PlantParams::default().node_z_mm
}

fn experiment(s: &CosimSettings, record_every: usize) -> Experiment {
    Experiment {
        start: 0.0,
        stop: s.stop_s,
        step: s.step_s,
        algorithm: s.algorithm.clone(),
        record_every,
        tolerance: None,
    }
}

/// Runs `system`; returns the table and, if the run stopped early, the failure.
fn simulate(system: &System, exp: Experiment) -> Result<(Table, Option<RunFailure>), RunFailure> {
    let mut sim = Simulation::new(system, exp, Arc::new(NullSink))
        .map_err(|e| RunFailure::new(format!("cannot set up the system: {e}")))?;
    let mut table = Table::default();
    let outcome = sim
        .run(&mut table, &mut |_| {})
        .map_err(|e| RunFailure::new(e.to_string()))?;
    let failure = outcome.failure.map(|f| RunFailure {
        time_s: Some(f.time),
        message: f.reason.clone(),
    });
    Ok((table, failure))
}

/// One controlled run of `case` with controller `kind`.
pub fn controlled(
    paths: &FmuPaths,
    s: &CosimSettings,
    case: u8,
    kind: ControllerKind,
) -> Result<super::data::ControlledRun, RunFailure> {
    let system = spine_system(
        &paths.plant,
        paths.controller(kind),
        parameters(s, case, None)?,
    );
    let every = if case == 1 && kind == ControllerKind::NeuroFuzzy {
        s.record_every_detailed
    } else {
        s.record_every
    };
    let (table, failure) = simulate(&system, experiment(s, every))?;
    if let Some(f) = failure {
        return Err(f);
    }
    from_table::controlled_run(case, kind, &table, targets_mm(), s.step_s).map_err(RunFailure::new)
}

/// One uncontrolled run of `case`: the plant alone, activations at their start value 0.
pub fn uncontrolled(
    paths: &FmuPaths,
    s: &CosimSettings,
    case: u8,
) -> Result<super::data::UncontrolledRun, RunFailure> {
    let system = System {
        name: format!("uncontrolled-case-{case}"),
        components: vec![Component {
            name: PLANT.into(),
            source: paths.plant.clone(),
        }],
        wiring: Wiring::IdenticalNames,
        parameters: parameters(s, case, None)?,
    };
    let (table, failure) = simulate(&system, experiment(s, 1))?;
    from_table::uncontrolled_run(case, &table, targets_mm(), failure.and_then(|f| f.time_s))
        .map_err(RunFailure::new)
}

/// One point of the case-2 load sweep with the NeuroFuzzyController.
pub fn sweep_point(paths: &FmuPaths, s: &CosimSettings, load_l1_n: f64) -> SweepPoint {
    let run = parameters(s, 2, Some(load_l1_n)).and_then(|params| {
        let system = spine_system(&paths.plant, &paths.neuro_fuzzy, params);
        let (table, failure) = simulate(&system, experiment(s, s.record_every))?;
        if let Some(f) = failure {
            return Err(f);
        }
        from_table::controlled_run(
            2,
            ControllerKind::NeuroFuzzy,
            &table,
            targets_mm(),
            s.step_s,
        )
        .map_err(RunFailure::new)
    });
    match run {
        Ok(r) => SweepPoint {
            load_l1_n,
            max_abs_error_mm: Some(r.max_abs_error_mm),
            steady: Ok(r.steady),
        },
        Err(f) => SweepPoint {
            load_l1_n,
            max_abs_error_mm: None,
            steady: Err(f),
        },
    }
}

/// The Fig. 7 perturbation: case 1 with the NeuroFuzzyController settles until `stop_s`, then
/// `perturbation_load_n` at L1 for `perturbation_duration_s`, then `perturbation_tail_s` without.
///
/// The master steps the system one communication step at a time (Jacobi); before each step the
/// plant input `load.L1.extra` is set to the load of that step. The history covers the last
/// 0.5 s of settling and everything after, every step.
pub fn perturbation(paths: &FmuPaths, s: &CosimSettings) -> Result<PerturbationRun, RunFailure> {
    let system = spine_system(&paths.plant, &paths.neuro_fuzzy, parameters(s, 1, None)?);
    let start = s.stop_s;
    let off = start + s.perturbation_duration_s;
    let end = off + s.perturbation_tail_s;
    let exp = Experiment {
        start: 0.0,
        stop: end,
        algorithm: Algorithm::Jacobi,
        ..experiment(s, 1)
    };
    let extra_at = |t: f64| {
        if t >= start - 1e-9 && t < off - 1e-9 {
            s.perturbation_load_n
        } else {
            0.0
        }
    };
    let mut sim = Simulation::new(&system, exp, Arc::new(NullSink))
        .map_err(|e| RunFailure::new(format!("cannot set up the system: {e}")))?;
    let extra_l1 = plant_input(&sim, "load.L1.extra")?;
    let mut table = Table::default();
    table
        .begin(sim.columns())
        .map_err(|e| RunFailure::new(e.to_string()))?;
    let mut extra_load_l1_n = Vec::new();
    loop {
        let t = sim.time();
        let fail = |e: MasterError| RunFailure {
            time_s: Some(t),
            message: e.to_string(),
        };
        if t >= start - 0.5 - 1e-9 {
            sim.record(&mut table).map_err(fail)?;
            extra_load_l1_n.push(extra_at(t));
        }
        if sim.is_finished() {
            break;
        }
        sim.instance_mut(PLANT)
            .ok_or_else(|| RunFailure::new("no plant"))?
            .set_real(&[extra_l1], &[extra_at(t)])
            .map_err(|e| fail(e.into()))?;
        sim.step().map_err(|e| match e {
            MasterError::Step(f) => RunFailure {
                time_s: Some(f.time),
                message: f.to_string(),
            },
            other => fail(other),
        })?;
    }
    let mut h = from_table::history(&table, targets_mm()).map_err(RunFailure::new)?;
    h.extra_load_l1_n = extra_load_l1_n;
    h.validate().map_err(RunFailure::new)?;
    let from = h
        .time_s
        .iter()
        .position(|&t| t >= start - 1e-9)
        .unwrap_or(0);
    let max_abs_error_mm = (from..h.time_s.len())
        .map(|i| h.max_abs_error_at(i))
        .fold(0.0, f64::max);
    let final_abs_error_mm = h.max_abs_error_at(h.time_s.len() - 1);
    Ok(PerturbationRun {
        case: 1,
        extra_load_n: s.perturbation_load_n,
        start_s: start,
        duration_s: s.perturbation_duration_s,
        max_abs_error_mm,
        final_abs_error_mm,
        history: h,
    })
}

/// The value reference of the plant's variable `name` in the set-up simulation.
pub(crate) fn plant_input(sim: &Simulation, name: &str) -> Result<u32, RunFailure> {
    let plant = sim
        .component_names()
        .iter()
        .position(|n| n == PLANT)
        .ok_or_else(|| RunFailure::new("the system has no plant"))?;
    sim.fmu(plant)
        .description()
        .variable(name)
        .map(|v| v.value_reference)
        .ok_or_else(|| RunFailure::new(format!("the plant FMU has no variable `{name}`")))
}

/// The parameters an FMU declares, with their start values, as modelling decisions (group = the
/// model name; note = the FMU's own description).
pub fn fmu_decisions(path: &Path) -> Result<Vec<ModellingDecision>, RunFailure> {
    let md = Fmu::read_model_description(path).map_err(|e| RunFailure::new(e.to_string()))?;
    Ok(md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| ModellingDecision {
            group: format!("{} (FMU start value)", md.model_name),
            name: v.name.clone(),
            value: match &v.start {
                Some(fmi_master::fmi::Value::Real(x)) => decisions::format_number(*x),
                Some(other) => other.to_string(),
                None => "—".into(),
            },
            unit: v.unit.clone().unwrap_or_default(),
            note: v.description.clone().unwrap_or_default(),
        })
        .collect())
}

enum Task {
    Controlled(u8, ControllerKind),
    Uncontrolled(u8),
    Sweep(f64),
    Perturbation,
    /// A cell of the mass × step study: configuration index, step (s).
    Cell(usize, f64),
}

impl Task {
    /// The estimated cost: communication steps if the run goes to its end, a PidController
    /// step ~0.6 of a NeuroFuzzyController one and the plant alone ~0.5 (measured: 0.3-0.6 s
    /// against 0.6-1.0 s of CPU for 20 s at 0.1 ms). An uncontrolled run stops within ~1 s.
    fn cost(&self, s: &CosimSettings) -> f64 {
        let steps = |t: f64| t / s.step_s;
        let perturbed = s.stop_s + s.perturbation_duration_s + s.perturbation_tail_s;
        match *self {
            Task::Controlled(_, ControllerKind::NeuroFuzzy) | Task::Sweep(_) => steps(s.stop_s),
            Task::Controlled(_, ControllerKind::Pid) => 0.6 * steps(s.stop_s),
            Task::Uncontrolled(_) => 0.5 * steps(s.stop_s.min(1.0)),
            Task::Perturbation => steps(perturbed),
            Task::Cell(_, h) => super::dynamics::cell_steps(s, h),
        }
    }
}

enum Done {
    Controlled(
        u8,
        ControllerKind,
        Result<Box<super::data::ControlledRun>, RunFailure>,
    ),
    Uncontrolled(u8, Result<super::data::UncontrolledRun, RunFailure>),
    Sweep(SweepPoint),
    Perturbation(Box<Result<PerturbationRun, RunFailure>>),
    Cell(usize, super::dynamics::Cell),
}

/// Runs every co-simulation experiment (and the cells of the mass × step study) in parallel,
/// the longest first, and fills those parts of `rep`, plus the controllers' parameters as
/// decisions.
pub fn run_cosim(rep: &mut Reproduction, paths: &FmuPaths, s: &CosimSettings) {
    let mut tasks: Vec<Task> = Vec::new();
    for c in CASES {
        tasks.push(Task::Controlled(c, ControllerKind::NeuroFuzzy));
        tasks.push(Task::Controlled(c, ControllerKind::Pid));
        tasks.push(Task::Uncontrolled(c));
    }
    tasks.push(Task::Perturbation);
    tasks.extend(s.sweep_loads_n.iter().map(|&p| Task::Sweep(p)));
    if let Some(grid) = &s.dynamics {
        let cells = super::dynamics::cell_tasks(grid);
        tasks.extend(cells.into_iter().map(|(i, h)| Task::Cell(i, h)));
    }
    let bar = progress_bar(tasks.len() as u64, "co-simulations");
    let done: Vec<Done> = super::schedule::longest_first(
        &tasks,
        |t| t.cost(s),
        |t| {
            let d = match *t {
                Task::Controlled(c, k) => {
                    Done::Controlled(c, k, controlled(paths, s, c, k).map(Box::new))
                }
                Task::Uncontrolled(c) => Done::Uncontrolled(c, uncontrolled(paths, s, c)),
                Task::Sweep(p) => Done::Sweep(sweep_point(paths, s, p)),
                Task::Perturbation => Done::Perturbation(Box::new(perturbation(paths, s))),
                Task::Cell(i, h) => match &s.dynamics {
                    Some(grid) => Done::Cell(i, super::dynamics::run_cell(paths, s, grid, i, h)),
                    None => unreachable!("cells are tasks only with a grid"),
                },
            };
            bar.inc(1);
            d
        },
    );
    bar.finish_and_clear();
    let mut sweep = super::data::LoadSweep {
        case: 2,
        controller: Some(ControllerKind::NeuroFuzzy),
        points: vec![],
    };
    let mut cells = Vec::new();
    for d in done {
        match d {
            Done::Controlled(_, _, Ok(run)) => rep.controlled.push(*run),
            Done::Controlled(case, controller, Err(failure)) => {
                rep.controlled_failed.push(ControlledFailure {
                    case,
                    controller,
                    failure,
                })
            }
            Done::Uncontrolled(_, Ok(u)) => rep.uncontrolled.push(u),
            Done::Uncontrolled(case, Err(f)) => rep
                .info
                .notes
                .push(format!("uncontrolled case {case} could not run: {f}")),
            Done::Sweep(p) => sweep.points.push(p),
            Done::Perturbation(p) => rep.perturbation = Some(*p),
            Done::Cell(i, cell) => cells.push((i, cell)),
        }
    }
    sweep
        .points
        .sort_by(|a, b| a.load_l1_n.total_cmp(&b.load_l1_n));
    rep.sweep = Some(sweep);
    if let Some(grid) = &s.dynamics {
        rep.dynamics = Some(super::dynamics::study(s, grid, &cells));
    }
    for (variable, value) in &s.plant_overrides {
        rep.decisions.push(ModellingDecision {
            group: "SpinePlant (override)".into(),
            name: variable.clone(),
            value: value.clone(),
            unit: String::new(),
            note: "set by the reproduction over the FMU's default".into(),
        });
    }
    for path in [&paths.plant, &paths.neuro_fuzzy, &paths.pid] {
        match fmu_decisions(path) {
            Ok(d) => rep.decisions.extend(d),
            Err(f) => rep
                .info
                .notes
                .push(format!("parameters of {}: {f}", path.display())),
        }
    }
    rep.info.algorithm = match &s.algorithm {
        Algorithm::Jacobi => "jacobi".into(),
        Algorithm::GaussSeidel { .. } => "gauss-seidel".into(),
    };
}

//! The report's study of physical dynamics: vertebra (trunk-slice) mass × exchange step.
//!
//! Each cell is one run of case 1 with the NeuroFuzzyController in the Jacobi order (the harder
//! order): the loop settles to the stop time, then the Fig. 7 perturbation (+100 N at L1 for
//! 0.5 s) and a tail without it. From the settling part: whether the loop converged (|e| below
//! 0.01 mm at the stop time, no level co-activated), the peak |e|, the time from which |e| stays
//! below 0.01 mm and the peak muscle force; from the rest, the perturbation's peak |e| against
//! the paper's 2 mm. Per mass, the largest grid step that converged. Metrics stream from the
//! rows (every 1 ms), so fine steps cost no memory. Cells run in parallel, the longest first.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use fmi_master::fmi::NullSink;
use fmi_master::master::{Algorithm, Experiment, MasterError, Simulation};
use fmi_master::results::ResultSink;

use super::cosim::{CosimSettings, FmuPaths, case_parameters, targets_mm};
use super::data::RunFailure;
use super::reference::PERTURBATION_ERROR_LIMIT_MM;
use crate::spine::convergence::{Criteria, LoopMetrics};
use crate::spine::{PLANT, spine_system};

/// One mass configuration of the study: plant parameters over the FMU's defaults and the
/// exchange steps tried.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MassConfiguration {
    /// Label in the report, e.g. `1 kg`.
    pub label: String,
    /// Vertebra (trunk-slice) mass at each level, kg (the carried mass |P|/g comes on top).
    pub vertebra_mass_kg: f64,
    /// Plant parameters set over the FMU's defaults, (variable, value text).
    pub plant_overrides: Vec<(String, String)>,
    /// Exchange steps tried, s, ascending.
    pub steps_s: Vec<f64>,
}

/// The grid of the study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DynamicsGrid {
    /// The configurations, in report order.
    pub configurations: Vec<MassConfiguration>,
    /// What converging means.
    pub criteria: Criteria,
}

impl Default for DynamicsGrid {
    /// Masses 0.1, 1 and 2 kg (the FMU's other defaults) and the first defaults (50 kg with
    /// 50 /s mass damping and the 35 mm block's radius of gyration), each over the steps around
    /// its boundary measured with `spine-cosim envelope`.
    fn default() -> Self {
        let physical = |kg: f64, steps_ms: &[f64]| MassConfiguration {
            label: format!("{kg} kg"),
            vertebra_mass_kg: kg,
            plant_overrides: vec![("mass.vertebra".into(), format!("{}", kg * 1e-3))],
            steps_s: steps_ms.iter().map(|ms| ms * 1e-3).collect(),
        };
        DynamicsGrid {
            configurations: vec![
                physical(0.1, &[0.02, 0.05, 0.1]),
                physical(1.0, &[0.05, 0.1, 0.2, 0.5]),
                physical(2.0, &[0.1, 0.2, 0.5, 1.0]),
                MassConfiguration {
                    label: "50 kg (first defaults)".into(),
                    vertebra_mass_kg: 50.0,
                    plant_overrides: vec![
                        ("mass.vertebra".into(), "0.05".into()),
                        ("damping.rayleigh_alpha".into(), "50".into()),
                        (
                            "mass.vertebra_radius_of_gyration".into(),
                            format!("{:.4}", 35.0 / 6f64.sqrt()),
                        ),
                    ],
                    steps_s: [0.5, 1.0, 2.0, 5.0].iter().map(|ms| ms * 1e-3).collect(),
                },
            ],
            criteria: Criteria::default(),
        }
    }
}

/// The figures of one completed (or stopped) cell.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellFigures {
    /// Whether the loop converged by the stop time (criteria of the grid).
    pub converged: bool,
    /// One line with the figures behind `converged`.
    pub detail: String,
    /// Largest |e| over the five nodes at the stop time, mm.
    pub final_abs_error_mm: f64,
    /// Largest |e| while settling, mm.
    pub peak_abs_error_mm: f64,
    /// Time from which |e| stays below the error limit to the stop time, s.
    pub time_below_limit_s: Option<f64>,
    /// Largest force of any muscle while settling, N.
    pub peak_muscle_force_n: f64,
    /// Largest weaker-side activation over the levels at the stop time (1).
    pub max_weaker_activation: f64,
    /// Peak |e| from the perturbation on, mm; `None` when the run stopped before it.
    pub perturbation_peak_abs_error_mm: Option<f64>,
    /// Whether the perturbation was rejected: the run went on to its end and |e| stayed below
    /// the paper's 2 mm.
    pub perturbation_held: bool,
    /// Why the run stopped early, if it did.
    pub stopped: Option<RunFailure>,
}

/// One cell: a mass configuration at one step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Exchange step, s.
    pub step_s: f64,
    /// The figures, or why the run could not be made at all.
    pub figures: Result<CellFigures, RunFailure>,
}

/// A configuration with its cells.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConfigurationResult {
    /// The configuration.
    pub configuration: MassConfiguration,
    /// One cell per step, ascending.
    pub cells: Vec<Cell>,
}

impl ConfigurationResult {
    /// The largest step of the grid at which the loop converged, s.
    pub fn largest_converged_step_s(&self) -> Option<f64> {
        self.cells
            .iter()
            .filter(|c| c.figures.as_ref().is_ok_and(|f| f.converged))
            .map(|c| c.step_s)
            .fold(None, |m, s| Some(m.map_or(s, |m: f64| m.max(s))))
    }
}

/// The whole study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DynamicsStudy {
    /// Load case of every cell (1).
    pub case: u8,
    /// Coupling order of every cell (`jacobi`).
    pub algorithm: String,
    /// Settling time before the perturbation, s.
    pub settle_s: f64,
    /// The criteria.
    pub criteria: Criteria,
    /// Results per configuration, in grid order.
    pub configurations: Vec<ConfigurationResult>,
}

/// The cell's run: case 1, NeuroFuzzyController, Jacobi, `step_s`, settling to `s.stop_s`,
/// then the perturbation of `s` and its tail.
pub fn cell(
    paths: &FmuPaths,
    s: &CosimSettings,
    configuration: &MassConfiguration,
    criteria: &Criteria,
    step_s: f64,
) -> Result<CellFigures, RunFailure> {
    let mut params = case_parameters(1, None)?;
    params.extend(configuration.plant_overrides.iter().map(|(v, value)| {
        fmi_master::ssp::ParameterBinding {
            target: fmi_master::ssp::Endpoint {
                component: PLANT.into(),
                variable: v.clone(),
            },
            value: value.clone(),
        }
    }));
    let system = spine_system(&paths.plant, &paths.neuro_fuzzy, params);
    let start = s.stop_s;
    let off = start + s.perturbation_duration_s;
    let end = off + s.perturbation_tail_s;
    let every = ((1e-3 / step_s).round() as usize).max(1);
    let exp = Experiment {
        start: 0.0,
        stop: end,
        step: step_s,
        algorithm: Algorithm::Jacobi,
        record_every: every,
        tolerance: None,
    };
    let mut sim = Simulation::new(&system, exp, Arc::new(NullSink))
        .map_err(|e| RunFailure::new(format!("cannot set up the system: {e}")))?;
    let extra = super::cosim::plant_input(&sim, "load.L1.extra")?;
    let mut metrics = LoopMetrics::new(targets_mm(), criteria.error_limit_mm, start + 1e-9);
    metrics
        .begin(sim.columns())
        .map_err(|e| RunFailure::new(e.to_string()))?;
    let mut stopped = None;
    loop {
        let t = sim.time();
        let due = sim.steps_done() % every == 0 || sim.is_finished();
        if let Err(e) = due.then(|| sim.record(&mut metrics)).transpose() {
            stopped = Some(failure_of(e, t));
            break;
        }
        if sim.is_finished() {
            break;
        }
        let load = if t >= start - 1e-9 && t < off - 1e-9 {
            s.perturbation_load_n
        } else {
            0.0
        };
        let set = sim
            .instance_mut(PLANT)
            .ok_or_else(|| RunFailure::new("no plant"))?
            .set_real(&[extra], &[load]);
        if let Err(e) = set {
            stopped = Some(RunFailure {
                time_s: Some(t),
                message: e.to_string(),
            });
            break;
        }
        if let Err(e) = sim.step() {
            stopped = Some(failure_of(e, t));
            break;
        }
    }
    let settled = match &stopped {
        Some(f) if f.time_s.is_none_or(|t| t < start) => Err(f.to_string()),
        _ => Ok(()),
    };
    let (converged, detail) = metrics.judge(criteria, settled);
    let reached_perturbation = metrics.rows > 0
        && stopped
            .as_ref()
            .is_none_or(|f| f.time_s.is_some_and(|t| t >= start));
    let perturbation_peak = reached_perturbation.then_some(metrics.peak_abs_error_after_split_mm);
    Ok(CellFigures {
        converged,
        detail,
        final_abs_error_mm: metrics.final_abs_error_mm,
        peak_abs_error_mm: metrics.peak_abs_error_mm,
        time_below_limit_s: metrics.time_below_limit_s(),
        peak_muscle_force_n: metrics.peak_muscle_force_n,
        max_weaker_activation: metrics
            .weaker_activation
            .iter()
            .copied()
            .fold(f64::NAN, f64::max),
        perturbation_peak_abs_error_mm: perturbation_peak,
        perturbation_held: stopped.is_none()
            && perturbation_peak.is_some_and(|p| p < PERTURBATION_ERROR_LIMIT_MM),
        stopped,
    })
}

fn failure_of(e: MasterError, t: f64) -> RunFailure {
    match e {
        MasterError::Step(f) => RunFailure {
            time_s: Some(f.time),
            message: f.to_string(),
        },
        other => RunFailure {
            time_s: Some(t),
            message: other.to_string(),
        },
    }
}

/// The cells of `grid` as (configuration index, step s), in grid order.
pub fn cell_tasks(grid: &DynamicsGrid) -> Vec<(usize, f64)> {
    grid.configurations
        .iter()
        .enumerate()
        .flat_map(|(i, c)| c.steps_s.iter().map(move |&h| (i, h)))
        .collect()
}

/// The number of communication steps of a cell at `step_s` if it runs to its end (its cost).
pub fn cell_steps(s: &CosimSettings, step_s: f64) -> f64 {
    (s.stop_s + s.perturbation_duration_s + s.perturbation_tail_s) / step_s
}

/// Runs the cell of configuration `i` of `grid` at `step_s`.
pub fn run_cell(
    paths: &FmuPaths,
    s: &CosimSettings,
    grid: &DynamicsGrid,
    i: usize,
    step_s: f64,
) -> Cell {
    Cell {
        step_s,
        figures: cell(paths, s, &grid.configurations[i], &grid.criteria, step_s),
    }
}

/// The study of `grid` from its cells, each with its configuration's index (any order).
pub fn study(s: &CosimSettings, grid: &DynamicsGrid, done: &[(usize, Cell)]) -> DynamicsStudy {
    let configurations = grid
        .configurations
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut cells: Vec<Cell> = done
                .iter()
                .filter(|(j, _)| *j == i)
                .map(|(_, cell)| cell.clone())
                .collect();
            cells.sort_by(|a, b| a.step_s.total_cmp(&b.step_s));
            ConfigurationResult {
                configuration: c.clone(),
                cells,
            }
        })
        .collect();
    DynamicsStudy {
        case: 1,
        algorithm: "jacobi".into(),
        settle_s: s.stop_s,
        criteria: grid.criteria,
        configurations,
    }
}

/// Runs every cell of `grid` in parallel, the longest first.
pub fn run_study(paths: &FmuPaths, s: &CosimSettings, grid: &DynamicsGrid) -> DynamicsStudy {
    let tasks = cell_tasks(grid);
    let cells = super::schedule::longest_first(
        &tasks,
        |&(_, h)| cell_steps(s, h),
        |&(i, h)| (i, run_cell(paths, s, grid, i, h)),
    );
    study(s, grid, &cells)
}

//! The results of every experiment of the reproduction, as plain data.
//!
//! The co-simulation runs and the static analyses fill these; the report writers only read them.
//! Units: mm, N, s, deg (follower angle), 1 (activation). Orders: muscles as
//! `fmu_plant::names::MUSCLE_NAMES` (`L1_left, L1_right, .., L5_right`), nodes/levels `L1..L5`,
//! segments `L1-L2 .. L5-S1`. Time series are plain `Vec<f64>` columns sharing one time column.

use serde::{Deserialize, Serialize};

pub use crate::summary::{Source, StabilitySummary};

/// Muscle names in the order of every 10-element array.
pub const MUSCLES: [&str; 10] = [
    "L1_left", "L1_right", "L2_left", "L2_right", "L3_left", "L3_right", "L4_left", "L4_right",
    "L5_left", "L5_right",
];
/// Node (level) names in the order of every 5-element per-node array.
pub const NODES: [&str; 5] = ["L1", "L2", "L3", "L4", "L5"];
/// Segment names in the order of every 5-element per-segment array.
pub const SEGMENTS: [&str; 5] = crate::report::reference::SEGMENTS;
/// The five loading cases of the paper's Table 1.
pub const CASES: [u8; 5] = [1, 2, 3, 4, 5];

/// Which controller FMU drove a controlled run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ControllerKind {
    /// The paper's neuro-fuzzy emotional-learning controller (`NeuroFuzzyController.fmu`).
    NeuroFuzzy,
    /// The alternative PID controller (`PidController.fmu`).
    Pid,
}

impl ControllerKind {
    /// The FMU's model name, as used in the report.
    pub fn label(self) -> &'static str {
        match self {
            ControllerKind::NeuroFuzzy => "NeuroFuzzyController",
            ControllerKind::Pid => "PidController",
        }
    }
}

/// Why an experiment has no result (a run that failed or was not run).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunFailure {
    /// Simulated time of the failure, s, when it happened during a run.
    pub time_s: Option<f64>,
    /// One readable line: what went wrong.
    pub message: String,
}

impl RunFailure {
    /// A failure with a message and no simulated time.
    pub fn new(message: impl Into<String>) -> Self {
        RunFailure {
            time_s: None,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for RunFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.time_s {
            Some(t) => write!(f, "at t = {t:.3} s: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// The result of an experiment, or why there is none.
pub type Outcome<T> = Result<T, RunFailure>;

/// A steady (equilibrium) state of the spine: muscles, segment loads and node positions.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SteadyState {
    /// Muscle forces, N, in [`MUSCLES`] order.
    pub muscle_force_n: [f64; 10],
    /// Activations, 1, in [`MUSCLES`] order (for the follower-load model: the activations that
    /// produce its forces, when known; else 0).
    pub activation: [f64; 10],
    /// Compression per segment, N, positive compressive, [`SEGMENTS`] order.
    pub compression_n: [f64; 5],
    /// Shear per segment, N, + toward +Z (right), [`SEGMENTS`] order.
    pub shear_n: [f64; 5],
    /// Follower-load angle atan(|shear| / compression) per segment, deg.
    pub follower_angle_deg: [f64; 5],
    /// Node X per level, mm, [`NODES`] order.
    pub node_x_mm: [f64; 5],
    /// Node Z per level, mm, [`NODES`] order.
    pub node_z_mm: [f64; 5],
}

impl SteadyState {
    /// Sum of the ten muscle forces, N.
    pub fn force_sum_n(&self) -> f64 {
        self.muscle_force_n.iter().sum()
    }
}

/// Time histories of a run, one shared time column. Every column has the length of `time_s`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TimeHistory {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Position error e = Z_target − Z per node, mm, [`NODES`] order.
    pub error_mm: [Vec<f64>; 5],
    /// Error rate ė = −Ż per node, mm/s, [`NODES`] order.
    pub error_rate_mm_per_s: [Vec<f64>; 5],
    /// Muscle forces, N, [`MUSCLES`] order.
    pub muscle_force_n: [Vec<f64>; 10],
    /// Extra load at L1 (perturbation input `load.L1.extra`), N; empty when not recorded.
    pub extra_load_l1_n: Vec<f64>,
}

impl TimeHistory {
    /// Checks that every column has the length of the time column (the extra-load column may also
    /// be empty) and that time increases. Returns a message naming the offending column.
    pub fn validate(&self) -> Result<(), String> {
        let n = self.time_s.len();
        let named = self
            .error_mm
            .iter()
            .zip(NODES)
            .map(|(c, name)| (format!("error_mm[{name}]"), c.len()))
            .chain(
                self.error_rate_mm_per_s
                    .iter()
                    .zip(NODES)
                    .map(|(c, name)| (format!("error_rate_mm_per_s[{name}]"), c.len())),
            )
            .chain(
                self.muscle_force_n
                    .iter()
                    .zip(MUSCLES)
                    .map(|(c, name)| (format!("muscle_force_n[{name}]"), c.len())),
            );
        for (name, len) in named {
            if len != n {
                return Err(format!(
                    "time history column {name} has {len} samples, time has {n}"
                ));
            }
        }
        if !self.extra_load_l1_n.is_empty() && self.extra_load_l1_n.len() != n {
            return Err(format!(
                "time history column extra_load_l1_n has {} samples, time has {n} (or must be empty)",
                self.extra_load_l1_n.len()
            ));
        }
        if let Some(i) = self.time_s.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!("time column does not increase at sample {}", i + 1));
        }
        Ok(())
    }

    /// Largest |e| over all nodes at sample `i`, mm.
    pub fn max_abs_error_at(&self, i: usize) -> f64 {
        self.error_mm.iter().map(|c| c[i].abs()).fold(0.0, f64::max)
    }

    /// The earliest time after which max |e| over all nodes stays below `tolerance_mm` to the end,
    /// s; `None` if the last sample is not below it (or there are no samples).
    pub fn time_to_converge(&self, tolerance_mm: f64) -> Option<f64> {
        let n = self.time_s.len();
        if n == 0 || self.max_abs_error_at(n - 1) >= tolerance_mm {
            return None;
        }
        let last_above = (0..n)
            .rev()
            .find(|&i| self.max_abs_error_at(i) >= tolerance_mm);
        Some(match last_above {
            Some(i) => self.time_s[i + 1],
            None => self.time_s[0],
        })
    }
}

/// A controlled co-simulation of one loading case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlledRun {
    /// Loading case of Table 1 (1..=5).
    pub case: u8,
    /// The controller FMU used.
    pub controller: ControllerKind,
    /// Simulated stop time, s (20 s in the paper).
    pub stop_time_s: f64,
    /// Communication step, s.
    pub step_s: f64,
    /// The state at the stop time.
    pub steady: SteadyState,
    /// Largest |e| over the five nodes at the stop time, mm.
    pub max_abs_error_mm: f64,
    /// Time after which max |e| stays below the paper's 0.2 mm, s; `None` if it never does.
    pub time_to_converge_s: Option<f64>,
    /// Largest |e| over the whole run (transient included), mm.
    pub peak_abs_error_mm: f64,
    /// Recorded time histories (possibly decimated).
    pub history: TimeHistory,
}

/// A controlled run that did not complete.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlledFailure {
    /// Loading case (1..=5).
    pub case: u8,
    /// The controller FMU used.
    pub controller: ControllerKind,
    /// What went wrong.
    pub failure: RunFailure,
}

/// When and where an uncontrolled run left the stability bound.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instability {
    /// Simulated time, s.
    pub time_s: f64,
    /// The node whose lateral deflection exceeded the bound (`L1`..`L5`).
    pub node: String,
    /// Its lateral deflection from the target, mm.
    pub deflection_mm: f64,
}

/// A run of one loading case with all activations 0.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UncontrolledRun {
    /// Loading case (1..=5).
    pub case: u8,
    /// The instability the plant reported, or `None` if the run reached its stop time.
    pub instability: Option<Instability>,
    /// Simulated time reached, s.
    pub end_time_s: f64,
    /// Time column, s.
    pub time_s: Vec<f64>,
    /// Lateral deflection from the target per node (Z − Z_target), mm, [`NODES`] order.
    pub deflection_mm: [Vec<f64>; 5],
}

/// The static analyses of one loading case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StaticsCase {
    /// Loading case (1..=5).
    pub case: u8,
    /// The plant's static inverse.
    pub static_inverse: Outcome<SteadyState>,
    /// Largest residual force of the static inverse, N.
    pub static_inverse_residual_n: Option<f64>,
    /// The follower-load equilibrium (closed form).
    pub follower_load: Outcome<SteadyState>,
    /// Stability at the static-inverse state with activations frozen.
    pub stability: Outcome<StabilitySummary>,
}

/// One point of the load sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// P at L1, N.
    pub load_l1_n: f64,
    /// The controlled steady state, or why there is none.
    pub steady: Outcome<SteadyState>,
    /// Largest |e| at the end of the run, mm (when it ran).
    pub max_abs_error_mm: Option<f64>,
}

/// The load sweep: case 2 with P at L1 from 150 to 750 N, controlled.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadSweep {
    /// Loading case the sweep starts from (2).
    pub case: u8,
    /// The controller used.
    pub controller: Option<ControllerKind>,
    /// Points in increasing load.
    pub points: Vec<SweepPoint>,
}

/// The Fig. 7 perturbation: +100 N at L1 for 0.5 s once case 1 has settled.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PerturbationRun {
    /// Loading case (1).
    pub case: u8,
    /// Extra load at L1, N.
    pub extra_load_n: f64,
    /// When the extra load is applied, s.
    pub start_s: f64,
    /// How long it is held, s.
    pub duration_s: f64,
    /// Largest |e| from the start of the perturbation to the end of the run, mm.
    pub max_abs_error_mm: f64,
    /// Largest |e| at the end of the run, mm.
    pub final_abs_error_mm: f64,
    /// Time histories around the perturbation (`extra_load_l1_n` recorded).
    pub history: TimeHistory,
}

/// A steady state computed with one modelling choice changed (mesh refinement, passive force).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Variation {
    /// Loading case of the paper's Table 1 (1..=5).
    pub case: u8,
    /// The parameter changed, as named in the plant's parameters (e.g. `elements_per_segment`).
    pub parameter: String,
    /// Its value, as text (e.g. `4`, `off`).
    pub value: String,
    /// Whether this is the default value.
    pub is_default: bool,
    /// How the steady state was obtained.
    pub source: Source,
    /// The steady state, or why there is none.
    pub steady: Outcome<SteadyState>,
}

/// One modelling decision with its value, as in the parameter structs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModellingDecision {
    /// Group: `plant`, `controller`, `pid`, `master`.
    pub group: String,
    /// Field name in the parameter struct.
    pub name: String,
    /// Value, as text.
    pub value: String,
    /// Unit, derived from the field name's suffix (`_mm`, `_n`, `_s`, ...) or empty.
    pub unit: String,
    /// What the paper or the model spec says about it.
    pub note: String,
}

/// Where and how the reproduction ran.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Wall time of the whole reproduction, s.
    pub wall_time_s: Option<f64>,
    /// Co-simulation algorithm (`jacobi` / `gauss-seidel`).
    pub algorithm: String,
    /// Any free-form notes (tool versions, FMU paths).
    pub notes: Vec<String>,
}

/// Everything the reproduction produced: the input of the report writers.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reproduction {
    /// Completed controlled runs, both controllers, any order.
    pub controlled: Vec<ControlledRun>,
    /// Controlled runs that did not complete.
    pub controlled_failed: Vec<ControlledFailure>,
    /// Uncontrolled runs, one per case.
    pub uncontrolled: Vec<UncontrolledRun>,
    /// Static analyses, one per case.
    pub statics: Vec<StaticsCase>,
    /// The load sweep.
    pub sweep: Option<LoadSweep>,
    /// The Fig. 7 perturbation.
    pub perturbation: Option<Outcome<PerturbationRun>>,
    /// Mesh refinement of case 3 (1, 2, 4, 8 elements per segment).
    pub mesh_refinement: Vec<Variation>,
    /// Passive force off / on for case 3.
    pub passive: Vec<Variation>,
    /// The vertebra mass × exchange step study, when it was part of the reproduction.
    pub dynamics: Option<super::dynamics::DynamicsStudy>,
    /// The modelling decisions with their values.
    pub decisions: Vec<ModellingDecision>,
    /// Provenance.
    pub info: RunInfo,
    /// The long campaigns' results read back for the report (not part of the summary).
    #[serde(skip)]
    pub campaigns: super::campaign::Campaigns,
}

impl Reproduction {
    /// The controlled run of `case` with `controller`, if it completed.
    pub fn controlled_run(&self, case: u8, controller: ControllerKind) -> Option<&ControlledRun> {
        self.controlled
            .iter()
            .find(|r| r.case == case && r.controller == controller)
    }

    /// Why the controlled run of `case` with `controller` has no result, if known.
    pub fn controlled_failure(&self, case: u8, controller: ControllerKind) -> Option<&RunFailure> {
        self.controlled_failed
            .iter()
            .find(|f| f.case == case && f.controller == controller)
            .map(|f| &f.failure)
    }

    /// The static analyses of `case`, if run.
    pub fn statics_case(&self, case: u8) -> Option<&StaticsCase> {
        self.statics.iter().find(|s| s.case == case)
    }

    /// The uncontrolled run of `case`, if run.
    pub fn uncontrolled_run(&self, case: u8) -> Option<&UncontrolledRun> {
        self.uncontrolled.iter().find(|u| u.case == case)
    }
}

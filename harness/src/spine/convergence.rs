//! Whether a run of the spine system converged: the error e = target − Z at the end, the
//! weaker-side activation of each level (co-activation), the peak |e|, the time after which |e|
//! stays below a limit and the peak muscle force, gathered row by row while the run goes (no
//! table kept, so a run at a fine exchange step costs no memory).
//!
//! Rows after an optional split time (e.g. the start of a perturbation) go to a second peak |e|
//! only, so one run can give both the settling of the loop and its response to a disturbance.

use std::sync::Arc;

use fmi_master::fmi::NullSink;
use fmi_master::master::{Experiment, Simulation};
use fmi_master::results::{Column, ResultSink};
use fmi_master::ssp::System;
use fmu_plant::names::{MUSCLE_NAMES, NODE_NAMES};
use serde::{Deserialize, Serialize};

use super::{CONTROLLER, PLANT};

/// What converging means (by default: below 0.01 mm at the end, no co-activation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Criteria {
    /// Largest |e| over the five nodes allowed at the end of the run (before the split), mm.
    pub error_limit_mm: f64,
    /// A level co-activates when the weaker of its two muscles ends above this activation (1).
    pub coactivation_threshold: f64,
}

impl Default for Criteria {
    /// |e| < 0.01 mm at the end, weaker-side activation ≤ 0.005 (the report's co-activation
    /// threshold: ~4.4 N, an order of magnitude below the smallest steady active force).
    fn default() -> Self {
        Criteria {
            error_limit_mm: 0.01,
            coactivation_threshold: crate::report::verdict::COACTIVATION_THRESHOLD,
        }
    }
}

/// Column indices of the recorded variables the metrics need.
#[derive(Clone, Debug, Default)]
struct Indices {
    node_z: [usize; 5],
    force: [usize; 10],
    activation: [usize; 10],
}

/// The metrics of one run, filled as a [`ResultSink`].
#[derive(Clone, Debug)]
pub struct LoopMetrics {
    targets_mm: [f64; 5],
    error_limit_mm: f64,
    split_s: f64,
    indices: Option<Indices>,
    /// Rows seen (settling and after the split).
    pub rows: usize,
    /// Time of the last row before (or at) the split, s.
    pub end_s: f64,
    /// max over nodes of |e| in the last row before the split, mm.
    pub final_abs_error_mm: f64,
    /// Largest max-over-nodes |e| before the split, mm.
    pub peak_abs_error_mm: f64,
    /// Time of the last row before the split with max |e| ≥ the error limit, s (`None`: none).
    pub last_above_limit_s: Option<f64>,
    /// Time of the row after `last_above_limit_s` (the time from which |e| stays below the limit
    /// to the split), s.
    pub below_limit_from_s: Option<f64>,
    /// Largest muscle force of any muscle before the split, N.
    pub peak_muscle_force_n: f64,
    /// Weaker-side activation of each level L1..L5 in the last row before the split (1).
    pub weaker_activation: [f64; 5],
    /// Largest max-over-nodes |e| after the split, mm (0 when no row came after it).
    pub peak_abs_error_after_split_mm: f64,
    /// max over nodes of |e| in the last row after the split, mm.
    pub final_abs_error_after_split_mm: f64,
    awaiting_first_below: bool,
}

impl LoopMetrics {
    /// Metrics against `targets_mm` (Z of L1..L5, mm); rows after `split_s` (s; `f64::INFINITY`
    /// for none) count only towards the after-split peak.
    pub fn new(targets_mm: [f64; 5], error_limit_mm: f64, split_s: f64) -> LoopMetrics {
        LoopMetrics {
            targets_mm,
            error_limit_mm,
            split_s,
            indices: None,
            rows: 0,
            end_s: f64::NAN,
            final_abs_error_mm: f64::NAN,
            peak_abs_error_mm: 0.0,
            last_above_limit_s: None,
            below_limit_from_s: None,
            peak_muscle_force_n: 0.0,
            weaker_activation: [f64::NAN; 5],
            peak_abs_error_after_split_mm: 0.0,
            final_abs_error_after_split_mm: f64::NAN,
            awaiting_first_below: true,
        }
    }

    /// Time from which max |e| stays below the limit up to the split, s; `None` if the last row
    /// before the split is not below it.
    pub fn time_below_limit_s(&self) -> Option<f64> {
        if self.final_abs_error_mm.is_nan() || self.final_abs_error_mm >= self.error_limit_mm {
            return None;
        }
        self.below_limit_from_s
    }

    /// Whether the metrics meet `criteria`: the run completed (`completed`), |e| at the end below
    /// the limit, no level co-activated. The detail is one line with the figures.
    pub fn judge(&self, criteria: &Criteria, completed: Result<(), String>) -> (bool, String) {
        if let Err(why) = completed {
            return (false, format!("run stopped: {why}"));
        }
        let worst = self
            .weaker_activation
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, f64::NAN));
        let converged = self.final_abs_error_mm < criteria.error_limit_mm;
        let single = worst.1 <= criteria.coactivation_threshold;
        let detail = format!(
            "|e| {:.3e} mm at {:.3} s (limit {}), weaker-side activation {:.2e} at {} (limit {}), \
             peak |e| {:.3e} mm, peak force {:.1} N",
            self.final_abs_error_mm,
            self.end_s,
            criteria.error_limit_mm,
            worst.1,
            NODE_NAMES[worst.0],
            criteria.coactivation_threshold,
            self.peak_abs_error_mm,
            self.peak_muscle_force_n,
        );
        (converged && single, detail)
    }
}

/// Runs `system` through `experiment` into `metrics`. The outer error: the system could not be
/// set up or the master failed; the inner one: an FMU stopped the run (e.g. the plant's
/// instability bound), with the master's one-line reason.
pub fn run_into(
    system: &System,
    experiment: Experiment,
    metrics: &mut LoopMetrics,
) -> Result<Result<(), String>, String> {
    let mut sim = Simulation::new(system, experiment, Arc::new(NullSink))
        .map_err(|e| format!("cannot set up the system: {e}"))?;
    let outcome = sim.run(metrics, &mut |_| {}).map_err(|e| e.to_string())?;
    Ok(match outcome.failure {
        Some(f) => Err(f.to_string()),
        None => Ok(()),
    })
}

fn find(columns: &[Column], name: &str) -> std::io::Result<usize> {
    columns.iter().position(|c| c.name == name).ok_or_else(|| {
        std::io::Error::other(format!(
            "the run does not record `{name}` (is this the spine system of a plant and a controller?)"
        ))
    })
}

impl ResultSink for LoopMetrics {
    fn begin(&mut self, columns: &[Column]) -> std::io::Result<()> {
        let mut ix = Indices::default();
        for (k, node) in NODE_NAMES.iter().enumerate() {
            ix.node_z[k] = find(columns, &format!("{PLANT}.node.{node}.z"))?;
        }
        for (k, muscle) in MUSCLE_NAMES.iter().enumerate() {
            ix.force[k] = find(columns, &format!("{PLANT}.muscle.{muscle}.force"))?;
            ix.activation[k] =
                find(columns, &format!("{CONTROLLER}.muscle.{muscle}.activation"))
                    .or_else(|_| find(columns, &format!("{PLANT}.muscle.{muscle}.activation")))?;
        }
        self.indices = Some(ix);
        Ok(())
    }

    fn row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
        let Some(ix) = &self.indices else {
            return Err(std::io::Error::other("row before begin"));
        };
        self.rows += 1;
        let abs_error = (0..5)
            .map(|k| (self.targets_mm[k] - values[ix.node_z[k]]).abs())
            .fold(0.0, f64::max);
        if time > self.split_s {
            self.peak_abs_error_after_split_mm = self.peak_abs_error_after_split_mm.max(abs_error);
            self.final_abs_error_after_split_mm = abs_error;
            return Ok(());
        }
        self.end_s = time;
        self.final_abs_error_mm = abs_error;
        self.peak_abs_error_mm = self.peak_abs_error_mm.max(abs_error);
        if abs_error >= self.error_limit_mm {
            self.last_above_limit_s = Some(time);
            self.awaiting_first_below = true;
        } else if self.awaiting_first_below {
            self.below_limit_from_s = Some(time);
            self.awaiting_first_below = false;
        }
        let peak_force = ix.force.iter().map(|&i| values[i]).fold(0.0, f64::max);
        self.peak_muscle_force_n = self.peak_muscle_force_n.max(peak_force);
        for level in 0..5 {
            let a = values[ix.activation[2 * level]];
            let b = values[ix.activation[2 * level + 1]];
            self.weaker_activation[level] = a.min(b);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_master::fmi::VariableType;

    fn columns() -> Vec<Column> {
        let mut c = Vec::new();
        for node in NODE_NAMES {
            c.push(format!("{PLANT}.node.{node}.z"));
        }
        for m in MUSCLE_NAMES {
            c.push(format!("{PLANT}.muscle.{m}.force"));
            c.push(format!("{CONTROLLER}.muscle.{m}.activation"));
        }
        c.into_iter()
            .map(|name| Column {
                name,
                kind: VariableType::Real,
            })
            .collect()
    }

    /// A row with every node at target − e, every force `f`, activations (right, left) per level.
    fn row(e: f64, f: f64, left: f64, right: f64) -> Vec<f64> {
        let mut v = vec![e; 5];
        for k in 0..10 {
            v.push(f);
            v.push(if k % 2 == 0 { left } else { right });
        }
        v.iter_mut().take(5).for_each(|z| *z = -e);
        v
    }

    #[test]
    fn metrics_follow_the_rows_and_judge_the_criteria() {
        let mut m = LoopMetrics::new([0.0; 5], 0.01, 2.0);
        m.begin(&columns()).unwrap();
        m.row(0.0, &row(0.0, 0.0, 0.0, 0.0)).unwrap();
        m.row(0.5, &row(0.05, 120.0, 0.3, 0.0)).unwrap();
        m.row(1.0, &row(0.02, 80.0, 0.2, 0.0)).unwrap();
        m.row(1.5, &row(0.004, 60.0, 0.1, 0.001)).unwrap();
        m.row(2.0, &row(0.002, 60.0, 0.1, 0.001)).unwrap();
        m.row(2.5, &row(0.3, 90.0, 0.1, 0.0)).unwrap();
        assert_eq!(m.rows, 6);
        assert_eq!(m.end_s, 2.0);
        assert_eq!(m.final_abs_error_mm, 0.002);
        assert_eq!(m.peak_abs_error_mm, 0.05);
        assert_eq!(m.peak_muscle_force_n, 120.0);
        assert_eq!(m.time_below_limit_s(), Some(1.5));
        assert_eq!(m.peak_abs_error_after_split_mm, 0.3);
        let (ok, detail) = m.judge(&Criteria::default(), Ok(()));
        assert!(ok, "{detail}");
        let strict = Criteria {
            error_limit_mm: 0.001,
            ..Criteria::default()
        };
        assert!(!m.judge(&strict, Ok(())).0);
        let (ok, detail) = m.judge(&Criteria::default(), Err("Unstable at L3".into()));
        assert!(!ok && detail.contains("Unstable at L3"));
    }

    #[test]
    fn co_activation_fails_and_missing_columns_are_named() {
        let mut m = LoopMetrics::new([0.0; 5], 0.01, f64::INFINITY);
        m.begin(&columns()).unwrap();
        m.row(1.0, &row(0.001, 60.0, 0.1, 0.02)).unwrap();
        let (ok, detail) = m.judge(&Criteria::default(), Ok(()));
        assert!(!ok && detail.contains("2.00e-2"), "{detail}");
        let mut m = LoopMetrics::new([0.0; 5], 0.01, f64::INFINITY);
        let err = m.begin(&columns()[1..]).unwrap_err();
        assert!(err.to_string().contains("plant.node.L1.z"), "{err}");
    }
}

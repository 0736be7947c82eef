//! Tests of the reproduction report with SYNTHETIC data built here: none of these numbers comes
//! from the model or the paper's experiments; they only have plausible shapes and magnitudes so
//! that every table, figure and verdict of the report is exercised.
//!
//! Set `SPINE_REPORT_KEEP=/some/dir` to keep the rendered synthetic report there for looking at.

use std::f64::consts::PI;
use std::path::Path;

use harness::report::data::{
    ControlledFailure, ControlledRun, ControllerKind, Instability, LoadSweep, ModellingDecision,
    PerturbationRun, Reproduction, RunFailure, RunInfo, Source, StabilitySummary, StaticsCase,
    SteadyState, SweepPoint, TimeHistory, UncontrolledRun, Variation,
};
use harness::report::dynamics::{
    Cell, CellFigures, ConfigurationResult, DynamicsGrid, DynamicsStudy,
};
use harness::report::figures::FIGURES;
use harness::report::markdown::SECTIONS;
use harness::report::reference::CLAIMS;
use harness::report::verdict::{self, Status};
use harness::report::{decisions, write_report};

const NODE_Z: [f64; 5] = [10.0, 6.2, 3.0, 1.7, 0.4];
const NODE_X: [f64; 5] = [190.0, 150.0, 105.0, 80.0, 38.0];
const LOADS: [[f64; 5]; 5] = [
    [635.0, 0.0, 0.0, 0.0, 0.0],
    [350.0, 50.0, 50.0, 50.0, 50.0],
    [110.0; 5],
    [110.0; 5],
    [110.0; 5],
];

/// A synthetic steady state: one active muscle per level (right, except L2 left in cases 3 and 5,
/// the paper's pattern), forces decreasing downwards by `decay` per level from `top` N.
fn steady(case: u8, top: f64, decay: f64) -> SteadyState {
    let mut s = SteadyState::default();
    for l in 0..5 {
        let f = top * (1.0 - decay * l as f64);
        let side = if l == 1 && (case == 3 || case == 5) {
            0
        } else {
            1
        };
        s.muscle_force_n[2 * l + side] = f;
        s.activation[2 * l + side] = f / (800.0 * 1.1);
    }
    let loads = LOADS[usize::from(case) - 1];
    let mut above = 0.0;
    for i in 0..5 {
        above += loads[i] + 0.97 * (s.muscle_force_n[2 * i] + s.muscle_force_n[2 * i + 1]);
        s.compression_n[i] = above;
        s.shear_n[i] = 1.5 * (i as f64 - 2.0);
        s.follower_angle_deg[i] = (s.shear_n[i].abs() / above).atan().to_degrees();
        s.node_x_mm[i] = NODE_X[i] - 0.05 * above / 100.0;
        s.node_z_mm[i] = NODE_Z[i];
    }
    s
}

/// A synthetic time history over [t0, t1] with step dt: decaying oscillating errors, forces that
/// overshoot then settle to `s`, and an optional extra load pulse (start, duration, N).
fn history(
    t0: f64,
    t1: f64,
    dt: f64,
    s: &SteadyState,
    pulse: Option<(f64, f64, f64)>,
) -> TimeHistory {
    let n = ((t1 - t0) / dt).round() as usize + 1;
    let mut h = TimeHistory {
        time_s: (0..n).map(|i| t0 + i as f64 * dt).collect(),
        ..Default::default()
    };
    let bump = |t: f64| match pulse {
        Some((start, dur, _)) if t >= start => {
            let on = (1.0 - (-(t - start) / 0.05).exp()).min(1.0);
            if t < start + dur {
                on
            } else {
                on * (-(t - start - dur) / 0.1).exp()
            }
        }
        _ => 0.0,
    };
    for k in 0..5 {
        let (a, w, tau) = (
            1.2 / (1.0 + k as f64),
            2.0 * PI * (3.0 + k as f64),
            0.15 + 0.02 * k as f64,
        );
        h.error_mm[k] = h
            .time_s
            .iter()
            .map(|&t| {
                let tt = t - t0;
                a * (-tt / tau).exp() * (w * tt).sin() + 0.4 * bump(t) / (1.0 + k as f64)
            })
            .collect();
        h.error_rate_mm_per_s[k] = h
            .time_s
            .iter()
            .map(|&t| {
                let tt = t - t0;
                a * (-tt / tau).exp() * (w * (w * tt).cos() - (w * tt).sin() / tau)
            })
            .collect();
    }
    for m in 0..10 {
        let f_ss = s.muscle_force_n[m];
        h.muscle_force_n[m] = h
            .time_s
            .iter()
            .map(|&t| {
                let tt = t - t0;
                let transient =
                    250.0 * (-tt / 0.25).exp() * (1.0 + (7.0 * tt + m as f64).sin()) / 2.0;
                f_ss + transient
                    + if f_ss > 0.0 {
                        0.3 * f_ss * bump(t)
                    } else {
                        0.0
                    }
            })
            .collect();
    }
    if let Some((_, _, load)) = pulse {
        h.extra_load_l1_n = h
            .time_s
            .iter()
            .map(|&t| {
                let (start, dur, _) = pulse.unwrap();
                if t >= start && t < start + dur {
                    load
                } else {
                    0.0
                }
            })
            .collect();
    }
    h
}

fn controlled(case: u8, kind: ControllerKind, max_e: f64) -> ControlledRun {
    let s = steady(case, 80.0 - 8.0 * f64::from(case), 0.2);
    let history = if case == 1 && kind == ControllerKind::NeuroFuzzy {
        history(0.0, 20.0, 0.002, &s, None)
    } else {
        history(0.0, 20.0, 0.05, &s, None)
    };
    ControlledRun {
        case,
        controller: kind,
        stop_time_s: 20.0,
        step_s: 0.001,
        steady: s,
        max_abs_error_mm: max_e,
        time_to_converge_s: history.time_to_converge(0.2),
        peak_abs_error_mm: 1.2,
        history,
    }
}

fn statics(case: u8) -> StaticsCase {
    let mut si = steady(case, 80.0 - 8.0 * f64::from(case), 0.2);
    si.muscle_force_n[1] += 0.3;
    let fl = steady(case, 95.0 - 8.0 * f64::from(case), 0.19);
    let eigenvalues: Vec<f64> = (0..15)
        .map(|i| -30.0 + 12.0 * i as f64 + 0.5 * f64::from(case))
        .collect();
    let negative_count = eigenvalues.iter().filter(|v| **v < 0.0).count();
    StaticsCase {
        case,
        static_inverse: Ok(si),
        static_inverse_residual_n: Some(1e-9),
        follower_load: Ok(fl),
        stability: Ok(StabilitySummary {
            eigenvalues,
            negative_count,
        }),
    }
}

fn sweep_points(curvature: f64) -> Vec<SweepPoint> {
    (0..13)
        .map(|i| {
            let p = 150.0 + 50.0 * i as f64;
            let mut s = steady(2, 10.0, 0.2);
            for m in 0..10 {
                if s.muscle_force_n[m] > 0.0 {
                    s.muscle_force_n[m] =
                        (0.12 - 0.02 * (m / 2) as f64) * p + 2.0 + curvature * (p - 450.0).powi(2);
                }
            }
            SweepPoint {
                load_l1_n: p,
                steady: Ok(s),
                max_abs_error_mm: Some(0.01),
            }
        })
        .collect()
}

fn uncontrolled(case: u8) -> UncontrolledRun {
    let tau = 0.05 + 0.01 * f64::from(case);
    let t_end = tau * (20.0f64 / 0.01).ln();
    let time_s: Vec<f64> = (0..=200).map(|i| t_end * i as f64 / 200.0).collect();
    let deflection_mm = std::array::from_fn(|k| {
        time_s
            .iter()
            .map(|&t| 0.01 * (t / tau).exp() * (1.0 - 0.15 * k as f64))
            .collect()
    });
    UncontrolledRun {
        case,
        instability: Some(Instability {
            time_s: t_end,
            node: "L1".into(),
            deflection_mm: 20.0,
        }),
        end_time_s: t_end,
        time_s,
        deflection_mm,
    }
}

/// Synthetic parameters standing in for the plant's parameter struct.
#[derive(serde::Serialize)]
struct SyntheticPlantParams {
    loads_n: [f64; 5],
    ramp_time_s: f64,
    origin_distance_mm: f64,
    ei_nmm2: f64,
    passive_force: bool,
    elements_per_segment: usize,
    rayleigh_alpha_per_s: f64,
}

fn variation(parameter: &str, value: &str, is_default: bool, scale: f64) -> Variation {
    let mut s = steady(3, 56.0 * scale, 0.2);
    s.compression_n[4] *= scale;
    Variation {
        case: 3,
        parameter: parameter.into(),
        value: value.into(),
        is_default,
        source: Source::StaticInverse,
        steady: Ok(s),
    }
}

/// A complete, plausible synthetic reproduction in which every claim holds.
/// A mass × step study: 1 kg converges at 0.1 ms and goes unstable at 0.2 ms; 50 kg converges
/// at 1 ms but does not hold the perturbation.
fn synthetic_dynamics() -> DynamicsStudy {
    let figures = |converged: bool, held: bool, stopped: Option<f64>| CellFigures {
        converged,
        detail: "synthetic".into(),
        final_abs_error_mm: if converged { 0.003 } else { 5.0 },
        peak_abs_error_mm: 0.09,
        time_below_limit_s: converged.then_some(1.25),
        peak_muscle_force_n: 282.0,
        max_weaker_activation: 0.0,
        perturbation_peak_abs_error_mm: converged.then_some(if held { 0.01 } else { 2.5 }),
        perturbation_held: held,
        stopped: stopped.map(|t| RunFailure {
            time_s: Some(t),
            message: "synthetic: unstable".into(),
        }),
    };
    let grid = DynamicsGrid::default();
    let config = |i: usize, cells: Vec<Cell>| ConfigurationResult {
        configuration: grid.configurations[i].clone(),
        cells,
    };
    DynamicsStudy {
        case: 1,
        algorithm: "jacobi".into(),
        settle_s: 20.0,
        criteria: grid.criteria,
        configurations: vec![
            config(
                1,
                vec![
                    Cell {
                        step_s: 1e-4,
                        figures: Ok(figures(true, true, None)),
                    },
                    Cell {
                        step_s: 2e-4,
                        figures: Ok(figures(false, false, Some(0.58))),
                    },
                ],
            ),
            config(
                3,
                vec![Cell {
                    step_s: 1e-3,
                    figures: Ok(figures(true, false, None)),
                }],
            ),
        ],
    }
}

fn synthetic() -> Reproduction {
    let mut controlled_runs = Vec::new();
    for case in 1..=5u8 {
        controlled_runs.push(controlled(
            case,
            ControllerKind::NeuroFuzzy,
            0.01 * f64::from(case),
        ));
        if case != 4 {
            controlled_runs.push(controlled(case, ControllerKind::Pid, 0.002));
        }
    }
    let s1 = steady(1, 72.0, 0.2);
    let mut decisions = decisions::from_params(
        "plant",
        &SyntheticPlantParams {
            loads_n: LOADS[0],
            ramp_time_s: 0.2,
            origin_distance_mm: 50.0,
            ei_nmm2: 1.9e6,
            passive_force: false,
            elements_per_segment: 1,
            rayleigh_alpha_per_s: 200.0,
        },
    );
    decisions.push(ModellingDecision {
        group: "controller".into(),
        name: "k_alpha".into(),
        value: "0.2".into(),
        unit: String::new(),
        note: decisions::note_of("k_alpha").into(),
    });
    Reproduction {
        controlled: controlled_runs,
        controlled_failed: vec![ControlledFailure {
            case: 4,
            controller: ControllerKind::Pid,
            failure: RunFailure {
                time_s: Some(0.42),
                message: "synthetic: plant reported Unstable".into(),
            },
        }],
        uncontrolled: (1..=5).map(uncontrolled).collect(),
        statics: (1..=5).map(statics).collect(),
        sweep: Some(LoadSweep {
            case: 2,
            controller: Some(ControllerKind::NeuroFuzzy),
            points: sweep_points(0.0),
        }),
        perturbation: Some(Ok(PerturbationRun {
            case: 1,
            extra_load_n: 100.0,
            start_s: 20.0,
            duration_s: 0.5,
            max_abs_error_mm: 0.45,
            final_abs_error_mm: 0.003,
            history: history(19.5, 22.0, 0.002, &s1, Some((20.0, 0.5, 100.0))),
        })),
        mesh_refinement: [
            ("1", true, 1.0),
            ("2", false, 1.01),
            ("4", false, 1.012),
            ("8", false, 1.0125),
        ]
        .iter()
        .map(|(v, d, s)| variation("elements_per_segment", v, *d, *s))
        .collect(),
        passive: vec![
            variation("passive_force", "off", true, 1.0),
            variation("passive_force", "on", false, 1.4),
        ],
        dynamics: Some(synthetic_dynamics()),
        decisions,
        info: RunInfo {
            wall_time_s: Some(12.3),
            algorithm: "gauss-seidel".into(),
            notes: vec!["SYNTHETIC DATA".into()],
        },
        campaigns: Default::default(),
    }
}

fn out_dir(tag: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let dir = match std::env::var_os("SPINE_REPORT_KEEP") {
        Some(d) => Path::new(&d).join(tag),
        None => tmp.path().join(tag),
    };
    (tmp, dir)
}

#[test]
fn report_holds_every_section_figure_and_verdict() {
    let rep = synthetic();
    let (_tmp, dir) = out_dir("full");
    let written = write_report(&rep, &dir).unwrap();
    let md = std::fs::read_to_string(&written.report).unwrap();
    for s in SECTIONS {
        assert!(md.contains(&format!("\n{s}\n")), "missing section {s}");
    }
    for f in &written.figures {
        assert!(f.result.is_ok(), "{}: {:?}", f.spec.file, f.result);
        let bytes = std::fs::read(dir.join(f.spec.file)).unwrap();
        assert_eq!(
            &bytes[..8],
            b"\x89PNG\r\n\x1a\n",
            "{} is not a PNG",
            f.spec.file
        );
        assert!(
            md.contains(&format!("]({})", f.spec.file)),
            "{} not embedded",
            f.spec.file
        );
    }
    assert_eq!(written.figures.len(), FIGURES.len());
    for c in CLAIMS {
        assert!(md.contains(c.statement), "verdict for {} missing", c.id);
    }
    // In this synthetic data every claim holds.
    for v in &written.verdicts {
        assert_eq!(
            v.status,
            Status::Pass,
            "{}: {} {:?}",
            v.id,
            v.measured,
            v.details
        );
        assert!(md.contains(&format!("**PASS** — {}", v.statement)));
    }
    // Table 3 as published sits beside ours: spot-check published cells and a difference.
    assert!(
        md.contains("| compression | L5-S1 | 804 |"),
        "case 2 published control L5-S1"
    );
    assert!(md.contains("| 938 |"), "case 4 published equilibrium L5-S1");
    assert!(md.contains("The paper's Table 3 has no case 1"));
    assert!(md.contains("| 1 | 41 |"), "paper RMSE of case 1");
    assert!(md.contains("PidController run of case 4 failed at t = 0.420 s"));
    assert!(md.contains("`ei_nmm2` | 1.9e6 | N·mm² |"));
    // The mass × step study: the largest converged grid step per mass, each cell, and the
    // perturbation claim that fails where the loop converged but did not hold it.
    assert!(
        md.contains("| 1 kg | 0.100 | 0.200 | `mass.vertebra` = 0.001 |"),
        "{md}"
    );
    assert!(md.contains("| 1 kg | 0.200 | no: unstable at 0.580 s |"));
    assert!(md.contains("| 1 kg | 0.100 | yes | 0.0030 | 0.0900 | 1.25 | 282.0 | 0.0100 | yes |"));
    assert!(md.contains(
        "The paper's perturbation claim fails with the loop converged at: 50 kg (first defaults) at 1.000 ms."
    ));
    let json = std::fs::read_to_string(&written.summary).unwrap();
    assert!(
        json.contains("\"dynamics\""),
        "summary.json holds the study"
    );
    // No temporary file left behind.
    for e in std::fs::read_dir(&dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!name.starts_with(".partial-"), "left {name}");
    }
}

#[test]
fn summary_json_has_the_five_cases_in_the_architecture_schema() {
    let rep = synthetic();
    let (_tmp, dir) = out_dir("json");
    let written = write_report(&rep, &dir).unwrap();
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&written.summary).unwrap()).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 5);
    for (i, c) in cases.iter().enumerate() {
        assert_eq!(c["case"], i + 1);
        assert_eq!(c["source"], "cosimulation");
        assert_eq!(c["muscles"].as_array().unwrap().len(), 10);
        assert_eq!(c["segments"].as_array().unwrap().len(), 5);
        assert_eq!(c["nodes"].as_array().unwrap().len(), 5);
        assert!(c["max_abs_error"].is_f64() && c["time"] == 20.0);
        assert_eq!(c["muscles"][1]["name"], "L1_right");
        assert_eq!(c["segments"][4]["name"], "L5-S1");
        // Each case parses back into the harness's summary type.
        let _: harness::summary::CaseSummary = serde_json::from_value(c.clone()).unwrap();
    }
    assert_eq!(v["sweep"]["points"].as_array().unwrap().len(), 13);
    assert_eq!(v["perturbation"]["extra_load"], 100.0);
    assert_eq!(v["verdicts"].as_array().unwrap().len(), CLAIMS.len());
    assert_eq!(v["verdicts"][0]["status"], "PASS");
    assert_eq!(v["verdicts"][0]["id"], "steady_error");
    assert_eq!(v["missing"][0]["controller"], "PidController");
    assert_eq!(
        v["statics"][2]["static_inverse"]["source"],
        "static-inverse"
    );
    assert!(v["statics"][2]["static_inverse"]["stability"]["negative_count"].is_u64());
}

#[test]
fn empty_reproduction_still_writes_a_report_with_every_claim_failing() {
    let rep = Reproduction::default();
    let (_tmp, dir) = out_dir("empty");
    let written = write_report(&rep, &dir).unwrap();
    let md = std::fs::read_to_string(&written.report).unwrap();
    for s in SECTIONS {
        assert!(md.contains(s), "missing section {s}");
    }
    assert!(written.verdicts.iter().all(|v| v.status == Status::Fail));
    assert!(written.figures.iter().all(|f| f.result.is_err()));
    assert!(md.contains("not drawn: no data"));
    assert!(!dir.join(FIGURES[0].file).exists(), "no PNG without data");
}

// ---- verdict logic, threshold by threshold ----

#[test]
fn steady_error_threshold_is_0_2_mm_after_20_s() {
    let mut rep = synthetic();
    assert_eq!(verdict::steady_error(&rep).status, Status::Pass);
    rep.controlled[0].max_abs_error_mm = 0.199;
    assert_eq!(verdict::steady_error(&rep).status, Status::Pass);
    rep.controlled[0].max_abs_error_mm = 0.201;
    let v = verdict::steady_error(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(v.measured.contains("0.2010 mm (case 1)"), "{}", v.measured);
    let mut rep = synthetic();
    rep.controlled[0].stop_time_s = 10.0;
    assert_eq!(
        verdict::steady_error(&rep).status,
        Status::Fail,
        "a 10 s run shows nothing about 20 s"
    );
    let mut rep = synthetic();
    rep.controlled
        .retain(|r| !(r.case == 3 && r.controller == ControllerKind::NeuroFuzzy));
    let v = verdict::steady_error(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(v.details.iter().any(|d| d == "case 3: not run"));
}

#[test]
fn coactivation_counts_the_weaker_side_above_threshold() {
    let mut rep = synthetic();
    assert_eq!(verdict::no_coactivation(&rep).status, Status::Pass);
    rep.controlled[0].steady.activation[4] = verdict::COACTIVATION_THRESHOLD * 0.9; // L3_left, weak
    assert_eq!(verdict::no_coactivation(&rep).status, Status::Pass);
    rep.controlled[0].steady.activation[4] = verdict::COACTIVATION_THRESHOLD * 1.1;
    let v = verdict::no_coactivation(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(
        v.details[0].starts_with("case 1: co-activation at L3"),
        "{:?}",
        v.details
    );
}

#[test]
fn forces_not_decreasing_are_located_and_compared_with_the_static_inverse() {
    let mut rep = synthetic();
    assert_eq!(verdict::forces_decrease(&rep).status, Status::Pass);
    // Case 1: L3 (right) above L2 in the controlled run only.
    rep.controlled[0].steady.muscle_force_n[5] = 100.0;
    let v = verdict::forces_decrease(&rep);
    assert_eq!(v.status, Status::Fail);
    assert_eq!(v.measured, "decreasing in 4 of 5 cases");
    assert!(
        v.details[0].contains("L2 57.6 N ≤ L3 100.0 N"),
        "{:?}",
        v.details
    );
    assert!(
        v.details[0].contains("orders these levels differently"),
        "{:?}",
        v.details
    );
    // The same in the static inverse: then the geometry and loads decide it.
    if let Ok(si) = rep.statics[0].static_inverse.as_mut() {
        si.muscle_force_n[5] = 100.0;
    }
    let v = verdict::forces_decrease(&rep);
    assert!(
        v.details[0].contains("the static inverse has the same order"),
        "{:?}",
        v.details
    );
}

#[test]
fn follower_angle_limit_is_3_degrees() {
    let mut rep = synthetic();
    rep.controlled[2].steady.follower_angle_deg[2] = 2.99;
    assert_eq!(verdict::follower_angle(&rep).status, Status::Pass);
    rep.controlled[2].steady.follower_angle_deg[2] = 3.01;
    let v = verdict::follower_angle(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(v.measured.contains("3.010 deg"), "{}", v.measured);
    rep.controlled[2].steady.follower_angle_deg[2] = f64::NAN;
    assert_eq!(
        verdict::follower_angle(&rep).status,
        Status::Fail,
        "NaN never passes"
    );
}

#[test]
fn sweep_linearity_uses_r2_range_and_active_set() {
    let mut rep = synthetic();
    let v = verdict::linear_sweep(&rep);
    assert_eq!(v.status, Status::Pass, "{} {:?}", v.measured, v.details);
    assert!(
        v.measured.contains("over 5 active muscles and 13 loads"),
        "{}",
        v.measured
    );
    // Mild curvature stays linear (R² > 0.99); strong curvature does not.
    rep.sweep.as_mut().unwrap().points = sweep_points(2e-5);
    assert_eq!(verdict::linear_sweep(&rep).status, Status::Pass);
    rep.sweep.as_mut().unwrap().points = sweep_points(5e-4);
    let v = verdict::linear_sweep(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(
        v.details.iter().any(|d| d.contains("R² = ")),
        "{:?}",
        v.details
    );
    // A sweep that stops at 500 N does not cover the paper's range.
    rep.sweep.as_mut().unwrap().points = sweep_points(0.0)
        .into_iter()
        .filter(|p| p.load_l1_n <= 500.0)
        .collect();
    let v = verdict::linear_sweep(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(v.details[0].contains("covers 150-500 N"), "{:?}", v.details);
    // A muscle switching on at one load changes the active set.
    let mut pts = sweep_points(0.0);
    if let Ok(s) = pts[6].steady.as_mut() {
        s.muscle_force_n[0] = 30.0;
    }
    rep.sweep.as_mut().unwrap().points = pts;
    let v = verdict::linear_sweep(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(
        v.details
            .iter()
            .any(|d| d.contains("P = 450 N: active set changes")),
        "{:?}",
        v.details
    );
    // A failed point fails the claim.
    let mut pts = sweep_points(0.0);
    pts[3].steady = Err(RunFailure::new("synthetic failure"));
    rep.sweep.as_mut().unwrap().points = pts;
    assert_eq!(verdict::linear_sweep(&rep).status, Status::Fail);
    rep.sweep = None;
    assert_eq!(verdict::linear_sweep(&rep).status, Status::Fail);
}

#[test]
fn perturbation_bound_is_2_mm() {
    let mut rep = synthetic();
    let set = |rep: &mut Reproduction, e: f64| {
        if let Some(Ok(p)) = rep.perturbation.as_mut() {
            p.max_abs_error_mm = e;
        }
    };
    set(&mut rep, 1.99);
    assert_eq!(verdict::perturbation(&rep).status, Status::Pass);
    set(&mut rep, 2.01);
    assert_eq!(verdict::perturbation(&rep).status, Status::Fail);
    rep.perturbation = Some(Err(RunFailure {
        time_s: Some(20.3),
        message: "synthetic: unstable".into(),
    }));
    let v = verdict::perturbation(&rep);
    assert_eq!(v.status, Status::Fail);
    assert!(v.measured.contains("20.300 s"));
}

#[test]
fn uncontrolled_must_be_unstable_in_every_case() {
    let mut rep = synthetic();
    assert_eq!(verdict::uncontrolled_unstable(&rep).status, Status::Pass);
    rep.uncontrolled[3].instability = None;
    let v = verdict::uncontrolled_unstable(&rep);
    assert_eq!(v.status, Status::Fail);
    assert_eq!(v.measured, "unstable in 4 of 5 cases");
    rep.uncontrolled.truncate(2);
    assert!(
        verdict::uncontrolled_unstable(&rep)
            .details
            .iter()
            .any(|d| d == "case 5: not run")
    );
}

#[test]
fn time_to_converge_is_when_error_stays_below() {
    let mut h = TimeHistory {
        time_s: vec![0.0, 1.0, 2.0, 3.0, 4.0],
        ..Default::default()
    };
    for k in 0..5 {
        h.error_mm[k] = vec![0.0, 0.5, 0.1, 0.3, 0.05];
        h.error_rate_mm_per_s[k] = vec![0.0; 5];
    }
    for m in 0..10 {
        h.muscle_force_n[m] = vec![0.0; 5];
    }
    h.validate().unwrap();
    assert_eq!(h.time_to_converge(0.2), Some(4.0));
    assert_eq!(h.time_to_converge(0.4), Some(2.0));
    assert_eq!(h.time_to_converge(0.01), None);
    h.muscle_force_n[3].pop();
    assert!(
        h.validate()
            .unwrap_err()
            .contains("muscle_force_n[L2_right]")
    );
}

//! The closed loop's stability, formally: the spectral radius of the linearised discrete-time map of
//! one communication step of the NeuroFuzzyController and SpinePlant cores (Jacobi exchange, the
//! default step, a plant → controller delay as extra states), on the quotient that removes the
//! loop's structural neutral directions (see `linearised_loop`), at each of the five cases'
//! equilibria, checked against the envelope's bisection brackets.
//!
//! For each case: the default point (stiffness factor 1, no delay) and the two runs of the
//! lowest-stiffness and the longest-delay brackets in `results/envelope/` (the holding one and the
//! failing one). At each point:
//! 1. the run from rest over 20 s in this map (it reproduces the FMU runs: the same failure times);
//! 2. the equilibrium: the plant's static inverse, the integrals that zero the learning, the active
//!    muscles' weights those learned by the holding run of the same bracket (at the default point,
//!    its own run), moved along φ* to the static activation;
//! 3. the reduced map's spectral radius, the fixed-point residual, the neutral directions' defect,
//!    and the old full-state spectrum for comparison; where active weights sit at a bound (a kink
//!    of the projection), both sides: the weights held, and the interior equilibrium next to it;
//! 4. a run of the map from the equilibrium with L1 moved by 1e-8 mm: its measured growth rate and
//!    where it ends; and, where the 20 s run held or failed without diverging, a 120 s run from
//!    rest.
//!
//! Usage (from the repository root): `cargo run --release -p fmu-controller --example
//! closed_loop_spectrum -- [OUT.json]` (default `results/envelope/stability.json`).

mod linearised_loop;

use fmu_controller::NeuroFuzzyState;
use fmu_plant::{DEFAULT_EXCHANGE_STEP_S, PlantParams};
use linearised_loop::{
    Equilibrium, LoopModel, LoopState, delay_steps, full_spectrum, linearise, run_perturbed,
};
use serde_json::{Value, json};

/// The run from rest (s): the envelope's criterion time.
const RUN_S: f64 = 20.0;
/// The run from the perturbed equilibrium (s) and its window for the envelope of the deviation.
const CHECK_S: f64 = 4.0;
const CHECK_WINDOW_S: f64 = 0.1;
/// The perturbation of L1's lateral position for that run (mm): 1e-8 mm, far below the inactive
/// muscles' margins (1e-5 to 1e-3 mm of critic) so that the run starts in the linear regime, and
/// far above the Newton iteration's error (1e-15 mm).
const CHECK_PERTURBATION_MM: f64 = 1e-8;
/// How far inside [0, 1] the interior equilibrium next to a kink keeps its weights (1): far above
/// the differences' weight step (1e-6), far below the weights' spread (1e-2).
const KINK_MARGIN: f64 = 1e-3;
/// The long run from rest at the default points (s) and its last window (s).
const LONG_RUN_S: f64 = 120.0;
const LONG_WINDOW_S: f64 = 10.0;
/// A long run whose last window stays below this |e| (mm) has converged: the envelope's 0.01 mm.
const SETTLED_MM: f64 = 0.01;
/// Eigenvalues of the full-state map this close to 1 count as its neutral ones.
const NEUTRAL_WITHIN: f64 = 1e-6;

struct Point {
    case: u8,
    kind: &'static str,
    stiffness_factor: f64,
    delay_s: f64,
    /// The bisection's verdict for this run ("holds" / "fails"), and its one-line detail.
    bisection: Option<(bool, String)>,
    /// Gauss-Seidel with the plant first instead of Jacobi.
    plant_first: bool,
}

/// A bracket's holding and failing values, each with its run's one-line detail.
type Bracket = ((f64, String), (f64, String));

fn bracket(path: &str, case: u8) -> Result<Bracket, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let all: Value = serde_json::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
    // The campaign's files: {"bound", ..., "cases": [...]}, or the bare array they once were.
    let cases = all.get("cases").unwrap_or(&all);
    let record = cases
        .as_array()
        .and_then(|a| a.iter().find(|r| r["case"] == case))
        .ok_or(format!("{path}: no case {case}"))?;
    let env = &record["envelope"];
    let value = |key: &str| env[key].as_f64().ok_or(format!("{path}: no {key}"));
    let (holds, fails) = (value("largest_passing")?, value("smallest_failing")?);
    let detail = |v: f64| {
        env["probes"]
            .as_array()
            .and_then(|p| p.iter().find(|p| p["value"].as_f64() == Some(v)))
            .and_then(|p| p["detail"].as_str())
            .unwrap_or("")
            .to_string()
    };
    Ok(((holds, detail(holds)), (fails, detail(fails))))
}

fn points(case: u8) -> Result<Vec<Point>, String> {
    let ((f_hold, f_hold_d), (f_fail, f_fail_d)) =
        bracket("results/envelope/stiffness-NeuroFuzzyController.json", case)?;
    let ((d_hold, d_hold_d), (d_fail, d_fail_d)) =
        bracket("results/envelope/delay-NeuroFuzzyController.json", case)?;
    // The Gauss-Seidel (plant first) stiffness bracket. Its delay bracket needs no map of its
    // own: Gauss-Seidel with k steps is Jacobi with k − 2 (see `LoopModel::plant_first`).
    let ((g_hold, g_hold_d), (g_fail, g_fail_d)) = bracket(
        "results/envelope/stiffness-NeuroFuzzyController.gauss-seidel.json",
        case,
    )?;
    let p = |kind, f, d, b, plant_first| Point {
        case,
        kind,
        stiffness_factor: f,
        delay_s: d,
        bisection: b,
        plant_first,
    };
    Ok(vec![
        p("default", 1.0, 0.0, None, false),
        p(
            "stiffness_holds",
            f_hold,
            0.0,
            Some((true, f_hold_d)),
            false,
        ),
        p(
            "stiffness_fails",
            f_fail,
            0.0,
            Some((false, f_fail_d)),
            false,
        ),
        p("delay_holds", 1.0, d_hold, Some((true, d_hold_d)), false),
        p("delay_fails", 1.0, d_fail, Some((false, d_fail_d)), false),
        p("gs_default", 1.0, 0.0, None, true),
        p(
            "gs_stiffness_holds",
            g_hold,
            0.0,
            Some((true, g_hold_d)),
            true,
        ),
        p(
            "gs_stiffness_fails",
            g_fail,
            0.0,
            Some((false, g_fail_d)),
            true,
        ),
    ])
}

fn model(case: u8, f: f64, k: usize, plant_first: bool) -> Result<LoopModel, String> {
    let params = PlantParams {
        stiffness_factor: f,
        ..PlantParams::case(case).map_err(|e| e.to_string())?
    };
    LoopModel::new(params, DEFAULT_EXCHANGE_STEP_S, k).map(|m| LoopModel { plant_first, ..m })
}

/// The run from rest: the end state, or the failure time and message; and |e| at the end.
struct FromRest {
    end: LoopState,
    failure: Option<(f64, String)>,
    final_error_mm: f64,
    weaker_side_activation: f64,
}

fn run_from_rest(m: &mut LoopModel) -> FromRest {
    let mut x = m.initial_state();
    let steps = (RUN_S / m.h_s).round() as usize;
    for n in 0..steps {
        match m.step(&x) {
            Ok(next) => x = next,
            Err(e) => {
                return FromRest {
                    final_error_mm: m.max_error_mm(&x),
                    weaker_side_activation: f64::NAN,
                    end: x,
                    failure: Some((n as f64 * m.h_s, e)),
                };
            }
        }
    }
    let held = x.history[m.delay_steps];
    let mut c = m.controller.clone();
    let weaker = c
        .set_state(x.controller.clone())
        .ok()
        .and_then(|_| fmu_controller::Controller::activations(&c, &held).ok())
        .map(|a| {
            (0..5)
                .map(|l| a[2 * l].min(a[2 * l + 1]))
                .fold(0.0, f64::max)
        })
        .unwrap_or(f64::NAN);
    FromRest {
        final_error_mm: m.max_error_mm(&x),
        weaker_side_activation: weaker,
        end: x,
        failure: None,
    }
}

/// The last window of a long run from rest: max |e| (mm), max |ż| (mm/s), and the largest weight
/// of each level's weaker muscle (its co-activation).
struct LongRun {
    duration_s: f64,
    window_s: f64,
    error_mm: f64,
    speed_mm_per_s: f64,
    weaker_weight: f64,
    failure: Option<f64>,
}

fn long_run(m: &mut LoopModel, duration_s: f64, window_s: f64) -> LongRun {
    let mut x = m.initial_state();
    let steps = (duration_s / m.h_s).round() as usize;
    let from = steps - (window_s / m.h_s).round() as usize;
    let mut r = LongRun {
        duration_s,
        window_s,
        error_mm: 0.0,
        speed_mm_per_s: 0.0,
        weaker_weight: 0.0,
        failure: None,
    };
    for n in 0..steps {
        if n >= from {
            r.error_mm = r.error_mm.max(m.max_error_mm(&x));
            let z = linearised_loop::measurement(&m.plant, &x.plant);
            r.speed_mm_per_s = z
                .z_dot_mm_per_s
                .iter()
                .fold(r.speed_mm_per_s, |a, v| a.max(v.abs()));
            for level in 0..5 {
                let [a, b] = [2 * level, 2 * level + 1].map(|i| &x.controller.muscles[i].weights);
                let weaker = if a.iter().sum::<f64>() < b.iter().sum::<f64>() {
                    a
                } else {
                    b
                };
                r.weaker_weight = weaker.iter().fold(r.weaker_weight, |acc, w| acc.max(*w));
            }
        }
        match m.step(&x) {
            Ok(next) => x = next,
            Err(_) => {
                r.failure = Some(n as f64 * m.h_s);
                return r;
            }
        }
    }
    r
}

fn round(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

fn evaluate(
    point: &Point,
    shape: &NeuroFuzzyState,
    shape_from: &str,
    rest: &FromRest,
) -> Result<Value, String> {
    let h = DEFAULT_EXCHANGE_STEP_S;
    let k = delay_steps(point.delay_s, h);
    let mut m = model(point.case, point.stiffness_factor, k, point.plant_first)?;
    let eq: Equilibrium = m.equilibrium(shape, RUN_S)?;
    let mut precise = m.precise()?;
    let lin = linearise(&mut precise, &eq)?;
    let full = full_spectrum(&mut precise, &eq.state)?;
    let full_neutral = full
        .iter()
        .filter(|l| (*l - nalgebra::Complex::new(1.0, 0.0)).norm() < NEUTRAL_WITHIN)
        .count();
    let rho = lin.spectral_radius();
    let dominant = lin.reduced_eigenvalues[0];
    let check = run_perturbed(
        &mut m,
        &eq,
        &lin.complement,
        CHECK_PERTURBATION_MM,
        CHECK_S,
        CHECK_WINDOW_S,
    );
    // At a kink (active weights at a bound, G = 0) `lin` is the side that holds them; the other
    // side is the interior equilibrium next to it on x* + V.
    let free_side = if eq.weights_at_bound > 0 {
        let inside = m.equilibrium_inside(shape, RUN_S, KINK_MARGIN)?;
        let l = linearise(&mut precise, &inside)?;
        Some((inside.weights_at_bound, l))
    } else {
        None
    };
    let rho_free = free_side.as_ref().map(|(_, l)| l.spectral_radius());
    let sides_differ = rho_free.is_some_and(|r| (r < 1.0) != (rho < 1.0));
    let predicted_stable = rho < 1.0 && rho_free.is_none_or(|r| r < 1.0);
    let run_diverged = rest.failure.is_some();
    let verdict = point.bisection.as_ref().map(|b| b.0);
    let saturated = check.failure.is_none() && check.largest_inactive_weight > 0.0;
    // The long run from rest, where the 20 s run did not diverge: where the loop ends up.
    let long = if run_diverged {
        None
    } else {
        Some(long_run(&mut m, LONG_RUN_S, LONG_WINDOW_S))
    };
    let long_settles = long
        .as_ref()
        .is_some_and(|r| r.failure.is_none() && r.error_mm < SETTLED_MM);
    let check_word = if sides_differ {
        "inconclusive: the kink's sides differ"
    } else {
        match (verdict, predicted_stable, run_diverged) {
            (None, true, _) => "stable",
            (None, false, _) if saturated => "unstable, saturated",
            (None, false, _) => "unstable",
            (Some(true), true, _) => "agree",
            (Some(true), false, _) if saturated => "disagree: bounded limit cycle",
            (Some(true), false, _) => "disagree",
            (Some(false), false, true) => "agree",
            (Some(false), _, false) if long_settles => "not an instability: slow convergence",
            (Some(false), false, false) => "agree: no divergence, no convergence",
            (Some(false), true, true) => "disagree: transient divergence",
            (Some(false), true, false) => "disagree",
        }
    };
    let long = long.map_or(Value::Null, |r| {
        json!({
            "duration_s": r.duration_s,
            "window_s": r.window_s,
            "diverged_at_s": r.failure,
            "last_window_max_error_mm": round(r.error_mm, 3),
            "last_window_max_speed_mm_per_s": round(r.speed_mm_per_s, 3),
            "last_window_weaker_side_weight": round(r.weaker_weight, 3),
        })
    });
    let (n_full, n_reduced) = (lin.complement.nrows(), lin.complement.ncols());
    Ok(json!({
        "case": point.case,
        "controller": "NeuroFuzzyController",
        "point": point.kind,
        "exchange": if point.plant_first { "gauss-seidel (plant first)" } else { "jacobi" },
        "stiffness_factor": point.stiffness_factor,
        "delay_s": point.delay_s,
        "delay_steps": k,
        "h_s": h,
        "bisection": verdict.map(|v| if v { "holds" } else { "fails" }),
        "bisection_detail": point.bisection.as_ref().map(|b| b.1.clone()),
        "run_from_rest": {
            "duration_s": RUN_S,
            "diverged_at_s": rest.failure.as_ref().map(|f| round(f.0, 6)),
            "final_max_error_mm": round(rest.final_error_mm, 4),
            "weaker_side_activation": if rest.weaker_side_activation.is_finite() { json!(round(rest.weaker_side_activation, 3)) } else { Value::Null },
        },
        "linearisation": {
            "weights_from": shape_from,
            "active_muscles": eq.active_muscles.to_vec(),
            "static_activation": eq.active_muscles.iter().map(|&m| round(eq.activation[m], 4)).collect::<Vec<_>>(),
            "face_margin_mm": round(eq.face_margin_mm, 3),
            "full_states": n_full,
            "reduced_states": n_reduced,
            "neutral_directions": lin.neutral_dimension,
            "weights_at_bound": eq.weights_at_bound,
            "kink_free_side": free_side.as_ref().map(|(at_bound, l)| json!({
                "margin": KINK_MARGIN,
                "weights_at_bound": at_bound,
                "spectral_radius": l.spectral_radius(),
                "dominant_eigenvalue": { "re": l.reduced_eigenvalues[0].re, "im": l.reduced_eigenvalues[0].im },
                "growth_rate_per_s": round(l.spectral_radius().ln() / h, 5),
                "neutral_defect_scaled": round(l.neutral_defect, 3),
                "fixed_point_residual_scaled": round(l.fixed_point_residual, 3),
            })),
            "fixed_point_residual_scaled": round(lin.fixed_point_residual, 3),
            "neutral_defect_scaled": round(lin.neutral_defect, 3),
            "spectral_radius": rho,
            "dominant_eigenvalue": { "re": dominant.re, "im": dominant.im },
            "growth_rate_per_s": round(rho.ln() / h, 5),
            "frequency_hz": round(dominant.im.abs().atan2(dominant.re) / (2.0 * std::f64::consts::PI * h), 4),
            "largest_eigenvalues": lin.reduced_eigenvalues.iter().take(6).map(|l| json!({"re": l.re, "im": l.im, "modulus": l.norm()})).collect::<Vec<_>>(),
            "full_map": {
                "spectral_radius": full[0].norm(),
                "eigenvalues_within_1e-6_of_1": full_neutral,
            },
        },
        "long_run_from_rest": long,
        "prediction": if predicted_stable { "stable" } else { "unstable" },
        "perturbed_equilibrium_run": {
            "perturbation": format!("L1 lateral displacement +{CHECK_PERTURBATION_MM:e} mm"),
            "duration_s": round(check.time_s, 6),
            "diverged_at_s": check.failure.as_ref().map(|_| round(check.time_s, 6)),
            "window_s": CHECK_WINDOW_S,
            "early_growth_rate_per_s": check.linear_growth_rate_per_s().map(|r| round(r, 4)),
            "first_window_distance_scaled": check.window_maxima.first().map(|v| round(*v, 3)),
            "last_window_distance_scaled": check.window_maxima.last().map(|v| round(*v, 3)),
            "last_window_max_error_mm": round(check.last_window_error_mm, 3),
            "last_window_max_speed_mm_per_s": round(check.last_window_speed_mm_per_s, 3),
            "largest_inactive_weight": round(check.largest_inactive_weight, 3),
        },
        "check": check_word,
    }))
}

fn main() -> Result<(), String> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or("results/envelope/stability.json".into());
    let mut records = Vec::new();
    for case in 1..=5u8 {
        let pts = points(case)?;
        let mut rests = Vec::new();
        for p in &pts {
            let mut m = model(
                case,
                p.stiffness_factor,
                delay_steps(p.delay_s, DEFAULT_EXCHANGE_STEP_S),
                p.plant_first,
            )?;
            rests.push(run_from_rest(&mut m));
        }
        for (i, p) in pts.iter().enumerate() {
            // The weights' shape: the point's own run if it held, else the holding run of its bracket.
            let source = if rests[i].failure.is_none() {
                i
            } else {
                match p.kind {
                    "stiffness_fails" => 1,
                    "delay_fails" => 3,
                    "gs_stiffness_fails" => 6,
                    _ => 0,
                }
            };
            if rests[source].failure.is_some() {
                return Err(format!(
                    "case {case}: no converged run to take the weights from for {}",
                    p.kind
                ));
            }
            let from = format!("the run from rest of point {} at 20 s", pts[source].kind);
            let r = match evaluate(p, &rests[source].end.controller, &from, &rests[i]) {
                Ok(r) => r,
                Err(e) => {
                    // No equilibrium to linearise at (e.g. the static inverse needs an activation
                    // above 1): the loop cannot converge, whatever the spectrum.
                    let record = json!({
                        "case": case,
                        "controller": "NeuroFuzzyController",
                        "point": p.kind,
                        "exchange": if p.plant_first { "gauss-seidel (plant first)" } else { "jacobi" },
                        "stiffness_factor": p.stiffness_factor,
                        "delay_s": p.delay_s,
                        "delay_steps": delay_steps(p.delay_s, DEFAULT_EXCHANGE_STEP_S),
                        "h_s": DEFAULT_EXCHANGE_STEP_S,
                        "bisection": p.bisection.as_ref().map(|b| if b.0 { "holds" } else { "fails" }),
                        "bisection_detail": p.bisection.as_ref().map(|b| b.1.clone()),
                        "run_from_rest": {
                            "duration_s": RUN_S,
                            "diverged_at_s": rests[i].failure.as_ref().map(|f| round(f.0, 6)),
                            "final_max_error_mm": round(rests[i].final_error_mm, 4),
                        },
                        "linearisation": Value::Null,
                        "no_equilibrium": e,
                        "prediction": "no equilibrium",
                        "check": if rests[i].failure.is_some() { "agree" } else { "disagree" },
                    });
                    eprintln!(
                        "case {case} {:<16} f {:.5}: no equilibrium: {e} | run from rest {}",
                        p.kind,
                        p.stiffness_factor,
                        match &rests[i].failure {
                            Some((t, _)) => format!("diverged at {t:.4} s"),
                            None => "held".into(),
                        }
                    );
                    records.push(record);
                    continue;
                }
            };
            let run = match &rests[i].failure {
                Some((t, _)) => format!("diverged at {t:.4} s"),
                None => format!("|e| {:.3e} mm", rests[i].final_error_mm),
            };
            let lin = &r["linearisation"];
            eprintln!(
                "case {case} {:<16} f {:.5} k {:>2}: rho {:.9} ({:+.4}/s, {:.1} Hz) {} | run from rest {run} | {}",
                p.kind,
                p.stiffness_factor,
                r["delay_steps"],
                lin["spectral_radius"].as_f64().unwrap_or(f64::NAN),
                lin["growth_rate_per_s"].as_f64().unwrap_or(f64::NAN),
                lin["frequency_hz"].as_f64().unwrap_or(f64::NAN),
                r["prediction"].as_str().unwrap_or(""),
                r["check"].as_str().unwrap_or(""),
            );
            records.push(r);
        }
    }
    let doc = json!({
        "description": "Linearised closed loop (NeuroFuzzyController + SpinePlant, Jacobi, default step) at each case's equilibrium, on the quotient by the structural neutral directions; checked against the envelope's stiffness and delay brackets. Generated by fmu-controller/examples/closed_loop_spectrum.rs.",
        "records": records,
    });
    let text = serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())?;
    let tmp = format!("{out}.part");
    std::fs::write(&tmp, text + "\n").map_err(|e| format!("{tmp}: {e}"))?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("{out}: {e}"))?;
    Ok(())
}

//! Search driver for the defaults of the plant and the neuro-fuzzy controller: every combination of the
//! given values is checked against the closed-loop requirements, cheapest and most fragile first, and
//! stops at its first failure.
//!
//! `cargo run --release -p fmu-controller --example search_defaults -- [name=v1,v2,...]...`
//! with names `plant.mass` (t), `plant.radius` (the vertebra's radius of gyration, mm), `plant.damping`
//! (1/s), `plant.bound` (mm), `plant.carried` (0|1) and any
//! neuro-fuzzy parameter by its FMU name (`controller.eta`, `controller.membership_width`, ...).
//! `SEARCH_FULL=1` runs every check even after a failure (for the table of a chosen candidate);
//! `SEARCH_PID=1` also checks the PID defaults on the candidate plant; `SEARCH_STABILITY_ONLY=1` drops the
//! co-activation and force criteria of R2 (keeps max |e| at 20 s); `SEARCH_ZERO_STEPS=n` gives R5 n
//! zero-input steps instead of 1.
//!
//! Requirements (units mm, N, s): R1 uncontrolled: `Unstable` within 2 s, every case; R2 neuro-fuzzy,
//! at the spine system's default exchange step ([`fmu_plant::DEFAULT_EXCHANGE_STEP_S`], 0.1 ms), 20 s,
//! every case, plant-first and Jacobi order: max |e| < 0.05 mm at 20 s, no level with
//! both activations > 1e-3, every muscle force within 2 N of the static inverse; R4 case 1 settled, then
//! +100 N at L1 from 10 s for 0.5 s: |e| < 2 mm throughout, back within 0.05 mm at 20 s; R5 the R2
//! criteria after a disturbed start: the controller's inputs are 0.0 over the first step (a master that
//! starts every connector at 0.0, e.g. fmpy's `simulate_ssp`), so it sees e = 10 mm at L1.

#[path = "../tests/support/closed_loop.rs"]
mod support;

use fmu_controller::Parameters;
use fmu_controller::{
    Controller, NeuroFuzzyController, NeuroFuzzyParams, PidController, PidParams,
};
use fmu_plant::{Plant, PlantError, PlantInputs, PlantParams};
use support::{Exchange, SETTLE_BAND_MM, run_disturbed};

/// Co-activation threshold of R2 (1).
const COACTIVATION: f64 = 1e-3;
/// Force tolerance of R2 against the static inverse (N).
const FORCE_TOLERANCE_N: f64 = 2.0;
/// Perturbation bound of R4 (mm).
const PERTURBATION_BOUND_MM: f64 = 2.0;

struct Candidate {
    plant: Vec<(String, f64)>,
    controller: Vec<(String, f64)>,
}

fn plant_params(case: u8, c: &Candidate) -> PlantParams {
    let mut p = PlantParams::case(case).unwrap();
    for (k, v) in &c.plant {
        match k.as_str() {
            "plant.mass" => p.vertebra_mass_t = *v,
            "plant.radius" => p.vertebra_radius_of_gyration_mm = *v,
            "plant.damping" => p.rayleigh_alpha_per_s = *v,
            "plant.bound" => p.lateral_deflection_bound_mm = *v,
            "plant.carried" => p.carried_mass_from_loads = *v != 0.0,
            _ => panic!("unknown plant setting {k}"),
        }
    }
    p
}

/// Time (s) of the uncontrolled column's `Unstable` error, or None if none within 2 s.
fn fall_time_s(params: PlantParams) -> Option<f64> {
    let plant = Plant::new(params).unwrap();
    let mut state = plant.initial_state();
    let inputs = PlantInputs::default();
    for _ in 0..2000 {
        match plant.advance(&mut state, &inputs, 1e-3) {
            Ok(_) => {}
            Err(PlantError::Unstable { time_s, .. }) => return Some(time_s),
            Err(_) => return None,
        }
    }
    None
}

/// One closed-loop check; returns (pass, row text).
fn check(
    params: PlantParams,
    controller: &mut dyn Controller,
    targets: [f64; 5],
    exchange: Exchange,
    perturb: bool,
    zero_input_steps: usize,
) -> (bool, String) {
    let plant = Plant::new(params.clone()).unwrap();
    let extra = |t: f64| {
        if perturb && (10.0..10.5).contains(&t) {
            [100.0, 0.0, 0.0, 0.0, 0.0]
        } else {
            [0.0; 5]
        }
    };
    let r = run_disturbed(
        params,
        controller,
        targets,
        fmu_plant::DEFAULT_EXCHANGE_STEP_S,
        20.0,
        &extra,
        exchange,
        zero_input_steps,
    );
    if let Some(f) = r.failure {
        return (false, format!("FAIL {f}"));
    }
    let inverse = fmu_plant::statics::static_inverse(&plant).expect("static inverse");
    let force_gap = (0..10)
        .map(|m| (r.forces_n[m] - inverse.muscle_force_n[m]).abs())
        .fold(0.0, f64::max);
    let coactivation = (0..5)
        .map(|l| r.activations[2 * l].min(r.activations[2 * l + 1]))
        .fold(0.0, f64::max);
    let coactivated_level = (0..5)
        .max_by(|&a, &b| {
            let c = |l: usize| r.activations[2 * l].min(r.activations[2 * l + 1]);
            c(a).total_cmp(&c(b))
        })
        .map_or(0, |l| l + 1);
    let stability_only = std::env::var("SEARCH_STABILITY_ONLY").as_deref() == Ok("1");
    let pass = if perturb {
        r.peak_error_mm < PERTURBATION_BOUND_MM && r.final_max_error_mm < SETTLE_BAND_MM
    } else {
        r.final_max_error_mm < SETTLE_BAND_MM
            && (stability_only || (coactivation <= COACTIVATION && force_gap <= FORCE_TOLERANCE_N))
    };
    (
        pass,
        format!(
            "{} |e|20={:.2e} peak={:.3} settle={:?} coact={:.2e} (L{}) dF={:.2}",
            if pass { "ok  " } else { "FAIL" },
            r.final_max_error_mm,
            r.peak_error_mm,
            r.settle_time_s.map(|t| (t * 100.0).round() / 100.0),
            coactivation,
            coactivated_level,
            force_gap
        ),
    )
}

fn evaluate(c: &Candidate, full: bool, with_pid: bool) -> (bool, Vec<String>) {
    let mut rows = Vec::new();
    let mut all = true;
    // R1 first (cheap).
    let falls: Vec<Option<f64>> = (1..=5u8).map(|k| fall_time_s(plant_params(k, c))).collect();
    let r1 = falls.iter().all(Option::is_some);
    rows.push(format!(
        "R1 {} falls {:?}",
        if r1 { "ok  " } else { "FAIL" },
        falls
    ));
    all &= r1;
    if !all && !full {
        return (false, rows);
    }
    let mut nf = NeuroFuzzyParams::default();
    for (k, v) in &c.controller {
        nf.set(k, *v).expect("neuro-fuzzy parameter");
    }
    // Most fragile first: Jacobi cases 5 and 2.
    let order = [
        (Exchange::Jacobi, 5u8),
        (Exchange::Jacobi, 2),
        (Exchange::Jacobi, 1),
        (Exchange::Jacobi, 3),
        (Exchange::Jacobi, 4),
        (Exchange::PlantFirst, 5),
        (Exchange::PlantFirst, 2),
        (Exchange::PlantFirst, 1),
        (Exchange::PlantFirst, 3),
        (Exchange::PlantFirst, 4),
    ];
    for (exchange, case) in order {
        let mut ctl = NeuroFuzzyController::new(nf.clone()).unwrap();
        let (ok, row) = check(
            plant_params(case, c),
            &mut ctl,
            nf.target_z_mm,
            exchange,
            false,
            0,
        );
        rows.push(format!("R2 nf {exchange:?} case {case}: {row}"));
        all &= ok;
        if !all && !full {
            return (false, rows);
        }
    }
    for exchange in [Exchange::PlantFirst, Exchange::Jacobi] {
        let mut ctl = NeuroFuzzyController::new(nf.clone()).unwrap();
        let (ok, row) = check(
            plant_params(1, c),
            &mut ctl,
            nf.target_z_mm,
            exchange,
            true,
            0,
        );
        rows.push(format!("R4 nf {exchange:?} perturbed case 1: {row}"));
        all &= ok;
        if !all && !full {
            return (false, rows);
        }
    }
    // R5: the R2 criteria after a disturbed start (the first step's inputs are all 0.0;
    // SEARCH_ZERO_STEPS=n makes it the first n steps).
    let zero_steps: usize = std::env::var("SEARCH_ZERO_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    for (exchange, case) in order {
        let mut ctl = NeuroFuzzyController::new(nf.clone()).unwrap();
        let (ok, row) = check(
            plant_params(case, c),
            &mut ctl,
            nf.target_z_mm,
            exchange,
            false,
            zero_steps,
        );
        rows.push(format!(
            "R5 nf {exchange:?} zero-input start ({zero_steps} steps) case {case}: {row}"
        ));
        all &= ok;
        if !all && !full {
            return (false, rows);
        }
    }
    if with_pid {
        let pid = PidParams::default();
        for exchange in [Exchange::PlantFirst, Exchange::Jacobi] {
            for case in 1..=5u8 {
                let mut ctl = PidController::new(pid.clone()).unwrap();
                let (ok, row) = check(
                    plant_params(case, c),
                    &mut ctl,
                    nf.target_z_mm,
                    exchange,
                    false,
                    0,
                );
                rows.push(format!("R3 pid {exchange:?} case {case}: {row}"));
                all &= ok;
            }
            let mut ctl = PidController::new(pid.clone()).unwrap();
            let (ok, row) = check(
                plant_params(1, c),
                &mut ctl,
                nf.target_z_mm,
                exchange,
                true,
                0,
            );
            rows.push(format!("R4 pid {exchange:?} perturbed case 1: {row}"));
            all &= ok;
        }
    }
    (all, rows)
}

fn main() {
    let full = std::env::var("SEARCH_FULL").as_deref() == Ok("1");
    let with_pid = std::env::var("SEARCH_PID").as_deref() == Ok("1");
    let axes: Vec<(String, Vec<f64>)> = std::env::args()
        .skip(1)
        .map(|a| {
            let (k, vs) = a.split_once('=').expect("name=v1,v2,...");
            (
                k.to_string(),
                vs.split(',').map(|v| v.parse().expect("number")).collect(),
            )
        })
        .collect();
    let total: usize = axes.iter().map(|(_, v)| v.len()).product();
    for index in 0..total {
        let mut rest = index;
        let mut c = Candidate {
            plant: Vec::new(),
            controller: Vec::new(),
        };
        for (k, vs) in &axes {
            let v = vs[rest % vs.len()];
            rest /= vs.len();
            if k.starts_with("plant.") {
                c.plant.push((k.clone(), v));
            } else {
                c.controller.push((k.clone(), v));
            }
        }
        let started = std::time::Instant::now();
        let (pass, rows) = evaluate(&c, full, with_pid);
        let label: Vec<String> = c
            .plant
            .iter()
            .chain(&c.controller)
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        println!(
            "{} {} ({:.1} s)",
            if pass { "PASS" } else { "fail" },
            label.join(" "),
            started.elapsed().as_secs_f64()
        );
        for r in rows {
            println!("    {r}");
        }
    }
}

//! Both controller cores hold all five load cases of Table 1 in a closed loop with the plant core, with
//! every default (the spine system's 0.1 ms exchange, 20 s, both orders): max |e| < 0.05 mm at the end
//! (the project's settle criterion), and the steady muscle forces are the plant's static inverse. Also the paper's Fig. 7
//! perturbation. The defaults come from `examples/search_defaults.rs` (see README.md).

#[path = "support/closed_loop.rs"]
mod support;

use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::{
    Controller, NeuroFuzzyController, NeuroFuzzyParams, PidController, PidParams,
};
use fmu_plant::PlantParams;
use support::{Exchange, LoopResult, SETTLE_BAND_MM, net_lateral_force_n, run_disturbed};

const H_S: f64 = fmu_plant::DEFAULT_EXCHANGE_STEP_S;
const T_END_S: f64 = 20.0;

/// Co-activation threshold of the spine-cosim acceptance runs (1): a level co-activates if both its
/// activations exceed it.
const COACTIVATION: f64 = 1e-3;

/// Force tolerance of the spine-cosim acceptance runs against the static inverse, per muscle (N): the
/// statics decide the steady forces, whichever controller holds the posture.
const FORCE_TOLERANCE_N: f64 = 2.0;

/// What one closed-loop run is compared with.
struct Steady {
    /// The run.
    r: LoopResult,
    /// max over muscles of |F − F_static_inverse| (N).
    force_gap_n: f64,
    /// max over levels of the net lateral force gap (N).
    lateral_gap_n: f64,
    /// max over levels of min(α_left, α_right) (1).
    coactivation: f64,
}

/// One case; the controller's inputs are 0.0 over the first `zero_input_steps` steps.
fn run_case(
    controller: &mut dyn Controller,
    case: u8,
    exchange: Exchange,
    zero_input_steps: usize,
) -> Steady {
    let params = PlantParams::case(case).unwrap();
    let r = run_disturbed(
        params.clone(),
        controller,
        TABLE2_TARGET_Z_MM,
        H_S,
        T_END_S,
        &|_| [0.0; 5],
        exchange,
        zero_input_steps,
    );
    let plant = fmu_plant::Plant::new(params).unwrap();
    let inverse = fmu_plant::statics::static_inverse(&plant).expect("static inverse");
    let force_gap_n = (0..10)
        .map(|m| (r.forces_n[m] - inverse.muscle_force_n[m]).abs())
        .fold(0.0, f64::max);
    let inverse_nodes =
        std::array::from_fn(|l| [inverse.outputs.nodes[l].x_mm, inverse.outputs.nodes[l].z_mm]);
    let lateral = net_lateral_force_n(&plant, &r.forces_n, &r.nodes_mm);
    let lateral_inverse = net_lateral_force_n(&plant, &inverse.muscle_force_n, &inverse_nodes);
    let lateral_gap_n = (0..5)
        .map(|l| (lateral[l] - lateral_inverse[l]).abs())
        .fold(0.0, f64::max);
    let coactivation = (0..5)
        .map(|l| r.activations[2 * l].min(r.activations[2 * l + 1]))
        .fold(0.0, f64::max);
    Steady {
        r,
        force_gap_n,
        lateral_gap_n,
        coactivation,
    }
}

fn describe(name: &str, case: u8, exchange: Exchange, s: &Steady) -> String {
    let steady: Vec<String> = (0..10)
        .map(|m| {
            format!(
                "{} {:.4} ({:.1} N)",
                fmu_controller::names::MUSCLE_NAMES[m],
                s.r.activations[m],
                s.r.forces_n[m]
            )
        })
        .collect();
    format!(
        "{name} {exchange:?} case {case}: t = {:.3} s, max|e| at end {:.2e} mm, last 1 s {:.2e} mm, peak {:.3} mm, \
         settled at {:?} s, failure {:?}; max |F - F_inverse| {:.2e} N, net lateral gap {:.2e} N, co-activation {:.2e}\n  {}\n",
        s.r.time_s,
        s.r.final_max_error_mm,
        s.r.last_second_max_error_mm,
        s.r.peak_error_mm,
        s.r.settle_time_s,
        s.r.failure,
        s.force_gap_n,
        s.lateral_gap_n,
        s.coactivation,
        steady.join(", ")
    )
}

/// Runs all five cases in both exchange orders with `make`'s controller and the plant defaults; each run
/// must hold (no failure, max |e| < [`SETTLE_BAND_MM`] at the end and over the last second) and pass
/// `criterion`. The controller's inputs are 0.0 over the first `zero_input_steps` steps.
fn check_all_cases(
    make: &dyn Fn() -> Box<dyn Controller>,
    name: &str,
    zero_input_steps: usize,
    criterion: &dyn Fn(&Steady) -> bool,
) {
    let mut report = String::new();
    let mut ok = true;
    for exchange in [Exchange::PlantFirst, Exchange::Jacobi] {
        for case in 1..=5u8 {
            let mut controller = make();
            let s = run_case(controller.as_mut(), case, exchange, zero_input_steps);
            report += &describe(name, case, exchange, &s);
            ok &= s.r.failure.is_none()
                && s.r.final_max_error_mm < SETTLE_BAND_MM
                && s.r.last_second_max_error_mm < SETTLE_BAND_MM
                && criterion(&s);
        }
    }
    eprint!("{report}");
    assert!(ok, "{name}: not every case met the criteria:\n{report}");
}

fn neuro_fuzzy() -> Box<dyn Controller> {
    Box::new(NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap())
}

fn pid() -> Box<dyn Controller> {
    Box::new(PidController::new(PidParams::default()).unwrap())
}

#[test]
fn neuro_fuzzy_controller_holds_all_five_cases_in_both_orders_at_the_static_inverse() {
    // The acceptance runs' steady-state criterion. Measured with the defaults (both orders): max |e| at 20 s
    // ≤ 2.7e-3 mm, co-activation ≤ 1.9e-4, every muscle force within 0.57 N of the static inverse.
    check_all_cases(&neuro_fuzzy, "neuro-fuzzy", 0, &|s| {
        s.coactivation <= COACTIVATION && s.force_gap_n <= FORCE_TOLERANCE_N
    });
}

#[test]
fn neuro_fuzzy_controller_reaches_the_static_inverse_after_a_zero_input_first_step() {
    // A master that starts every connector at 0.0 (fmpy's simulate_ssp) shows the controller Z = 0,
    // Ż = 0 over the first step, i.e. e = Z_target (10 mm at L1). With the raw error in the critic that
    // one step moved the L1 weights by ~0.6 and the loop settled into a bang-bang limit cycle of the L1
    // pair (~840 N peak to peak); the critic's error limit e_c = 0.5 mm bounds the step. Measured with
    // the defaults (both orders): max |e| at 20 s ≤ 2.7e-3 mm, co-activation ≤ 1.9e-4, every muscle
    // force within 0.57 N of the static inverse; the same criteria as the undisturbed start.
    check_all_cases(
        &neuro_fuzzy,
        "neuro-fuzzy, zero-input first step",
        1,
        &|s| s.coactivation <= COACTIVATION && s.force_gap_n <= FORCE_TOLERANCE_N,
    );
}

#[test]
fn pid_controller_holds_all_five_cases_in_both_orders_at_the_static_inverse() {
    // Measured with the defaults (both orders): max |e| over the last second ≤ 1.1e-10 mm, force
    // and net lateral gaps ≤ 7e-8 N: the PID's integrators leave |e| ~ 1e-10 mm, and it never
    // co-activates (by construction). (While the plant's Newton iteration accepted residuals of
    // up to 4e-5 N at the 0.1 ms step, those left a 3e-6 mm jitter and 1e-3 N gaps.)
    check_all_cases(&pid, "PID", 0, &|s| {
        s.coactivation == 0.0 && s.force_gap_n <= 1e-4 && s.lateral_gap_n <= 1e-4
    });
}

/// Paper Fig. 7: +100 N at L1 for 0.5 s on top of case 1, from t = 10 s (settled since ~2 s): |e| must
/// stay below 2 mm (the paper's learning band) and return within [`SETTLE_BAND_MM`] by 20 s.
fn check_perturbation(make: &dyn Fn() -> Box<dyn Controller>, name: &str, exchange: Exchange) {
    let mut controller = make();
    let extra = |t: f64| {
        if (10.0..10.5).contains(&t) {
            [100.0, 0.0, 0.0, 0.0, 0.0]
        } else {
            [0.0; 5]
        }
    };
    let r = run_disturbed(
        PlantParams::case(1).unwrap(),
        controller.as_mut(),
        TABLE2_TARGET_Z_MM,
        H_S,
        T_END_S,
        &extra,
        exchange,
        0,
    );
    eprintln!(
        "{name} {exchange:?} perturbed case 1: peak {:.3} mm, at end {:.2e} mm, last 1 s {:.2e} mm, failure {:?}",
        r.peak_error_mm, r.final_max_error_mm, r.last_second_max_error_mm, r.failure
    );
    assert!(r.failure.is_none(), "{name}: {:?}", r.failure);
    assert!(
        r.peak_error_mm < 2.0,
        "{name}: peak |e| {} mm",
        r.peak_error_mm
    );
    assert!(
        r.last_second_max_error_mm < SETTLE_BAND_MM,
        "{name}: last second {} mm",
        r.last_second_max_error_mm
    );
}

#[test]
fn both_controllers_reject_the_paper_s_perturbation_in_both_orders() {
    // Measured peaks over the run: neuro-fuzzy 0.089 mm (from the load ramp; the perturbation stays
    // below it), PID 0.319 mm.
    for exchange in [Exchange::PlantFirst, Exchange::Jacobi] {
        check_perturbation(&neuro_fuzzy, "neuro-fuzzy", exchange);
        check_perturbation(&pid, "PID", exchange);
    }
}

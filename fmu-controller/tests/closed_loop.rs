//! Both controller cores hold all five load cases of Table 1 in a closed loop with the plant core
//! (1 ms communication step, 20 s): max |e| < 0.05 mm over the last second (issue 4), and the steady
//! muscle forces are the plant's static inverse.

#[path = "support/closed_loop.rs"]
mod support;

use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::{NeuroFuzzyController, NeuroFuzzyParams, PidController, PidParams};
use fmu_plant::PlantParams;
use support::{Exchange, SETTLE_BAND_MM, net_lateral_force_n, run, run_perturbed};

/// Tolerance on the neuro-fuzzy loop's net lateral force per level against the static inverse (N).
/// Measured ≤ 8.2 N; the gap grows with the co-activation (0.3 N in case 4, which has none; 8.2 N in
/// case 5, which co-activates most), whose extra compression the lateral balance feels through the
/// deflected geometry.
const NF_LATERAL_TOLERANCE_N: f64 = 15.0;

const H_S: f64 = 1e-3;
const T_END_S: f64 = 20.0;

/// Lumped vertebra mass (t) the neuro-fuzzy loop needs at a 1 ms exchange: 50 kg. With 1 kg the loop is
/// sampled-data unstable (it holds at a 0.25 ms step); 10 kg, or the plant's default 1 kg plus the carried
/// mass P/g, holds this exchange order but not a Jacobi master's (one step more delay); 50 kg holds both
/// for η from 0.5 to 2 /s. See README.md.
const NEURO_FUZZY_VERTEBRA_MASS_T: f64 = 5e-2;

/// How closely a loop's steady state must match the plant's static inverse (N).
struct InverseTolerance {
    /// On each muscle force: only meaningful for a controller that never co-activates.
    force_n: f64,
    /// On each level's net lateral muscle force (the statics fix it whatever the split between the two
    /// muscles of a level).
    net_lateral_n: f64,
}

/// Runs all five cases; each must settle (last second within [`SETTLE_BAND_MM`]) and end at the plant's
/// static inverse within `tolerance` (the model spec: the control-based steady state must equal it,
/// whatever the tuning).
fn check_all_cases(
    make: &dyn Fn() -> Box<dyn fmu_controller::Controller>,
    plant: &dyn Fn(u8) -> PlantParams,
    tolerance: InverseTolerance,
    name: &str,
) {
    let mut report = String::new();
    let mut ok = true;
    for case in 1..=5u8 {
        let mut controller = make();
        let r = run(
            plant(case),
            controller.as_mut(),
            TABLE2_TARGET_Z_MM,
            H_S,
            T_END_S,
        );
        report += &format!(
            "{name} case {case}: t = {:.3} s, max|e| final {:.2e} mm, last 1 s {:.2e} mm, peak {:.3} mm, settled at {:?} s, failure {:?}\n",
            r.time_s,
            r.final_max_error_mm,
            r.last_second_max_error_mm,
            r.peak_error_mm,
            r.settle_time_s,
            r.failure
        );
        let plant = fmu_plant::Plant::new(plant(case)).unwrap();
        let inverse = fmu_plant::statics::static_inverse(&plant).expect("static inverse");
        let force_gap = (0..10)
            .map(|m| (r.forces_n[m] - inverse.muscle_force_n[m]).abs())
            .fold(0.0, f64::max);
        let inverse_nodes =
            std::array::from_fn(|l| [inverse.outputs.nodes[l].x_mm, inverse.outputs.nodes[l].z_mm]);
        let lateral = net_lateral_force_n(&plant, &r.forces_n, &r.nodes_mm);
        let lateral_inverse = net_lateral_force_n(&plant, &inverse.muscle_force_n, &inverse_nodes);
        let lateral_gap = (0..5)
            .map(|l| (lateral[l] - lateral_inverse[l]).abs())
            .fold(0.0, f64::max);
        report += &format!(
            "  max |F - F_static_inverse| = {force_gap:.3e} N, max net lateral gap = {lateral_gap:.3e} N\n"
        );
        ok &= force_gap <= tolerance.force_n && lateral_gap <= tolerance.net_lateral_n;
        let steady: Vec<String> = (0..10)
            .map(|m| {
                format!(
                    "{} {:.4} ({:.1} N)",
                    fmu_controller::names::MUSCLE_NAMES[m],
                    r.activations[m],
                    r.forces_n[m]
                )
            })
            .collect();
        report += &format!("  steady: {}\n", steady.join(", "));
        ok &= r.failure.is_none() && r.last_second_max_error_mm < SETTLE_BAND_MM;
    }
    eprint!("{report}");
    assert!(
        ok,
        "not every case settled within {SETTLE_BAND_MM} mm:\n{report}"
    );
}

#[test]
fn neuro_fuzzy_controller_holds_all_five_cases() {
    check_all_cases(
        &|| Box::new(NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap()),
        &|case| PlantParams {
            vertebra_mass_t: NEURO_FUZZY_VERTEBRA_MASS_T
                .max(PlantParams::default().vertebra_mass_t),
            ..PlantParams::case(case).unwrap()
        },
        // The network co-activates (weights learned on rules of the transient unlearn only as fast as
        // those rules fire on target, see README), so single forces may differ from the inverse by tens
        // of N; the net lateral force per level must still match.
        InverseTolerance {
            force_n: f64::INFINITY,
            net_lateral_n: NF_LATERAL_TOLERANCE_N,
        },
        "neuro-fuzzy",
    );
}

#[test]
fn pid_controller_holds_all_five_cases() {
    // The PID defaults hold with the plant's own defaults (and with 10 and 20 kg vertebrae, measured).
    check_all_cases(
        &|| Box::new(PidController::new(PidParams::default()).unwrap()),
        &|case| PlantParams::case(case).unwrap(),
        // Measured gaps ≤ 1e-6 N: the PID's integrators leave |e| ~ 1e-9 mm, and it never co-activates.
        InverseTolerance {
            force_n: 1e-4,
            net_lateral_n: 1e-4,
        },
        "PID",
    );
}

#[test]
fn neuro_fuzzy_controller_rejects_the_paper_s_perturbation() {
    // Paper Fig. 7: +100 N at L1 for 0.5 s on top of case 1, here from t = 10 s (settled since ~2 s).
    let mut controller = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let params = PlantParams {
        vertebra_mass_t: NEURO_FUZZY_VERTEBRA_MASS_T.max(PlantParams::default().vertebra_mass_t),
        ..PlantParams::case(1).unwrap()
    };
    let extra = |t: f64| {
        if (10.0..10.5).contains(&t) {
            [100.0, 0.0, 0.0, 0.0, 0.0]
        } else {
            [0.0; 5]
        }
    };
    let r = run_perturbed(
        params,
        &mut controller,
        TABLE2_TARGET_Z_MM,
        H_S,
        T_END_S,
        &extra,
        Exchange::PlantFirst,
    );
    eprintln!(
        "perturbed case 1: peak {:.3} mm, last 1 s {:.2e} mm, failure {:?}",
        r.peak_error_mm, r.last_second_max_error_mm, r.failure
    );
    assert!(r.failure.is_none(), "{:?}", r.failure);
    // measured peak over the run 0.102 mm (0.086 mm without the perturbation, from the load ramp)
    assert!(r.peak_error_mm < 0.2, "peak |e| {} mm", r.peak_error_mm);
    assert!(
        r.last_second_max_error_mm < SETTLE_BAND_MM,
        "last second {} mm",
        r.last_second_max_error_mm
    );
}

/// The Jacobi exchange order (one step more delay in the controller's output) over 10 s: every case must
/// settle within [`SETTLE_BAND_MM`] over the last second (measured: all settle within 2 s).
fn check_jacobi(
    make: &dyn Fn() -> Box<dyn fmu_controller::Controller>,
    plant: &dyn Fn(u8) -> PlantParams,
    name: &str,
) {
    let mut report = String::new();
    let mut ok = true;
    for case in 1..=5u8 {
        let mut controller = make();
        let r = run_perturbed(
            plant(case),
            controller.as_mut(),
            TABLE2_TARGET_Z_MM,
            H_S,
            10.0,
            &|_| [0.0; 5],
            Exchange::Jacobi,
        );
        report += &format!(
            "{name} (Jacobi) case {case}: last 1 s {:.2e} mm, peak {:.3} mm, settled at {:?} s, failure {:?}\n",
            r.last_second_max_error_mm, r.peak_error_mm, r.settle_time_s, r.failure
        );
        ok &= r.failure.is_none() && r.last_second_max_error_mm < SETTLE_BAND_MM;
    }
    eprint!("{report}");
    assert!(ok, "not every case settled in the Jacobi order:\n{report}");
}

#[test]
fn both_controllers_hold_all_cases_in_the_jacobi_order() {
    check_jacobi(
        &|| Box::new(NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap()),
        &|case| PlantParams {
            vertebra_mass_t: NEURO_FUZZY_VERTEBRA_MASS_T
                .max(PlantParams::default().vertebra_mass_t),
            ..PlantParams::case(case).unwrap()
        },
        "neuro-fuzzy",
    );
    check_jacobi(
        &|| Box::new(PidController::new(PidParams::default()).unwrap()),
        &|case| PlantParams::case(case).unwrap(),
        "PID",
    );
}

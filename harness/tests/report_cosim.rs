//! The co-simulation part of the reproduction on the packaged FMUs (`cargo xtask dist`, or
//! `SPINE_DIST=/dir/with/the/fmus`), on short runs; the whole reproduction is run through the
//! command line in `report_cli.rs`. Without the FMUs the tests skip, or fail under
//! `SPINE_REQUIRE_ALL=1`.

use harness::report::cosim::{CosimSettings, FmuPaths, controlled, perturbation, uncontrolled};
use harness::report::data::ControllerKind;
use harness::report::dynamics::{DynamicsGrid, cell};
use test_support::dist;

fn paths() -> Option<FmuPaths> {
    Some(FmuPaths {
        plant: dist::fmu("SpinePlant")?,
        neuro_fuzzy: dist::fmu("NeuroFuzzyController")?,
        pid: dist::fmu("PidController")?,
    })
}

#[test]
fn a_short_controlled_run_and_an_uncontrolled_run_fill_the_report_types() {
    let Some(paths) = paths() else { return };
    let s = CosimSettings {
        stop_s: 1.0,
        ..Default::default()
    };
    let run = controlled(&paths, &s, 1, ControllerKind::NeuroFuzzy).unwrap();
    // Recorded 1 ms apart (every 10 steps of 0.1 ms) over 1 s: 1001 rows.
    assert_eq!(run.history.time_s.len(), 1001);
    assert_eq!(run.stop_time_s, 1.0);
    assert!(
        run.steady
            .muscle_force_n
            .iter()
            .all(|f| f.is_finite() && *f >= 0.0)
    );
    assert!(
        run.steady.compression_n[4] > 600.0,
        "case 1 puts 635 N on top: {:?}",
        run.steady.compression_n
    );
    let u = uncontrolled(
        &paths,
        &CosimSettings {
            stop_s: 5.0,
            ..Default::default()
        },
        1,
    )
    .unwrap();
    let i = u
        .instability
        .expect("the uncontrolled column must fall within 5 s");
    assert!(i.time_s < 5.0 && i.deflection_mm.abs() > 1.0, "{i:?}");
}

#[test]
fn the_perturbation_applies_and_removes_the_extra_load_during_one_run() {
    let Some(paths) = paths() else { return };
    // A 2 s settle instead of 20 s keeps this quick.
    let s = CosimSettings {
        stop_s: 2.0,
        perturbation_tail_s: 0.5,
        ..Default::default()
    };
    let p = perturbation(&paths, &s).unwrap();
    let h = &p.history;
    h.validate().unwrap();
    assert!((h.time_s[0] - 1.5).abs() < 1e-9 && (h.time_s.last().unwrap() - 3.0).abs() < 1e-9);
    // The extra load at L1: the active L1 muscle carries more force at the end of the 0.5 s
    // than just before it, and |e| stays finite and is reported from 2 s on.
    let i0 = h.time_s.iter().position(|&t| t >= 2.0).unwrap();
    let i1 = h.time_s.iter().position(|&t| t >= 2.5).unwrap();
    let l1 = |i: usize| h.muscle_force_n[0][i].max(h.muscle_force_n[1][i]);
    assert!(
        l1(i1) > l1(i0 - 1),
        "L1 force {} before, {} at the end of the load",
        l1(i0 - 1),
        l1(i1)
    );
    assert!(p.max_abs_error_mm.is_finite() && p.max_abs_error_mm > 0.0);
    // 100 N on exactly the 5000 steps of 0.1 ms from 2 s to 2.5 s, none before or after.
    assert_eq!(
        h.extra_load_l1_n.iter().filter(|&&x| x == 100.0).count(),
        5000
    );
    assert_eq!(h.extra_load_l1_n[i0 - 1], 0.0);
    assert_eq!(h.extra_load_l1_n[i0], 100.0);
    assert_eq!(h.extra_load_l1_n[i1 - 1], 100.0);
    assert_eq!(h.extra_load_l1_n[i1], 0.0);
}

#[test]
fn a_mass_step_cell_reports_settling_and_perturbation_or_where_it_stopped() {
    let Some(paths) = paths() else { return };
    let s = CosimSettings {
        stop_s: 2.0,
        perturbation_tail_s: 0.5,
        ..Default::default()
    };
    let grid = DynamicsGrid::default();
    let first_defaults = grid
        .configurations
        .iter()
        .find(|c| c.vertebra_mass_kg == 50.0)
        .unwrap();
    // At 1 ms the 50 kg column holds; 2 s is too short for |e| < 0.01 mm (the full study's
    // 20 s run gets there at ~8.7 s), and the +100 N is held far inside the paper's 2 mm.
    let held = cell(&paths, &s, first_defaults, &grid.criteria, 1e-3).unwrap();
    assert!(held.stopped.is_none(), "{:?}", held.stopped);
    assert!(
        !held.converged && held.final_abs_error_mm >= 0.01,
        "{}",
        held.detail
    );
    assert!(held.peak_abs_error_mm >= held.final_abs_error_mm);
    assert!(held.peak_muscle_force_n > 100.0 && held.peak_muscle_force_n < 800.0);
    let p = held.perturbation_peak_abs_error_mm.unwrap();
    assert!(p > 0.0 && p < 2.0 && held.perturbation_held, "{p}");
    // At 5 ms the exchange is too slow for the column: the plant stops the run before the
    // perturbation, so there is no perturbation figure and the claim is not held.
    let fell = cell(&paths, &s, first_defaults, &grid.criteria, 5e-3).unwrap();
    let stop = fell.stopped.as_ref().expect("unstable");
    assert!(
        stop.time_s.unwrap() < 2.0 && stop.message.contains("unstable"),
        "{stop}"
    );
    assert!(!fell.converged && fell.detail.starts_with("run stopped"));
    assert_eq!(fell.perturbation_peak_abs_error_mm, None);
    assert!(!fell.perturbation_held);
}

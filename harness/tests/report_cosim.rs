//! The co-simulation part of the reproduction on the built FMUs. Needs `cargo xtask dist` (or
//! `SPINE_DIST=/dir/with/the/fmus`), hence ignored by default:
//! `cargo test -p harness --test report_cosim -- --ignored`.

use std::path::PathBuf;

use harness::report::cosim::{CosimSettings, FmuPaths, controlled, uncontrolled};
use harness::report::data::ControllerKind;

fn paths() -> FmuPaths {
    let dist = std::env::var_os("SPINE_DIST").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist"),
        PathBuf::from,
    );
    FmuPaths::in_dir(&dist)
}

#[test]
#[ignore = "needs the FMUs of `cargo xtask dist`"]
fn a_short_controlled_run_and_an_uncontrolled_run_fill_the_report_types() {
    // 50 kg vertebrae: the mass the controller's closed-loop tests found the neuro-fuzzy loop
    // needs at a 1 ms exchange (fmu-controller/README.md); the plant's default may differ.
    let s = CosimSettings {
        stop_s: 1.0,
        plant_overrides: vec![("mass.vertebra".into(), "0.05".into())],
        ..Default::default()
    };
    let run = controlled(&paths(), &s, 1, ControllerKind::NeuroFuzzy).unwrap();
    // Recorded every step over 1 s at 1 ms: 1001 rows.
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
        &paths(),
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
#[ignore = "needs the FMUs of `cargo xtask dist`"]
fn the_perturbation_applies_and_removes_the_extra_load_during_one_run() {
    // A 2 s settle instead of 20 s keeps this quick; 50 kg vertebrae as above.
    let s = CosimSettings {
        stop_s: 2.0,
        perturbation_tail_s: 0.5,
        plant_overrides: vec![("mass.vertebra".into(), "0.05".into())],
        ..Default::default()
    };
    let p = harness::report::cosim::perturbation(&paths(), &s).unwrap();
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
    assert_eq!(
        h.extra_load_l1_n.iter().filter(|&&x| x == 100.0).count(),
        500
    );
}

/// The whole reproduction into `SPINE_REPORT_OUT` (default: a temporary directory), with plant
/// overrides from `SPINE_PLANT_PARAMS` (`name=value,name=value`). Prints the wall time.
#[test]
#[ignore = "needs the FMUs of `cargo xtask dist`; runs every experiment (minutes in debug)"]
fn full_reproduction_writes_every_section() {
    use harness::report::data::Reproduction;
    let overrides: Vec<(String, String)> = std::env::var("SPINE_PLANT_PARAMS")
        .unwrap_or_default()
        .split(',')
        .filter_map(|kv| {
            kv.split_once('=')
                .map(|(k, v)| (k.to_string(), v.to_string()))
        })
        .collect();
    let s = CosimSettings {
        plant_overrides: overrides,
        ..Default::default()
    };
    let started = std::time::Instant::now();
    let mut rep = Reproduction::default();
    harness::report::run::run_statics(&mut rep);
    harness::report::cosim::run_cosim(&mut rep, &paths(), &s);
    rep.info.wall_time_s = Some(started.elapsed().as_secs_f64());
    let tmp = tempfile::tempdir().unwrap();
    let out = std::env::var_os("SPINE_REPORT_OUT")
        .map_or_else(|| tmp.path().to_path_buf(), PathBuf::from);
    let written = harness::report::write_report(&rep, &out).unwrap();
    eprintln!(
        "wall time {:.1} s; report {}",
        started.elapsed().as_secs_f64(),
        written.report.display()
    );
    for v in &written.verdicts {
        eprintln!("{} {}: {}", v.status.as_str(), v.id, v.measured);
    }
    for f in &written.figures {
        assert!(f.result.is_ok(), "{}: {:?}", f.spec.file, f.result);
    }
}

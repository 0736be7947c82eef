//! The spine experiment with the real FMUs: `spine-cosim run --case N --json` against
//! `spine-cosim statics --case N`, both algorithms, both controllers, and a third-party
//! (pythonfmu) controller.
//!
//! The FMUs come from `$SPINE_DIST` (a folder with SpinePlant.fmu, NeuroFuzzyController.fmu,
//! PidController.fmu), else `<repo>/dist` (`cargo xtask dist`). Without them the tests print a
//! skip notice and pass, unless `SPINE_REQUIRE_ALL=1`, where they fail.
//!
//! All runs use the FMUs' default parameters (SpinePlant: 1.8 kg trunk slices plus the carried
//! mass, damping 50 /s; NeuroFuzzyController: n = 2, σ = 0.2, η = 1 /s) and the default exchange
//! step (0.1 ms, `fmu_plant::DEFAULT_EXCHANGE_STEP_S`).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

use fmi_master::fmi::NullSink;
use fmi_master::master::{Algorithm, Experiment, Simulation};
use fmi_master::results::Table;
use harness::spine::spine_summary;
use harness::spine::spine_system;
use harness::summary::CaseSummary;
use test_support::dist;

/// Steady position error allowed at 20 s, mm: a quarter of the paper's 0.2 mm claim, the
/// requirement on the master and FMUs.
const MAX_ERROR_MM: f64 = 0.05;
/// Steady muscle forces must match the static inverse within this, N (at steady state statics
/// alone decides the active forces, whatever the controller).
const FORCE_TOLERANCE_N: f64 = 2.0;
/// A level co-activates when both of its muscles have an activation above this: 1e-3 of full
/// activation is below 1 N of force (f_max = 800 N).
const COACTIVATION: f64 = 1e-3;

/// The three packaged FMUs (plant, neuro-fuzzy, PID), or `None` when they are missing (a failure
/// under `SPINE_REQUIRE_ALL=1`).
fn fmus() -> Option<[PathBuf; 3]> {
    Some([
        dist::fmu("SpinePlant")?,
        dist::fmu("NeuroFuzzyController")?,
        dist::fmu("PidController")?,
    ])
}

fn spine_cosim(args: &[&str]) -> CaseSummary {
    let output = Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "spine-cosim {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

fn check_against_statics(label: &str, run: &CaseSummary, statics: &CaseSummary) {
    let error = run.max_abs_error.unwrap();
    assert!(error < MAX_ERROR_MM, "{label}: max |e| = {error} mm");
    assert_eq!(run.time, Some(20.0), "{label}");
    for (r, s) in run.muscles.iter().zip(&statics.muscles) {
        assert_eq!(r.name, s.name);
        assert!(
            (r.force - s.force).abs() < FORCE_TOLERANCE_N,
            "{label}: {} force {} N vs statics {} N",
            r.name,
            r.force,
            s.force
        );
    }
    for level in run.muscles.chunks(2) {
        assert!(
            level[0].activation.min(level[1].activation) <= COACTIVATION,
            "{label}: {} and {} co-activate ({}, {})",
            level[0].name,
            level[1].name,
            level[0].activation,
            level[1].activation
        );
    }
}

#[test]
fn both_controllers_reach_the_static_inverse_in_all_five_cases_with_both_algorithms() {
    let Some([plant, neuro_fuzzy, pid]) = fmus() else {
        return;
    };
    let plant = plant.to_str().unwrap();
    let mut runs = Vec::new();
    for case in 1..=5u8 {
        for controller in [&neuro_fuzzy, &pid] {
            for algorithm in ["jacobi", "gauss-seidel"] {
                runs.push((case, controller, algorithm));
            }
        }
    }
    // Two at a time (the machine has two cores); each run is its own process.
    for pair in runs.chunks(2) {
        let handles: Vec<_> = pair
            .iter()
            .map(|&(case, controller, algorithm)| {
                let plant = plant.to_string();
                let controller_path = controller.clone();
                let controller = controller
                    .file_stem()
                    .unwrap()
                    .to_string_lossy()
                    .into_owned();
                std::thread::spawn(move || {
                    let case_text = case.to_string();
                    let statics = spine_cosim(&["statics", "--case", &case_text, "--json"]);
                    let run = spine_cosim(&[
                        "run",
                        "--case",
                        &case_text,
                        "--plant",
                        &plant,
                        "--controller",
                        controller_path.to_str().unwrap(),
                        "--algorithm",
                        algorithm,
                        "--json",
                    ]);
                    let label = format!("case {case}, {controller}, {algorithm}");
                    check_against_statics(&label, &run, &statics);
                    eprintln!(
                        "{label}: max |e| = {:.4} mm, forces {:?} N",
                        run.max_abs_error.unwrap(),
                        run.muscles
                            .iter()
                            .map(|m| (m.force * 10.0).round() / 10.0)
                            .collect::<Vec<_>>()
                    );
                })
            })
            .collect();
        for handle in handles {
            handle.join().unwrap();
        }
    }
}

#[test]
fn a_pythonfmu_controller_holds_the_posture() {
    let Some([plant, _, _]) = fmus() else { return };
    let Some(venv) = test_support::python::venv() else {
        return;
    };
    test_support::python::preload_libpython(&venv);
    let out = tempfile::tempdir().unwrap();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/python/py_pid.py");
    let controller = test_support::python::build_pythonfmu(&venv, &script, out.path(), "PyPid");
    let system = spine_system(&plant, &controller, Vec::new());
    let experiment = Experiment {
        start: 0.0,
        stop: 20.0,
        step: fmu_plant::DEFAULT_EXCHANGE_STEP_S,
        algorithm: Algorithm::Jacobi,
        record_every: 100,
        tolerance: None,
    };
    let mut simulation = Simulation::new(&system, experiment, Arc::new(NullSink)).unwrap();
    assert_eq!(
        simulation.connections().len(),
        20,
        "z, z_dot and ten activations by name"
    );
    let mut table = Table::default();
    let outcome = simulation.run(&mut table, &mut |_| {}).unwrap();
    assert!(outcome.is_complete(), "{:?}", outcome.failure);
    let summary = spine_summary(1, &table, [10.0, 6.2, 3.0, 1.7, 0.4]).unwrap();
    let statics = spine_cosim(&["statics", "--case", "1", "--json"]);
    check_against_statics("case 1, pythonfmu PyPid, jacobi", &summary, &statics);
}

#[test]
fn the_shipped_ssp_system_runs_like_the_built_in_spine_system() {
    let Some([archive, neuro_fuzzy, _]) = fmus() else {
        return;
    };
    let dist = dist::dist_dir();
    let ssd =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("../systems/spine.ssd")).unwrap();
    // The file carries OMSimulator's vendor annotation (its master kind): it must not get in the way.
    assert!(
        String::from_utf8_lossy(&ssd).contains(r#"<ssc:Annotation type="org.openmodelica">"#),
        "systems/spine.ssd lost OMSimulator's system annotation"
    );
    let plant = std::fs::read(&archive).unwrap();
    let controller = std::fs::read(&neuro_fuzzy).unwrap();
    let ssp = test_support::scratch_path("spine.ssp");
    test_support::write_zip(
        &ssp,
        &[
            ("SystemStructure.ssd", &ssd),
            ("resources/SpinePlant.fmu", &plant),
            ("resources/NeuroFuzzyController.fmu", &controller),
        ],
    );
    let common = ["--case", "2", "--stop", "2", "--json"];
    let from_ssp =
        spine_cosim(&[&["run", "--system", ssp.to_str().unwrap()][..], &common[..]].concat());
    let built_in = spine_cosim(
        &[
            &[
                "run",
                "--plant",
                archive.to_str().unwrap(),
                "--dist",
                dist.to_str().unwrap(),
            ][..],
            &common[..],
        ]
        .concat(),
    );
    // Same FMUs, the same 20 connections, the same Jacobi algorithm: identical numbers.
    assert_eq!(from_ssp, built_in);
}

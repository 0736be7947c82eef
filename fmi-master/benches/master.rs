//! Benchmarks of the co-simulation master (a plain bench binary: `cargo bench -p fmi-master --bench
//! master`, release profile).
//!
//! 1. The master's own cost per communication step, with FMU compute excluded: a Jacobi run of
//!    two trivial C FMUs (`tests/support/src/toy_fmu.c` of the `test-support` crate, two
//!    connections with a unit conversion) minus the same FMI calls (2 × get, 2 × set, 2 × DoStep per step) made directly in a loop;
//!    the same with the toy's FMI 3.0 twin (`toy_fmu3.c`).
//!    Target: < 2 µs per step.
//! 2. If `dist/SpinePlant.fmu` and `dist/NeuroFuzzyController.fmu` exist: one 20 s case at 1 ms
//!    (20 000 steps, outputs recorded every 10 steps in memory), wall time. Target: < 0.2 s.
//!    The two archives are connected by identical names, as the `spine-cosim` application does.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use fmi_master::fmi::{Fmu, NullSink, Status};
use fmi_master::master::{Algorithm, Experiment, Simulation};
use fmi_master::results::{NoResults, Table};
use fmi_master::ssp::{Component, System, Wiring};
use test_support::{ToyStandard, toy_loop_system_of};

const STEPS: usize = 200_000;

fn experiment(steps: usize, record_every: usize) -> Experiment {
    Experiment {
        start: 0.0,
        stop: steps as f64 * 1e-3,
        step: 1e-3,
        algorithm: Algorithm::Jacobi,
        record_every,
        tolerance: None,
    }
}

/// Seconds per step of the master driving the two toy FMUs.
fn master_per_step(system: &System) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let mut simulation =
            Simulation::new(system, experiment(STEPS, STEPS), Arc::new(NullSink)).unwrap();
        let started = Instant::now();
        let outcome = simulation.run(&mut NoResults, &mut |_| {}).unwrap();
        best = best.min(started.elapsed().as_secs_f64());
        assert!(outcome.is_complete());
    }
    best / STEPS as f64
}

/// Seconds per step of the same FMI calls without the master.
fn direct_calls_per_step(system: &System) -> f64 {
    let fmus: Vec<Fmu> = system
        .components
        .iter()
        .map(|c| Fmu::load(&c.source).unwrap())
        .collect();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let mut a = fmus[0]
            .instantiate("source", Arc::new(NullSink), false)
            .unwrap();
        let mut b = fmus[1]
            .instantiate("gain", Arc::new(NullSink), false)
            .unwrap();
        for i in [&mut a, &mut b] {
            i.setup_experiment(None, 0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
        }
        let (mut ya, mut yb) = ([0.0], [0.0]);
        let started = Instant::now();
        for n in 0..STEPS {
            let t = n as f64 * 1e-3;
            let h = (n + 1) as f64 * 1e-3 - t;
            a.get_real(&[1], &mut ya).unwrap();
            b.get_real(&[1], &mut yb).unwrap();
            b.set_real(&[0], &[ya[0] * 1000.0]).unwrap();
            a.set_real(&[0], &[yb[0]]).unwrap();
            assert_eq!(a.do_step(t, h, true), Status::Ok);
            assert_eq!(b.do_step(t, h, true), Status::Ok);
        }
        best = best.min(started.elapsed().as_secs_f64());
    }
    best / STEPS as f64
}

fn spine_case(dist: &Path, algorithm: Algorithm) -> Option<(f64, f64)> {
    let plant = dist.join("SpinePlant.fmu");
    let controller = dist.join("NeuroFuzzyController.fmu");
    if !plant.exists() || !controller.exists() {
        println!(
            "spine case: SKIPPED (no {} or {}; run `cargo xtask dist`)",
            plant.display(),
            controller.display()
        );
        return None;
    }
    let system = System {
        name: "spine".into(),
        components: vec![
            Component {
                name: "plant".into(),
                source: plant,
            },
            Component {
                name: "controller".into(),
                source: controller,
            },
        ],
        wiring: Wiring::IdenticalNames,
        parameters: vec![],
    };
    let mut e = experiment(20_000, 10);
    e.algorithm = algorithm;
    let setup = Instant::now();
    let mut simulation = Simulation::new(&system, e, Arc::new(NullSink)).unwrap();
    let setup = setup.elapsed().as_secs_f64();
    let mut table = Table::with_capacity(2001, simulation.columns().len());
    let started = Instant::now();
    let outcome = simulation.run(&mut table, &mut |_| {}).unwrap();
    let run = started.elapsed().as_secs_f64();
    assert!(outcome.is_complete(), "{:?}", outcome.failure);
    Some((setup, run))
}

fn main() {
    // `cargo bench` passes `--bench`; nothing else is taken from the command line.
    for (standards, label) in [
        ((ToyStandard::Fmi2, ToyStandard::Fmi2), "FMI 2.0"),
        ((ToyStandard::Fmi3, ToyStandard::Fmi3), "FMI 3.0"),
    ] {
        let system = toy_loop_system_of(&format!("bench-{label}"), standards.0, standards.1);
        let master = master_per_step(&system);
        let direct = direct_calls_per_step(&system);
        println!(
            "master per step, {label} toy FMUs, Jacobi, 2 connections: total {:.3} µs, same FMI calls direct {:.3} µs, master's own cost {:.3} µs (target < 2 µs)",
            master * 1e6,
            direct * 1e6,
            (master - direct) * 1e6
        );
    }
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dist");
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel { order: None }] {
        if let Some((setup, run)) = spine_case(&dist, algorithm.clone()) {
            println!(
                "spine case 1, 20 s at 1 ms, {algorithm:?}: run {run:.3} s wall (target < 0.2 s), setup (extract, load, init) {setup:.3} s"
            );
        }
    }
}

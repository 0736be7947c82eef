//! What a co-simulation step costs against what its physics costs, side by side in one run (a plain
//! bench binary: `cargo bench -p harness --bench cosim_step [-- --case N] [-- --step H] [-- --stop T]
//! [-- --quick]`; needs the packaged FMUs of `cargo xtask dist`, from `$SPINE_DIST` or
//! `<repo>/dist`).
//!
//! - co-simulation: case N (default 1) for T s (default 2) at the exchange step H (default the
//!   system's, 0.1 ms: 20 000 steps), Jacobi, SpinePlant + NeuroFuzzyController through the
//!   packaged FMUs and the master, on the FMUs' defaults, nothing recorded but the first and last
//!   points;
//! - plant's own advance: `Plant::advance` of the same case, step by step with the activations the
//!   co-simulation sent the plant (read back from a recording run), so the same trajectory (checked:
//!   the final positions agree to 1e-9 relative).
//!
//! Prints the medians of the thread's CPU time per step over alternating repetitions (the machine is
//! shared: CPU time, not wall time) and their ratio; the target is a ratio ≤ 1.5 (the FMI layers
//! and the master may add half the plant's own cost, no more).

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use fmi_master::fmi::NullSink;
use fmi_master::master::{Algorithm, Experiment, Simulation};
use fmi_master::results::{NoResults, Table};
use fmu_plant::names::{MUSCLE_NAMES, NODE_NAMES};
use fmu_plant::{Plant, PlantInputs, PlantParams};
use harness::spine::{case_parameters, spine_system};

/// The default run: 2 s at the system's exchange step (20 000 steps at 0.1 ms).
const STOP_S: f64 = 2.0;

/// CPU time of this thread (s) from /proc/thread-self/schedstat; wall time where that is missing.
fn cpu_now() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Seconds of CPU (or wall, without /proc) time spent in `f`.
fn timed(f: impl FnOnce()) -> f64 {
    let (wall, cpu) = (Instant::now(), cpu_now());
    f();
    match (cpu, cpu_now()) {
        (Some(a), Some(b)) => b - a,
        _ => wall.elapsed().as_secs_f64(),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn dist_dir() -> PathBuf {
    std::env::var_os("SPINE_DIST").map_or_else(
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../dist"),
        PathBuf::from,
    )
}

/// The value after `--flag` in `args`, parsed, or `default`.
fn option<T: std::str::FromStr>(args: &[String], flag: &str, default: T) -> T {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .map_or(default, |v| {
            v.parse()
                .unwrap_or_else(|_| panic!("{flag} {v}: not a number"))
        })
}

fn experiment(stop_s: f64, step_s: f64, record_every: usize) -> Experiment {
    Experiment {
        start: 0.0,
        stop: stop_s,
        step: step_s,
        algorithm: Algorithm::Jacobi,
        record_every,
        tolerance: None,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let case: u8 = option(&args, "--case", 1);
    assert!((1..=5).contains(&case), "--case {case}: 1..=5");
    let step_s: f64 = option(&args, "--step", fmu_plant::DEFAULT_EXCHANGE_STEP_S);
    let stop_s: f64 = option(&args, "--stop", STOP_S);
    assert!(
        step_s > 0.0 && stop_s > step_s,
        "--step {step_s} --stop {stop_s}"
    );
    let steps = (stop_s / step_s).round() as usize;
    let repetitions = if quick { 3 } else { 7 };
    let (plant_fmu, controller_fmu) = (
        dist_dir().join("SpinePlant.fmu"),
        dist_dir().join("NeuroFuzzyController.fmu"),
    );
    if !plant_fmu.is_file() || !controller_fmu.is_file() {
        println!(
            "SKIPPED: {} or {} missing (run `cargo xtask dist` or set SPINE_DIST)",
            plant_fmu.display(),
            controller_fmu.display()
        );
        return;
    }
    let system = spine_system(&plant_fmu, &controller_fmu, case_parameters(case).unwrap());

    // The activations the plant receives at every step: the controller's outputs at t_n (Jacobi).
    let mut recording =
        Simulation::new(&system, experiment(stop_s, step_s, 1), Arc::new(NullSink)).unwrap();
    let mut table = Table::with_capacity(steps + 1, recording.columns().len());
    let outcome = recording.run(&mut table, &mut |_| {}).unwrap();
    assert!(outcome.is_complete(), "{:?}", outcome.failure);
    let activations: Vec<Vec<f64>> = MUSCLE_NAMES
        .iter()
        .map(|m| {
            table
                .series(&format!("controller.muscle.{m}.activation"))
                .unwrap_or_else(|| panic!("no column controller.muscle.{m}.activation"))
        })
        .collect();
    let final_z: Vec<f64> = NODE_NAMES
        .iter()
        .map(|n| table.last(&format!("plant.node.{n}.z")).unwrap())
        .collect();

    let plant = Plant::new(PlantParams::case(case).unwrap()).unwrap();
    // The step sizes the master passes: t_{n+1} − t_n of its communication points (a few ulp off
    // h; the open-loop column amplifies any difference).
    let timing = experiment(stop_s, step_s, steps);
    let steps_s: Vec<f64> = (0..steps)
        .map(|n| timing.time(n + 1) - timing.time(n))
        .collect();
    // (final state, Newton iterations, residual evaluations, tangent updates)
    let replay = || {
        let mut state = plant.initial_state();
        let mut inputs = PlantInputs::default();
        let mut work = (0, 0, 0);
        for (n, &h) in steps_s.iter().enumerate() {
            for (m, series) in activations.iter().enumerate() {
                inputs.activation[m] = series[n];
            }
            let report = plant.advance(&mut state, &inputs, h).unwrap();
            work.0 += report.newton_iterations;
            work.1 += report.residual_evaluations;
            work.2 += report.tangent_updates;
        }
        (state, work)
    };
    let (state, work) = replay();
    let outputs = plant.outputs(&state, &PlantInputs::default());
    for (level, z) in final_z.iter().enumerate() {
        let own = outputs.nodes[level].z_mm;
        assert!(
            (own - z).abs() <= 1e-9 * z.abs().max(1.0),
            "the replay is not the co-simulation's trajectory: {} z = {own} mm vs {z} mm",
            NODE_NAMES[level]
        );
    }

    let (mut cosim, mut advance) = (Vec::new(), Vec::new());
    for _ in 0..repetitions {
        let mut simulation = Simulation::new(
            &system,
            experiment(stop_s, step_s, steps),
            Arc::new(NullSink),
        )
        .unwrap();
        cosim.push(timed(|| {
            let outcome = simulation.run(&mut NoResults, &mut |_| {}).unwrap();
            assert!(outcome.is_complete());
        }));
        advance.push(timed(|| {
            std::hint::black_box(replay());
        }));
    }
    let per_step = |v: Vec<f64>| median(v) / steps as f64 * 1e6;
    let (cosim, advance) = (per_step(cosim), per_step(advance));
    println!(
        "case {case}, {stop_s} s at {} ms ({steps} steps), Jacobi, median of {repetitions} (thread \
         CPU time):\n\
         \x20 co-simulation step (SpinePlant + NeuroFuzzyController FMUs, master): {cosim:.3} us\n\
         \x20 plant's own advance on the same trajectory:                         {advance:.3} us \
         ({:.2} Newton iterations, {:.2} residual evaluations, {:.3} tangent updates per step)\n\
         \x20 ratio {:.2} (target <= 1.5)",
        step_s * 1e3,
        work.0 as f64 / steps as f64,
        work.1 as f64 / steps as f64,
        work.2 as f64 / steps as f64,
        cosim / advance
    );
}

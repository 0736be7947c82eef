//! The spine system with FMI 3.0 components gives the FMI 2.0 results bit for bit: the real
//! archives of `cargo xtask dist` (`dist/<Id>.fmu` and `dist/fmi3/<Id>.fmu`) run through the
//! real master, all FMI 2.0, all FMI 3.0, and mixed (an FMI 2.0 plant with an FMI 3.0 controller
//! and the reverse), both algorithms, on a short run of load case 3 (the case whose transient is
//! largest, so the trajectories change at every step). Every recorded value of every run is
//! compared by its bits with the all-FMI-2.0 run's.

use std::path::Path;
use std::sync::Arc;

use fmi_master::fmi::NullSink;
use fmi_master::master::{Algorithm, Experiment, Simulation};
use fmi_master::results::Table;
use harness::spine::{case_parameters, spine_system};
use test_support::dist;

/// 0.2 s at 1 ms: 200 steps with the controller acting at each one, short enough to keep the
/// suite fast (the four runs of both algorithms take a few seconds in a debug build).
const STOP_S: f64 = 0.2;
const STEP_S: f64 = 1e-3;
const CASE: u8 = 3;

fn run(plant: &Path, controller: &Path, algorithm: &Algorithm) -> Table {
    let system = spine_system(plant, controller, case_parameters(CASE).unwrap());
    let experiment = Experiment {
        start: 0.0,
        stop: STOP_S,
        step: STEP_S,
        algorithm: algorithm.clone(),
        record_every: 1,
        tolerance: None,
    };
    let mut simulation = Simulation::new(&system, experiment, Arc::new(NullSink))
        .unwrap_or_else(|e| panic!("{}, {}: {e}", plant.display(), controller.display()));
    let mut table = Table::default();
    let outcome = simulation.run(&mut table, &mut |_| {}).unwrap();
    assert!(outcome.is_complete(), "{:?}", outcome.failure);
    table
}

fn bits(table: &Table) -> Vec<u64> {
    table
        .times
        .iter()
        .chain(&table.values)
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn the_fmi3_spine_system_gives_the_fmi2_results_bit_for_bit() {
    let (Some(plant2), Some(controller2), Some(plant3), Some(controller3)) = (
        dist::fmu("SpinePlant"),
        dist::fmu("NeuroFuzzyController"),
        dist::fmu3("SpinePlant"),
        dist::fmu3("NeuroFuzzyController"),
    ) else {
        return;
    };
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel { order: None }] {
        let reference = run(&plant2, &controller2, &algorithm);
        assert_eq!(reference.len(), 201);
        for (plant, controller, label) in [
            (&plant3, &controller3, "FMI 3.0 plant and controller"),
            (&plant2, &controller3, "FMI 2.0 plant, FMI 3.0 controller"),
            (&plant3, &controller2, "FMI 3.0 plant, FMI 2.0 controller"),
        ] {
            let table = run(plant, controller, &algorithm);
            let names = |t: &Table| t.columns.iter().map(|c| c.name.clone()).collect::<Vec<_>>();
            assert_eq!(
                names(&table),
                names(&reference),
                "{label}: recorded columns"
            );
            assert!(
                bits(&table) == bits(&reference),
                "{label}, {algorithm:?}: results differ from the FMI 2.0 system's"
            );
        }
    }
}

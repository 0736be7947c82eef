//! Instances in threads do not interfere: several instances, each in its own thread along its own
//! trajectory, give bit-identical outputs to the same trajectories run one after another in one thread.

use super::Scenario;
use crate::driver::Importer;

/// Four instances in four threads against four sequential runs.
pub fn threads<F: Importer>(fmu: &F, scenario: &Scenario) {
    let phases = [0.0, 0.7, 1.9, 2.6];
    let run = |phase: f64| scenario.run(&scenario.start(fmu), 0, scenario.steps, phase);
    let sequential: Vec<Vec<u64>> = phases.iter().map(|&p| run(p)).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = phases.iter().map(|&p| s.spawn(move || run(p))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    for (k, (a, b)) in sequential.iter().zip(&parallel).enumerate() {
        assert!(a == b, "thread {k} differs from the same run alone");
    }
    assert_ne!(
        sequential[0], sequential[1],
        "different trajectories must give different outputs"
    );
}

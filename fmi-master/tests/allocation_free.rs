//! The master's per-step path does not allocate: a run of 2000 steps makes exactly as many heap
//! allocations as a run of 20 (counted by a global allocator wrapper), with both algorithms, with
//! FMI 2.0 components, FMI 3.0 ones, and one of each.

use std::alloc::{GlobalAlloc, Layout, System as SystemAllocator};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use fmi_master::fmi::NullSink;
use fmi_master::master::{Algorithm, Experiment, Simulation};
use fmi_master::results::NoResults;
use test_support::{ToyStandard, toy_loop_system_of};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: forwarded unchanged.
        unsafe { SystemAllocator.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged.
        unsafe { SystemAllocator.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_of_a_run(
    steps: usize,
    algorithm: Algorithm,
    standards: (ToyStandard, ToyStandard),
) -> usize {
    // Units that convert (m → mm), so the conversion path is exercised too.
    let stem = format!("alloc-{:?}-{:?}", standards.0, standards.1);
    let system = toy_loop_system_of(&stem, standards.0, standards.1);
    let experiment = Experiment {
        start: 0.0,
        stop: steps as f64 * 0.001,
        step: 0.001,
        algorithm,
        record_every: 10,
        tolerance: None,
    };
    let mut simulation = Simulation::new(&system, experiment, Arc::new(NullSink)).unwrap();
    let mut sink = NoResults;
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let outcome = simulation.run(&mut sink, &mut |_| {}).unwrap();
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert!(outcome.is_complete());
    assert_eq!(outcome.steps, steps);
    after - before
}

#[test]
fn the_stepping_loop_does_not_allocate() {
    use ToyStandard::{Fmi2, Fmi3};
    for standards in [(Fmi2, Fmi2), (Fmi3, Fmi3), (Fmi2, Fmi3)] {
        for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel { order: None }] {
            let short = allocations_of_a_run(20, algorithm.clone(), standards);
            let long = allocations_of_a_run(2000, algorithm.clone(), standards);
            assert_eq!(
                short, long,
                "{standards:?} {algorithm:?}: allocations grow with the number of steps"
            );
        }
    }
}

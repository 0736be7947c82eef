//! Cost of one communication step of each controller core (all ten muscles): output + state update.
//! Target: well below the plant's advance (tens of µs per 1 ms step), so the controller never matters
//! for a co-simulation's speed.

use criterion::{Criterion, criterion_group, criterion_main};
use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::{
    Controller, Measurement, NeuroFuzzyController, NeuroFuzzyParams, PidController, PidParams,
};
use std::hint::black_box;

fn measurement(k: usize) -> Measurement {
    let t = k as f64 * 1e-3;
    Measurement {
        z_mm: std::array::from_fn(|l| TABLE2_TARGET_Z_MM[l] + 0.3 * (5.0 * t + l as f64).sin()),
        z_dot_mm_per_s: std::array::from_fn(|l| 1.5 * (5.0 * t + l as f64).cos()),
    }
}

fn bench(c: &mut Criterion) {
    let mut nf = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
    let mut k = 0;
    c.bench_function("neuro_fuzzy_output_and_step", |b| {
        b.iter(|| {
            let m = measurement(k);
            k += 1;
            black_box(nf.activations(&m).unwrap());
            nf.step(&m, 1e-3).unwrap();
        })
    });
    let mut pid = PidController::new(PidParams::default()).unwrap();
    c.bench_function("pid_output_and_step", |b| {
        b.iter(|| {
            let m = measurement(k);
            k += 1;
            black_box(pid.activations(&m).unwrap());
            pid.step(&m, 1e-3).unwrap();
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

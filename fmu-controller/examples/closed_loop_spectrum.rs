//! The closed loop's stability, formally: the spectral radius of the linearised discrete-time map of
//! one communication step of the NeuroFuzzyController and the SpinePlant cores, Jacobi exchange, about
//! the state the loop reaches after a settling run, for each of the paper's five load cases.
//!
//! One step maps x_n = (plant u, v, a; the controller's weights and error integrals; the measurement
//! the controller holds from the previous exchange) to x_{n+1}, as a Jacobi master with these
//! feed-through FMUs does: the plant advances over h with α = Σ w(t_n) φ(measurement of t_{n−1}), the
//! controller learns over h with the measurement of t_n. Its Jacobian is taken by finite differences
//! through the real `Plant::advance` and `Controller::step` (forward differences, so that weights at
//! the projection's bound 0 are perturbed into the feasible set), with a tight Newton tolerance so
//! that the iteration's error is far below the differences. ρ < 1: the steady state is locally
//! asymptotically stable; ρ > 1: a perturbation of it grows.
//!
//! Usage: `cargo run --release -p fmu-controller --example closed_loop_spectrum -- [STIFFNESS_FACTOR]
//! [SETTLE_S] [H_S]` (defaults 1, 20 s, the default exchange step). Prints one line per case.

use fmu_controller::neuro_fuzzy::NeuroFuzzyState;
use fmu_controller::{Controller, Measurement, NeuroFuzzyController, NeuroFuzzyParams};
use fmu_plant::{DEFAULT_EXCHANGE_STEP_S, Plant, PlantInputs, PlantParams, PlantState};
use nalgebra::DMatrix;

/// The loop's state between two communication steps.
#[derive(Clone)]
struct LoopState {
    plant: PlantState,
    controller: NeuroFuzzyState,
    held: Measurement,
}

fn measurement(plant: &Plant, state: &PlantState) -> Measurement {
    let out = plant.outputs(state, &PlantInputs::default());
    Measurement {
        z_mm: std::array::from_fn(|l| out.nodes[l].z_mm),
        z_dot_mm_per_s: std::array::from_fn(|l| out.nodes[l].z_dot_mm_per_s),
    }
}

/// One Jacobi communication step of the loop; `None` if the plant fails.
fn step(
    plant: &Plant,
    controller: &mut NeuroFuzzyController,
    x: &LoopState,
    h: f64,
) -> Option<LoopState> {
    controller.set_state(x.controller.clone()).ok()?;
    let now = measurement(plant, &x.plant);
    let inputs = PlantInputs {
        activation: controller.activations(&x.held).ok()?,
        ..PlantInputs::default()
    };
    let mut p = x.plant.clone();
    plant.advance(&mut p, &inputs, h).ok()?;
    controller.step(&now, h).ok()?;
    Some(LoopState {
        plant: p,
        controller: controller.state().clone(),
        held: now,
    })
}

/// The state as a vector and its perturbation scales (mm, rad, mm/s, ..., 1, mm·s).
fn flatten(x: &LoopState) -> (Vec<f64>, Vec<f64>) {
    let mut v = Vec::new();
    let mut d = Vec::new();
    let mut push = |values: &[f64], delta: f64| {
        for &a in values {
            v.push(a);
            d.push(delta);
        }
    };
    push(&x.plant.displacement, 1e-5);
    push(&x.plant.velocity, 1e-3);
    push(&x.plant.acceleration, 1e-1);
    for m in &x.controller.muscles {
        push(&m.weights, 1e-6);
        push(&[m.error_integral_mm_s], 1e-6);
    }
    push(&x.held.z_mm, 1e-5);
    push(&x.held.z_dot_mm_per_s, 1e-3);
    (v, d)
}

fn unflatten(template: &LoopState, v: &[f64]) -> LoopState {
    let mut x = template.clone();
    let mut i = 0;
    let mut take = |out: &mut [f64]| {
        for o in out.iter_mut() {
            *o = v[i];
            i += 1;
        }
    };
    take(&mut x.plant.displacement);
    take(&mut x.plant.velocity);
    take(&mut x.plant.acceleration);
    for m in &mut x.controller.muscles {
        take(&mut m.weights);
        take(std::slice::from_mut(&mut m.error_integral_mm_s));
    }
    take(&mut x.held.z_mm);
    take(&mut x.held.z_dot_mm_per_s);
    x
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("numbers: STIFFNESS_FACTOR SETTLE_S H_S"))
        .collect();
    let factor = args.first().copied().unwrap_or(1.0);
    let settle_s = args.get(1).copied().unwrap_or(20.0);
    let h = args.get(2).copied().unwrap_or(DEFAULT_EXCHANGE_STEP_S);
    for case in 1..=5 {
        let params = PlantParams {
            stiffness_factor: factor,
            ..PlantParams::case(case).unwrap()
        };
        let plant = Plant::new(params.clone()).unwrap();
        // The same plant with a Newton tolerance 100 times tighter for the differences (the
        // residual's round-off floor, 1e-13 of the forces, stays below it).
        let precise = Plant::new(PlantParams {
            newton_tolerance_n: 1e-9,
            newton_increment_tolerance_mm: 1e-11,
            ..params
        })
        .unwrap();
        let mut controller = NeuroFuzzyController::new(NeuroFuzzyParams::default()).unwrap();
        let start = plant.initial_state();
        let mut x = LoopState {
            held: measurement(&plant, &start),
            plant: start,
            controller: controller.state().clone(),
        };
        let steps = (settle_s / h).round() as usize;
        let mut failed = None;
        for k in 0..steps {
            match step(&plant, &mut controller, &x, h) {
                Some(next) => x = next,
                None => {
                    failed = Some(k as f64 * h);
                    break;
                }
            }
        }
        if let Some(t) = failed {
            println!("case {case}: the settling run failed at t = {t:.4} s (f = {factor})");
            continue;
        }
        let targets = PlantParams::default().node_z_mm;
        let e = (0..5)
            .map(|l| (targets[l] - x.held.z_mm[l]).abs())
            .fold(0.0, f64::max);
        let (x0, delta) = flatten(&x);
        let Some(next) = step(&precise, &mut controller, &x, h) else {
            println!("case {case}: the step from the settled state failed");
            continue;
        };
        let f0 = flatten(&next).0;
        let n = x0.len();
        let mut jac = DMatrix::zeros(n, n);
        for j in 0..n {
            // Forward, or backward where the forward state is not admissible (a weight at its
            // upper bound 1).
            let perturbed = [1.0, -1.0].iter().find_map(|&sign| {
                let mut xp = x0.clone();
                xp[j] += sign * delta[j];
                step(&precise, &mut controller, &unflatten(&x, &xp), h).map(|s| (sign, s))
            });
            let Some((sign, perturbed)) = perturbed else {
                panic!("case {case}: the steps from the state perturbed in component {j} failed");
            };
            let fp = flatten(&perturbed).0;
            // In the scaled coordinates x_i / δ_i (a similarity D⁻¹ J D, D = diag(δ): the same
            // eigenvalues), every entry is of order one whatever the units.
            for i in 0..n {
                jac[(i, j)] = sign * (fp[i] - f0[i]) / delta[i];
            }
        }
        let Some(schur) = nalgebra::linalg::Schur::try_new(jac.clone(), 1e-10, 1_000_000) else {
            let finite = jac.iter().all(|v| v.is_finite());
            let largest = jac.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            println!(
                "case {case}: the Schur iteration did not converge (entries finite: {finite}, largest |entry| {largest:e})"
            );
            continue;
        };
        let eigen = schur.complex_eigenvalues();
        let (k, lambda) = eigen
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
            .unwrap();
        let rho = lambda.norm();
        println!(
            "case {case}: f = {factor}, h = {h:e} s, settled {settle_s} s to |e| {e:.3e} mm; {n} states; \
             spectral radius {rho:.9} (eigenvalue {k}: {:.9} {:+.9}i; growth ln(rho)/h = {:+.4} 1/s)",
            lambda.re,
            lambda.im,
            rho.ln() / h
        );
    }
}

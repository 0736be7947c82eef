//! The closed loop of a controller core with the plant core, at a fixed communication step.
//!
//! Order of one communication step from t_k to t_k+1 = (k + 1)·h: read the plant's node outputs at t_k;
//! the controller's output for them (direct feed-through: α(t_k) = Σ w(t_k) φ(e(t_k), ė(t_k))); then
//! `plant.advance` over h with those activations held, and `controller.step` over h with the t_k
//! measurement held. Both advance from the same t_k data (Jacobi-like); the controller output has no
//! extra delay, as with a master that steps the plant first (Gauss-Seidel): [`Exchange::PlantFirst`].
//! [`Exchange::Jacobi`] feeds the plant the output computed from the t_k-1 measurement instead, which is
//! what a Jacobi master that reads every output after the step and then sets the inputs does with this
//! feed-through controller.
#![allow(dead_code)]

use fmu_controller::Controller;
use fmu_controller::Measurement;
use fmu_plant::{Plant, PlantInputs, PlantParams};

/// What a closed-loop run reports (units mm, N, s).
#[derive(Clone, Debug)]
pub struct LoopResult {
    /// Time reached (s); equals the requested end unless the plant failed.
    pub time_s: f64,
    /// max over nodes of |e| at the end (mm).
    pub final_max_error_mm: f64,
    /// max over nodes and over the last second of |e| (mm).
    pub last_second_max_error_mm: f64,
    /// max over nodes and over the whole run of |e| (mm).
    pub peak_error_mm: f64,
    /// The first time from which max |e| stays below the settle band until the end (s); None if never.
    pub settle_time_s: Option<f64>,
    /// Activations at the end (MUSCLE_NAMES order).
    pub activations: [f64; 10],
    /// Muscle forces at the end (N).
    pub forces_n: [f64; 10],
    /// Node positions (X, Z) of L1..L5 at the end (mm).
    pub nodes_mm: [[f64; 2]; 5],
    /// The plant's error if it failed.
    pub failure: Option<String>,
}

/// Which controller output the plant gets over [t_k, t_k+1] (see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exchange {
    /// The output for the t_k measurement (a master that steps the plant first).
    PlantFirst,
    /// The output for the t_k-1 measurement (a Jacobi master with this feed-through controller).
    Jacobi,
}

impl Exchange {
    /// `Jacobi` if the environment variable `CLOSED_LOOP_DELAY` is `1` (tuning aid), else `PlantFirst`.
    pub fn from_env() -> Exchange {
        if std::env::var("CLOSED_LOOP_DELAY").as_deref() == Ok("1") {
            Exchange::Jacobi
        } else {
            Exchange::PlantFirst
        }
    }
}

/// Settle band (mm): every case must end within it of its target (the project's acceptance bound).
pub const SETTLE_BAND_MM: f64 = 0.05;

fn measurement(plant: &Plant, state: &fmu_plant::PlantState, inputs: &PlantInputs) -> Measurement {
    let out = plant.outputs(state, inputs);
    Measurement {
        z_mm: std::array::from_fn(|l| out.nodes[l].z_mm),
        z_dot_mm_per_s: std::array::from_fn(|l| out.nodes[l].z_dot_mm_per_s),
    }
}

/// Runs `controller` against the plant built from `params` for `t_end_s` seconds at step `h_s`.
/// `targets_mm` are the controller's targets (to measure e).
pub fn run(
    params: PlantParams,
    controller: &mut dyn Controller,
    targets_mm: [f64; 5],
    h_s: f64,
    t_end_s: f64,
) -> LoopResult {
    run_perturbed(
        params,
        controller,
        targets_mm,
        h_s,
        t_end_s,
        &|_| [0.0; 5],
        Exchange::PlantFirst,
    )
}

/// As [`run`], with the plant's extra load input (N, −X, at L1..L5) set to `extra_load_n(t_k)` over each
/// step from t_k.
pub fn run_perturbed(
    params: PlantParams,
    controller: &mut dyn Controller,
    targets_mm: [f64; 5],
    h_s: f64,
    t_end_s: f64,
    extra_load_n: &dyn Fn(f64) -> [f64; 5],
    exchange: Exchange,
) -> LoopResult {
    run_disturbed(
        params,
        controller,
        targets_mm,
        h_s,
        t_end_s,
        extra_load_n,
        exchange,
        0,
    )
}

/// As [`run_perturbed`], with a disturbed start: over the first `zero_input_steps` steps the controller's
/// inputs are 0.0 (Z = 0 mm, Ż = 0 mm/s at every node) for both its output and its `step`, as with a
/// master that starts every connector at 0.0 (fmpy's `simulate_ssp`): the controller then sees
/// e = Z_target (10 mm at L1, Table 2) instead of about 0. In the Jacobi order the first real
/// measurement reaches the plant one step later, as usual.
#[allow(clippy::too_many_arguments)]
pub fn run_disturbed(
    params: PlantParams,
    controller: &mut dyn Controller,
    targets_mm: [f64; 5],
    h_s: f64,
    t_end_s: f64,
    extra_load_n: &dyn Fn(f64) -> [f64; 5],
    exchange: Exchange,
    zero_input_steps: usize,
) -> LoopResult {
    let plant = Plant::new(params).expect("valid plant parameters");
    let mut state = plant.initial_state();
    let mut inputs = PlantInputs {
        activation: [0.0; 10],
        extra_load_n: [0.0; 5],
        extra_moment_nmm: [0.0; 5],
    };
    let steps = (t_end_s / h_s).round() as usize;
    let max_error = |m: &Measurement| {
        (0..5)
            .map(|l| (targets_mm[l] - m.z_mm[l]).abs())
            .fold(0.0, f64::max)
    };
    let mut result = LoopResult {
        time_s: 0.0,
        final_max_error_mm: 0.0,
        last_second_max_error_mm: 0.0,
        peak_error_mm: 0.0,
        settle_time_s: Some(0.0),
        activations: [0.0; 10],
        forces_n: [0.0; 10],
        nodes_mm: [[0.0; 2]; 5],
        failure: None,
    };
    // Tuning aid: CLOSED_LOOP_TRACE=n prints e and α every n steps.
    let trace_every: usize = std::env::var("CLOSED_LOOP_TRACE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0);
    let tail_from = steps.saturating_sub((1.0 / h_s).round() as usize);
    let delayed = exchange == Exchange::Jacobi;
    let zero = Measurement {
        z_mm: [0.0; 5],
        z_dot_mm_per_s: [0.0; 5],
    };
    let mut previous = if zero_input_steps > 0 {
        zero
    } else {
        measurement(&plant, &state, &inputs)
    };
    for k in 0..steps {
        let m = if k < zero_input_steps {
            zero
        } else {
            measurement(&plant, &state, &inputs)
        };
        let shown = if delayed { previous } else { m };
        previous = m;
        inputs.activation = controller.activations(&shown).expect("finite measurement");
        inputs.extra_load_n = extra_load_n(k as f64 * h_s);
        if let Err(e) = plant.advance(&mut state, &inputs, h_s) {
            result.failure = Some(e.to_string());
            result.settle_time_s = None;
            break;
        }
        controller
            .step(&m, h_s)
            .expect("finite measurement and step");
        let t = (k + 1) as f64 * h_s;
        let m_next = measurement(&plant, &state, &inputs);
        let err = max_error(&m_next);
        if trace_every > 0 && (k + 1) % trace_every == 0 {
            let e: Vec<String> = (0..5)
                .map(|l| format!("{:+.4}", targets_mm[l] - m_next.z_mm[l]))
                .collect();
            let a: Vec<String> = inputs
                .activation
                .iter()
                .map(|a| format!("{a:.3}"))
                .collect();
            println!("t={t:.3} e=[{}] a=[{}]", e.join(" "), a.join(" "));
        }
        result.time_s = t;
        result.final_max_error_mm = err;
        result.peak_error_mm = result.peak_error_mm.max(err);
        if k >= tail_from {
            result.last_second_max_error_mm = result.last_second_max_error_mm.max(err);
        }
        if err >= SETTLE_BAND_MM {
            result.settle_time_s = None;
        } else if result.settle_time_s.is_none() {
            result.settle_time_s = Some(t);
        }
    }
    let out = plant.outputs(&state, &inputs);
    result.activations = inputs.activation;
    result.forces_n = std::array::from_fn(|m| out.muscles[m].force_n);
    result.nodes_mm = std::array::from_fn(|l| [out.nodes[l].x_mm, out.nodes[l].z_mm]);
    result
}

/// Net lateral (Z) muscle force on each node L1..L5 (N): Σ over its two muscles of F·(Z_origin − Z)/length,
/// for muscle forces `forces_n` (N) and node positions `nodes_mm` (X, Z in mm).
pub fn net_lateral_force_n(
    plant: &Plant,
    forces_n: &[f64; 10],
    nodes_mm: &[[f64; 2]; 5],
) -> [f64; 5] {
    std::array::from_fn(|level| {
        (2 * level..2 * level + 2)
            .map(|m| {
                let [xo, zo] = plant.muscle_origin_mm(m);
                let [x, z] = nodes_mm[level];
                forces_n[m] * (zo - z) / ((xo - x).hypot(zo - z))
            })
            .sum()
    })
}

//! Benchmark of `Plant::advance`, a plain bench binary (`cargo bench -p fmu-plant`):
//! (a) 20 s at 1 ms steps, case 1, activations held at the static-inverse values
//!     (`statics::static_inverse`, cross-checked by a small Newton on the plant's public static
//!     residual) scaled with the load ramp, plus a
//!     proportional-derivative feedback on each level's Z that keeps the posture;
//! (b) cost per step of the same controlled run (first 2 s) for 1, 4, 16 and 64 elements per
//!     segment.
//! Prints medians over a few repetitions of the thread's CPU time (the machine is shared). Options: `--quick` (fewer repetitions), `--only-a` (skip (b)).

use std::time::Instant;

use fmu_plant::{Plant, PlantInputs, PlantParams};
use nalgebra::{DMatrix, DVector};

/// Signed holding activation per level: > 0 = right muscle, < 0 = left muscle.
fn activations_from_signed(s: &[f64; 5]) -> [f64; 10] {
    let mut a = [0.0; 10];
    for k in 0..5 {
        if s[k] >= 0.0 {
            a[2 * k + 1] = s[k];
        } else {
            a[2 * k] = -s[k];
        }
    }
    a
}

/// Static inverse by Newton on (u, s): r(u, α(s)) = 0 and u_z(L1..L5) = 0.
fn holding_activations(plant: &Plant) -> [f64; 5] {
    let n = plant.n_dofs();
    let t = plant.params().ramp_time_s + 1.0;
    let mut u = vec![0.0; n];
    let mut s = [0.0; 5];
    for _ in 0..60 {
        let act = activations_from_signed(&s);
        let (r, j) = plant.static_residual_and_tangent(&u, &act, t);
        let mut big = DMatrix::zeros(n + 5, n + 5);
        let mut rhs = DVector::zeros(n + 5);
        big.view_mut((0, 0), (n, n)).copy_from(&j);
        for i in 0..n {
            rhs[i] = -r[i];
        }
        for k in 0..5 {
            // ∂r/∂s_k by central differences (r is affine in each activation at v = 0).
            let h = 1e-6;
            let mut sp = s;
            let mut sm = s;
            sp[k] += h;
            sm[k] -= h;
            let rp = plant.static_residual(
                &u,
                &activations_from_signed(&sp),
                t,
                &fmu_plant::dynamics::ExtraLoads::NONE,
            );
            let rm = plant.static_residual(
                &u,
                &activations_from_signed(&sm),
                t,
                &fmu_plant::dynamics::ExtraLoads::NONE,
            );
            for i in 0..n {
                big[(i, n + k)] = (rp[i] - rm[i]) / (2.0 * h);
            }
            let z = plant.vertebra_dofs(k)[1];
            big[(n + k, z)] = 1.0;
            rhs[n + k] = -u[z];
        }
        let res = rhs.amax();
        if res < 1e-9 {
            break;
        }
        let d = big
            .lu()
            .solve(&rhs)
            .expect("nonsingular static-inverse Jacobian");
        for i in 0..n {
            u[i] += d[i];
        }
        for k in 0..5 {
            s[k] += d[n + k];
        }
    }
    s
}

/// Feedback gains: activation per mm of Z error, and per mm/s. Proportional only: with the
/// 1 kg lower vertebrae a derivative term at a 1 ms zero-order hold rings (measured: KD = 0.002
/// s/mm leaves 2e-4 mm of oscillation at 20 s, 0.01 s/mm diverges), as any sampled-data loop
/// with a fast plant does. KP = 0.05/mm settles case 1 to < 1e-9 mm.
const KP_PER_MM: f64 = 0.05;
const KD_S_PER_MM: f64 = 0.0;

/// Runs the controlled case for `steps` steps of `h`; returns (wall seconds, max |e| at the end
/// in mm, Newton iterations).
fn run(plant: &Plant, hold: &[f64; 5], steps: usize, h: f64) -> (f64, f64, usize, usize, usize) {
    let mut state = plant.initial_state();
    let mut inputs = PlantInputs::default();
    let z_ref: [f64; 5] = std::array::from_fn(|k| plant.reference_position_mm(k)[1]);
    let dofs: [[usize; 3]; 5] = std::array::from_fn(|k| plant.vertebra_dofs(k));
    let mut iterations = 0;
    let mut evaluations = 0;
    let mut updates = 0;
    let start = Clock::start();
    for _ in 0..steps {
        let lf = plant.load_factor(state.time_s);
        let mut s = [0.0; 5];
        for k in 0..5 {
            let e = -state.displacement[dofs[k][1]];
            let edot = -state.velocity[dofs[k][1]];
            s[k] = hold[k] * lf + KP_PER_MM * e + KD_S_PER_MM * edot;
        }
        inputs.activation = activations_from_signed(&s);
        match plant.advance(&mut state, &inputs, h) {
            Ok(r) => {
                iterations += r.newton_iterations;
                evaluations += r.residual_evaluations;
                updates += r.tangent_updates;
            }
            Err(e) => panic!("controlled run failed: {e}"),
        }
    }
    let wall = start.elapsed().0;
    let err = (0..5)
        .map(|k| (state.displacement[dofs[k][1]] + z_ref[k] - z_ref[k]).abs())
        .fold(0.0, f64::max);
    (wall, err, iterations, evaluations, updates)
}

/// CPU time of this thread (s) from /proc/thread-self/schedstat (Linux; the machine is shared,
/// so wall time includes time spent descheduled). Falls back to wall time elsewhere.
struct Clock {
    wall: Instant,
    cpu: Option<f64>,
}

fn thread_cpu_s() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

impl Clock {
    fn start() -> Self {
        Clock {
            wall: Instant::now(),
            cpu: thread_cpu_s(),
        }
    }

    /// Elapsed (cpu or wall seconds, wall seconds).
    fn elapsed(&self) -> (f64, f64) {
        let wall = self.wall.elapsed().as_secs_f64();
        match (self.cpu, thread_cpu_s()) {
            (Some(a), Some(b)) => (b - a, wall),
            _ => (wall, wall),
        }
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let only_a = std::env::args().any(|a| a == "--only-a");
    let reps = if quick { 3 } else { 7 };
    let h = 1e-3;

    let plant = Plant::new(PlantParams::case(1).unwrap()).unwrap();
    // Holding activations from the statics module's static inverse, cross-checked against the
    // small Newton above.
    let own = holding_activations(&plant);
    let hold = match fmu_plant::statics::static_inverse(&plant) {
        Ok(sol) => {
            let s: [f64; 5] =
                std::array::from_fn(|k| sol.activation[2 * k + 1] - sol.activation[2 * k]);
            let gap = (0..5).map(|k| (s[k] - own[k]).abs()).fold(0.0, f64::max);
            println!(
                "static inverse (statics module) vs bench Newton: max activation gap {gap:.1e}"
            );
            s
        }
        Err(e) => {
            println!("statics::static_inverse failed ({e}); using the bench's own Newton");
            own
        }
    };
    println!("case 1 holding signed activations (+ right, - left): {hold:?}");
    let mut walls = Vec::new();
    let mut last = (0.0, 0.0, 0, 0, 0);
    for _ in 0..reps {
        last = run(&plant, &hold, 20_000, h);
        walls.push(last.0);
    }
    let med = median(walls);
    println!(
        "(a) case 1, 20 s at 1 ms, 1 element/segment: median {:.2} ms ({:.3} us/step), \
         {:.2} Newton iterations, {:.2} residual evaluations, {:.4} tangent updates per step, \
         final max |e| = {:.2e} mm",
        med * 1e3,
        med / 20_000.0 * 1e6,
        last.2 as f64 / 20_000.0,
        last.3 as f64 / 20_000.0,
        last.4 as f64 / 20_000.0,
        last.1
    );

    if only_a {
        return;
    }
    for k in [1usize, 4, 16, 64] {
        let plant = Plant::new(PlantParams {
            elements_per_segment: k,
            ..PlantParams::case(1).unwrap()
        })
        .unwrap();
        let hold = holding_activations(&plant);
        let steps = 2000;
        let mut walls = Vec::new();
        let mut last = (0.0, 0.0, 0, 0, 0);
        for _ in 0..reps.min(5) {
            last = run(&plant, &hold, steps, h);
            walls.push(last.0);
        }
        let med = median(walls);
        println!(
            "(b) {k:>2} elements/segment ({:>3} dofs): median {:.3} us/step, \
             {:.2} Newton iterations, {:.2} residual evaluations, {:.4} tangent updates per step, \
             max |e| at 2 s = {:.2e} mm",
            plant.n_dofs(),
            med / steps as f64 * 1e6,
            last.2 as f64 / steps as f64,
            last.3 as f64 / steps as f64,
            last.4 as f64 / steps as f64,
            last.1
        );
    }
}

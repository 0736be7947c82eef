//! The closed loop of the NeuroFuzzyController and SpinePlant cores as a discrete-time map over one
//! communication step (Jacobi exchange, an optional plant → controller delay of whole steps), its
//! equilibria, and its linearisation on the quotient that removes the loop's structural neutral
//! directions.
//!
//! # The map
//! The state between two exchanges is x_n = (plant u, v, a; the controllers' weights and error
//! integrals; the measurements z_{n−1}, …, z_{n−1−k} the loop still holds). A Jacobi master with these
//! feed-through FMUs and a TransportDelay of k steps in between advances the plant over h with
//! α_n = Σ w_n φ(z_{n−1−k}) and the controller over h with z_{n−k} (k = 0: no delay FMU). A delay d
//! that is not a multiple of h is k = ⌈d / h⌉ steps (the delay FMU holds the input of the latest
//! step start at or before t − d).
//!
//! # Why a quotient
//! At an equilibrium (e = 0, ė = 0, φ(z*) = φ*) the map has two kinds of neutral directions, both
//! structural (they exist for every parameter value), not numerical:
//! - each active muscle's weight directions orthogonal to φ*: α = w·φ* does not change, so nothing
//!   else does, and w + v is again an equilibrium. They span 3 of the 4 weight dimensions (n² − 1).
//! - each inactive muscle (the static inverse uses one side per level): its learning factor G is
//!   strictly negative there, so the projection onto [0, 1] holds all its weights at 0 (the face
//!   w = 0 is locally invariant and a perturbation into the box drains to it in finitely many steps,
//!   at a rate |G| φ h per step, not geometrically), and its error integral then feeds nothing: an
//!   unobservable integrator, eigenvalue 1.
//!
//! The equilibria near x* form a manifold whose tangent is the span V of these directions (its
//! dimension is their number), J V = V, so the map induces a linear map on the quotient R^N / V
//! restricted to the face, and spec J|face = {1 (dim V times)} ∪ spec(quotient). The quotient's
//! spectral radius below 1 makes every nearby trajectory converge to a point of the equilibrium
//! manifold (a neutral, not an unstable, direction along it); above 1, a perturbation of x* grows.
//! [`Linearisation::reduced`] takes the quotient with the orthonormal complement of V in the scaled
//! coordinates, which represents R^N / V.
//!
//! Shared by `examples/closed_loop_spectrum.rs` and `tests/linearised_loop.rs`; each uses a part.
#![allow(dead_code)]

use fmu_controller::neuro_fuzzy::{MuscleState, NeuroFuzzyState};
use fmu_controller::{Controller, Measurement, NeuroFuzzyController, NeuroFuzzyParams};
use fmu_plant::statics::static_inverse_holding;
use fmu_plant::{Plant, PlantInputs, PlantParams, PlantState};
use nalgebra::{Complex, DMatrix, DVector};

/// Number of lateral measurement channels (five positions, five velocities).
const CHANNELS: usize = 10;

/// The loop's state between two communication steps.
#[derive(Clone, Debug)]
pub struct LoopState {
    /// The plant's state.
    pub plant: PlantState,
    /// The ten controllers' weights and error integrals.
    pub controller: NeuroFuzzyState,
    /// z_{n−1}, …, z_{n−1−k}: the measurements of the last k + 1 exchanges, newest first.
    pub history: Vec<Measurement>,
}

/// The loop: the two cores, the exchange step and the delay.
pub struct LoopModel {
    /// The plant core.
    pub plant: Plant,
    /// The controller core (its state is set from the loop state at every step).
    pub controller: NeuroFuzzyController,
    /// Communication step h (s).
    pub h_s: f64,
    /// Plant → controller delay in whole communication steps (k).
    pub delay_steps: usize,
    /// Gauss-Seidel with the plant first instead of Jacobi (no delay only): the plant advances
    /// with α = w_n φ(z_n) and the controller then learns from z_{n+1}, the plant's output after
    /// its step. With a TransportDelay in the loop, Gauss-Seidel (plant, delay, controller) with
    /// k steps is Jacobi with k − 2: the delay then samples z_{n+1} at t_n and the controller
    /// reads the delay after its step.
    pub plant_first: bool,
}

/// The measurement the plant sends at a state: lateral positions (mm) and velocities (mm/s).
pub fn measurement(plant: &Plant, state: &PlantState) -> Measurement {
    let out = plant.outputs(state, &PlantInputs::default());
    Measurement {
        z_mm: std::array::from_fn(|l| out.nodes[l].z_mm),
        z_dot_mm_per_s: std::array::from_fn(|l| out.nodes[l].z_dot_mm_per_s),
    }
}

/// The delay in whole steps of a TransportDelay of `delay_s` (s) at step `h_s` (s): ⌈d / h⌉, with
/// the delay FMU's own tolerance of 1e-6 of a step for a d that is a multiple of h.
pub fn delay_steps(delay_s: f64, h_s: f64) -> usize {
    (delay_s / h_s - 1e-6).ceil().max(0.0) as usize
}

impl LoopModel {
    /// The loop for plant parameters `plant`, the default controller, step `h_s` (s) and a delay of
    /// `delay_steps` steps.
    pub fn new(plant: PlantParams, h_s: f64, delay_steps: usize) -> Result<LoopModel, String> {
        Ok(LoopModel {
            plant: Plant::new(plant).map_err(|e| e.to_string())?,
            controller: NeuroFuzzyController::new(NeuroFuzzyParams::default())
                .map_err(|e| e.to_string())?,
            h_s,
            delay_steps,
            plant_first: false,
        })
    }

    /// The same loop with the plant's Newton iteration run to its round-off floor, for finite
    /// differences: the tolerances at the lower ends of their ranges (1e-12 N, 1e-15 mm), so that
    /// the iteration ends on the residual (plus 1e-13 of the forces) or on detected round-off.
    /// At the defaults (1e-7 N, 1e-8 mm) the increment criterion leaves an error of up to about
    /// 1e-8 mm, which the integrator turns into 1e-8 / (β h²) ≈ 4 mm/s² of acceleration: more than
    /// the differences themselves.
    pub fn precise(&self) -> Result<LoopModel, String> {
        let p = self.plant.params();
        LoopModel::new(
            PlantParams {
                newton_tolerance_n: fmu_plant::params::limits::NEWTON_TOLERANCE_RANGE_N.0,
                newton_increment_tolerance_mm:
                    fmu_plant::params::limits::NEWTON_INCREMENT_TOLERANCE_RANGE_MM.0,
                ..p.clone()
            },
            self.h_s,
            self.delay_steps,
        )
        .map(|m| LoopModel {
            plant_first: self.plant_first,
            ..m
        })
    }

    /// The state at rest in the reference shape, the controller in its initial state, every held
    /// measurement the initial one (the delay's initial outputs are the plant's initial outputs).
    pub fn initial_state(&self) -> LoopState {
        let plant = self.plant.initial_state();
        let m = measurement(&self.plant, &plant);
        // The controller core holds the state of the last step taken: reset a copy.
        let mut controller = self.controller.clone();
        controller.reset();
        LoopState {
            plant,
            controller: controller.state().clone(),
            history: vec![m; self.delay_steps + 1],
        }
    }

    /// One communication step from `x`; an error if a core refuses it (e.g. the plant's instability
    /// check).
    pub fn step(&mut self, x: &LoopState) -> Result<LoopState, String> {
        let k = self.delay_steps;
        self.controller
            .set_state(x.controller.clone())
            .map_err(|e| e.to_string())?;
        let now = measurement(&self.plant, &x.plant);
        if self.plant_first && k > 0 {
            return Err("the plant-first map has no delay (it is Jacobi with k − 2)".into());
        }
        let seen = if self.plant_first { now } else { x.history[k] };
        let inputs = PlantInputs {
            activation: self
                .controller
                .activations(&seen)
                .map_err(|e| e.to_string())?,
            ..PlantInputs::default()
        };
        let mut plant = x.plant.clone();
        // The master's communication points are t_n = n·h, so its steps differ from h by rounding;
        // the plant rebuilds its Newton matrix when the step changes, which moves its iteration's
        // error (below the Newton tolerance) and with it the seed of an unstable mode.
        let n = (x.plant.time_s / self.h_s).round();
        let step = (n + 1.0) * self.h_s - n * self.h_s;
        self.plant
            .advance(&mut plant, &inputs, step)
            .map_err(|e| e.to_string())?;
        let learned_from = if self.plant_first {
            measurement(&self.plant, &plant)
        } else if k == 0 {
            now
        } else {
            x.history[k - 1]
        };
        self.controller
            .step(&learned_from, step)
            .map_err(|e| e.to_string())?;
        let mut history = Vec::with_capacity(k + 1);
        history.push(now);
        history.extend_from_slice(&x.history[..k]);
        Ok(LoopState {
            plant,
            controller: self.controller.state().clone(),
            history,
        })
    }

    /// max over L1..L5 of |e| (mm) at the plant's state in `x`.
    pub fn max_error_mm(&self, x: &LoopState) -> f64 {
        let z = measurement(&self.plant, &x.plant).z_mm;
        let target = self.controller.params().target_z_mm;
        (0..5).map(|l| (target[l] - z[l]).abs()).fold(0.0, f64::max)
    }

    /// The equilibrium at which the loop holds its targets (the plant's static inverse: one muscle
    /// per level), with the active muscles' weights `shape` moved along φ* to give the static
    /// activation (the weights' components orthogonal to φ* are free: they span the equilibrium
    /// manifold) and the inactive muscles' weights 0. Both error integrals of a level are the one
    /// that zeroes the active muscle's learning factor G: k_e h1 h3 ∫e j = k_α α*.
    pub fn equilibrium(&self, shape: &NeuroFuzzyState, time_s: f64) -> Result<Equilibrium, String> {
        self.equilibrium_inside(shape, time_s, 0.0)
    }

    /// [`LoopModel::equilibrium`] with the active weights kept `margin` (1) inside [0, 1]: where the
    /// learned shape puts weights at a bound, this is the interior equilibrium next to it, on the
    /// same manifold x* + V (the smooth side of the projection's kink).
    pub fn equilibrium_inside(
        &self,
        shape: &NeuroFuzzyState,
        time_s: f64,
        margin: f64,
    ) -> Result<Equilibrium, String> {
        let p = self.controller.params().clone();
        let sol = static_inverse_holding(&self.plant, &p.target_z_mm).map_err(|e| e.to_string())?;
        let n = self.plant.n_dofs();
        let plant = PlantState {
            time_s,
            displacement: sol.displacement.clone(),
            velocity: vec![0.0; n],
            acceleration: vec![0.0; n],
            clamp_reported: [false; 10],
            newton_matrix: None,
        };
        let held = measurement(&self.plant, &plant);
        let phi = self.controller.firing_strengths(&held, 0);
        let mut held_weights = Vec::new();
        let mut muscles = Vec::with_capacity(10);
        for level in 0..5 {
            let side = sol.active_side[level];
            let active = 2 * level + side;
            let alpha = sol.activation[active];
            let rule = self.controller.weight_rule(active);
            let integral =
                p.k_alpha * alpha / (rule.k_e_per_mm2 * p.h1 * p.h3_per_s * rule.jacobian_mm);
            for muscle in [2 * level, 2 * level + 1] {
                let weights = if muscle == active {
                    let (moved, held) = move_to_activation(
                        &shape.muscles[muscle].weights,
                        &phi,
                        alpha,
                        margin,
                    )
                    .ok_or(format!(
                        "no weights in [0, 1] give muscle {muscle} its static activation {alpha:.4}"
                    ))?;
                    if margin == 0.0 {
                        held_weights.extend(held.into_iter().map(|i| (muscle, i)));
                    }
                    moved
                } else {
                    vec![0.0; phi.len()]
                };
                muscles.push(MuscleState {
                    weights,
                    error_integral_mm_s: integral,
                });
            }
        }
        let active: [usize; 5] = std::array::from_fn(|level| 2 * level + sol.active_side[level]);
        let face_margin_mm = active
            .iter()
            .map(|&m| p.k_alpha * sol.activation[m] / (p.k_e_per_mm2[m / 2] * p.h1))
            .fold(f64::INFINITY, f64::min);
        Ok(Equilibrium {
            state: LoopState {
                plant,
                controller: NeuroFuzzyState { muscles },
                history: vec![held; self.delay_steps + 1],
            },
            active_muscles: active,
            activation: sol.activation,
            phi,
            face_margin_mm,
            weights_at_bound: held_weights.len(),
            held_weights,
        })
    }
}

/// An equilibrium of the loop and what the quotient needs to know about it.
#[derive(Clone, Debug)]
pub struct Equilibrium {
    /// The state.
    pub state: LoopState,
    /// The active muscle of each level L1..L5 (index into the ten muscles).
    pub active_muscles: [usize; 5],
    /// The static activations (0 for the inactive side).
    pub activation: [f64; 10],
    /// φ* = φ(e = 0, ė = 0), the firing strengths at the equilibrium (the same for every level).
    pub phi: Vec<f64>,
    /// The inactive muscles' margin, min over levels of k_α α* / (k_e h1) (mm): a change of the
    /// critic r_e by more than this at a level makes its inactive muscle's G positive, so that
    /// its weights leave 0 (co-activation). The linearisation on the face holds for perturbations
    /// that keep |Δr_e| below it; larger ones add the projection's nonsmooth dynamics.
    pub face_margin_mm: f64,
    /// How many active weights sit at a bound of [0, 1]. With G = 0 there the projection has a
    /// kink at x*; [`linearise`] takes the side where it holds them (they are frozen, like the
    /// inactive muscles' weights), [`LoopModel::equilibrium_inside`] gives the other side.
    pub weights_at_bound: usize,
    /// Those weights: (muscle, rule).
    pub held_weights: Vec<(usize, usize)>,
}

/// The weights nearest `w` (moved along φ, then with the weights that leave [m, 1 − m] held
/// there and the others moved again, m = `margin`) with Σ w φ = `alpha`; and the indices of the
/// held ones. None if there are none.
fn move_to_activation(
    w: &[f64],
    phi: &[f64],
    alpha: f64,
    margin: f64,
) -> Option<(Vec<f64>, Vec<usize>)> {
    let mut w = w.to_vec();
    let mut held = vec![false; w.len()];
    let (low, high) = (margin, 1.0 - margin);
    for _ in 0..=w.len() {
        let now: f64 = w.iter().zip(phi).map(|(w, f)| w * f).sum();
        let free2: f64 = (0..w.len())
            .filter(|&i| !held[i])
            .map(|i| phi[i] * phi[i])
            .sum();
        if free2 == 0.0 {
            return None;
        }
        let c = (alpha - now) / free2;
        let mut clipped_any = false;
        for i in 0..w.len() {
            if !held[i] {
                w[i] += c * phi[i];
                if !(low..=high).contains(&w[i]) {
                    w[i] = w[i].clamp(low, high);
                    held[i] = true;
                    clipped_any = true;
                }
            }
        }
        if !clipped_any {
            let held = (0..w.len()).filter(|&i| held[i]).collect();
            return Some((w, held));
        }
    }
    None
}

/// Where each part of a [`LoopState`] sits in its flat vector.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Plant dofs.
    pub dofs: usize,
    /// Rules per muscle (n²).
    pub rules: usize,
    /// Held measurements (k + 1).
    pub held: usize,
}

impl Layout {
    /// The layout of `x`.
    pub fn of(x: &LoopState) -> Layout {
        Layout {
            dofs: x.plant.displacement.len(),
            rules: x.controller.muscles[0].weights.len(),
            held: x.history.len(),
        }
    }
    /// Length of the flat vector.
    pub fn len(&self) -> usize {
        3 * self.dofs + 10 * (self.rules + 1) + CHANNELS * self.held
    }
    /// Index of muscle `m`'s weight `i`.
    pub fn weight(&self, m: usize, i: usize) -> usize {
        3 * self.dofs + m * (self.rules + 1) + i
    }
    /// Index of muscle `m`'s error integral.
    pub fn integral(&self, m: usize) -> usize {
        3 * self.dofs + m * (self.rules + 1) + self.rules
    }
    /// Index of the first held measurement's first channel.
    pub fn first_held(&self) -> usize {
        3 * self.dofs + 10 * (self.rules + 1)
    }
}

/// The state as a flat vector, with each entry's perturbation scale: 1e-5 mm and rad, 1e-3 mm/s,
/// 1e-1 mm/s², 1e-6 on weights, 1e-6 mm·s on integrals, the measurements as the plant's.
pub fn flatten(x: &LoopState) -> (Vec<f64>, Vec<f64>) {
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
    for h in &x.history {
        push(&h.z_mm, 1e-5);
        push(&h.z_dot_mm_per_s, 1e-3);
    }
    (v, d)
}

/// The state with the flat values `v` in the places of `template`'s.
pub fn unflatten(template: &LoopState, v: &[f64]) -> LoopState {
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
    for h in &mut x.history {
        take(&mut h.z_mm);
        take(&mut h.z_dot_mm_per_s);
    }
    x
}

/// The bases of the quotient at an equilibrium, in scaled coordinates y = x / δ: `complement`
/// (orthonormal columns: every plant and measurement coordinate, each active muscle's integral and
/// its weights along φ*) and `neutral` (orthonormal columns spanning V: each active muscle's weight
/// directions orthogonal to φ*, each inactive muscle's integral). The inactive muscles' weights,
/// and active weights held at a bound, are in neither: they stay on their face.
pub fn quotient_bases(eq: &Equilibrium) -> (DMatrix<f64>, DMatrix<f64>) {
    let layout = Layout::of(&eq.state);
    let n = layout.len();
    let mut complement: Vec<DVector<f64>> = Vec::new();
    let mut neutral: Vec<DVector<f64>> = Vec::new();
    let unit = |i: usize| {
        let mut e = DVector::zeros(n);
        e[i] = 1.0;
        e
    };
    for i in 0..3 * layout.dofs {
        complement.push(unit(i));
    }
    let phi = DVector::from_column_slice(&eq.phi).normalize();
    for m in 0..10 {
        if eq.active_muscles.contains(&m) {
            complement.push(unit(layout.integral(m)));
            let mut along = DVector::zeros(n);
            // Weight directions over the free weights (those not held at a bound): φ* restricted
            // to them and an orthonormal basis of its complement there (Gram-Schmidt on the unit
            // vectors, dropping the one that becomes dependent).
            let free: Vec<usize> = (0..layout.rules)
                .filter(|i| !eq.held_weights.contains(&(m, *i)))
                .collect();
            let mut phi_free = DVector::zeros(layout.rules);
            for &i in &free {
                phi_free[i] = phi[i];
            }
            let mut weight_basis = vec![phi_free.normalize()];
            for &i in &free {
                let mut e = DVector::zeros(layout.rules);
                e[i] = 1.0;
                for b in &weight_basis {
                    let c = b.dot(&e);
                    e -= b * c;
                }
                if e.norm() > 1e-6 {
                    weight_basis.push(e.normalize());
                }
            }
            for (j, b) in weight_basis.iter().enumerate() {
                let mut full = DVector::zeros(n);
                for i in 0..layout.rules {
                    full[layout.weight(m, i)] = b[i];
                }
                if j == 0 {
                    along = full;
                } else {
                    neutral.push(full);
                }
            }
            complement.push(along);
        } else {
            neutral.push(unit(layout.integral(m)));
        }
    }
    for i in layout.first_held()..n {
        complement.push(unit(i));
    }
    (
        DMatrix::from_columns(&complement),
        DMatrix::from_columns(&neutral),
    )
}

/// A linearisation of a map F at a point x* in scaled coordinates y = x / δ along the orthonormal
/// columns of a basis B: the matrix B^T D⁻¹ J D B by central differences of F, with each column
/// perturbed by `epsilon` scale units.
pub fn jacobian_along(
    f: &mut impl FnMut(&[f64]) -> Result<Vec<f64>, String>,
    x: &[f64],
    scale: &[f64],
    basis: &DMatrix<f64>,
    epsilon: f64,
) -> Result<DMatrix<f64>, String> {
    let r = basis.ncols();
    let mut jac = DMatrix::zeros(r, r);
    for j in 0..r {
        let shifted = |sign: f64| -> Vec<f64> {
            x.iter()
                .zip(scale)
                .enumerate()
                .map(|(i, (x, d))| x + sign * epsilon * d * basis[(i, j)])
                .collect()
        };
        let plus = f(&shifted(1.0))?;
        let minus = f(&shifted(-1.0))?;
        let dy = DVector::from_iterator(
            x.len(),
            plus.iter()
                .zip(&minus)
                .zip(scale)
                .map(|((p, m), d)| (p - m) / (2.0 * epsilon * d)),
        );
        jac.set_column(j, &(basis.transpose() * dy));
    }
    Ok(jac)
}

/// Eigenvalues of a square matrix, largest modulus first.
pub fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, String> {
    // The deflation threshold is relative to the diagonal; 1e-12 leaves the eigenvalues' error far
    // below the differences' (1e-6), and rounding can keep the iteration from reaching 1e-13.
    let schur = [1e-12, 1e-10]
        .iter()
        .find_map(|&eps| nalgebra::linalg::Schur::try_new(m.clone(), eps, 1_000_000))
        .ok_or("the Schur iteration did not converge")?;
    let mut ev: Vec<Complex<f64>> = schur.complex_eigenvalues().iter().copied().collect();
    ev.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    Ok(ev)
}

/// The linearised loop at one equilibrium.
pub struct Linearisation {
    /// The reduced map (on the quotient), scaled coordinates.
    pub reduced: DMatrix<f64>,
    /// Its eigenvalues, largest modulus first.
    pub reduced_eigenvalues: Vec<Complex<f64>>,
    /// max over the neutral directions v of ‖D⁻¹(F(x* + εDv) − F(x*)) / ε − v‖∞ (scaled units): how
    /// far V is from being invariant with eigenvalue 1 (zero up to the differences' error if the
    /// neutral directions are structural).
    pub neutral_defect: f64,
    /// ‖D⁻¹(F(x*) − x*)‖∞ over the complement's coordinates (scaled units): how far x* is from a
    /// fixed point of the map.
    pub fixed_point_residual: f64,
    /// The complement basis B (columns in scaled coordinates).
    pub complement: DMatrix<f64>,
    /// dim V, the number of neutral directions removed.
    pub neutral_dimension: usize,
}

impl Linearisation {
    /// The spectral radius of the reduced map.
    pub fn spectral_radius(&self) -> f64 {
        self.reduced_eigenvalues[0].norm()
    }
}

/// Linearises `model` (use [`LoopModel::precise`]) at `eq` on the quotient of [`quotient_bases`].
pub fn linearise(model: &mut LoopModel, eq: &Equilibrium) -> Result<Linearisation, String> {
    let (x0, scale) = flatten(&eq.state);
    let (complement, neutral) = quotient_bases(eq);
    let inactive: Vec<usize> = (0..10).filter(|m| !eq.active_muscles.contains(m)).collect();
    let template = eq.state.clone();
    // The map restricted to the face w = 0 of the inactive muscles. Their weights act on the rest
    // only through the next step's activation, so this step's other components are those of the
    // unrestricted map; resetting the weights to 0 afterwards gives the face-restricted map also
    // for a difference step that crosses the face's margin (see `Equilibrium::face_margin_mm`).
    let mut f = |v: &[f64]| -> Result<Vec<f64>, String> {
        let mut x = unflatten(&template, v);
        // A difference step may push a weight held at a bound out of [0, 1]; the projection
        // (part of the map) puts it back.
        for m in &mut x.controller.muscles {
            fmu_controller::neuro_fuzzy::learning::project_unit(&mut m.weights);
        }
        let mut next = model.step(&x)?;
        for &m in &inactive {
            next.controller.muscles[m]
                .weights
                .iter_mut()
                .for_each(|w| *w = 0.0);
        }
        for &(m, i) in &eq.held_weights {
            next.controller.muscles[m].weights[i] = template.controller.muscles[m].weights[i];
        }
        Ok(flatten(&next).0)
    };
    let f0 = f(&x0)?;
    let residual: Vec<f64> = (0..x0.len()).map(|i| (f0[i] - x0[i]) / scale[i]).collect();
    let fixed_point_residual = (complement.transpose() * DVector::from_vec(residual)).amax();
    let reduced = jacobian_along(&mut f, &x0, &scale, &complement, 1.0)?;
    // J v for each neutral v, in full scaled coordinates, minus v.
    let mut neutral_defect = 0.0f64;
    for j in 0..neutral.ncols() {
        let v = neutral.column(j);
        let shifted = |sign: f64| -> Vec<f64> {
            (0..x0.len())
                .map(|i| x0[i] + sign * scale[i] * v[i])
                .collect()
        };
        let plus = f(&shifted(1.0))?;
        let minus = f(&shifted(-1.0))?;
        for i in 0..x0.len() {
            let jv = (plus[i] - minus[i]) / (2.0 * scale[i]);
            neutral_defect = neutral_defect.max((jv - v[i]).abs());
        }
    }
    let reduced_eigenvalues = eigenvalues(&reduced)?;
    Ok(Linearisation {
        reduced,
        reduced_eigenvalues,
        neutral_defect,
        fixed_point_residual,
        complement,
        neutral_dimension: neutral.ncols(),
    })
}

/// The linearisation of the old, full-state kind, for comparison: every coordinate of x perturbed
/// forward by one scale unit (the inactive muscles' weights at 0 cannot go below), no quotient.
/// Returns its eigenvalues, largest modulus first.
pub fn full_spectrum(model: &mut LoopModel, x: &LoopState) -> Result<Vec<Complex<f64>>, String> {
    let (x0, scale) = flatten(x);
    let f0 = flatten(&model.step(x)?).0;
    let n = x0.len();
    let mut jac = DMatrix::zeros(n, n);
    for j in 0..n {
        // Forward, or backward where the forward state is not admissible (a weight at 1).
        let mut last_error = String::new();
        let mut found = None;
        for sign in [1.0, -1.0] {
            let mut xp = x0.clone();
            xp[j] += sign * scale[j];
            match model.step(&unflatten(x, &xp)) {
                Ok(next) => {
                    found = Some((sign, flatten(&next).0));
                    break;
                }
                Err(e) => last_error = e,
            }
        }
        let (sign, fp) = found.ok_or(last_error)?;
        for i in 0..n {
            jac[(i, j)] = sign * (fp[i] - f0[i]) / scale[i];
        }
    }
    eigenvalues(&jac)
}

/// How a perturbation of an equilibrium evolves in the loop itself.
#[derive(Clone, Debug)]
pub struct PerturbedRun {
    /// Time simulated (s); shorter than asked if the plant stopped the run.
    pub time_s: f64,
    /// The plant's message if it stopped the run (its instability check).
    pub failure: Option<String>,
    /// The window length (s).
    pub window_s: f64,
    /// The distance from the equilibrium manifold, ‖B^T D⁻¹ (x − x*)‖₂ (scaled units): its
    /// maximum over each window.
    pub window_maxima: Vec<f64>,
    /// max over L1..L5 of |e| (mm) in the last window.
    pub last_window_error_mm: f64,
    /// max over L1..L5 of |ż| (mm/s) in the last window.
    pub last_window_speed_mm_per_s: f64,
    /// The largest weight of an inactive muscle over the run (0 if they stayed on the face).
    pub largest_inactive_weight: f64,
}

impl PerturbedRun {
    /// The early growth rate (1/s) of the window maxima, fitted by least squares on ln over
    /// windows 2 to 12 while they stay below 1e3 times the first (the linear regime for a small
    /// perturbation); None with fewer than three such windows. It measures a growing mode well;
    /// a decaying one is masked there by the other modes' transient (compare the first and last
    /// windows instead).
    pub fn linear_growth_rate_per_s(&self) -> Option<f64> {
        let first = *self.window_maxima.first()?;
        let pts: Vec<(f64, f64)> = self
            .window_maxima
            .iter()
            .enumerate()
            .skip(2)
            .take(11)
            .take_while(|(_, v)| **v < 1e3 * first)
            .map(|(i, v)| (i as f64 * self.window_s, v.ln()))
            .collect();
        if pts.len() < 3 {
            return None;
        }
        let m = pts.len() as f64;
        let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
        let (mx, my) = (sx / m, sy / m);
        let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |a, p| {
            (a.0 + (p.0 - mx) * (p.1 - my), a.1 + (p.0 - mx) * (p.0 - mx))
        });
        Some(sxy / sxx)
    }
}

/// Runs the loop from `eq` with L1's lateral displacement moved by `perturbation_mm` (mm) for
/// `duration_s` (s) and records the distance from the equilibrium manifold x* + V in windows of
/// `window_s` (s).
pub fn run_perturbed(
    model: &mut LoopModel,
    eq: &Equilibrium,
    complement: &DMatrix<f64>,
    perturbation_mm: f64,
    duration_s: f64,
    window_s: f64,
) -> PerturbedRun {
    let (x_star, scale) = flatten(&eq.state);
    let mut x = eq.state.clone();
    let l1 = model.plant.vertebra_dofs(0)[1];
    x.plant.displacement[l1] += perturbation_mm;
    let steps = (duration_s / model.h_s).round() as usize;
    let per_window = ((window_s / model.h_s).round() as usize).max(1);
    let inactive: Vec<usize> = (0..10).filter(|m| !eq.active_muscles.contains(m)).collect();
    let target = model.controller.params().target_z_mm;
    let mut run = PerturbedRun {
        time_s: duration_s,
        failure: None,
        window_s,
        window_maxima: Vec::new(),
        last_window_error_mm: 0.0,
        last_window_speed_mm_per_s: 0.0,
        largest_inactive_weight: 0.0,
    };
    let (mut distance, mut error, mut speed) = (0.0f64, 0.0f64, 0.0f64);
    for n in 0..steps {
        let v = flatten(&x).0;
        let d =
            DVector::from_iterator(v.len(), (0..v.len()).map(|i| (v[i] - x_star[i]) / scale[i]));
        distance = distance.max((complement.transpose() * d).norm());
        let m = measurement(&model.plant, &x.plant);
        for (l, t) in target.iter().enumerate() {
            error = error.max((t - m.z_mm[l]).abs());
            speed = speed.max(m.z_dot_mm_per_s[l].abs());
        }
        for &i in &inactive {
            for w in &x.controller.muscles[i].weights {
                run.largest_inactive_weight = run.largest_inactive_weight.max(*w);
            }
        }
        if (n + 1) % per_window == 0 {
            run.window_maxima.push(distance);
            run.last_window_error_mm = error;
            run.last_window_speed_mm_per_s = speed;
            (distance, error, speed) = (0.0, 0.0, 0.0);
        }
        match model.step(&x) {
            Ok(next) => x = next,
            Err(e) => {
                run.time_s = n as f64 * model.h_s;
                run.failure = Some(e);
                return run;
            }
        }
    }
    run
}

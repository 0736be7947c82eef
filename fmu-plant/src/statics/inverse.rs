//! Static inverse: the active muscle forces (one side per level) that hold every vertebra node at
//! its target Z, with X, rotations and all intermediate mesh nodes free.
//!
//! Unknowns: every free dof except the five vertebra u_z (held at the target Z minus the reference
//! Z: 0 for the stress-free Table 2 shape), plus one signed active force A_k per level, acting along the chosen muscle of
//! level k. Equations: the full static residual r = f_ext + f_muscle − f_int = 0 (loads at full
//! value, muscle velocity 0, passive force in all ten muscles when `passive_force` is on). The
//! square system is solved by Newton on the dense augmented Jacobian:
//!
//! 1. **Force stage.** The plant's residual with all activations 0 (beam, loads, passive forces)
//!    plus A_k n_k(u), where n_k is the unit vector from the deformed node toward the chosen
//!    muscle's origin (with the passive term on, the muscle's total force is A_k plus its passive
//!    force, so α = (F/f_max − f_p)/(f_l f_v(0)) below). A_k may take either sign during the iterations, so a level whose force comes
//!    out negative is flipped to the other side and the solve repeated until the choice is
//!    consistent.
//! 2. **Activation stage.** α_k = A_k / (f_max f_l(l_k) f_v(0)), then a few Newton iterations on
//!    the plant's own residual with (u, α_active) as unknowns, so that the reported state satisfies
//!    exactly the equations the dynamic plant integrates. r is affine in α at zero velocity, so
//!    ∂r/∂α_k is the exact difference of two residual evaluations.
//!
//! The full load is applied at once from the stress-free shape, with a backtracking line search:
//! with the default parameters this converges in 3-4 iterations for all five cases and still
//! for case 1 with four times its load (no load stepping is needed, so none is implemented).

use nalgebra::{DMatrix, DVector};

use super::StaticsError;
use crate::{ExtraLoads, Plant, PlantError};

/// Newton stops when the largest residual component is at most this (N, or N·mm for rotational
/// dofs). Ten times below the 1e-8 N the static inverse must reach; forces here are O(1e3) N and
/// rotational terms O(1e5) N·mm, so this is 1e-12 to 1e-14 relative, still above the rounding of
/// the assembly (reached: ~1e-11).
pub const RESIDUAL_TOLERANCE_N: f64 = 1e-9;

/// Newton iterations per solve before the solve is declared failed.
const MAX_NEWTON_ITERATIONS: usize = 60;
/// Side-choice rounds before giving up.
const MAX_SIDE_ROUNDS: usize = 12;

/// Which dofs are unknowns: all but the five vertebra u_z, then the five level forces.
pub(crate) struct Layout {
    pub n_dofs: usize,
    /// (u_x, u_z, θ) dof indices of L1..L5.
    pub vertebra: [[usize; 3]; 5],
    /// Dof indices that remain unknown (all except the vertebra u_z), ascending.
    pub free: Vec<usize>,
}

impl Layout {
    pub fn new(plant: &Plant) -> Self {
        let n_dofs = plant.n_dofs();
        let vertebra: [[usize; 3]; 5] = std::array::from_fn(|k| plant.vertebra_dofs(k));
        let held: Vec<usize> = vertebra.iter().map(|d| d[1]).collect();
        let free = (0..n_dofs).filter(|i| !held.contains(i)).collect();
        Layout {
            n_dofs,
            vertebra,
            free,
        }
    }

    fn n_unknowns(&self) -> usize {
        self.free.len() + 5
    }
}

/// Result of the force stage for one side choice.
pub(crate) struct ForceSolution {
    pub displacement: Vec<f64>,
    pub active_force_n: [f64; 5],
    pub newton_iterations: usize,
}

/// Unit vector from the deformed vertebra node of `level` toward the origin of `muscle`, and the
/// muscle's length (mm).
pub(crate) fn muscle_line(
    plant: &Plant,
    layout: &Layout,
    u: &[f64],
    level: usize,
    muscle: usize,
) -> ([f64; 2], f64) {
    let x0 = plant.reference_position_mm(level);
    let d = layout.vertebra[level];
    let p = [x0[0] + u[d[0]], x0[1] + u[d[1]]];
    let o = plant.muscle_origin_mm(muscle);
    let v = [o[0] - p[0], o[1] - p[1]];
    let l = v[0].hypot(v[1]);
    ([v[0] / l, v[1] / l], l)
}

/// Residual (n_dofs) and augmented Jacobian (n_dofs × n_unknowns) of the force stage.
fn force_stage_system(
    plant: &Plant,
    layout: &Layout,
    u: &[f64],
    force: &[f64; 5],
    sides: &[usize; 5],
    time_s: f64,
    extra: &ExtraLoads,
) -> (DVector<f64>, DMatrix<f64>) {
    let (r, dr) = plant.static_residual_and_tangent_with(u, &[0.0; 10], time_s, extra);
    let mut r = DVector::from_vec(r);
    let mut dr = dr;
    let nf = layout.free.len();
    let mut jac = DMatrix::zeros(layout.n_dofs, layout.n_unknowns());
    for k in 0..5 {
        let (n, l) = muscle_line(plant, layout, u, k, 2 * k + sides[k]);
        let [dx, dz, _] = layout.vertebra[k];
        let idx = [dx, dz];
        for a in 0..2 {
            r[idx[a]] += force[k] * n[a];
            jac[(idx[a], nf + k)] = n[a];
            for b in 0..2 {
                // ∂n/∂p = −(I − n nᵀ)/l, p the node position.
                let delta = if a == b { 1.0 } else { 0.0 };
                dr[(idx[a], idx[b])] += -force[k] * (delta - n[a] * n[b]) / l;
            }
        }
    }
    for (c, &j) in layout.free.iter().enumerate() {
        jac.set_column(c, &dr.column(j));
    }
    (r, jac)
}

fn max_abs(v: &DVector<f64>) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Newton on the force stage at one load level (time), from the given start.
fn force_newton(
    plant: &Plant,
    layout: &Layout,
    start_u: &[f64],
    start_force: &[f64; 5],
    sides: &[usize; 5],
    time_s: f64,
    extra: &ExtraLoads,
) -> Result<ForceSolution, f64> {
    let mut u = start_u.to_vec();
    let mut force = *start_force;
    let nf = layout.free.len();
    let (mut r, mut jac) = force_stage_system(plant, layout, &u, &force, sides, time_s, extra);
    let mut res = max_abs(&r);
    for it in 0..MAX_NEWTON_ITERATIONS {
        if res <= RESIDUAL_TOLERANCE_N {
            return Ok(ForceSolution {
                displacement: u,
                active_force_n: force,
                newton_iterations: it,
            });
        }
        let Some(step) = jac.clone().lu().solve(&(-&r)) else {
            return Err(res);
        };
        if step.iter().any(|s| !s.is_finite()) {
            return Err(res);
        }
        // Backtracking on the residual's max norm: full steps near the solution, halved ones if
        // the full step makes things worse far from it.
        let mut scale = 1.0;
        loop {
            let mut u_try = u.clone();
            for (c, &j) in layout.free.iter().enumerate() {
                u_try[j] += scale * step[c];
            }
            let force_try: [f64; 5] = std::array::from_fn(|k| force[k] + scale * step[nf + k]);
            let (r_try, jac_try) =
                force_stage_system(plant, layout, &u_try, &force_try, sides, time_s, extra);
            let res_try = max_abs(&r_try);
            if res_try.is_finite() && (res_try < res || scale < 1e-3 || res_try < 1e-6) {
                u = u_try;
                force = force_try;
                r = r_try;
                jac = jac_try;
                res = res_try;
                break;
            }
            scale *= 0.5;
        }
    }
    if res <= RESIDUAL_TOLERANCE_N {
        Ok(ForceSolution {
            displacement: u,
            active_force_n: force,
            newton_iterations: MAX_NEWTON_ITERATIONS,
        })
    } else {
        Err(res)
    }
}

/// Force stage at full load (`time_s`) for one side choice.
pub(crate) fn solve_forces(
    plant: &Plant,
    layout: &Layout,
    start_u: &[f64],
    start_force: &[f64; 5],
    sides: &[usize; 5],
    time_s: f64,
    extra: &ExtraLoads,
) -> Result<ForceSolution, StaticsError> {
    force_newton(plant, layout, start_u, start_force, sides, time_s, extra).map_err(|residual_n| {
        StaticsError::NoConvergence {
            stage: "static inverse (force stage)".into(),
            iterations: MAX_NEWTON_ITERATIONS,
            residual_n,
        }
    })
}

/// Force stage with the side-choice loop: flip every level whose force is negative, repeat.
/// `held_uz_mm` are the vertebrae's lateral displacements the solution keeps (mm, L1..L5).
pub(crate) fn solve_with_side_choice(
    plant: &Plant,
    layout: &Layout,
    start_force: &[f64; 5],
    start_sides: &[usize; 5],
    held_uz_mm: &[f64; 5],
    time_s: f64,
    extra: &ExtraLoads,
) -> Result<([usize; 5], ForceSolution, usize), StaticsError> {
    let mut sides = *start_sides;
    let mut force = start_force.map(f64::abs);
    let mut u = vec![0.0; layout.n_dofs];
    for (k, dofs) in layout.vertebra.iter().enumerate() {
        u[dofs[1]] = held_uz_mm[k];
    }
    let mut seen: Vec<[usize; 5]> = Vec::new();
    let mut iterations = 0;
    for round in 0..MAX_SIDE_ROUNDS {
        seen.push(sides);
        let sol = solve_forces(plant, layout, &u, &force, &sides, time_s, extra)?;
        iterations += sol.newton_iterations;
        let negative: Vec<usize> = (0..5).filter(|&k| sol.active_force_n[k] < 0.0).collect();
        if negative.is_empty() {
            let mut sol = sol;
            sol.newton_iterations = iterations;
            return Ok((sides, sol, round));
        }
        for &k in &negative {
            sides[k] = 1 - sides[k];
        }
        if seen.contains(&sides) {
            return Err(StaticsError::NoConsistentSides {
                detail: format!(
                    "side choice cycles (levels {:?} negative with sides {:?})",
                    negative, seen
                ),
            });
        }
        force = sol.active_force_n.map(f64::abs);
        u = sol.displacement;
    }
    Err(StaticsError::NoConsistentSides {
        detail: format!("no consistent side choice after {MAX_SIDE_ROUNDS} rounds"),
    })
}

/// Activation stage: Newton on the plant's own residual, unknowns (free u, active α), from the
/// force-stage solution. Returns (u, activations, max |r|, iterations).
pub(crate) fn polish_activations(
    plant: &Plant,
    layout: &Layout,
    u0: &[f64],
    activation0: &[f64; 10],
    sides: &[usize; 5],
    time_s: f64,
    extra: &ExtraLoads,
) -> Result<(Vec<f64>, [f64; 10], f64, usize), PlantError> {
    let mut u = u0.to_vec();
    let mut act = *activation0;
    let nf = layout.free.len();
    let mut res = f64::INFINITY;
    for it in 0..MAX_NEWTON_ITERATIONS {
        let (r, dr) = plant.static_residual_and_tangent_with(&u, &act, time_s, extra);
        let r = DVector::from_vec(r);
        res = max_abs(&r);
        if res <= RESIDUAL_TOLERANCE_N {
            return Ok((u, act, res, it));
        }
        let mut jac = DMatrix::zeros(layout.n_dofs, layout.n_unknowns());
        for (c, &j) in layout.free.iter().enumerate() {
            jac.set_column(c, &dr.column(j));
        }
        for k in 0..5 {
            let m = 2 * k + sides[k];
            // r is affine in α (zero velocity): the difference quotient is exact for any δ.
            // δ is chosen inside [0, 1] so that no activation clamp can interfere.
            let delta = if act[m] <= 0.5 { 0.25 } else { -0.25 };
            let mut shifted = act;
            shifted[m] += delta;
            let (r2, _) = plant.static_residual_and_tangent_with(&u, &shifted, time_s, extra);
            for i in 0..layout.n_dofs {
                jac[(i, nf + k)] = (r2[i] - r[i]) / delta;
            }
        }
        let Some(step) = jac.lu().solve(&(-&r)) else {
            break;
        };
        for (c, &j) in layout.free.iter().enumerate() {
            u[j] += step[c];
        }
        for k in 0..5 {
            act[2 * k + sides[k]] += step[nf + k];
        }
    }
    Ok((u, act, res, MAX_NEWTON_ITERATIONS))
}

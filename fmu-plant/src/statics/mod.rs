//! Static analyses of the plant: static inverse, follower-load equilibrium, stability eigenvalues.
//!
//! - [`static_inverse`]: the active muscle forces, one side per level chosen by sign, and the
//!   activations that produce them, that hold every vertebra node L1..L5 at its target Z (the
//!   stress-free Table 2 shape) with X, rotations and intermediate mesh nodes free; plus the full
//!   equilibrium state and its outputs. Loads at full value, muscle velocity 0.
//! - [`follower_load`]: Patwardhan's premise in closed form (resultant along every chord).
//! - [`stability`]: eigenvalues of the symmetric tangent stiffness with activations frozen.
//!
//! Findings with the default parameters (all five cases, 1 to 8 elements per segment): the
//! static inverse converges in 3-4 Newton iterations from the follower-load start, with a
//! residual ~1e-11 N; one muscle per level; shear below 1.2 N and follower angles below 0.13°;
//! with activations frozen the symmetric tangent has exactly one negative eigenvalue (a lateral
//! sway growing toward L1), so the posture is stable only in closed loop.
//!
//! Everything here is built on the plant's public API (`static_residual_and_tangent`, `outputs`,
//! the geometry accessors); the muscle force of a given activation is read from the plant itself,
//! so the statics and the dynamic plant solve the same equations.

pub mod follower_load;
mod inverse;
pub mod stability;
pub mod vec2;

pub use inverse::RESIDUAL_TOLERANCE_N;
pub use stability::StabilityReport;

/// The largest residual component a static-inverse solution may keep (N, N·mm on rotations):
/// the 1e-8 N required of the static inverse. Newton aims at [`RESIDUAL_TOLERANCE_N`], ten times
/// lower.
pub const ACCEPTED_RESIDUAL_N: f64 = 1e-8;

use crate::names::MUSCLE_NAMES;
use crate::{
    ExtraLoads, MuscleOutput, Plant, PlantError, PlantInputs, PlantOutputs, PlantParams,
    SegmentOutput,
};
use follower_load::{FollowerLoadFailure, FollowerLoadGeometry};
use inverse::Layout;

/// Errors of the static analyses. `Display` is one readable line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// The plant rejected its parameters or inputs.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// The activation that produces the required force is outside [0, 1].
    #[error(
        "static inverse needs activation {activation:.4} for muscle {muscle} (force {force_n:.2} N), outside the allowed range [0, 1]"
    )]
    ActivationOutOfRange {
        /// Muscle name, e.g. `L1_left`.
        muscle: String,
        /// The activation that would be needed (dimensionless).
        activation: f64,
        /// The muscle's total force, N.
        force_n: f64,
    },
    /// Newton did not reach the residual tolerance.
    #[error(
        "{stage}: Newton did not converge in {iterations} iterations (largest residual {residual_n:.3e} N, target {tol:.0e} N)",
        tol = RESIDUAL_TOLERANCE_N
    )]
    NoConvergence {
        /// Which solve failed.
        stage: String,
        /// Iterations spent.
        iterations: usize,
        /// Largest residual component at the end, N (N·mm for rotations).
        residual_n: f64,
    },
    /// The side-choice loop did not settle on one tensile muscle per level.
    #[error("static inverse: {detail}")]
    NoConsistentSides {
        /// What happened.
        detail: String,
    },
    /// The follower-load premise has no tensile solution at a level.
    #[error(
        "follower load: no muscle at {level} can turn the resultant onto the segment chord with a tensile force"
    )]
    NoFollowerLoad {
        /// Level name, e.g. `L3`.
        level: String,
    },
}

/// The static-inverse equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticSolution {
    /// The plant parameters solved for.
    pub params: PlantParams,
    /// Time at which the loads were evaluated (after the ramp: full load), s.
    pub time_s: f64,
    /// Active side per level L1..L5: 0 = left, 1 = right.
    pub active_side: [usize; 5],
    /// Total force (active + passive) per muscle, `MUSCLE_NAMES` order, N.
    pub muscle_force_n: [f64; 10],
    /// Activation per muscle (0 for the inactive side), dimensionless in [0, 1].
    pub activation: [f64; 10],
    /// Nodal displacements at equilibrium (the plant's free dofs), mm and rad.
    pub displacement: Vec<f64>,
    /// The plant's outputs at the equilibrium (zero velocity).
    pub outputs: PlantOutputs,
    /// Largest absolute component of the plant's static residual at the solution, N (N·mm for
    /// rotational dofs).
    pub residual_n: f64,
    /// Newton iterations spent in all.
    pub newton_iterations: usize,
    /// How many times the side choice was revised.
    pub side_rounds: usize,
}

/// The follower-load equilibrium (closed form, undeformed geometry).
#[derive(Clone, Debug, PartialEq)]
pub struct FollowerLoadSolution {
    /// The plant parameters solved for.
    pub params: PlantParams,
    /// Active side per level L1..L5: 0 = left, 1 = right.
    pub active_side: [usize; 5],
    /// Total force (active + passive at rest length) per muscle, `MUSCLE_NAMES` order, N.
    pub muscle_force_n: [f64; 10],
    /// Activation per muscle at rest length and zero velocity, dimensionless in [0, 1].
    pub activation: [f64; 10],
    /// Segments L1-L2 ... L5-S1: compression (N), shear (N, zero by the premise), moment of the
    /// forces above about the lower node (N·mm), follower angle (deg).
    pub segments: [SegmentOutput; 5],
    /// Vertebra positions (Table 2), `[X, Z]` mm.
    pub nodes_mm: [[f64; 2]; 5],
}

/// The clamped sacrum node S1 (model spec, Table 2: X = 0, Z = 0), mm.
pub const SACRUM_MM: [f64; 2] = [0.0, 0.0];

/// Muscle force per unit activation and passive force, read from the plant at a state: returns
/// (passive force F(α = 0), active force per unit activation F(1) − F(0)) per muscle, N. At zero
/// velocity F is affine in α, so these two numbers define it.
fn muscle_force_law(plant: &Plant, state: &crate::PlantState) -> ([f64; 10], [f64; 10]) {
    let zero = PlantInputs {
        activation: [0.0; 10],
        ..PlantInputs::default()
    };
    let one = PlantInputs {
        activation: [1.0; 10],
        ..PlantInputs::default()
    };
    let f0 = plant
        .outputs(state, &zero)
        .muscles
        .map(|m: MuscleOutput| m.force_n);
    let f1 = plant
        .outputs(state, &one)
        .muscles
        .map(|m: MuscleOutput| m.force_n);
    (f0, std::array::from_fn(|m| f1[m] - f0[m]))
}

/// Activations that give active force `active_n` on the chosen sides; errors outside [0, 1].
fn activations_for(
    active_n: &[f64; 5],
    sides: &[usize; 5],
    passive_n: &[f64; 10],
    per_activation_n: &[f64; 10],
) -> Result<[f64; 10], StaticsError> {
    let mut act = [0.0; 10];
    for k in 0..5 {
        let m = 2 * k + sides[k];
        let a = active_n[k] / per_activation_n[m];
        if !(0.0..=1.0).contains(&a) || !a.is_finite() {
            return Err(StaticsError::ActivationOutOfRange {
                muscle: MUSCLE_NAMES[m].to_string(),
                activation: a,
                force_n: active_n[k] + passive_n[m],
            });
        }
        act[m] = a;
    }
    Ok(act)
}

/// The static inverse of the plant holding the stress-free shape (see the module docs): the
/// vertebrae at their reference Z.
pub fn static_inverse(plant: &Plant) -> Result<StaticSolution, StaticsError> {
    let reference: [f64; 5] = std::array::from_fn(|k| plant.reference_position_mm(k)[1]);
    static_inverse_holding(plant, &reference)
}

/// The static inverse of the plant holding vertebra L1..L5 at lateral positions `target_z_mm`
/// (mm; X and rotations free), e.g. a controller's targets; at the reference Z it is
/// [`static_inverse`].
///
/// Starts from the follower-load sides and forces, solves the force stage with the side-choice
/// loop, converts forces to activations (error if outside [0, 1]) and polishes the equilibrium on
/// the plant's own residual. The residual reached is reported in [`StaticSolution::residual_n`];
/// a solve that cannot reach [`ACCEPTED_RESIDUAL_N`] is an error.
pub fn static_inverse_holding(
    plant: &Plant,
    target_z_mm: &[f64; 5],
) -> Result<StaticSolution, StaticsError> {
    static_inverse_holding_with(plant, target_z_mm, &ExtraLoads::NONE)
}

/// The static inverse with perturbation loads held beside the gravity loads, at the reference Z:
/// the activations that hold the stress-free shape against both (see [`static_inverse`]).
pub fn static_inverse_with(
    plant: &Plant,
    extra: &ExtraLoads,
) -> Result<StaticSolution, StaticsError> {
    let reference: [f64; 5] = std::array::from_fn(|k| plant.reference_position_mm(k)[1]);
    static_inverse_holding_with(plant, &reference, extra)
}

/// [`static_inverse_holding`] with perturbation loads `extra` beside the gravity loads.
pub fn static_inverse_holding_with(
    plant: &Plant,
    target_z_mm: &[f64; 5],
    extra: &ExtraLoads,
) -> Result<StaticSolution, StaticsError> {
    for (k, z) in target_z_mm.iter().enumerate() {
        if !z.is_finite() {
            return Err(PlantError::InvalidInput {
                name: format!("target Z of {}", crate::names::NODE_NAMES[k]),
                value: z.to_string(),
                allowed: "a finite position (mm)".into(),
            }
            .into());
        }
    }
    let held_uz_mm: [f64; 5] =
        std::array::from_fn(|k| target_z_mm[k] - plant.reference_position_mm(k)[1]);
    let params = plant.params().clone();
    let time_s = params.ramp_time_s.max(0.0) + 1.0;
    let layout = Layout::new(plant);

    // Start: the follower-load sides and forces (a good guess for a near-follower-load state).
    let (start_sides, start_force) = match follower_load_with(plant, &params) {
        Ok(fl) => (
            fl.active_side,
            std::array::from_fn(|k| {
                let m = 2 * k + fl.active_side[k];
                fl.muscle_force_n[m] - passive_at_rest(plant)[m]
            }),
        ),
        Err(_) => ([0; 5], [0.0; 5]),
    };

    let (sides, forces, side_rounds) = inverse::solve_with_side_choice(
        plant,
        &layout,
        &start_force,
        &start_sides,
        &held_uz_mm,
        time_s,
        extra,
    )?;

    let mut state = plant.initial_state();
    state.time_s = time_s;
    state.displacement = forces.displacement.clone();
    let (passive_n, per_activation_n) = muscle_force_law(plant, &state);
    let act0 = activations_for(
        &forces.active_force_n,
        &sides,
        &passive_n,
        &per_activation_n,
    )?;

    let (u, activation, residual_n, polish_iterations) = inverse::polish_activations(
        plant,
        &layout,
        &forces.displacement,
        &act0,
        &sides,
        time_s,
        extra,
    )?;
    if residual_n.is_nan() || residual_n > ACCEPTED_RESIDUAL_N {
        return Err(StaticsError::NoConvergence {
            stage: "static inverse (activation stage)".into(),
            iterations: polish_iterations,
            residual_n,
        });
    }

    state.displacement = u.clone();
    let inputs = PlantInputs {
        activation,
        extra_load_n: extra.force_n,
        extra_moment_nmm: extra.moment_nmm,
    };
    let outputs = plant.outputs(&state, &inputs);
    for (m, &a) in activation.iter().enumerate() {
        // The activation stage may only move α slightly; it must stay a valid activation.
        if !(0.0..=1.0).contains(&a) {
            return Err(StaticsError::ActivationOutOfRange {
                muscle: MUSCLE_NAMES[m].to_string(),
                activation: a,
                force_n: outputs.muscles[m].force_n,
            });
        }
    }
    let muscle_force_n = outputs.muscles.map(|m| m.force_n);
    Ok(StaticSolution {
        params,
        time_s,
        active_side: sides,
        muscle_force_n,
        activation,
        displacement: u,
        outputs,
        residual_n,
        newton_iterations: forces.newton_iterations + polish_iterations,
        side_rounds,
    })
}

/// Passive force of every muscle at rest length and zero velocity (0 when the passive term is
/// off), N.
fn passive_at_rest(plant: &Plant) -> [f64; 10] {
    muscle_force_law(plant, &plant.initial_state()).0
}

/// The follower-load equilibrium for these parameters (closed form; see [`follower_load`]
/// module docs). Uses the plant built from `params` for the geometry and the muscle law.
pub fn follower_load(params: &PlantParams) -> Result<FollowerLoadSolution, StaticsError> {
    let plant = Plant::new(params.clone())?;
    follower_load_with(&plant, params)
}

fn follower_load_with(
    plant: &Plant,
    params: &PlantParams,
) -> Result<FollowerLoadSolution, StaticsError> {
    let nodes_mm: [[f64; 2]; 5] = std::array::from_fn(|k| plant.reference_position_mm(k));
    let geometry = FollowerLoadGeometry {
        nodes_mm,
        sacrum_mm: SACRUM_MM,
        origins_mm: std::array::from_fn(|m| plant.muscle_origin_mm(m)),
    };
    let (passive_n, per_activation_n) = muscle_force_law(plant, &plant.initial_state());
    let forces = follower_load::solve(&geometry, &params.loads_n, &passive_n).map_err(
        |FollowerLoadFailure::NoTensileSolution { level }| StaticsError::NoFollowerLoad {
            level: crate::names::NODE_NAMES[level].to_string(),
        },
    )?;
    let activation = activations_for(
        &forces.active_force_n,
        &forces.active_side,
        &passive_n,
        &per_activation_n,
    )?;
    let mut muscle_force_n = passive_n;
    for k in 0..5 {
        muscle_force_n[2 * k + forces.active_side[k]] += forces.active_force_n[k];
    }
    let segments = forces.segments.map(|s| SegmentOutput {
        compression_n: s.compression_n,
        shear_n: s.shear_n,
        moment_nmm: s.moment_nmm,
        follower_angle_deg: s.shear_n.abs().atan2(s.compression_n).to_degrees(),
    });
    Ok(FollowerLoadSolution {
        params: params.clone(),
        active_side: forces.active_side,
        muscle_force_n,
        activation,
        segments,
        nodes_mm,
    })
}

/// Stability at a static state with activations frozen: eigenvalues (ascending) of the symmetric
/// part of K = −∂r/∂u (muscle stiffness at the frozen activations included) and how many are
/// negative. `u` in the plant's dofs (mm, rad), `time_s` selects the load level (s).
pub fn stability(
    plant: &Plant,
    u: &[f64],
    activations: &[f64; 10],
    time_s: f64,
) -> StabilityReport {
    let (_, dr_du) = plant.static_residual_and_tangent(u, activations, time_s);
    StabilityReport::from_residual_tangent(&dr_du)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant(case: u8) -> Plant {
        Plant::new(PlantParams::case(case).unwrap()).unwrap()
    }

    #[test]
    fn side_choice_recovers_from_a_wrong_start() {
        // Start every level on the left with no force: the loop must flip the levels that need
        // the right side and land on the same equilibrium as the follower-load start.
        for case in [1, 3] {
            let p = plant(case);
            let reference = static_inverse(&p).unwrap();
            let layout = Layout::new(&p);
            let (sides, sol, rounds) = inverse::solve_with_side_choice(
                &p,
                &layout,
                &[0.0; 5],
                &[0; 5],
                &[0.0; 5],
                reference.time_s,
                &ExtraLoads::NONE,
            )
            .unwrap();
            assert_eq!(sides, reference.active_side, "case {case}");
            assert!(rounds >= 1, "case {case}: some level needs the right side");
            for k in 0..5 {
                let m = 2 * k + sides[k];
                // Same equations, different start: agreement to Newton's tolerance.
                assert!((sol.active_force_n[k] - reference.muscle_force_n[m]).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn force_stage_agrees_with_the_plant_muscle_law() {
        // The force stage models the active muscle itself; its activations must already satisfy
        // the plant's own residual, so the activation stage has nothing left to do.
        let p = plant(2);
        let s = static_inverse(&p).unwrap();
        let layout = Layout::new(&p);
        let (_, forces, _) = inverse::solve_with_side_choice(
            &p,
            &layout,
            &[0.0; 5],
            &s.active_side,
            &[0.0; 5],
            s.time_s,
            &ExtraLoads::NONE,
        )
        .unwrap();
        let mut state = p.initial_state();
        state.displacement = forces.displacement.clone();
        let (passive, per_activation) = muscle_force_law(&p, &state);
        let act = activations_for(
            &forces.active_force_n,
            &s.active_side,
            &passive,
            &per_activation,
        )
        .unwrap();
        let r = p.static_residual(&forces.displacement, &act, s.time_s, &ExtraLoads::NONE);
        let res = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!(
            res < 1e-8,
            "plant residual at force-stage activations: {res:e}"
        );
    }

    #[test]
    fn activation_above_one_is_an_error_naming_the_muscle() {
        // Case 1 needs ~281 N in L1_left: with f_max = 250 N that is α ≈ 1.02 > 1.
        let mut params = PlantParams::case(1).unwrap();
        params.f_max_n = 250.0;
        let err = static_inverse(&Plant::new(params).unwrap()).unwrap_err();
        match &err {
            StaticsError::ActivationOutOfRange {
                muscle, activation, ..
            } => {
                assert_eq!(muscle, "L1_left");
                assert!(*activation > 1.0);
            }
            other => panic!("unexpected {other:?}"),
        }
        let text = err.to_string();
        assert!(text.contains("[0, 1]") && !text.contains('\n'), "{text}");
    }
}

//! Static inverse, all five load cases: equilibrium, one muscle per level, targets held, mesh
//! convergence; the stability of the resulting posture with activations frozen; and two checks
//! that do not use the plant's assembly: free bodies from the muscle lines of action and the
//! loads, and the closed-form follower load as the limit EI → 0.

use fmu_plant::muscle::{force_length, force_velocity};
use fmu_plant::names::MUSCLE_NAMES;
use fmu_plant::statics::follower_load::{self, FollowerLoadGeometry};
use fmu_plant::statics::{self, StaticSolution};
use fmu_plant::{ExtraLoads, Plant, PlantInputs, PlantParams};

/// The static-inverse equilibrium residual must be at most 1e-8 N (the requirement, which the
/// solver accepts); Newton aims at [`statics::RESIDUAL_TOLERANCE_N`] = 1e-9 N and reaches
/// 3.7e-12 to 1.6e-10 N in the five cases, so the tests hold it to that.
const RESIDUAL_LIMIT_N: f64 = statics::RESIDUAL_TOLERANCE_N;
/// The muscle forces for 1, 2, 4 and 8 elements per segment within 1 N of each other (the
/// requirement). Achieved: at most 0.37 N (L1_left in case 1, 281.2 N to 281.6 N).
const MESH_SPREAD_LIMIT_N: f64 = 1.0;

fn solve(case: u8, elements_per_segment: usize) -> (Plant, StaticSolution) {
    let mut params = PlantParams::case(case).unwrap();
    params.elements_per_segment = elements_per_segment;
    let plant = Plant::new(params).unwrap();
    let solution = statics::static_inverse(&plant)
        .unwrap_or_else(|e| panic!("case {case}, {elements_per_segment} el/seg: {e}"));
    (plant, solution)
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

#[test]
fn every_case_is_in_equilibrium_with_one_muscle_per_level_at_the_targets() {
    for case in 1..=5 {
        let (plant, s) = solve(case, 1);
        // Recompute the residual with the plant's own function, independently of the report.
        let (r, _) = plant.static_residual_and_tangent(&s.displacement, &s.activation, s.time_s);
        let residual = max_abs(&r);
        eprintln!("case {case}: residual {residual:e} N");
        assert!(
            residual <= RESIDUAL_LIMIT_N,
            "case {case}: residual {residual:e} N"
        );
        assert!(
            s.residual_n <= RESIDUAL_LIMIT_N,
            "case {case}: reported {:e}",
            s.residual_n
        );
        for level in 0..5 {
            let (left, right) = (s.activation[2 * level], s.activation[2 * level + 1]);
            let active = [left, right].iter().filter(|&&a| a > 0.0).count();
            assert_eq!(
                active, 1,
                "case {case} level {level}: activations {left}, {right}"
            );
            assert!((0.0..=1.0).contains(&left) && (0.0..=1.0).contains(&right));
            let dz = s.displacement[plant.vertebra_dofs(level)[1]];
            assert_eq!(
                dz, 0.0,
                "case {case} level {level}: vertebra u_z must be held at 0"
            );
            // Node output z equals the Table 2 target (rounding of x0 + u only).
            let target = plant.reference_position_mm(level)[1];
            assert!((s.outputs.nodes[level].z_mm - target).abs() < 1e-12);
        }
        // Without passive force only the active muscle pulls.
        for (m, name) in MUSCLE_NAMES.iter().enumerate() {
            if s.activation[m] == 0.0 {
                assert_eq!(s.muscle_force_n[m], 0.0, "case {case} {name}");
            } else {
                assert!(s.muscle_force_n[m] > 0.0, "case {case} {name}");
            }
        }
    }
}

#[test]
fn muscle_forces_converge_with_the_mesh() {
    for case in 1..=5 {
        let forces: Vec<[f64; 10]> = [1, 2, 4, 8]
            .iter()
            .map(|&k| solve(case, k).1.muscle_force_n)
            .collect();
        for m in 0..10 {
            let lo = forces.iter().map(|f| f[m]).fold(f64::INFINITY, f64::min);
            let hi = forces
                .iter()
                .map(|f| f[m])
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(
                hi - lo <= MESH_SPREAD_LIMIT_N,
                "case {case} {}: forces {:?} spread {} N",
                MUSCLE_NAMES[m],
                forces.iter().map(|f| f[m]).collect::<Vec<_>>(),
                hi - lo
            );
        }
    }
}

#[test]
fn passive_force_solution_is_in_equilibrium() {
    let mut params = PlantParams::case(3).unwrap();
    params.passive_force = true;
    let plant = Plant::new(params).unwrap();
    let s = statics::static_inverse(&plant).unwrap();
    let (r, _) = plant.static_residual_and_tangent(&s.displacement, &s.activation, s.time_s);
    assert!(
        max_abs(&r) <= RESIDUAL_LIMIT_N,
        "residual {:e}",
        max_abs(&r)
    );
    // Every muscle carries passive force; the inactive ones only that.
    assert!(
        s.muscle_force_n.iter().all(|&f| f > 0.0),
        "{:?}",
        s.muscle_force_n
    );
}

#[test]
fn frozen_activation_posture_is_not_stable_in_open_loop() {
    // Model spec: with activations frozen at their steady values the tangent stiffness is not
    // positive definite. Verified here for every case (the count is reported, not assumed).
    for case in 1..=5 {
        let (plant, s) = solve(case, 1);
        let report = statics::stability(&plant, &s.displacement, &s.activation, s.time_s);
        assert_eq!(report.eigenvalues.len(), plant.n_dofs());
        assert!(
            report.eigenvalues.windows(2).all(|w| w[0] <= w[1]),
            "ascending"
        );
        // What we found (not assumed): exactly one negative eigenvalue in every case, a lateral
        // sway growing toward L1. The count does not depend on how the dofs are scaled
        // (Sylvester's law of inertia), so the mixed units of the matrix do not matter here.
        assert_eq!(
            report.negative_count, 1,
            "case {case}: eigenvalues {:?}",
            report.eigenvalues
        );
    }
}

#[test]
fn the_dynamic_plant_rests_at_the_static_inverse_state() {
    // Statics and dynamics must solve the same equations: started at the static-inverse state
    // with its activations held, the dynamic plant stays there. The posture is unstable in open
    // loop (one negative eigenvalue), so any mismatch grows: activations 0.1 % low move case 1 by
    // 0.06 mm in these 0.1 s, while the true equilibrium does not move at all (measured: 0 in
    // every case). The bound 1e-9 mm (or rad) leaves room for rounding only.
    for case in 1..=5 {
        let (plant, s) = solve(case, 1);
        let mut state = plant.initial_state();
        state.time_s = s.time_s;
        state.displacement = s.displacement.clone();
        let inputs = PlantInputs {
            activation: s.activation,
            extra_load_n: [0.0; 5],
            extra_moment_nmm: [0.0; 5],
        };
        for _ in 0..100 {
            plant.advance(&mut state, &inputs, 1e-3).unwrap();
        }
        let drift = state
            .displacement
            .iter()
            .zip(&s.displacement)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            drift < 1e-9,
            "case {case}: drift {drift:e} mm (or rad) in 0.1 s"
        );
    }
}

// Checks of the static inverse that do not go through the plant's assembly: a free-body
// balance from the muscle lines of action and the loads alone, and the limit EI → 0, where the
// closed-form follower load must be the answer. Geometry here comes from the parameters (Table
// 2 nodes, origins at (0, ∓D)) and the solution's displacements only.

/// Pelvic origin of muscle `m` (`MUSCLE_NAMES` order: 2·level + side, side 0 = left) from the
/// parameters: (0, −D) on the left, (0, +D) on the right (model spec), mm.
fn origin_from_params(params: &PlantParams, m: usize) -> [f64; 2] {
    let d = params.origin_distance_mm;
    [0.0, if m.is_multiple_of(2) { -d } else { d }]
}

/// Deformed (X, Z) of every vertebra L1..L5 (mm): the Table 2 coordinates in the parameters plus
/// the solution's displacements.
fn deformed_vertebrae(plant: &Plant, s: &StaticSolution) -> [[f64; 2]; 5] {
    let params = plant.params();
    std::array::from_fn(|level| {
        let [dx, dz, _] = plant.vertebra_dofs(level);
        [
            params.node_x_mm[level] + s.displacement[dx],
            params.node_z_mm[level] + s.displacement[dz],
        ]
    })
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn unit(v: [f64; 2]) -> [f64; 2] {
    let l = v[0].hypot(v[1]);
    [v[0] / l, v[1] / l]
}

/// a_X b_Z − a_Z b_X: the moment of force b at arm a, + from +X toward +Z.
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// One segment's load by a free body: `[compression, shear, moment]` (N, N, N·mm) in the plant's
/// convention, and the sum of |force| and of |force|·|arm| over the free body (N, N·mm) for the
/// rounding allowance.
struct FreeBodyLoad {
    load: [f64; 3],
    force_scale_n: f64,
    moment_scale_nmm: f64,
}

/// The load of every segment from the applied forces alone. For the cut just above each
/// segment's lower vertebra node (S1 for L5-S1), the part above carries the loads (full value,
/// −X) and the muscle forces (magnitude `force_n[m]`, along the line from the deformed node to
/// the origin) of every level above; their resultant is what that part exerts on the lower node,
/// and their moment about the lower node the bending moment there. Both are resolved on the
/// deformed chord (compression +, shear toward +Z) as the plant reports its segments.
fn free_body_segment_loads(
    params: &PlantParams,
    nodes: &[[f64; 2]; 5],
    force_n: &[f64; 10],
) -> [FreeBodyLoad; 5] {
    free_body_segment_loads_with_moments(params, nodes, force_n, &[0.0; 5])
}

/// As [`free_body_segment_loads`], with a couple `moment_nmm[level]` (+ from +X toward +Z) applied
/// at each vertebra: it adds to the bending moment of every cut below its level and to no force.
fn free_body_segment_loads_with_moments(
    params: &PlantParams,
    nodes: &[[f64; 2]; 5],
    force_n: &[f64; 10],
    moment_nmm: &[f64; 5],
) -> [FreeBodyLoad; 5] {
    std::array::from_fn(|segment| {
        let lower = if segment < 4 {
            nodes[segment + 1]
        } else {
            [0.0, 0.0]
        };
        let (mut resultant, mut moment) = ([0.0, 0.0], 0.0);
        let (mut force_scale_n, mut moment_scale_nmm) = (0.0, 0.0);
        for (level, &p) in nodes.iter().enumerate().take(segment + 1) {
            let mut forces = vec![[-params.loads_n[level], 0.0]];
            for m in [2 * level, 2 * level + 1] {
                let e = unit(sub(origin_from_params(params, m), p));
                forces.push([force_n[m] * e[0], force_n[m] * e[1]]);
            }
            let arm = sub(p, lower);
            moment += moment_nmm[level];
            moment_scale_nmm += moment_nmm[level].abs();
            for f in forces {
                resultant = [resultant[0] + f[0], resultant[1] + f[1]];
                moment += cross(arm, f);
                force_scale_n += f[0].hypot(f[1]);
                moment_scale_nmm += f[0].hypot(f[1]) * arm[0].hypot(arm[1]);
            }
        }
        let t = unit(sub(nodes[segment], lower));
        FreeBodyLoad {
            load: [
                -(resultant[0] * t[0] + resultant[1] * t[1]),
                -resultant[0] * t[1] + resultant[1] * t[0],
                moment,
            ],
            force_scale_n,
            moment_scale_nmm,
        }
    })
}

#[test]
fn free_bodies_from_the_muscle_lines_balance_the_reported_segment_loads() {
    for (case, k) in [(1, 1), (2, 1), (3, 1), (4, 1), (5, 1), (3, 4)] {
        let (plant, s) = solve(case, k);
        let params = plant.params();
        let nodes = deformed_vertebrae(&plant, &s);
        // The reported forces are Eq. 1 at zero velocity for the lengths of this geometry:
        // F = f_max α f_l(l/l0) f_v(0), l0 the distance to the Table 2 node. Achieved: 1.2e-13 N
        // at most (a few ulps of forces up to 290 N); 5e-13 N allows four times that.
        for (m, name) in MUSCLE_NAMES.iter().enumerate() {
            let level = m / 2;
            let o = origin_from_params(params, m);
            let l0 = (params.node_x_mm[level] - o[0]).hypot(params.node_z_mm[level] - o[1]);
            let l = (nodes[level][0] - o[0]).hypot(nodes[level][1] - o[1]);
            let hill =
                params.f_max_n * s.activation[m] * force_length(l / l0).0 * force_velocity(0.0).0;
            assert!(
                (s.muscle_force_n[m] - hill).abs() <= 5e-13,
                "case {case}, {k} el/seg, {name}: force {} N, Eq. 1 gives {hill} N",
                s.muscle_force_n[m]
            );
        }
        // The free body above a cut balances exactly but for the residual the solve left at
        // its nodes: (segment + 1)·k free nodes, each with |r| ≤ residual_n per component, so
        // the resultant can be off by √2 (segment + 1) k residual_n and the moment by that
        // times (1 + the largest arm), plus the rounding of the sums (1e-13 of the magnitudes
        // summed; the free body's own sums round at ~1e-15 of them). Achieved: 5.4e-11 N and
        // 6.8e-9 N·mm at most (case 2, residual 1.6e-10 N); every bound is at least 5 times the
        // difference it holds, and an error in a line of action is of order 1 N.
        let fb = free_body_segment_loads(params, &nodes, &s.muscle_force_n);
        for (segment, body) in fb.iter().enumerate() {
            let out = s.outputs.segments[segment];
            let reported = [out.compression_n, out.shear_n, out.moment_nmm];
            let nodes_above = ((segment + 1) * k) as f64;
            let largest_arm_mm = params.node_x_mm[0].hypot(params.node_z_mm[0]);
            let force_bound = 2f64.sqrt() * nodes_above * s.residual_n + 1e-13 * body.force_scale_n;
            let moment_bound = nodes_above * s.residual_n * (1.0 + 2f64.sqrt() * largest_arm_mm)
                + 1e-13 * body.moment_scale_nmm;
            let bounds = [force_bound, force_bound, moment_bound];
            for (what, ((fb, rep), bound)) in ["compression", "shear", "moment"]
                .iter()
                .zip(body.load.iter().zip(&reported).zip(&bounds))
            {
                assert!(
                    (fb - rep).abs() <= *bound,
                    "case {case}, {k} el/seg, segment {segment}: {what} {rep} reported, {fb} from \
                     the free body (difference {:e}, allowed {bound:e})",
                    (fb - rep).abs()
                );
            }
        }
    }
}

#[test]
fn as_bending_stiffness_vanishes_the_inverse_approaches_the_follower_load_in_its_geometry() {
    // EI (and I, so that E, EA and κGA stay) scaled down by decades. Without bending stiffness
    // an element carries only axial force along its chord, so the resultant of everything above
    // a segment must lie along the segment's deformed chord: Patwardhan's premise, which the
    // closed form solves, here in the inverse's own deformed geometry. One element per segment:
    // with more, the intermediate nodes become a mechanism as EI → 0. The departure from the
    // limit is first order in EI.
    for case in 1..=5 {
        // Per decade: (active force, segment compression and shear, segment moment) differences.
        let mut errors: Vec<[f64; 3]> = Vec::new();
        for decade in 0..=5 {
            let scale = 10f64.powi(-decade);
            let mut params = PlantParams::case(case).unwrap();
            params.ei_nmm2 *= scale;
            params.second_moment_mm4 *= scale;
            params.elements_per_segment = 1;
            let plant = Plant::new(params.clone()).unwrap();
            let s = statics::static_inverse(&plant)
                .unwrap_or_else(|e| panic!("case {case}, EI × {scale:e}: {e}"));
            let geometry = FollowerLoadGeometry {
                nodes_mm: deformed_vertebrae(&plant, &s),
                sacrum_mm: [0.0, 0.0],
                origins_mm: std::array::from_fn(|m| origin_from_params(&params, m)),
            };
            let fl = follower_load::solve(&geometry, &params.loads_n, &[0.0; 10])
                .unwrap_or_else(|e| panic!("case {case}, EI × {scale:e}: {e:?}"));
            assert_eq!(
                fl.active_side, s.active_side,
                "case {case}, EI × {scale:e}: sides"
            );
            let max = |f: &dyn Fn(usize) -> f64| (0..5).map(f).fold(0.0f64, f64::max);
            let force =
                max(&|k| (s.muscle_force_n[2 * k + s.active_side[k]] - fl.active_force_n[k]).abs());
            let segment = max(&|j| {
                let (a, b) = (s.outputs.segments[j], fl.segments[j]);
                (a.compression_n - b.compression_n)
                    .abs()
                    .max((a.shear_n - b.shear_n).abs())
            });
            let moment =
                max(&|j| (s.outputs.segments[j].moment_nmm - fl.segments[j].moment_nmm).abs());
            eprintln!(
                "case {case}, EI × {scale:.0e}: active forces off by {force:.2e} N, segment forces by {segment:.2e} N, moments by {moment:.2e} N·mm"
            );
            errors.push([force, segment, moment]);
        }
        // Achieved: each difference falls by 8.3 to 10.0 per decade; 5 still fails a limit
        // that is not approached linearly.
        for w in errors.windows(2) {
            for (finer, coarser) in w[1].iter().zip(&w[0]) {
                assert!(
                    *finer < coarser / 5.0,
                    "case {case}: no first-order convergence to the follower load: {errors:?}"
                );
            }
        }
        // At EI × 1e-5 achieved at most 7.0e-5 N (forces, case 4), 1.1e-4 N (segments, case 1)
        // and 7.3e-4 N·mm (moments, case 1); the bounds are about three times those.
        let last = errors[errors.len() - 1];
        assert!(
            last[0] < 2e-4 && last[1] < 4e-4 && last[2] < 2e-3,
            "case {case}: at EI × 1e-5 still {last:?} (N, N, N·mm) from the follower load"
        );
    }
}

#[test]
fn offset_targets_are_held_in_equilibrium_and_balance_their_free_bodies() {
    // The paper's stated steady error, ±0.2 mm, in a pattern that bends the column both ways.
    let offsets_mm = [0.2, -0.2, 0.1, -0.1, 0.2];
    for case in [1, 3, 5] {
        let plant = Plant::new(PlantParams::case(case).unwrap()).unwrap();
        let nominal = statics::static_inverse(&plant).unwrap();
        let reference: [f64; 5] = std::array::from_fn(|k| plant.reference_position_mm(k)[1]);
        let at_reference = statics::static_inverse_holding(&plant, &reference).unwrap();
        assert_eq!(
            at_reference, nominal,
            "case {case}: the reference targets are the default"
        );
        let targets: [f64; 5] = std::array::from_fn(|k| reference[k] + offsets_mm[k]);
        let s = statics::static_inverse_holding(&plant, &targets)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        let (r, _) = plant.static_residual_and_tangent(&s.displacement, &s.activation, s.time_s);
        assert!(
            max_abs(&r) <= RESIDUAL_LIMIT_N,
            "case {case}: residual {:e} N",
            max_abs(&r)
        );
        for (level, target) in targets.iter().enumerate() {
            // x0 + u rounds at ~1e-15 of 10 mm.
            assert!(
                (s.outputs.nodes[level].z_mm - target).abs() < 1e-12,
                "case {case} level {level}: z {} mm, target {target} mm",
                s.outputs.nodes[level].z_mm,
            );
            let active = (0..2)
                .filter(|side| s.activation[2 * level + side] > 0.0)
                .count();
            assert_eq!(active, 1, "case {case} level {level}: {:?}", s.activation);
        }
        // The free bodies balance as for the stress-free targets (bounds as there, for one
        // element per segment); a wrong held displacement would leave them off by newtons.
        let params = plant.params();
        let nodes = deformed_vertebrae(&plant, &s);
        let fb = free_body_segment_loads(params, &nodes, &s.muscle_force_n);
        for (segment, body) in fb.iter().enumerate() {
            let out = s.outputs.segments[segment];
            let bound =
                2f64.sqrt() * (segment + 1) as f64 * s.residual_n + 1e-13 * body.force_scale_n;
            for (fb, rep) in body.load.iter().zip([out.compression_n, out.shear_n]) {
                assert!(
                    (fb - rep).abs() <= bound,
                    "case {case} segment {segment}: {rep} vs {fb}"
                );
            }
        }
        let change =
            (s.outputs.segments[4].compression_n - nominal.outputs.segments[4].compression_n).abs();
        eprintln!("case {case}: L5-S1 compression moves {change:.2} N with the offsets");
        assert!(
            change > 0.0,
            "case {case}: the offsets must change the loads"
        );
    }
}

#[test]
fn a_moment_at_l1_changes_the_static_inverse_as_the_free_body_says() {
    // A couple M at L1 (load.L1.moment) must enter every cut below L1 as M and no force: the
    // inverse with M is checked against the free body that includes M, with the same bounds as
    // the free-body test above, and the free body without M must then be off by M in every
    // segment moment (it would not be, had the plant ignored the moment or put it at another
    // level). ±2 N·m keeps every activation inside [0, 1] in all five cases.
    for case in 1..=5 {
        let plant = Plant::new(PlantParams::case(case).unwrap()).unwrap();
        let params = plant.params();
        let unperturbed = statics::static_inverse(&plant).unwrap();
        for m_nmm in [2000.0, -2000.0] {
            let extra = ExtraLoads {
                moment_nmm: [m_nmm, 0.0, 0.0, 0.0, 0.0],
                ..ExtraLoads::NONE
            };
            let s = statics::static_inverse_with(&plant, &extra)
                .unwrap_or_else(|e| panic!("case {case}, M = {m_nmm} N·mm: {e}"));
            let (r, _) = plant.static_residual_and_tangent_with(
                &s.displacement,
                &s.activation,
                s.time_s,
                &extra,
            );
            assert!(
                max_abs(&r) <= RESIDUAL_LIMIT_N,
                "case {case}: residual {:e}",
                max_abs(&r)
            );
            let nodes = deformed_vertebrae(&plant, &s);
            let with = free_body_segment_loads_with_moments(
                params,
                &nodes,
                &s.muscle_force_n,
                &extra.moment_nmm,
            );
            let without = free_body_segment_loads(params, &nodes, &s.muscle_force_n);
            let largest_arm_mm = params.node_x_mm[0].hypot(params.node_z_mm[0]);
            for segment in 0..5 {
                let out = s.outputs.segments[segment];
                let nodes_above = (segment + 1) as f64;
                let moment_bound =
                    nodes_above * s.residual_n * (1.0 + 2f64.sqrt() * largest_arm_mm)
                        + 1e-13 * with[segment].moment_scale_nmm;
                let force_bound =
                    2f64.sqrt() * nodes_above * s.residual_n + 1e-13 * with[segment].force_scale_n;
                let reported = [out.compression_n, out.shear_n, out.moment_nmm];
                for (i, bound) in [force_bound, force_bound, moment_bound].iter().enumerate() {
                    assert!(
                        (with[segment].load[i] - reported[i]).abs() <= *bound,
                        "case {case}, M = {m_nmm} N·mm, segment {segment}, component {i}: \
                         {} reported, {} from the free body",
                        reported[i],
                        with[segment].load[i]
                    );
                }
                let off = out.moment_nmm - without[segment].load[2];
                assert!(
                    (off - m_nmm).abs() <= moment_bound,
                    "case {case}, segment {segment}: the reported moment differs from the free \
                     body without M by {off} N·mm, not by M = {m_nmm}"
                );
            }
            // The couple is carried by the muscles, which run nearly along the column and so
            // have short lever arms: L1's active force changes by 50 to 526 N (measured; where it
            // changes least, the side of L1 or of a level below flipped).
            let k = s.active_side[0];
            let change = s.muscle_force_n[k] - unperturbed.muscle_force_n[k];
            eprintln!("case {case}, M = {m_nmm} N·mm: L1 active force changes by {change:.3} N");
            assert!(
                change.abs() > 1.0,
                "case {case}: L1 force changed by {change} N only"
            );
        }
    }
}

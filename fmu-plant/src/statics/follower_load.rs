//! Follower-load equilibrium (Patwardhan's premise), closed form, top-down.
//!
//! Premise: at every segment the resultant of all forces acting on the part of the spine above the
//! segment's lower node (gravity loads P_k, vertical −X, and the muscle forces at L1..Li) lies
//! along the segment's undeformed chord (lower node → upper node), pointing down it, so the segment
//! carries pure compression and no shear. With one active muscle per level this fixes the active
//! force level by level from the top: at level i the resultant R_{i−1} of the levels above, the load
//! P_i, the passive forces of both muscles at L_i (when the passive term is on) and the unknown
//! active force A_i along the chosen muscle must sum to a vector parallel to chord i. That is one
//! linear equation in A_i; the side is the one that gives A_i ≥ 0.
//!
//! Everything is evaluated in the undeformed (Table 2) geometry with muscles at their rest length,
//! so f_l = f_l(1), f_p = f_p(1) and f_v = f_v(0). The bending moment reported per segment is the
//! moment of the forces above about the segment's lower node: what the beam would have to carry in
//! that geometry (the premise says nothing about moment equilibrium).

use super::vec2::{Vec2, cross, dot, norm, sub};

/// The geometry the closed form needs (positions in mm as `[X, Z]`).
#[derive(Clone, Debug, PartialEq)]
pub struct FollowerLoadGeometry {
    /// Vertebra nodes L1..L5 (index 0 = L1), mm.
    pub nodes_mm: [Vec2; 5],
    /// The clamped sacrum node S1, mm.
    pub sacrum_mm: Vec2,
    /// Muscle origins in `MUSCLE_NAMES` order (index 2·level + side, side 0 = left), mm.
    pub origins_mm: [Vec2; 10],
}

/// One segment's load in the follower-load equilibrium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FollowerLoadSegment {
    /// Resultant magnitude along the chord, N, positive when compressive.
    pub compression_n: f64,
    /// Component of the resultant perpendicular to the chord, N (+Z side positive); zero up to
    /// rounding by construction.
    pub shear_n: f64,
    /// Moment of all forces above about the segment's lower node, N·mm, + from +X toward +Z.
    pub moment_nmm: f64,
}

/// The closed-form result before Hill activations are attached.
#[derive(Clone, Debug, PartialEq)]
pub struct FollowerLoadForces {
    /// Active side per level (0 = left, 1 = right).
    pub active_side: [usize; 5],
    /// Active force of the chosen muscle per level, N (≥ 0).
    pub active_force_n: [f64; 5],
    /// Segments L1-L2 ... L5-S1.
    pub segments: [FollowerLoadSegment; 5],
}

/// Errors of the closed form.
#[derive(Clone, Debug, PartialEq)]
pub enum FollowerLoadFailure {
    /// Neither muscle at this level can turn the resultant onto the chord with a tensile force.
    NoTensileSolution {
        /// Level index (0 = L1).
        level: usize,
    },
}

/// Solves the follower-load equilibrium top-down.
///
/// `loads_n`: P at L1..L5 (N, acting in −X). `passive_n`: passive force of each muscle at rest
/// (N, `MUSCLE_NAMES` order; zeros when the passive term is off). Both muscles at a level carry
/// their passive force; only the chosen one carries the active force.
pub fn solve(
    geometry: &FollowerLoadGeometry,
    loads_n: &[f64; 5],
    passive_n: &[f64; 10],
) -> Result<FollowerLoadForces, FollowerLoadFailure> {
    let mut resultant: Vec2 = [0.0, 0.0];
    let mut active_side = [0usize; 5];
    let mut active_force_n = [0.0; 5];
    let mut segments = [FollowerLoadSegment {
        compression_n: 0.0,
        shear_n: 0.0,
        moment_nmm: 0.0,
    }; 5];
    // Forces applied so far, with their points of application, for the moments.
    let mut applied: Vec<(Vec2, Vec2)> = Vec::with_capacity(15);

    for level in 0..5 {
        let node = geometry.nodes_mm[level];
        let lower = if level < 4 {
            geometry.nodes_mm[level + 1]
        } else {
            geometry.sacrum_mm
        };
        let chord = sub(node, lower);
        let chord_len = norm(chord);
        let c = [chord[0] / chord_len, chord[1] / chord_len];

        // Everything at this level except the unknown active force.
        let mut known = [resultant[0] - loads_n[level], resultant[1]];
        applied.push((node, [-loads_n[level], 0.0]));
        for side in 0..2 {
            let dir = muscle_direction(node, geometry.origins_mm[2 * level + side]);
            let fp = passive_n[2 * level + side];
            known = [known[0] + fp * dir[0], known[1] + fp * dir[1]];
            applied.push((node, [fp * dir[0], fp * dir[1]]));
        }

        // cross(known + A e, c) = 0  →  A = −cross(known, c) / cross(e, c).
        let mut chosen = None;
        for side in 0..2 {
            let e = muscle_direction(node, geometry.origins_mm[2 * level + side]);
            let denom = cross(e, c);
            if denom.abs() < 1e-12 {
                continue;
            }
            let a = -cross(known, c) / denom;
            if a >= 0.0 {
                chosen = Some((side, a, e));
                break;
            }
        }
        let (side, a, e) = chosen.ok_or(FollowerLoadFailure::NoTensileSolution { level })?;
        active_side[level] = side;
        active_force_n[level] = a;
        applied.push((node, [a * e[0], a * e[1]]));
        resultant = [known[0] + a * e[0], known[1] + a * e[1]];

        let moment_nmm = applied
            .iter()
            .map(|(point, force)| cross(sub(*point, lower), *force))
            .sum();
        segments[level] = FollowerLoadSegment {
            compression_n: -dot(resultant, c),
            shear_n: shear_component(resultant, c),
            moment_nmm,
        };
    }
    Ok(FollowerLoadForces {
        active_side,
        active_force_n,
        segments,
    })
}

/// Unit vector from a node toward a muscle origin (the direction the muscle pulls the node).
fn muscle_direction(node: Vec2, origin: Vec2) -> Vec2 {
    let d = sub(origin, node);
    let l = norm(d);
    [d[0] / l, d[1] / l]
}

/// Component of `force` perpendicular to the unit chord `c`, along the normal that points to +Z
/// for a near-vertical chord: n = (−c_Z, c_X).
fn shear_component(force: Vec2, c: Vec2) -> f64 {
    dot(force, [-c[1], c[0]])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 2 geometry, origins at Z = ±d.
    fn geometry(d: f64) -> FollowerLoadGeometry {
        let x = [190.0, 150.0, 105.0, 80.0, 38.0];
        let z = [10.0, 6.2, 3.0, 1.7, 0.4];
        let nodes_mm = std::array::from_fn(|i| [x[i], z[i]]);
        let origins_mm = std::array::from_fn(|m| [0.0, if m % 2 == 0 { -d } else { d }]);
        FollowerLoadGeometry {
            nodes_mm,
            sacrum_mm: [0.0, 0.0],
            origins_mm,
        }
    }

    #[test]
    fn resultant_lies_on_every_chord() {
        let g = geometry(50.0);
        let f = solve(&g, &[110.0; 5], &[0.0; 10]).unwrap();
        for s in &f.segments {
            // Rounding only: forces are O(1e3) N.
            assert!(s.shear_n.abs() < 1e-9, "{s:?}");
            assert!(s.compression_n > 0.0);
        }
        assert!(f.active_force_n.iter().all(|&a| a >= 0.0));
    }

    #[test]
    fn straight_vertical_column_needs_no_muscle() {
        let mut g = geometry(50.0);
        for n in &mut g.nodes_mm {
            n[1] = 0.0;
        }
        let f = solve(&g, &[100.0; 5], &[0.0; 10]).unwrap();
        for (i, s) in f.segments.iter().enumerate() {
            assert!(f.active_force_n[i].abs() < 1e-9);
            assert!((s.compression_n - 100.0 * (i as f64 + 1.0)).abs() < 1e-9);
            assert!(s.moment_nmm.abs() < 1e-9);
        }
    }

    #[test]
    fn published_geometry_gives_the_model_spec_figures() {
        // Model spec: L1-L2 compression ~158 N in case 3 (D = 50 mm) and ~228 N in case 4
        // (D = 25 mm). The closed form gives 158.0 and 228.2; 0.5 N covers the spec's rounding.
        let c3 = solve(&geometry(50.0), &[110.0; 5], &[0.0; 10]).unwrap();
        let c4 = solve(&geometry(25.0), &[110.0; 5], &[0.0; 10]).unwrap();
        assert!((c3.segments[0].compression_n - 158.0).abs() < 0.5, "{c3:?}");
        assert!((c4.segments[0].compression_n - 228.0).abs() < 0.5, "{c4:?}");
        // L1 leans to +Z: the left muscle pulls the resultant onto the chord.
        assert_eq!(c3.active_side[0], 0);
    }
}

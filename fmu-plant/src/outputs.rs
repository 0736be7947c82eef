//! Outputs of the plant at a state: nodes, muscles and segment loads.
//!
//! Segment convention (architecture page): for segment "Li-Lj" (upper node Li, lower node Lj or
//! S1), the resultant that the part above the lower node exerts on the part below, at the lower
//! end: the end force of the segment's lowest element on its lower node (elastic internal force;
//! Rayleigh damping forces are not included). `compression` is its component along the deformed
//! chord (lower → upper vertebra node), + when compressive; `shear` its component along the chord
//! normal that points toward +Z; `moment` the bending moment there (N·mm, + from +X toward +Z);
//! `follower_angle_deg` = atan2(|shear|, compression) in degrees (= atan(|shear|/compression) for
//! compression > 0; > 90° in tension).

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::dynamics::{PlantInputs, PlantState};
use crate::names::{N_LEVELS, N_MUSCLES, N_SEGMENTS, muscle_level};
use crate::plant::Plant;

/// One vertebra node.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct NodeOutput {
    /// Current X (mm, vertical).
    pub x_mm: f64,
    /// Current Z (mm, lateral, + right).
    pub z_mm: f64,
    /// Rotation θ (rad, + from +X toward +Z).
    pub theta_rad: f64,
    /// Velocity in X (mm/s).
    pub x_dot_mm_per_s: f64,
    /// Velocity in Z (mm/s).
    pub z_dot_mm_per_s: f64,
    /// Angular velocity (rad/s).
    pub theta_dot_rad_per_s: f64,
}

/// One muscle.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MuscleOutput {
    /// Tension F of Eq. 1 (N, ≥ 0).
    pub force_n: f64,
    /// Length origin → node (mm).
    pub length_mm: f64,
    /// Lengthening velocity (mm/s, > 0 lengthening).
    pub velocity_mm_per_s: f64,
    /// Activation used (after clamping to [0, 1]; NaN counts as 0 here).
    pub activation: f64,
}

/// One segment's internal load at its lower end (convention in the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SegmentOutput {
    /// Component along the deformed chord, + compressive (N).
    pub compression_n: f64,
    /// Component normal to the chord, + toward +Z (N).
    pub shear_n: f64,
    /// Bending moment (N·mm, + from +X toward +Z).
    pub moment_nmm: f64,
    /// atan2(|shear|, compression) (degrees).
    pub follower_angle_deg: f64,
}

/// All outputs, in the fixed orders of [`crate::names`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantOutputs {
    /// L1..L5.
    pub nodes: [NodeOutput; N_LEVELS],
    /// L1_left, L1_right, ..., L5_right.
    pub muscles: [MuscleOutput; N_MUSCLES],
    /// L1-L2, ..., L5-S1.
    pub segments: [SegmentOutput; N_SEGMENTS],
}

/// The state's displacements and velocities as n_dofs-long slices: borrowed, or for a state with
/// shorter vectors (of another plant) padded copies that read as zero beyond their end (so this
/// plant's own states cost no allocation).
fn full_length(n: usize, state: &PlantState) -> (Cow<'_, [f64]>, Cow<'_, [f64]>) {
    (
        padded_to(n, &state.displacement),
        padded_to(n, &state.velocity),
    )
}

fn padded_to(n: usize, v: &[f64]) -> Cow<'_, [f64]> {
    if v.len() >= n {
        Cow::Borrowed(&v[..n])
    } else {
        let mut padded = v.to_vec();
        padded.resize(n, 0.0);
        Cow::Owned(padded)
    }
}

impl Plant {
    /// The outputs at `state` with the activations of `inputs` (clamped; NaN taken as 0).
    /// Expects a state of this plant (vectors of n_dofs entries); shorter vectors read as zero.
    pub fn outputs(&self, state: &PlantState, inputs: &PlantInputs) -> PlantOutputs {
        PlantOutputs {
            nodes: self.node_outputs(state),
            muscles: self.muscle_outputs(state, inputs),
            segments: self.segment_outputs(state),
        }
    }

    /// The vertebra nodes' part of [`Plant::outputs`].
    pub fn node_outputs(&self, state: &PlantState) -> [NodeOutput; N_LEVELS] {
        let (u, vel) = full_length(self.n_dofs(), state);
        // Filled in place (`array::from_fn` returned each node through memory, stored in pieces
        // and copied in pairs, a stall per copy).
        let mut nodes = [NodeOutput::default(); N_LEVELS];
        for (level, node) in nodes.iter_mut().enumerate() {
            let [bx, bz, bt] = self.vertebra_dofs(level);
            let x0 = self.reference_position_mm(level);
            *node = NodeOutput {
                x_mm: x0[0] + u[bx],
                z_mm: x0[1] + u[bz],
                theta_rad: u[bt],
                x_dot_mm_per_s: vel[bx],
                z_dot_mm_per_s: vel[bz],
                theta_dot_rad_per_s: vel[bt],
            };
        }
        nodes
    }

    /// The muscles' part of [`Plant::outputs`].
    pub fn muscle_outputs(
        &self,
        state: &PlantState,
        inputs: &PlantInputs,
    ) -> [MuscleOutput; N_MUSCLES] {
        let (u, vel) = full_length(self.n_dofs(), state);
        std::array::from_fn(|m| {
            let a = inputs.activation[m];
            let alpha = if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) };
            let b = self.muscle_dof[m];
            let x0 = self.reference_position_mm(muscle_level(m));
            let muscle = &self.muscles[m];
            let line =
                muscle.line_of_action([x0[0] + u[b], x0[1] + u[b + 1]], [vel[b], vel[b + 1]]);
            MuscleOutput {
                force_n: muscle.tension(line.length_mm, line.velocity_mm_per_s, alpha),
                length_mm: line.length_mm,
                velocity_mm_per_s: line.velocity_mm_per_s,
                activation: alpha,
            }
        })
    }

    /// The segments' part of [`Plant::outputs`].
    pub fn segment_outputs(&self, state: &PlantState) -> [SegmentOutput; N_SEGMENTS] {
        let (u, _) = full_length(self.n_dofs(), state);
        std::array::from_fn(|s| self.segment_load(s, &u))
    }

    /// The load of segment `s` (0 = L1-L2) at displacements `u` (convention in the module docs).
    pub fn segment_load(&self, s: usize, u: &[f64]) -> SegmentOutput {
        let lower = self.mesh.segment_lower_node(s);
        let e = lower; // element from `lower` to `lower + 1`
        let f = self.elements[e].force(&self.element_dofs(e, u));
        // The element exerts -f[0..3] on its lower node: that is the force of the part above.
        let fx = -f[0];
        let fz = -f[1];
        let moment = -f[2];
        // Deformed chord from the lower to the upper vertebra node of the segment.
        let pos = |node: usize| {
            let x0 = self.mesh.nodes[node];
            match self.mesh.dof(node, 0) {
                Some(b) => [x0[0] + u[b], x0[1] + u[b + 1]],
                None => x0,
            }
        };
        let lo = pos(lower);
        let hi = pos(lower + self.mesh.elements_per_segment);
        let (dx, dz) = (hi[0] - lo[0], hi[1] - lo[1]);
        let l = dx.hypot(dz);
        let (tx, tz) = (dx / l, dz / l);
        // Normal toward +Z: t rotated by +90° (from +X toward +Z).
        let (nx, nz) = (-tz, tx);
        let compression = -(fx * tx + fz * tz);
        let shear = fx * nx + fz * nz;
        SegmentOutput {
            compression_n: compression,
            shear_n: shear,
            moment_nmm: moment,
            follower_angle_deg: shear.abs().atan2(compression).to_degrees(),
        }
    }
}

//! The spine plant: corotational beam-column finite elements of the lumbar spine (frontal plane)
//! with ten Hill muscles, gravity loads, lumped mass, Rayleigh damping and a generalised-α
//! integrator; plus the static analyses (module `statics`).
//!
//! Units everywhere: mm, N, s, rad, N·mm; mass in tonnes (t = N·s²/mm), density in t/mm³.
//! Frame: X vertical (up), Z lateral (+ = subject's right), θ positive from +X toward +Z.

// Index loops over dofs read best as written in the formulas; the assembly entry point takes the
// whole evaluation point (u, v, α, t, loads, output, tangent) explicitly.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments)]

pub mod banded;
pub mod beam;
pub mod dynamics;
pub mod error;
pub mod mesh;
pub mod muscle;
pub mod named;
pub mod names;
pub mod outputs;
pub mod paper;
pub mod params;
pub mod plant;
pub mod statics;

pub use dynamics::{
    ExtraLoads, GeneralisedAlpha, NewtonMatrixKey, PlantInputs, PlantState, StepReport,
};
pub use error::PlantError;
pub use outputs::{MuscleOutput, NodeOutput, PlantOutputs, SegmentOutput};
pub use params::{BeamTheory, DEFAULT_EXCHANGE_STEP_S, PlantParams};
pub use plant::Plant;

//! The one error type of the plant.

/// Everything that can go wrong in the plant, each variant naming what was wrong and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// A model parameter is outside its allowed range (checked by [`crate::PlantParams::validate`]).
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// Field name, e.g. `ei_nmm2`.
        name: String,
        /// The offending value, as text.
        value: String,
        /// The allowed range, as text.
        allowed: String,
    },
    /// An input (activation, step size, state vector) is outside its allowed range.
    #[error("invalid input {name} = {value}: allowed {allowed}")]
    InvalidInput {
        /// Input name, e.g. `activation[3] (L2_right)`.
        name: String,
        /// The offending value, as text.
        value: String,
        /// The allowed range, as text.
        allowed: String,
    },
    /// The lateral deflection of a vertebra node from its reference Z exceeded the bound.
    #[error("unstable at t = {time_s} s: node {node} deflected {deflection_mm} mm laterally")]
    Unstable {
        /// Simulated time at which the bound was exceeded (s).
        time_s: f64,
        /// Name of the node with the largest lateral deflection (`L1`..`L5`).
        node: String,
        /// Its lateral deflection from the reference Z (mm, signed, + toward +Z).
        deflection_mm: f64,
    },
    /// Newton iterations did not converge even at the smallest allowed sub-step.
    #[error(
        "Newton iterations failed at t = {time_s} s with sub-step {substep_s} s (residual {residual_n} N)"
    )]
    NewtonFailed {
        /// Simulated time at the start of the failing sub-step (s).
        time_s: f64,
        /// The smallest sub-step tried (s).
        substep_s: f64,
        /// Infinity norm of the last residual (N, N·mm for rotational dofs).
        residual_n: f64,
    },
    /// A step needed more work than one call affords
    /// ([`crate::dynamics::MAX_DOF_RESIDUALS_PER_ADVANCE`]): its sub-step kept halving.
    #[error(
        "the step of {step_s} s stopped at t = {time_s} s after {residual_evaluations} residual \
         evaluations on {dofs} dofs (sub-step {substep_s} s), more than one step affords \
         (2e7 residual evaluations times dofs): the Newton iterations keep failing at the \
         nominal sub-step; take shorter steps, or lower the loads or beam.elements_per_segment"
    )]
    WorkLimit {
        /// Simulated time at which it stopped (s).
        time_s: f64,
        /// The step asked for (s).
        step_s: f64,
        /// Residual evaluations done.
        residual_evaluations: usize,
        /// Degrees of freedom of the mesh.
        dofs: usize,
        /// The sub-step being tried (s).
        substep_s: f64,
    },
    /// A static analysis did not converge (used by `statics`).
    #[error("no convergence in {what}: {detail}")]
    NoConvergence {
        /// Which analysis.
        what: String,
        /// Iterations, residual, or other detail.
        detail: String,
    },
}

impl PlantError {
    /// Shorthand for an [`PlantError::InvalidParameter`].
    pub fn invalid_parameter(name: &str, value: impl std::fmt::Display, allowed: &str) -> Self {
        PlantError::InvalidParameter {
            name: name.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }

    /// Shorthand for an [`PlantError::InvalidInput`].
    pub fn invalid_input(name: &str, value: impl std::fmt::Display, allowed: &str) -> Self {
        PlantError::InvalidInput {
            name: name.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

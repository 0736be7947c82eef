//! Stability of a static state with activations frozen: the spectrum of the symmetric part of the
//! tangent stiffness K = −∂r/∂u.
//!
//! With the residual r = f_ext + f_muscle − f_int, the stiffness is K = −∂r/∂u; its symmetric part
//! (K + Kᵀ)/2 is the Hessian of the potential energy when one exists (conservative dead loads,
//! elastic beam, muscles at frozen activation and zero velocity). A negative eigenvalue means the
//! state is not a minimum: it is unstable without feedback.

use nalgebra::{DMatrix, SymmetricEigen};

/// The spectrum of the symmetric tangent stiffness at a static state.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityReport {
    /// Eigenvalues of (K + Kᵀ)/2, K = −∂r/∂u, ascending, of the unscaled matrix in the plant's
    /// dofs: its entries are N/mm (translation–translation), N/rad (translation–rotation) and
    /// N·mm/rad (rotation–rotation), so the eigenvalues mix those units and their magnitudes
    /// depend on the dof scaling.
    pub eigenvalues: Vec<f64>,
    /// How many eigenvalues are strictly negative. Unlike the magnitudes, this count does not
    /// depend on how the dofs are scaled (Sylvester's law of inertia).
    pub negative_count: usize,
}

impl StabilityReport {
    /// Builds the report from the tangent ∂r/∂u (n × n, as the plant returns it).
    ///
    /// # Panics
    /// Never for a square matrix; a non-square matrix is a caller bug and panics.
    pub fn from_residual_tangent(dr_du: &DMatrix<f64>) -> Self {
        assert!(dr_du.is_square(), "tangent must be square");
        let k = -dr_du;
        let sym = (&k + k.transpose()) * 0.5;
        let mut eigenvalues: Vec<f64> = SymmetricEigen::new(sym)
            .eigenvalues
            .iter()
            .copied()
            .collect();
        eigenvalues.sort_by(f64::total_cmp);
        let negative_count = eigenvalues.iter().filter(|&&l| l < 0.0).count();
        StabilityReport {
            eigenvalues,
            negative_count,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_negative_eigenvalues_of_minus_tangent() {
        // dr/du = −K with K = diag(3, −1) plus an antisymmetric part that must be ignored.
        let dr_du = DMatrix::from_row_slice(2, 2, &[-3.0, 5.0, -5.0, 1.0]);
        let r = StabilityReport::from_residual_tangent(&dr_du);
        assert_eq!(r.negative_count, 1);
        assert!((r.eigenvalues[0] + 1.0).abs() < 1e-12);
        assert!((r.eigenvalues[1] - 3.0).abs() < 1e-12);
    }
}

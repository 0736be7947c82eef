//! The finite-element mesh of the column: nodes bottom (S1) to top (L1) on the Table 2 polyline,
//! `elements_per_segment` elements per segment, intermediate nodes on the straight chord.
//!
//! Node 0 is S1 (clamped in x, z and θ); node `k` (k ≥ 1) owns the free dofs `3(k-1) .. 3(k-1)+2`
//! = (u_x, u_z, θ). Element `e` joins nodes `e` and `e+1`, so the tangent has half-bandwidth 5.

use crate::params::PlantParams;

/// Node coordinates and the vertebra node indices of the mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Reference (X, Z) of every mesh node (mm), index 0 = S1, increasing upward.
    pub nodes: Vec<[f64; 2]>,
    /// Elements per segment.
    pub elements_per_segment: usize,
}

impl Mesh {
    /// Builds the mesh from the reference geometry of `params` (not validated here).
    pub fn new(params: &PlantParams) -> Self {
        let k = params.elements_per_segment.max(1);
        // Vertebra points bottom to top: S1, L5, L4, L3, L2, L1.
        let mut pts = vec![[0.0, 0.0]];
        for level in (0..5).rev() {
            pts.push([params.node_x_mm[level], params.node_z_mm[level]]);
        }
        let mut nodes = Vec::with_capacity(5 * k + 1);
        nodes.push(pts[0]);
        for w in pts.windows(2) {
            for j in 1..=k {
                let t = j as f64 / k as f64;
                nodes.push([
                    w[0][0] + t * (w[1][0] - w[0][0]),
                    w[0][1] + t * (w[1][1] - w[0][1]),
                ]);
            }
        }
        // Make the vertebra nodes exactly the Table 2 values (no rounding from interpolation).
        for (b, p) in pts.iter().enumerate() {
            nodes[b * k] = *p;
        }
        Mesh {
            nodes,
            elements_per_segment: k,
        }
    }

    /// Number of mesh nodes including S1.
    pub fn n_nodes(&self) -> usize {
        self.nodes.len()
    }

    /// Number of elements.
    pub fn n_elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Number of free dofs (3 per node, S1 clamped).
    pub fn n_dofs(&self) -> usize {
        3 * (self.nodes.len() - 1)
    }

    /// Mesh node index of vertebra level `level` (0 = L1 ... 4 = L5).
    pub fn vertebra_node(&self, level: usize) -> usize {
        (5 - level) * self.elements_per_segment
    }

    /// Mesh node index of the lower end of segment `segment` (0 = L1-L2 ... 4 = L5-S1).
    pub fn segment_lower_node(&self, segment: usize) -> usize {
        (4 - segment) * self.elements_per_segment
    }

    /// Index of the free dof `(node, component)` (component 0 = u_x, 1 = u_z, 2 = θ), or `None`
    /// for the clamped S1.
    pub fn dof(&self, node: usize, component: usize) -> Option<usize> {
        if node == 0 {
            None
        } else {
            Some(3 * (node - 1) + component)
        }
    }
}

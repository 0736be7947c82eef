//! The 2D corotational beam element (Crisfield 1991; Battini 2002; the transformation as in
//! OpenSees CorotCrdTransf2d) with a local linear law, Timoshenko (interdependent interpolation,
//! Φ = 12EI/(κGAL²)) or Euler-Bernoulli (Φ = 0).
//!
//! Frame: (x, z) with θ positive from +x toward +z. Element dofs
//! `d = [u1, w1, θ1, u2, w2, θ2]` (mm, mm, rad). The basic (local) deformations are the axial
//! stretch `ul = Ln - L0` and the end rotations relative to the chord, `θ̄i = θi + β0 - β`, with
//! β the current chord angle. Local forces `q = [N, M1, M2]` (N, N·mm):
//! `N = EA/L0 · ul`, `[M1, M2] = EI/(L0(1+Φ)) [[4+Φ, 2-Φ], [2-Φ, 4+Φ]] [θ̄1, θ̄2]`.
//! Global internal force `f = Bᵀ q` and consistent tangent
//! `K = Bᵀ k B + N/Ln z zᵀ + (M1+M2)/Ln² (r zᵀ + z rᵀ)`, with
//! `r = [-c, -s, 0, c, s, 0]`, `z = [s, -c, 0, -s, c, 0]`,
//! `B = [r; e3 - z/Ln; e6 - z/Ln]`.

use crate::params::{BeamTheory, PlantParams};

/// Section constants of the column (the same for every element).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Axial rigidity EA (N).
    pub ea_n: f64,
    /// Flexural rigidity EI (N·mm²).
    pub ei_nmm2: f64,
    /// Shear rigidity κGA (N); `f64::INFINITY` for Euler-Bernoulli.
    pub kappa_ga_n: f64,
}

impl Section {
    /// The section of `params`: E = f·EI/I, EI·f, EA = E·A, κGA = κ·E/(2(1+ν))·A (∞ for
    /// Euler-Bernoulli), f the stiffness factor.
    pub fn from_params(params: &PlantParams) -> Self {
        let e = params.youngs_modulus_n_per_mm2();
        let kappa_ga_n = match params.theory {
            BeamTheory::Timoshenko => {
                params.shear_coefficient * params.shear_modulus_n_per_mm2() * params.area_mm2
            }
            BeamTheory::EulerBernoulli => f64::INFINITY,
        };
        Section {
            ea_n: e * params.area_mm2,
            ei_nmm2: params.flexural_rigidity_nmm2(),
            kappa_ga_n,
        }
    }

    /// Shear flexibility parameter Φ = 12EI/(κGA L²) of an element of length `l_mm` (0 for EB).
    pub fn phi(&self, l_mm: f64) -> f64 {
        12.0 * self.ei_nmm2 / (self.kappa_ga_n * l_mm * l_mm)
    }
}

/// Local forces and deformations of an element at a configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalState {
    /// Current chord length Ln (mm).
    pub length_mm: f64,
    /// Chord direction cosine c = Δx/Ln.
    pub cos: f64,
    /// Chord direction sine s = Δz/Ln.
    pub sin: f64,
    /// Axial stretch ul = Ln - L0 (mm).
    pub stretch_mm: f64,
    /// End rotations relative to the chord θ̄1, θ̄2 (rad).
    pub rotations_rad: [f64; 2],
    /// Axial force N (N, + tension).
    pub axial_n: f64,
    /// End moments M1, M2 of the local law (N·mm).
    pub moments_nmm: [f64; 2],
}

/// One corotational element between two nodes, with its reference constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamElement {
    /// Reference chord (ΔX, ΔZ) from node 1 to node 2 (mm).
    pub chord_mm: [f64; 2],
    /// Reference length L0 (mm).
    pub length_mm: f64,
    /// Reference chord direction (cos β0, sin β0).
    pub direction0: [f64; 2],
    /// Axial stiffness EA/L0 (N/mm).
    pub axial_stiffness: f64,
    /// Bending stiffness [k11, k12, k22] of the local law (N·mm/rad).
    pub bending_stiffness: [f64; 3],
}

/// Element internal force vector (N, N·mm) in the element dofs `[u1, w1, θ1, u2, w2, θ2]`.
pub type ElementForce = [f64; 6];
/// Element tangent stiffness, row-major 6×6.
pub type ElementTangent = [[f64; 6]; 6];

impl BeamElement {
    /// The element from node 1 at `x1` to node 2 at `x2` (reference (X, Z), mm).
    pub fn new(x1: [f64; 2], x2: [f64; 2], section: &Section) -> Self {
        let chord_mm = [x2[0] - x1[0], x2[1] - x1[1]];
        let l0 = chord_mm[0].hypot(chord_mm[1]);
        let phi = section.phi(l0);
        let kb = section.ei_nmm2 / (l0 * (1.0 + phi));
        BeamElement {
            chord_mm,
            length_mm: l0,
            direction0: [chord_mm[0] / l0, chord_mm[1] / l0],
            axial_stiffness: section.ea_n / l0,
            bending_stiffness: [kb * (4.0 + phi), kb * (2.0 - phi), kb * (4.0 + phi)],
        }
    }

    /// Basic deformations and local forces at element displacements `d`.
    #[inline]
    pub fn local_state(&self, d: &[f64; 6]) -> LocalState {
        let dx = self.chord_mm[0] + d[3] - d[0];
        let dz = self.chord_mm[1] + d[4] - d[1];
        let ln = (dx * dx + dz * dz).sqrt();
        let inv_ln = 1.0 / ln;
        let c = dx * inv_ln;
        let s = dz * inv_ln;
        let l0 = self.length_mm;
        let [c0, s0] = self.direction0;
        // Chord rotation β - β0 in (-π, π].
        let rot = (c0 * s - s0 * c).atan2(c0 * c + s0 * s);
        let t1 = wrap_angle(d[2] - rot);
        let t2 = wrap_angle(d[5] - rot);
        // Ln - L0 without cancellation.
        let stretch = ((dx - self.chord_mm[0]) * (dx + self.chord_mm[0])
            + (dz - self.chord_mm[1]) * (dz + self.chord_mm[1]))
            / (ln + l0);
        let [k11, k12, k22] = self.bending_stiffness;
        LocalState {
            length_mm: ln,
            cos: c,
            sin: s,
            stretch_mm: stretch,
            rotations_rad: [t1, t2],
            axial_n: self.axial_stiffness * stretch,
            moments_nmm: [k11 * t1 + k12 * t2, k12 * t1 + k22 * t2],
        }
    }

    /// Internal force `f = Bᵀ q` (N, N·mm) at element displacements `d`.
    #[inline]
    pub fn force(&self, d: &[f64; 6]) -> ElementForce {
        let ls = self.local_state(d);
        Self::force_from_local(&ls)
    }

    #[inline]
    fn force_from_local(ls: &LocalState) -> ElementForce {
        let (c, s, ln) = (ls.cos, ls.sin, ls.length_mm);
        let n = ls.axial_n;
        let [m1, m2] = ls.moments_nmm;
        let msum = (m1 + m2) / ln;
        // f = r N + (e3 - z/Ln) M1 + (e6 - z/Ln) M2
        [
            -c * n - s * msum,
            -s * n + c * msum,
            m1,
            c * n + s * msum,
            s * n - c * msum,
            m2,
        ]
    }

    /// Internal force and consistent tangent (material + geometric) at element displacements `d`.
    #[inline]
    pub fn force_and_tangent(&self, d: &[f64; 6]) -> (ElementForce, ElementTangent) {
        let ls = self.local_state(d);
        let f = Self::force_from_local(&ls);
        let (c, s, ln) = (ls.cos, ls.sin, ls.length_mm);
        let r = [-c, -s, 0.0, c, s, 0.0];
        let z = [s, -c, 0.0, -s, c, 0.0];
        let inv_l = 1.0 / ln;
        let mut b1 = [0.0; 6];
        let mut b2 = [0.0; 6];
        for i in 0..6 {
            b1[i] = -z[i] * inv_l;
            b2[i] = -z[i] * inv_l;
        }
        b1[2] += 1.0;
        b2[5] += 1.0;
        let ka = self.axial_stiffness;
        let [k11, k12, k22] = self.bending_stiffness;
        let gn = ls.axial_n * inv_l;
        let gm = (ls.moments_nmm[0] + ls.moments_nmm[1]) * inv_l * inv_l;
        let mut k = [[0.0; 6]; 6];
        for i in 0..6 {
            // k B for row i: (B^T k B)_ij = ka r_i r_j + b1_i (k11 b1_j + k12 b2_j) + b2_i (k12 b1_j + k22 b2_j)
            let p1 = k11 * b1[i] + k12 * b2[i];
            let p2 = k12 * b1[i] + k22 * b2[i];
            for j in 0..6 {
                k[i][j] = ka * r[i] * r[j]
                    + p1 * b1[j]
                    + p2 * b2[j]
                    + gn * z[i] * z[j]
                    + gm * (r[i] * z[j] + z[i] * r[j]);
            }
        }
        (f, k)
    }

    /// Strain energy ½ EA/L0 ul² + ½ θ̄ᵀ k θ̄ (N·mm) at element displacements `d`.
    pub fn strain_energy(&self, d: &[f64; 6]) -> f64 {
        let ls = self.local_state(d);
        0.5 * ls.axial_n * ls.stretch_mm
            + 0.5
                * (ls.moments_nmm[0] * ls.rotations_rad[0]
                    + ls.moments_nmm[1] * ls.rotations_rad[1])
    }

    /// Linear stiffness in the reference configuration (N/mm, N, N·mm/rad), the K0 of Rayleigh
    /// damping.
    pub fn reference_tangent(&self) -> ElementTangent {
        self.force_and_tangent(&[0.0; 6]).1
    }
}

/// Wraps an angle to (-π, π].
#[inline]
fn wrap_angle(a: f64) -> f64 {
    if a > -std::f64::consts::PI && a <= std::f64::consts::PI {
        a
    } else {
        a.sin().atan2(a.cos())
    }
}

//! The plant model: mesh, elements, muscles, loads, mass and damping built once from the
//! parameters, and the assembly of forces and tangents that statics and dynamics share.

use std::sync::Mutex;

use nalgebra::DMatrix;

use crate::banded::BandMatrix;
use crate::beam::{BeamElement, ElementForce, ElementTangent, Section};
use crate::dynamics::{ExtraLoads, GeneralisedAlpha, Workspace};
use crate::error::PlantError;
use crate::mesh::Mesh;
use crate::muscle::Muscle;
use crate::names::{N_LEVELS, N_MUSCLES, muscle_level, muscle_side};
use crate::params::PlantParams;

/// Standard gravity (mm/s²), to turn a load P (N) into the mass P/g it is the weight of (t).
pub const STANDARD_GRAVITY_MM_PER_S2: f64 = 9806.65;

/// Half-bandwidth of every tangent of the column (3 dofs per node, 2-node elements).
pub const HALF_BANDWIDTH: usize = 5;

/// The immutable model built from [`PlantParams`]: mesh, elements, muscles, lumped mass and
/// Rayleigh damping. Time stepping ([`Plant::advance`]) keeps its scratch storage inside, behind a
/// mutex, so a `Plant` can be shared by reference; the simulation state lives in
/// [`crate::PlantState`].
#[derive(Debug)]
pub struct Plant {
    pub(crate) params: PlantParams,
    pub(crate) mesh: Mesh,
    pub(crate) section: Section,
    pub(crate) elements: Vec<BeamElement>,
    pub(crate) muscles: [Muscle; N_MUSCLES],
    /// Dof index of u_x of each muscle's insertion node (u_z is the next one).
    pub(crate) muscle_dof: [usize; N_MUSCLES],
    /// Reference (X, Z) of each muscle's insertion node (mm).
    pub(crate) muscle_node_mm: [[f64; 2]; N_MUSCLES],
    /// Dof index of u_x of each vertebra node, level 0 = L1.
    pub(crate) vertebra_dof: [usize; N_LEVELS],
    /// Lumped (diagonal) mass, one entry per free dof (t, t·mm² on rotations).
    pub(crate) mass: Vec<f64>,
    /// The largest entry of `mass` (t or t·mm²).
    pub(crate) max_mass: f64,
    /// Linear stiffness in the reference shape (banded), K0.
    pub(crate) stiffness0: BandMatrix,
    /// Rayleigh damping C0 = α M + β K0 (banded).
    pub(crate) damping0: BandMatrix,
    /// Whether C0 is diagonal (β = 0), so that C0 v = α M v.
    pub(crate) damping_is_diagonal: bool,
    pub(crate) integrator: GeneralisedAlpha,
    pub(crate) workspace: Mutex<Workspace>,
}

impl Clone for Plant {
    fn clone(&self) -> Self {
        Plant {
            params: self.params.clone(),
            mesh: self.mesh.clone(),
            section: self.section,
            elements: self.elements.clone(),
            muscles: self.muscles,
            muscle_dof: self.muscle_dof,
            muscle_node_mm: self.muscle_node_mm,
            vertebra_dof: self.vertebra_dof,
            mass: self.mass.clone(),
            max_mass: self.max_mass,
            stiffness0: self.stiffness0.clone(),
            damping0: self.damping0.clone(),
            damping_is_diagonal: self.damping_is_diagonal,
            integrator: self.integrator,
            workspace: Mutex::new(Workspace::new(self.mesh.n_dofs())),
        }
    }
}

/// Where assembly writes a tangent: a band matrix or a dense matrix.
pub(crate) trait TangentSink {
    fn add_entry(&mut self, i: usize, j: usize, v: f64);

    /// Adds `scale · k[i][j]` to entry (first + i - lo, first + j - lo) for i, j in `lo..6`:
    /// one element's tangent, its local dofs lo..6 at global dofs first, first + 1, ...
    #[inline]
    fn add_element_block(&mut self, first: usize, lo: usize, k: &ElementTangent, scale: f64) {
        for i in lo..6 {
            for j in lo..6 {
                self.add_entry(first + i - lo, first + j - lo, scale * k[i][j]);
            }
        }
    }
}

impl TangentSink for BandMatrix {
    #[inline]
    fn add_entry(&mut self, i: usize, j: usize, v: f64) {
        self.add(i, j, v);
    }

    #[inline]
    fn add_element_block(&mut self, first: usize, lo: usize, k: &ElementTangent, scale: f64) {
        self.add_block6(first, lo, k, scale);
    }
}

impl TangentSink for DMatrix<f64> {
    #[inline]
    fn add_entry(&mut self, i: usize, j: usize, v: f64) {
        self[(i, j)] += v;
    }
}

/// A tangent to assemble: `stiffness_scale · (K_int + K_muscle) + damping_scale · C_muscle`.
pub(crate) struct TangentRequest<'a, S: TangentSink> {
    pub sink: &'a mut S,
    pub stiffness_scale: f64,
    pub damping_scale: f64,
}

impl Plant {
    /// Builds the model from validated parameters.
    pub fn new(params: PlantParams) -> Result<Self, PlantError> {
        params.validate()?;
        let mesh = Mesh::new(&params);
        let section = Section::from_params(&params);
        let elements: Vec<BeamElement> = mesh
            .nodes
            .windows(2)
            .map(|w| BeamElement::new(w[0], w[1], &section))
            .collect();
        let n = mesh.n_dofs();
        let mut vertebra_dof = [0usize; N_LEVELS];
        for (level, d) in vertebra_dof.iter_mut().enumerate() {
            *d = mesh.dof(mesh.vertebra_node(level), 0).unwrap_or(0);
        }
        let d = params.origin_distance_mm;
        let mut muscles = [Muscle::new([0.0, -d], [1.0, 0.0], 0.0, false); N_MUSCLES];
        let mut muscle_dof = [0usize; N_MUSCLES];
        let mut muscle_node_mm = [[0.0; 2]; N_MUSCLES];
        for m in 0..N_MUSCLES {
            let level = muscle_level(m);
            let origin = [0.0, if muscle_side(m) == 0 { -d } else { d }];
            let node = mesh.nodes[mesh.vertebra_node(level)];
            muscles[m] = Muscle::new(origin, node, params.f_max_n, params.passive_force);
            muscle_dof[m] = vertebra_dof[level];
            muscle_node_mm[m] = node;
            if muscles[m].rest_length_mm < 1e-6 {
                return Err(PlantError::invalid_parameter(
                    "origin_distance_mm",
                    d,
                    "a value that keeps every muscle origin away from its insertion node",
                ));
            }
        }
        // Lumped mass: half of each element's ρAL to each end node (translations), ρIL/2 rotary
        // inertia (the section's own), plus the vertebra masses m and m r² at the vertebra nodes,
        // m = vertebra mass (+ P_i/g with `carried_mass_from_loads`).
        let mut mass = vec![0.0; n];
        let rho = params.density_t_per_mm3;
        for (e, el) in elements.iter().enumerate() {
            let mt = 0.5 * rho * params.area_mm2 * el.length_mm;
            let mr = 0.5 * rho * params.second_moment_mm4 * el.length_mm;
            for node in [e, e + 1] {
                if let Some(b) = mesh.dof(node, 0) {
                    mass[b] += mt;
                    mass[b + 1] += mt;
                    mass[b + 2] += mr;
                }
            }
        }
        let r2 = params.vertebra_radius_of_gyration_mm.powi(2);
        for (level, &b) in vertebra_dof.iter().enumerate() {
            let mut m = params.vertebra_mass_t;
            if params.carried_mass_from_loads {
                m += params.loads_n[level].abs() / STANDARD_GRAVITY_MM_PER_S2;
            }
            mass[b] += m;
            mass[b + 1] += m;
            mass[b + 2] += m * r2;
        }
        let max_mass = mass.iter().fold(0.0f64, |m, &x| m.max(x));
        let damping_is_diagonal = params.rayleigh_beta_s == 0.0;
        let mut plant = Plant {
            integrator: GeneralisedAlpha::new(params.rho_infinity),
            params,
            mesh,
            section,
            elements,
            muscles,
            muscle_dof,
            muscle_node_mm,
            vertebra_dof,
            mass,
            max_mass,
            stiffness0: BandMatrix::new(n, HALF_BANDWIDTH, HALF_BANDWIDTH),
            damping0: BandMatrix::new(n, HALF_BANDWIDTH, HALF_BANDWIDTH),
            damping_is_diagonal,
            workspace: Mutex::new(Workspace::new(n)),
        };
        let zero = vec![0.0; n];
        let mut k0 = BandMatrix::new(n, HALF_BANDWIDTH, HALF_BANDWIDTH);
        let mut fint = vec![0.0; n];
        plant.beam_assemble(&zero, &mut fint, Some((&mut k0, 1.0)));
        let mut c0 = BandMatrix::new(n, HALF_BANDWIDTH, HALF_BANDWIDTH);
        c0.add_scaled(plant.params.rayleigh_beta_s, &k0);
        for i in 0..n {
            c0.add(i, i, plant.params.rayleigh_alpha_per_s * plant.mass[i]);
        }
        plant.stiffness0 = k0;
        plant.damping0 = c0;
        Ok(plant)
    }

    /// The parameters the plant was built from.
    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    /// The mesh (node coordinates, elements per segment).
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The section constants (EA, EI, κGA).
    pub fn section(&self) -> &Section {
        &self.section
    }

    /// The beam elements, bottom (S1) to top (L1).
    pub fn elements(&self) -> &[BeamElement] {
        &self.elements
    }

    /// The ten muscles in [`crate::names::MUSCLE_NAMES`] order.
    pub fn muscles(&self) -> &[Muscle; N_MUSCLES] {
        &self.muscles
    }

    /// The lumped (diagonal) mass, one entry per free dof (t on translations, t·mm² on rotations).
    pub fn lumped_mass(&self) -> &[f64] {
        &self.mass
    }

    /// Number of free dofs (3 per mesh node, S1 clamped).
    pub fn n_dofs(&self) -> usize {
        self.mesh.n_dofs()
    }

    /// Dof indices (u_x, u_z, θ) of vertebra node L(level+1), level 0 = L1.
    pub fn vertebra_dofs(&self, level: usize) -> [usize; 3] {
        let b = self.vertebra_dof[level];
        [b, b + 1, b + 2]
    }

    /// Reference (X, Z) of vertebra node L(level+1) (mm), Table 2 by default.
    pub fn reference_position_mm(&self, level: usize) -> [f64; 2] {
        self.mesh.nodes[self.mesh.vertebra_node(level)]
    }

    /// Origin (X, Z) of muscle `muscle` on the pelvis (mm): (0, -D) left, (0, +D) right.
    pub fn muscle_origin_mm(&self, muscle: usize) -> [f64; 2] {
        self.muscles[muscle].origin_mm
    }

    /// Rest length l0 of muscle `muscle` = its length in the initial geometry (mm).
    pub fn muscle_rest_length_mm(&self, muscle: usize) -> f64 {
        self.muscles[muscle].rest_length_mm
    }

    /// Gravity load factor at time `t` (s): t / ramp_time clamped to [0, 1] (1 if no ramp).
    pub fn load_factor(&self, time_s: f64) -> f64 {
        let tr = self.params.ramp_time_s;
        if tr <= 0.0 {
            1.0
        } else {
            (time_s / tr).clamp(0.0, 1.0)
        }
    }

    /// The element displacements `[u1, w1, θ1, u2, w2, θ2]` of element `e` from global `u`.
    #[inline]
    pub(crate) fn element_dofs(&self, e: usize, u: &[f64]) -> [f64; 6] {
        let mut d = [0.0; 6];
        if e > 0 {
            let b = 3 * (e - 1);
            d[..3].copy_from_slice(&u[b..b + 3]);
        }
        let b = 3 * e;
        d[3..].copy_from_slice(&u[b..b + 3]);
        d
    }

    /// Adds the beam internal force to `f_int` (which is first zeroed) and, if asked,
    /// `scale · K_int` to a tangent.
    pub(crate) fn beam_assemble<S: TangentSink>(
        &self,
        u: &[f64],
        f_int: &mut [f64],
        tangent: Option<(&mut S, f64)>,
    ) {
        self.beam_assemble_signed::<S, false>(u, f_int, tangent);
    }

    /// As [`Plant::beam_assemble`], writing `-f_int` instead when `NEGATE` (the sign flipped as
    /// each entry is stored, not in a second pass that would load the entries just stored).
    #[inline(always)]
    fn beam_assemble_signed<S: TangentSink, const NEGATE: bool>(
        &self,
        u: &[f64],
        f_int: &mut [f64],
        mut tangent: Option<(&mut S, f64)>,
    ) {
        let sign = |x: f64| if NEGATE { -x } else { x };
        let n = self.n_dofs();
        let f_int = &mut f_int[..n];
        let Some((first, others)) = self.elements.split_first() else {
            return;
        };
        // Node k's entries are (0 + the force of element k - 1 on it) + that of element k, as
        // a sum into a zeroed vector gives them; the first term is carried in registers from one
        // element to the next. Element 0's dofs start with S1's clamped three; every other
        // element's six dofs are contiguous in `u` and read there in place. (Copying dofs into
        // a local array, or adding into entries just written, stores values in pieces that are
        // then loaded in pairs, and such loads stall on the stores.)
        let f = element_force(0, first, &[0.0, 0.0, 0.0, u[0], u[1], u[2]], &mut tangent);
        let mut carry = [0.0 + f[3], 0.0 + f[4], 0.0 + f[5]];
        for (k, el) in others.iter().enumerate() {
            let e = k + 1;
            let d: &[f64; 6] = u[3 * e - 3..3 * e + 3].try_into().unwrap();
            let f = element_force(e, el, d, &mut tangent);
            let node: &mut [f64; 3] = (&mut f_int[3 * e - 3..3 * e]).try_into().unwrap();
            for i in 0..3 {
                node[i] = sign(carry[i] + f[i]);
                carry[i] = 0.0 + f[3 + i];
            }
        }
        for (x, c) in f_int[n - 3..].iter_mut().zip(carry) {
            *x = sign(c);
        }
    }

    /// Net applied-minus-internal force `f_ext(t) + f_muscle(u, v, α) - f_int(u)` into `f_net`,
    /// and optionally the tangent `ks (K_int + K_muscle) + cs C_muscle` with K = -∂f/∂u,
    /// C = -∂f/∂v. `v = None` means at rest. Activations must already be clamped to [0, 1].
    pub(crate) fn assemble<S: TangentSink>(
        &self,
        u: &[f64],
        v: Option<&[f64]>,
        activation: &[f64; N_MUSCLES],
        time_s: f64,
        extra: &ExtraLoads,
        f_net: &mut [f64],
        tangent: Option<TangentRequest<'_, S>>,
    ) {
        let (mut sink, ks, cs) = match tangent {
            Some(t) => (Some(t.sink), t.stiffness_scale, t.damping_scale),
            None => (None, 0.0, 0.0),
        };
        // f_net = -f_int to start with.
        match sink.as_mut() {
            Some(s) => self.beam_assemble_signed::<S, true>(u, f_net, Some((&mut **s, ks))),
            None => self.beam_assemble_signed::<S, true>(u, f_net, None),
        }
        let lf = self.load_factor(time_s);
        for level in 0..N_LEVELS {
            let b = self.vertebra_dof[level];
            f_net[b] -= lf * self.params.loads_n[level] + extra.force_n[level];
            f_net[b + 2] += extra.moment_nmm[level];
        }
        for (m, muscle) in self.muscles.iter().enumerate() {
            let b = self.muscle_dof[m];
            let x0 = self.muscle_node_mm[m];
            let x = [x0[0] + u[b], x0[1] + u[b + 1]];
            let vel = match v {
                Some(v) => [v[b], v[b + 1]],
                None => [0.0, 0.0],
            };
            let alpha = activation[m];
            if alpha == 0.0 && !muscle.passive {
                continue;
            }
            let Some(s) = sink.as_mut() else {
                let f = muscle.force_on_node(x, vel, alpha);
                f_net[b] += f[0];
                f_net[b + 1] += f[1];
                continue;
            };
            let r = muscle.response(x, vel, alpha);
            f_net[b] += r.force_n[0];
            f_net[b + 1] += r.force_n[1];
            {
                for i in 0..2 {
                    for j in 0..2 {
                        s.add_entry(b + i, b + j, ks * r.stiffness[i][j] + cs * r.damping[i][j]);
                    }
                }
            }
        }
    }

    /// Beam internal force vector (n_dofs, N and N·mm) and consistent tangent K_int = ∂f_int/∂u
    /// (dense n×n, symmetric) at nodal displacements `u` (mm, rad); no muscles, no loads.
    pub fn beam_internal_force_and_tangent(&self, u: &[f64]) -> (Vec<f64>, DMatrix<f64>) {
        let n = self.n_dofs();
        assert_eq!(u.len(), n, "u must have n_dofs entries");
        let mut f = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        self.beam_assemble(u, &mut f, Some((&mut k, 1.0)));
        (f, k)
    }

    /// Full static residual `r = f_ext(t) + f_muscle(u, v = 0, α) - f_int(u)` (N, N·mm) and its
    /// Jacobian `dr/du = -(K_int + K_muscle)` (dense n×n; note the sign: the tangent *stiffness*
    /// is its negative). Activations are clamped to [0, 1]; NaN activations count as 0.
    /// `time_s` sets the load ramp (use ≥ ramp_time for the full loads).
    pub fn static_residual_and_tangent(
        &self,
        u: &[f64],
        activations: &[f64; N_MUSCLES],
        time_s: f64,
    ) -> (Vec<f64>, DMatrix<f64>) {
        self.static_residual_and_tangent_with(u, activations, time_s, &ExtraLoads::NONE)
    }

    /// As [`Plant::static_residual_and_tangent`], with perturbation loads in `f_ext` (they do not
    /// depend on `u`, so the Jacobian is the same).
    pub fn static_residual_and_tangent_with(
        &self,
        u: &[f64],
        activations: &[f64; N_MUSCLES],
        time_s: f64,
        extra: &ExtraLoads,
    ) -> (Vec<f64>, DMatrix<f64>) {
        let n = self.n_dofs();
        assert_eq!(u.len(), n, "u must have n_dofs entries");
        let act = clamped_for_statics(activations);
        let mut r = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        self.assemble(
            u,
            None,
            &act,
            time_s,
            extra,
            &mut r,
            Some(TangentRequest {
                sink: &mut k,
                stiffness_scale: 1.0,
                damping_scale: 0.0,
            }),
        );
        (r, -k)
    }

    /// Static residual only (see [`Plant::static_residual_and_tangent`]), with perturbation loads.
    pub fn static_residual(
        &self,
        u: &[f64],
        activations: &[f64; N_MUSCLES],
        time_s: f64,
        extra: &ExtraLoads,
    ) -> Vec<f64> {
        let n = self.n_dofs();
        assert_eq!(u.len(), n, "u must have n_dofs entries");
        let act = clamped_for_statics(activations);
        let mut r = vec![0.0; n];
        self.assemble::<DMatrix<f64>>(u, None, &act, time_s, extra, &mut r, None);
        r
    }

    /// Total strain energy of the beam at `u` (N·mm).
    pub fn strain_energy_nmm(&self, u: &[f64]) -> f64 {
        self.elements
            .iter()
            .enumerate()
            .map(|(e, el)| el.strain_energy(&self.element_dofs(e, u)))
            .sum()
    }

    /// Kinetic energy ½ vᵀ M v with the lumped mass (N·mm).
    pub fn kinetic_energy_nmm(&self, v: &[f64]) -> f64 {
        0.5 * v
            .iter()
            .zip(&self.mass)
            .map(|(v, m)| m * v * v)
            .sum::<f64>()
    }

    /// The linear stiffness K0 in the reference shape, dense (for eigen-analyses and tests).
    pub fn reference_stiffness(&self) -> DMatrix<f64> {
        let n = self.n_dofs();
        DMatrix::from_fn(n, n, |i, j| self.stiffness0.get(i, j))
    }
}

/// Element `e`'s internal force at its dofs `d`, and its tangent into the sink if asked. Local
/// dof i of element e is global dof 3e - 3 + i (S1's three are dropped). Always inlined: the
/// force stays in registers (returned through memory, it is stored in pieces and loaded in pairs,
/// and the loads stall on the stores).
#[inline(always)]
fn element_force<S: TangentSink>(
    e: usize,
    el: &BeamElement,
    d: &[f64; 6],
    tangent: &mut Option<(&mut S, f64)>,
) -> ElementForce {
    match tangent.as_mut() {
        Some((sink, scale)) => {
            let (f, k) = el.force_and_tangent(d);
            let lo = if e == 0 { 3 } else { 0 };
            sink.add_element_block(3 * e + lo - 3, lo, &k, *scale);
            f
        }
        None => el.force(d),
    }
}

/// Activations clamped to [0, 1] for the static analyses, NaN counted as 0.
fn clamped_for_statics(activations: &[f64; N_MUSCLES]) -> [f64; N_MUSCLES] {
    activations.map(|a| if a.is_nan() { 0.0 } else { a.clamp(0.0, 1.0) })
}

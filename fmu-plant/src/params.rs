//! Model parameters of the plant: the paper's values (Table 1, Table 2, Methods) and every decided
//! default (beam theory, mass, damping, integrator, instability bound), with validation.

use serde::{Deserialize, Serialize};

use crate::error::PlantError;
use crate::paper;
use limits::*;

/// The allowed range of every parameter (inclusive), the one source of what
/// [`PlantParams::validate`] enforces and of the `min`/`max` the FMU declares.
///
/// The bounds are physical where physics gives one and generous around the paper's values; each keeps
/// every derived quantity finite (E = EI / I, G, κGA, Φ = 12 EI / (κ G A L²), EA / L, 12 EI / L³, the
/// masses, squared coordinates and muscle lengths) at every combination within the ranges, and the
/// mesh small enough for a step to stay affordable. Where a parameter must be > 0, the lower bound is
/// a positive value, as FMI 2.0's `min` is inclusive.
pub mod limits {
    /// Largest |P| of a gravitational load (N): ten times the few kN of the largest compression
    /// estimated for the lumbar spine, ten times f_max's [`MAX_F_MAX_N`] scale at most.
    pub const MAX_LOAD_N: f64 = 1e5;
    /// Largest |M| of an external moment at a vertebra (N·mm): [`MAX_LOAD_N`] at a 1 m arm, five
    /// times the column's length.
    pub const MAX_MOMENT_NMM: f64 = 1e8;
    /// Longest load ramp (s): any finite ramp is finite arithmetic (t / T clamped to [0, 1]); 1e6 s
    /// is longer than any experiment.
    pub const MAX_RAMP_TIME_S: f64 = 1e6;
    /// Largest |X|, |Z| of a reference node, |D| of a muscle origin, a radius of gyration or a
    /// deflection bound (mm): 10 m, fifty times a lumbar spine's 200 mm; squares of coordinates and
    /// muscle lengths stay far from overflow (the findings started at 1e200 mm).
    pub const MAX_LENGTH_MM: f64 = 1e4;
    /// Smallest origin distance D (mm): 1 µm; D must be > 0 so that the left and right origins differ.
    pub const MIN_ORIGIN_DISTANCE_MM: f64 = 1e-3;
    /// Shortest segment chord (mm) between a vertebra node and the node below it.
    pub const MIN_SEGMENT_LENGTH_MM: f64 = 1e-6;
    /// Young's modulus E = EI / I (N/mm²) allowed at initialisation: 1 kPa (softer than any
    /// tissue) to 10 TPa (above diamond's 1.2 TPa).
    pub const E_RANGE_N_PER_MM2: (f64, f64) = (1e-3, 1e7);
    /// Cross-sectional area A (mm²): a square of side 1 µm to one of 10 m.
    pub const AREA_RANGE_MM2: (f64, f64) = (1e-6, 1e8);
    /// Second moment of area I (mm⁴): from a 1 µm square's 1e-13 mm⁴ (rounded down) to a 10 m
    /// square's 8e14 mm⁴ (rounded up).
    pub const SECOND_MOMENT_RANGE_MM4: (f64, f64) = (1e-13, 1e15);
    /// Flexural rigidity EI (N·mm²): the extremes of E times those of I (1e-3 × 1e-13 and
    /// 1e7 × 1e15); the combination is checked through E.
    pub const EI_RANGE_NMM2: (f64, f64) = (1e-16, 1e22);
    /// Stiffness factor f (1): six decades either way of the column given by EI, A and I; the
    /// modulus f EI / I is checked against [`E_RANGE_N_PER_MM2`] as well.
    pub const STIFFNESS_FACTOR_RANGE: (f64, f64) = (1e-6, 1e6);
    /// Poisson ratio ν: thermodynamics requires -1 < ν ≤ 0.5; the lower bound is the f64 next above -1
    /// (1 + ν = 1.1e-16, so G = E / (2 (1 + ν)) stays finite).
    pub const POISSON_RATIO_RANGE: (f64, f64) = (-1.0 + f64::EPSILON / 2.0, 0.5);
    /// Timoshenko shear coefficient κ: the shear area κA is a positive part of A (κ ≤ 1); 0.01 is
    /// far below the 0.3-0.9 of real sections, and keeps Φ finite.
    pub const SHEAR_COEFFICIENT_RANGE: (f64, f64) = (1e-2, 1.0);
    /// Most elements per segment: 64 (960 dofs), the largest mesh of the plant's benchmark; the
    /// measured cost per sub-step grows with the dofs (110-290 ns per dof and sub-step), and 4096
    /// (61 440 dofs) made one step take longer than 10 s.
    pub const MAX_ELEMENTS_PER_SEGMENT: usize = 64;
    /// Largest f_max (N).
    pub const MAX_F_MAX_N: f64 = 1e4;
    /// Largest beam density (t/mm³): 100 g/cm³, four times osmium's 22.6 g/cm³.
    pub const MAX_DENSITY_T_PER_MM3: f64 = 1e-7;
    /// Largest vertebra mass (t): 1 t = 1000 kg, fifteen times the upper body the loads stand for.
    pub const MAX_VERTEBRA_MASS_T: f64 = 1.0;
    /// Largest mass-proportional damping α (1/s).
    pub const MAX_RAYLEIGH_ALPHA_PER_S: f64 = 1e6;
    /// Largest stiffness-proportional damping β (s).
    pub const MAX_RAYLEIGH_BETA_S: f64 = 1e3;
    /// Range of the largest internal sub-step (s).
    pub const MAX_SUBSTEP_RANGE_S: (f64, f64) = (1e-9, 1.0);
    /// Range of the smallest sub-step of the halving (s): at most 40 halvings from 1 s to 1e-12 s.
    pub const MIN_SUBSTEP_RANGE_S: (f64, f64) = (1e-12, 1.0);
    /// Range of the Newton residual tolerance (N): 1e-12 N is at round-off of kN loads.
    pub const NEWTON_TOLERANCE_RANGE_N: (f64, f64) = (1e-12, 1e3);
    /// Range of the Newton increment tolerance (mm).
    pub const NEWTON_INCREMENT_TOLERANCE_RANGE_MM: (f64, f64) = (1e-15, 1.0);
    /// Newton iterations per sub-step.
    pub const NEWTON_ITERATIONS_RANGE: (usize, usize) = (1, 1000);
    /// Range of the instability bound on |Z - Z_ref| (mm).
    pub const LATERAL_DEFLECTION_BOUND_RANGE_MM: (f64, f64) = (1e-6, MAX_LENGTH_MM);
}

/// The exchange (communication) step the spine system is run at by default (s): the plant's and
/// the controllers' DefaultExperiment, `systems/spine.ssd` and `spine-cosim`. 0.1 ms is under half
/// of the largest step at which the neuro-fuzzy loop converges in all five cases and both
/// exchange orders with the default (anthropometric) masses, 0.31 ms (case 1, Jacobi; measured
/// with `spine-cosim envelope`, |e| < 0.01 mm at 20 s and no co-activation): the lightly loaded
/// levels L2-L5 of case 1 move with their 1.8 kg trunk slices only, and the loop's velocity
/// feedback, held over one step, must act faster than they fall.
pub const DEFAULT_EXCHANGE_STEP_S: f64 = 1e-4;

/// Local law of the beam element.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum BeamTheory {
    /// Shear-deformable, interdependent interpolation, Φ = 12EI/(κGAL²) (default, closest to the
    /// paper's Hughes-Liu beam).
    #[default]
    Timoshenko,
    /// Shear-rigid (Φ = 0).
    EulerBernoulli,
}

/// Every parameter of the plant. `Default` is load case 1 with all decided defaults.
///
/// Units: mm, N, s, rad; mass in tonnes (t = N·s²/mm), densities in t/mm³.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    /// Gravitational load P at L1..L5 (N, index 0 = L1), acting in -X (Table 1).
    pub loads_n: [f64; 5],
    /// Duration of the linear load ramp from 0 to P (s), then held (Table 1: 0.2 s). 0 = step load.
    pub ramp_time_s: f64,
    /// Lateral distance D of the muscle origins (mm): origins at (X = 0, Z = ±D) (Table 1).
    pub origin_distance_mm: f64,
    /// Flexural rigidity EI (N·mm²), paper 1.9e6.
    pub ei_nmm2: f64,
    /// Cross-sectional area A (mm²), paper 1225. EA = E·A with E = EI / I.
    pub area_mm2: f64,
    /// Second moment of area I (mm⁴) used to get E = EI / I (default 35⁴/12, the 35 mm square).
    pub second_moment_mm4: f64,
    /// Stiffness factor f (1): Young's modulus is f · EI / I, so EI, EA and κGA are all multiplied
    /// by f (the paper's Fig. 7 perturbation, "reduced Young's modulus"). Default 1 (the paper's
    /// column). Fixed for a run: the plant builds its reference stiffness K0 (Rayleigh β) and
    /// section from it at initialisation, and a softer spine is studied from the start.
    pub stiffness_factor: f64,
    /// Poisson ratio ν, for G = E / (2 (1 + ν)) (decided 0.3).
    pub poisson_ratio: f64,
    /// Timoshenko shear coefficient κ (decided 5/6).
    pub shear_coefficient: f64,
    /// Local beam law (decided: Timoshenko).
    pub theory: BeamTheory,
    /// Elements per segment (≥ 1; paper: 1). Intermediate nodes lie on the straight chord.
    pub elements_per_segment: usize,
    /// Reference (stress-free) X of L1..L5 (mm, index 0 = L1), Table 2. S1 is at (0, 0).
    pub node_x_mm: [f64; 5],
    /// Reference (stress-free) Z of L1..L5 (mm, index 0 = L1), Table 2; also the target posture.
    pub node_z_mm: [f64; 5],
    /// Maximum muscle force f_max (N), paper 800.
    pub f_max_n: f64,
    /// Whether the passive term f_p of Eq. 4 is included (decided: off by default, model spec).
    pub passive_force: bool,
    /// Beam density (t/mm³), lumped to the nodes. Default 1.1e-9 t/mm³ (1100 kg/m³, soft tissue and
    /// bone average); the whole column weighs about 0.26 kg, so the vertebra masses dominate.
    pub density_t_per_mm3: f64,
    /// Mass moving with each vertebra node L1..L5 (t): the lumbar trunk slice around the
    /// vertebra. Default 1.8e-3 t = 1.8 kg, anthropometric: Pearsall, Reid & Livingston (1996,
    /// "Segmental inertial parameters of the human trunk as determined from computed
    /// tomography", Ann Biomed Eng 24:198-210) give the trunk slice at L1..L5 as 2.4, 2.4, 2.3,
    /// 2.6 and 2.6 % of body mass (from T1's 1.1 % to L5's 2.6 %; mean over L1..L5 2.46 %, the
    /// levels within 6 % of it, so one value for all five); 2.46 % of a 73 kg adult is 1.8 kg.
    /// The carried mass |P|/g (`carried_mass_from_loads`) comes on top. This mass, not the load,
    /// decides how fine an exchange the neuro-fuzzy loop needs in case 1, where L2-L5 carry no
    /// load (measured with `spine-cosim envelope`: at 1.8 kg the loop converges in every case and
    /// both orders up to a 0.31 ms exchange, case 1 in the Jacobi order being the binding one; at
    /// 1 kg 0.1-0.2 ms, at 0.1 kg 0.02-0.05 ms). The first defaults (50 kg, a numerical device
    /// that let the loop hold at 1 ms) are this parameter set to 0.05 with
    /// `vertebra_radius_of_gyration_mm` = 35/√6 mm.
    pub vertebra_mass_t: f64,
    /// Whether each vertebra node also carries the mass whose weight is its load, |P_i| / g
    /// (g = 9806.65 mm/s²; translations, and m r² on the rotation), i.e. the upper-body mass the
    /// paper represents by forces only. Default true: it is the physically consistent inertia of
    /// the gravity loads (case 1: 64.7 kg at L1; cases 3-5: 11.2 kg at each level), added to
    /// `vertebra_mass_t`. Extra (perturbation) loads add no mass.
    pub carried_mass_from_loads: bool,
    /// Radius of gyration about the node of the mass at each vertebra node, for frontal-plane
    /// rotation (mm): rotary inertia m·r², the carried mass included. Default 75 mm, the trunk
    /// slice's: Pearsall et al. (1996) give the moment of inertia of the T12 slice about its
    /// antero-posterior axis as 110.5 kg·cm² (the lowest level whose value we could read, as
    /// tabulated in the CusToM toolbox's thoracic model), r = 78 mm for a 1.8 kg slice; a
    /// homogeneous elliptic slab of the lumbar trunk's ~0.30 m breadth and a level's ~38 mm
    /// height gives √(0.15²/4 + 0.038²/12) m = 75 mm. The slice's centre of mass lies anterior to
    /// the vertebra, on the rotation axis, so it adds no m·d². (The first defaults' 35/√6 mm was
    /// a 35 mm block, the vertebra alone; with 1.8 kg it moves the largest converging step of case
    /// 1 from 0.31 to 0.29 ms, measured.)
    pub vertebra_radius_of_gyration_mm: f64,
    /// Mass-proportional Rayleigh damping α (1/s): C = α M + β K0 (M includes the carried mass),
    /// the passive tissue around the column referred to the pelvis. Default 50 /s, kept from the
    /// first defaults and justified rather than measured: we found no measurement of passive
    /// lateral damping per lumbar level. With the 1.8 kg slice it is a 90 N·s/m dashpot at each
    /// of L2-L5, inside the 32-2094 N·s/m Izambert et al. (2003, Eur Spine J 12:562-566) measured
    /// for human lumbar discs (axial, 5-30 Hz). It is not what lets the loop hold at the default
    /// exchange (at 0.1 ms α = 1 /s converges in cases 1, 2 and 5), but with less of it the
    /// learning sees a less-damped transient and a level stays co-activated at 20 s (weaker side
    /// above 0.005: case 4 at 10.2 /s and below, case 3 at 1.8 /s and below; at 0 /s every case,
    /// 0.009-0.10; measured with `spine-cosim envelope` at 0.1 ms, and at 20 µs for 0 /s).
    pub rayleigh_alpha_per_s: f64,
    /// Stiffness-proportional Rayleigh damping β (s), with K0 the linear stiffness in the
    /// reference shape. Default 0 (high frequencies are damped by the integrator instead).
    pub rayleigh_beta_s: f64,
    /// Spectral radius at infinity ρ∞ ∈ [0, 1] of the generalised-α integrator. 1 = no numerical
    /// dissipation (trapezoidal rule); default 0.8 damps the stiff axial modes.
    pub rho_infinity: f64,
    /// Largest internal sub-step (s); a longer `advance` is split evenly. Default 1e-3 s.
    pub max_substep_s: f64,
    /// Smallest sub-step of the halving on Newton failure (s), default 1e-6 s; below it the step
    /// fails with `NewtonFailed`.
    pub min_substep_s: f64,
    /// Newton convergence: infinity norm of the dynamic residual (N, N·mm on rotations), default
    /// 1e-7 (plus 1e-13 of the loads and muscle forces, their round-off). Where the residual
    /// cannot get there, the iteration ends when a correction from a freshly built matrix no
    /// longer halves it (round-off, detected rather than estimated).
    pub newton_tolerance_n: f64,
    /// Newton convergence, second criterion: a Newton correction with infinity norm below this
    /// (mm, rad), computed from a residual within 100 × `newton_tolerance_n`, ends the iteration
    /// without one more assembly; the corrected iterate is kept, so its error is far below the
    /// correction. Default 1e-8 mm: at steady state the loop then costs one assembly and one
    /// back-substitution per step (measured), and 1e-8 mm is 1e-5 N of shear at ~1 kN/mm.
    pub newton_increment_tolerance_mm: f64,
    /// Newton iterations allowed per sub-step before it is halved. Default 30.
    pub max_newton_iterations: usize,
    /// Instability bound: |Z - Z_ref| of any vertebra node beyond it gives `Unstable` (mm).
    /// Default 5 mm (a reporting choice): 2.5 times the 2 mm band the paper's controller keeps
    /// during learning and some 55 times the largest controlled transient (0.09 mm, case 1 ramp).
    pub lateral_deflection_bound_mm: f64,
}

impl Default for PlantParams {
    fn default() -> Self {
        PlantParams {
            loads_n: paper::TABLE1_LOADS_N[0],
            ramp_time_s: paper::TABLE1_RAMP_TIME_S,
            origin_distance_mm: paper::TABLE1_ORIGIN_DISTANCE_MM[0],
            ei_nmm2: paper::EI_NMM2,
            area_mm2: paper::AREA_MM2,
            second_moment_mm4: paper::SECOND_MOMENT_MM4,
            stiffness_factor: 1.0,
            poisson_ratio: 0.3,
            shear_coefficient: 5.0 / 6.0,
            theory: BeamTheory::Timoshenko,
            elements_per_segment: 1,
            node_x_mm: paper::TABLE2_X_MM,
            node_z_mm: paper::TABLE2_Z_MM,
            f_max_n: paper::F_MAX_N,
            passive_force: false,
            density_t_per_mm3: 1.1e-9,
            vertebra_mass_t: 1.8e-3,
            carried_mass_from_loads: true,
            vertebra_radius_of_gyration_mm: 75.0,
            rayleigh_alpha_per_s: 50.0,
            rayleigh_beta_s: 0.0,
            rho_infinity: 0.8,
            max_substep_s: 1e-3,
            min_substep_s: 1e-6,
            newton_tolerance_n: 1e-7,
            newton_increment_tolerance_mm: 1e-8,
            max_newton_iterations: 30,
            lateral_deflection_bound_mm: 5.0,
        }
    }
}

/// `v` as text: plain where that is short, in exponent form otherwise.
fn show(v: f64) -> String {
    if v == 0.0 || (1e-4..1e6).contains(&v.abs()) || !v.is_finite() {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

/// `v` in `[lo, hi]` (which also excludes NaN).
fn within(name: &str, v: f64, (lo, hi): (f64, f64)) -> Result<(), PlantError> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(PlantError::invalid_parameter(
            name,
            show(v),
            &format!("in [{}, {}]", show(lo), show(hi)),
        ))
    }
}

fn within_count(name: &str, v: usize, (lo, hi): (usize, usize)) -> Result<(), PlantError> {
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(PlantError::invalid_parameter(
            name,
            v,
            &format!("an integer in {lo}..={hi}"),
        ))
    }
}

/// A derived quantity that must be finite (and > 0 where `positive`), named with how it is formed.
fn derived(name: &str, v: f64, positive: bool) -> Result<(), PlantError> {
    if v.is_finite() && (!positive || v > 0.0) {
        Ok(())
    } else {
        let allowed = if positive {
            "finite and > 0 (a combination of parameters within their ranges that overflows)"
        } else {
            "finite (a combination of parameters within their ranges that overflows)"
        };
        Err(PlantError::invalid_parameter(name, show(v), allowed))
    }
}

impl PlantParams {
    /// Load case `n` (1..=5) of Table 1 with all decided defaults.
    pub fn case(n: u8) -> Result<Self, PlantError> {
        if !(1..=5).contains(&n) {
            return Err(PlantError::invalid_parameter("case", n, "1..=5 (Table 1)"));
        }
        let i = (n - 1) as usize;
        Ok(PlantParams {
            loads_n: paper::TABLE1_LOADS_N[i],
            origin_distance_mm: paper::TABLE1_ORIGIN_DISTANCE_MM[i],
            ..PlantParams::default()
        })
    }

    /// Checks every field against [`limits`], then the derived quantities the beam, the mesh and the
    /// masses are built from; the error names the first bad field and its allowed range.
    pub fn validate(&self) -> Result<(), PlantError> {
        for (i, &p) in self.loads_n.iter().enumerate() {
            within(&format!("loads_n[{i}]"), p, (-MAX_LOAD_N, MAX_LOAD_N))?;
        }
        within("ramp_time_s", self.ramp_time_s, (0.0, MAX_RAMP_TIME_S))?;
        within(
            "origin_distance_mm",
            self.origin_distance_mm,
            (MIN_ORIGIN_DISTANCE_MM, MAX_LENGTH_MM),
        )?;
        within("ei_nmm2", self.ei_nmm2, EI_RANGE_NMM2)?;
        within("area_mm2", self.area_mm2, AREA_RANGE_MM2)?;
        within(
            "stiffness_factor",
            self.stiffness_factor,
            STIFFNESS_FACTOR_RANGE,
        )?;
        within(
            "second_moment_mm4",
            self.second_moment_mm4,
            SECOND_MOMENT_RANGE_MM4,
        )?;
        within("poisson_ratio", self.poisson_ratio, POISSON_RATIO_RANGE)?;
        within(
            "shear_coefficient",
            self.shear_coefficient,
            SHEAR_COEFFICIENT_RANGE,
        )?;
        within_count(
            "elements_per_segment",
            self.elements_per_segment,
            (1, MAX_ELEMENTS_PER_SEGMENT),
        )?;
        for i in 0..5 {
            let span = (-MAX_LENGTH_MM, MAX_LENGTH_MM);
            within(&format!("node_x_mm[{i}]"), self.node_x_mm[i], span)?;
            within(&format!("node_z_mm[{i}]"), self.node_z_mm[i], span)?;
        }
        let shortest = self.shortest_segment_mm()?;
        within("f_max_n", self.f_max_n, (0.0, MAX_F_MAX_N))?;
        within(
            "density_t_per_mm3",
            self.density_t_per_mm3,
            (0.0, MAX_DENSITY_T_PER_MM3),
        )?;
        within(
            "vertebra_mass_t",
            self.vertebra_mass_t,
            (0.0, MAX_VERTEBRA_MASS_T),
        )?;
        within(
            "vertebra_radius_of_gyration_mm",
            self.vertebra_radius_of_gyration_mm,
            (0.0, MAX_LENGTH_MM),
        )?;
        within(
            "rayleigh_alpha_per_s",
            self.rayleigh_alpha_per_s,
            (0.0, MAX_RAYLEIGH_ALPHA_PER_S),
        )?;
        within(
            "rayleigh_beta_s",
            self.rayleigh_beta_s,
            (0.0, MAX_RAYLEIGH_BETA_S),
        )?;
        within("rho_infinity", self.rho_infinity, (0.0, 1.0))?;
        within("max_substep_s", self.max_substep_s, MAX_SUBSTEP_RANGE_S)?;
        within("min_substep_s", self.min_substep_s, MIN_SUBSTEP_RANGE_S)?;
        if self.min_substep_s > self.max_substep_s {
            return Err(PlantError::invalid_parameter(
                "min_substep_s",
                show(self.min_substep_s),
                &format!("<= max_substep_s = {}", show(self.max_substep_s)),
            ));
        }
        within(
            "newton_tolerance_n",
            self.newton_tolerance_n,
            NEWTON_TOLERANCE_RANGE_N,
        )?;
        within(
            "newton_increment_tolerance_mm",
            self.newton_increment_tolerance_mm,
            NEWTON_INCREMENT_TOLERANCE_RANGE_MM,
        )?;
        within_count(
            "max_newton_iterations",
            self.max_newton_iterations,
            NEWTON_ITERATIONS_RANGE,
        )?;
        within(
            "lateral_deflection_bound_mm",
            self.lateral_deflection_bound_mm,
            LATERAL_DEFLECTION_BOUND_RANGE_MM,
        )?;
        self.check_derived(shortest / self.elements_per_segment as f64)
    }

    /// The shortest segment chord (mm); each must be at least [`MIN_SEGMENT_LENGTH_MM`]. The lower
    /// end of segment s is level s+1, or S1 at (0, 0).
    fn shortest_segment_mm(&self) -> Result<f64, PlantError> {
        let mut shortest = f64::INFINITY;
        for s in 0..5 {
            let (xl, zl) = if s == 4 {
                (0.0, 0.0)
            } else {
                (self.node_x_mm[s + 1], self.node_z_mm[s + 1])
            };
            let len = (self.node_x_mm[s] - xl).hypot(self.node_z_mm[s] - zl);
            if len.is_nan() || len < MIN_SEGMENT_LENGTH_MM {
                return Err(PlantError::invalid_parameter(
                    &format!("node_x_mm[{s}]/node_z_mm[{s}]"),
                    format!("({}, {})", self.node_x_mm[s], self.node_z_mm[s]),
                    &format!(
                        "a node distinct from the node below it (segment length >= \
                         {MIN_SEGMENT_LENGTH_MM:e} mm)"
                    ),
                ));
            }
            shortest = shortest.min(len);
        }
        Ok(shortest)
    }

    /// The quantities built from several parameters, at the shortest element `l_mm` (mm): E within
    /// [`E_RANGE_N_PER_MM2`], and G, κGA, Φ, EA / L, 12 EI / L³ and the masses finite.
    fn check_derived(&self, l_mm: f64) -> Result<(), PlantError> {
        let e = self.youngs_modulus_n_per_mm2();
        if !(E_RANGE_N_PER_MM2.0..=E_RANGE_N_PER_MM2.1).contains(&e) {
            return Err(PlantError::invalid_parameter(
                "stiffness_factor * ei_nmm2 / second_moment_mm4",
                show(e),
                &format!(
                    "a Young's modulus E = f EI / I in [{:e}, {:e}] N/mm2 (f = {}, EI = {:e} N.mm2, I = {:e} mm4)",
                    E_RANGE_N_PER_MM2.0,
                    E_RANGE_N_PER_MM2.1,
                    show(self.stiffness_factor),
                    self.ei_nmm2,
                    self.second_moment_mm4
                ),
            ));
        }
        let g = self.shear_modulus_n_per_mm2();
        derived("shear modulus G = E / (2 (1 + poisson_ratio))", g, true)?;
        let kappa_ga = self.shear_coefficient * g * self.area_mm2;
        derived("shear rigidity kappa G A", kappa_ga, true)?;
        derived(
            "shear parameter Phi = 12 EI / (kappa G A L^2) of the shortest element",
            12.0 * self.flexural_rigidity_nmm2() / (kappa_ga * l_mm * l_mm),
            false,
        )?;
        derived(
            "axial stiffness EA / L of the shortest element",
            e * self.area_mm2 / l_mm,
            true,
        )?;
        derived(
            "bending stiffness 12 EI / L^3 of the shortest element",
            12.0 * self.flexural_rigidity_nmm2() / (l_mm * l_mm * l_mm),
            true,
        )?;
        let heaviest = self.vertebra_mass_t
            + self.loads_n.iter().fold(0.0f64, |m, p| m.max(p.abs()))
                / crate::plant::STANDARD_GRAVITY_MM_PER_S2;
        derived(
            "rotary inertia m r^2 of the heaviest vertebra",
            heaviest * self.vertebra_radius_of_gyration_mm.powi(2),
            false,
        )
    }

    /// Young's modulus E = f · EI / I (N/mm²), f the stiffness factor.
    pub fn youngs_modulus_n_per_mm2(&self) -> f64 {
        self.stiffness_factor * self.ei_nmm2 / self.second_moment_mm4
    }

    /// The column's flexural rigidity f · EI (N·mm²), f the stiffness factor.
    pub fn flexural_rigidity_nmm2(&self) -> f64 {
        self.stiffness_factor * self.ei_nmm2
    }

    /// Shear modulus G = E / (2 (1 + ν)) (N/mm²).
    pub fn shear_modulus_n_per_mm2(&self) -> f64 {
        self.youngs_modulus_n_per_mm2() / (2.0 * (1.0 + self.poisson_ratio))
    }
}

//! Time integration: the generalised-α method (Chung & Hulbert 1993) with Newton iterations on
//! the full tangent (beam material + geometric, muscle stiffness and damping, Rayleigh damping,
//! lumped mass), a banded LU with partial pivoting, and automatic sub-stepping.
//!
//! Equation of motion at the α-points (displacement-interpolated form):
//! `M a_{n+1-αm} + C0 v_{n+1-αf} = f_ext(t_{n+1-αf}) + f_muscle(u_{n+1-αf}, v_{n+1-αf}) - f_int(u_{n+1-αf})`
//! with Newmark updates for u, v, a. ρ∞ = 1 gives the non-dissipative trapezoidal rule.
//!
//! Newton reuses work: the factorised iteration matrix is kept (in the plant's workspace) across
//! iterations and steps and refreshed only when the residual stops contracting fast (modified
//! Newton with automatic refresh); convergence is always judged on the true residual, against the
//! requested tolerance, or at its round-off once a fresh matrix no longer reduces it. A refresh
//! only records where the matrix is to be built; it is assembled and factorised when a Newton
//! iteration first needs it, so a sub-step whose predictor is accepted factorises nothing (and
//! the matrix, when built, is the one an immediate refresh would have built, bit for bit).

use serde::{Deserialize, Serialize};

use crate::banded::BandMatrix;
use crate::error::PlantError;
use crate::names::{MUSCLE_NAMES, N_LEVELS, N_MUSCLES, NODE_NAMES};
use crate::plant::{HALF_BANDWIDTH, Plant, TangentRequest};

/// The most work one `advance` may do, in residual evaluations times dofs: 2e7. A step the FMU
/// admits (at most 2e6 dof-sub-steps) needs 1-4 residual evaluations per sub-step when its
/// Newton iterations converge, 8e6 at most; a step whose sub-step keeps halving (Newton failing
/// at the nominal size, succeeding at a fraction of it, failing again after doubling back) can
/// need h / `min_substep_s` sub-steps of up to `max_newton_iterations` evaluations each, and ran
/// for minutes before this bound. At the measured 110-290 ns per dof and converging sub-step
/// (about 2 evaluations), 2e7 is 1-3 s.
pub const MAX_DOF_RESIDUALS_PER_ADVANCE: f64 = 2e7;

/// Coefficients of the generalised-α method for a given ρ∞.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeneralisedAlpha {
    /// α_m = (2ρ∞ - 1)/(ρ∞ + 1).
    pub alpha_m: f64,
    /// α_f = ρ∞/(ρ∞ + 1).
    pub alpha_f: f64,
    /// γ = 1/2 - α_m + α_f.
    pub gamma: f64,
    /// β = (1 - α_m + α_f)²/4.
    pub beta: f64,
}

impl GeneralisedAlpha {
    /// The second-order accurate, unconditionally stable set for spectral radius `rho_inf`.
    pub fn new(rho_inf: f64) -> Self {
        let alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let alpha_f = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 - alpha_m + alpha_f;
        let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
        GeneralisedAlpha {
            alpha_m,
            alpha_f,
            gamma,
            beta,
        }
    }
}

/// Where the integrator's iteration matrix was last built: the α-point displacement and velocity,
/// the activations and the sub-step. Keeping this in the state (rather than only the matrix in
/// the plant's scratch storage) makes `advance` a pure function of (state, inputs, h): a restored
/// state rebuilds exactly the same matrix, so reruns are bit-identical.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NewtonMatrixKey {
    /// α-point displacement (mm, rad), n_dofs entries.
    pub displacement: Vec<f64>,
    /// α-point velocity (mm/s, rad/s), n_dofs entries.
    pub velocity: Vec<f64>,
    /// Clamped activations.
    pub activation: [f64; N_MUSCLES],
    /// Sub-step size (s).
    pub step_s: f64,
}

/// The complete simulation state: a plain value that can be cloned, compared and serialised
/// (the FMU saves and restores it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlantState {
    /// Simulated time (s).
    pub time_s: f64,
    /// Nodal displacements from the reference shape, n_dofs entries (u_x, u_z in mm, θ in rad).
    pub displacement: Vec<f64>,
    /// Nodal velocities (mm/s, rad/s).
    pub velocity: Vec<f64>,
    /// Nodal accelerations (mm/s², rad/s²), the integrator's a_n.
    pub acceleration: Vec<f64>,
    /// Whether the clamping of each muscle's activation to [0, 1] has been reported already.
    pub clamp_reported: [bool; N_MUSCLES],
    /// Where the modified-Newton iteration matrix was built (`None` = build at the next step).
    #[serde(default)]
    pub newton_matrix: Option<NewtonMatrixKey>,
}

/// Inputs held constant over one `advance` call.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantInputs {
    /// Muscle activations α in [`MUSCLE_NAMES`] order; NaN is rejected, values outside [0, 1]
    /// are clamped (and reported once per muscle).
    pub activation: [f64; N_MUSCLES],
    /// Extra load at L1..L5 (N, -X direction, added to the ramped gravity load; perturbations).
    pub extra_load_n: [f64; N_LEVELS],
    /// External moment at L1..L5 (N·mm, + from +X toward +Z, the sense of θ; perturbations).
    #[serde(default)]
    pub extra_moment_nmm: [f64; N_LEVELS],
}

impl PlantInputs {
    /// The perturbation loads of these inputs.
    pub fn extra_loads(&self) -> ExtraLoads {
        ExtraLoads {
            force_n: self.extra_load_n,
            moment_nmm: self.extra_moment_nmm,
        }
    }
}

/// External perturbation loads at the vertebra nodes, beside the ramped gravity loads.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ExtraLoads {
    /// Force at L1..L5 (N, -X direction, added to the gravity load; no carried mass).
    pub force_n: [f64; N_LEVELS],
    /// Moment at L1..L5 (N·mm, + from +X toward +Z, the sense of θ).
    pub moment_nmm: [f64; N_LEVELS],
}

impl ExtraLoads {
    /// No perturbation.
    pub const NONE: ExtraLoads = ExtraLoads {
        force_n: [0.0; N_LEVELS],
        moment_nmm: [0.0; N_LEVELS],
    };
}

/// What one `advance` call did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepReport {
    /// Number of internal sub-steps taken.
    pub substeps: usize,
    /// Total Newton iterations (linear solves) over all sub-steps.
    pub newton_iterations: usize,
    /// Residual evaluations over all sub-steps (each is one assembly of the forces).
    pub residual_evaluations: usize,
    /// Iteration-matrix assemblies and factorisations (modified Newton refreshes).
    pub tangent_updates: usize,
    /// Warnings, e.g. the first clamping of a muscle's activation.
    pub warnings: Vec<String>,
}

/// Preallocated scratch storage of the integrator (one per plant, behind its mutex).
#[derive(Debug, Clone)]
pub(crate) struct Workspace {
    un: Vec<f64>,
    vn: Vec<f64>,
    an: Vec<f64>,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    ua: Vec<f64>,
    va: Vec<f64>,
    r: Vec<f64>,
    cv: Vec<f64>,
    jac: BandMatrix,
    /// Whether `key_*` name the iteration matrix to use (and it was not found singular).
    key_valid: bool,
    /// Whether `jac` holds the factorisation of the matrix at `key_*` (else it is still to be
    /// built there, when an iteration first needs it).
    factorised: bool,
    key_u: Vec<f64>,
    key_v: Vec<f64>,
    key_act: [f64; N_MUSCLES],
    key_h: f64,
}

impl Workspace {
    pub(crate) fn new(n: usize) -> Self {
        Workspace {
            un: vec![0.0; n],
            vn: vec![0.0; n],
            an: vec![0.0; n],
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            ua: vec![0.0; n],
            va: vec![0.0; n],
            r: vec![0.0; n],
            cv: vec![0.0; n],
            jac: BandMatrix::new(n, HALF_BANDWIDTH, HALF_BANDWIDTH),
            key_valid: false,
            factorised: false,
            key_u: vec![0.0; n],
            key_v: vec![0.0; n],
            key_act: [0.0; N_MUSCLES],
            key_h: 0.0,
        }
    }

    /// Whether the held matrix was built at `key` (bitwise).
    fn matches(&self, key: &NewtonMatrixKey) -> bool {
        // Branch-free over the whole (short) vectors.
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len()
                && a.iter()
                    .zip(b)
                    .fold(true, |ok, (x, y)| ok & (x.to_bits() == y.to_bits()))
        };
        self.key_valid
            && self.key_h.to_bits() == key.step_s.to_bits()
            && same(&self.key_act, &key.activation)
            && same(&self.key_u, &key.displacement)
            && same(&self.key_v, &key.velocity)
    }

    /// Makes the current iterate (ua, va) with `act` and `h` the key of the iteration matrix,
    /// to be built there when an iteration first needs it.
    fn defer_matrix_here(&mut self, act: &[f64; N_MUSCLES], h: f64) {
        self.key_u.copy_from_slice(&self.ua);
        self.key_v.copy_from_slice(&self.va);
        self.key_act = *act;
        self.key_h = h;
        self.key_valid = true;
        self.factorised = false;
    }

    /// Whether the key is the current iterate (ua, va) with `act` and `h` (bitwise).
    fn key_is_current(&self, act: &[f64; N_MUSCLES], h: f64) -> bool {
        let same = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .fold(true, |ok, (x, y)| ok & (x.to_bits() == y.to_bits()))
        };
        self.key_h.to_bits() == h.to_bits()
            && same(&self.key_act, act)
            && same(&self.key_u, &self.ua)
            && same(&self.key_v, &self.va)
    }

    /// Whether the held matrix is usable for a sub-step of size h.
    fn usable_for(&self, h: f64) -> bool {
        self.key_valid && self.key_h == h
    }
}

/// Why a sub-step failed (internal).
enum StepFailure {
    Newton { residual: f64 },
    Unstable { level: usize, deflection: f64 },
}

/// Newmark kinematics of the iterate `u` from the step's start (u_n, v_n, a_n): a, v and the
/// α-point values uα, vα. The vectors are separate parameters (not fields of a struct) so that
/// the compiler knows they do not overlap and runs the loop without aliasing checks.
#[allow(clippy::too_many_arguments)]
#[inline]
fn newmark_kinematics(
    un: &[f64],
    vn: &[f64],
    an: &[f64],
    u: &[f64],
    a: &mut [f64],
    v: &mut [f64],
    ua: &mut [f64],
    va: &mut [f64],
    coefficients: (f64, f64, f64, f64),
) {
    let (h, af, g, b) = coefficients;
    let bh2 = b * h * h;
    let (ca, cg, cf) = (0.5 / b - 1.0, 1.0 - g, 1.0 - af);
    let n = u.len();
    let (un, vn, an) = (&un[..n], &vn[..n], &an[..n]);
    let (a, v, ua, va) = (&mut a[..n], &mut v[..n], &mut ua[..n], &mut va[..n]);
    for i in 0..n {
        a[i] = (u[i] - un[i] - h * vn[i]) / bh2 - ca * an[i];
        v[i] = vn[i] + h * (cg * an[i] + g * a[i]);
        ua[i] = cf * u[i] + af * un[i];
        va[i] = cf * v[i] + af * vn[i];
    }
}

// The loops over the dof vectors below take each vector as a parameter of its own: the compiler
// then knows they do not overlap and runs them without aliasing checks.

/// The predictor with the same acceleration: u = u_n + h v_n + h²/2 a_n.
#[inline]
fn predict(u: &mut [f64], un: &[f64], vn: &[f64], an: &[f64], h: f64) {
    let hh = 0.5 * h * h;
    let n = u.len();
    let (un, vn, an) = (&un[..n], &vn[..n], &an[..n]);
    for i in 0..n {
        u[i] = un[i] + h * vn[i] + hh * an[i];
    }
}

/// x += dx.
#[inline]
fn add_assign(x: &mut [f64], dx: &[f64]) {
    for (x, dx) in x.iter_mut().zip(dx) {
        *x += dx;
    }
}

/// The mass-proportional damping force C0 v = α M v (diagonal M).
#[inline]
fn diagonal_damping_force(cv: &mut [f64], mass: &[f64], v: &[f64], alpha_per_s: f64) {
    let n = cv.len();
    let (mass, v) = (&mass[..n], &v[..n]);
    for i in 0..n {
        cv[i] = alpha_per_s * mass[i] * v[i];
    }
}

/// r -= C0 v_α + M a_α with a_α = (1 - α_m) a + α_m a_n.
#[inline]
fn subtract_damping_and_inertia(
    r: &mut [f64],
    cv: &[f64],
    mass: &[f64],
    a: &[f64],
    an: &[f64],
    am: f64,
) {
    let cm = 1.0 - am;
    let n = r.len();
    let (cv, mass, a, an) = (&cv[..n], &mass[..n], &a[..n], &an[..n]);
    for i in 0..n {
        let a_alpha = cm * a[i] + am * an[i];
        r[i] -= cv[i] + mass[i] * a_alpha;
    }
}

/// max |x_i| (NaN entries are skipped, as `f64::max` skips them; 0 for an empty slice).
fn inf_norm(x: &[f64]) -> f64 {
    // |x_i| >= +0 and m >= +0, so "the larger, or m" is `m.max(|x_i|)` bit for bit, NaN
    // included, in one comparison. A maximum selects one of its operands, so it does not depend
    // on the grouping: four running maxima (of every fourth entry) break the chain of dependent
    // comparisons and give the same value.
    #[inline(always)]
    fn larger(m: f64, v: f64) -> f64 {
        let a = v.abs();
        if a > m { a } else { m }
    }
    let mut lanes = [0.0f64; 4];
    let mut chunks = x.chunks_exact(4);
    for c in &mut chunks {
        for k in 0..4 {
            lanes[k] = larger(lanes[k], c[k]);
        }
    }
    let tail = chunks.remainder().iter().fold(0.0f64, |m, &v| larger(m, v));
    let [a, b, c, d] = lanes;
    larger(larger(larger(larger(tail, a), b), c), d)
}

/// Whether every entry is finite.
fn all_finite(x: &[f64]) -> bool {
    // No early exit: the whole (short) slice in one branch-free pass.
    x.iter().fold(true, |ok, v| ok & v.is_finite())
}

impl Plant {
    /// The state at rest in the stress-free reference (Table 2) shape at t = 0.
    pub fn initial_state(&self) -> PlantState {
        let n = self.n_dofs();
        PlantState {
            time_s: 0.0,
            displacement: vec![0.0; n],
            velocity: vec![0.0; n],
            acceleration: vec![0.0; n],
            clamp_reported: [false; N_MUSCLES],
            newton_matrix: None,
        }
    }

    /// Checks a state's shape and values.
    fn check_state(&self, state: &PlantState) -> Result<(), PlantError> {
        let n = self.n_dofs();
        for (name, v) in [
            ("state.displacement", &state.displacement),
            ("state.velocity", &state.velocity),
            ("state.acceleration", &state.acceleration),
        ] {
            if v.len() != n {
                return Err(PlantError::invalid_input(
                    &format!("{name}.len()"),
                    v.len(),
                    &format!("n_dofs = {n} for this plant"),
                ));
            }
            if !all_finite(v) {
                let x = v.iter().find(|x| !x.is_finite()).unwrap_or(&f64::NAN);
                return Err(PlantError::invalid_input(name, x, "finite entries"));
            }
        }
        if !state.time_s.is_finite() {
            return Err(PlantError::invalid_input(
                "state.time_s",
                state.time_s,
                "a finite time",
            ));
        }
        Ok(())
    }

    /// Activations clamped to [0, 1]; NaN is an error. Returns the clamped values and which
    /// muscles were clamped.
    pub(crate) fn clamp_activations(
        inputs: &PlantInputs,
    ) -> Result<([f64; N_MUSCLES], [bool; N_MUSCLES]), PlantError> {
        let mut act = [0.0; N_MUSCLES];
        let mut clamped = [false; N_MUSCLES];
        for m in 0..N_MUSCLES {
            let a = inputs.activation[m];
            if a.is_nan() {
                return Err(PlantError::invalid_input(
                    &format!("activation[{m}] ({})", MUSCLE_NAMES[m]),
                    a,
                    "a number in [0, 1] (values outside are clamped)",
                ));
            }
            act[m] = a.clamp(0.0, 1.0);
            clamped[m] = act[m] != a;
        }
        Ok((act, clamped))
    }

    /// Advances `state` by `h_s` seconds with `inputs` held constant, in internal sub-steps of at
    /// most `max_substep_s`, halved on Newton failure down to `min_substep_s`. On error the state
    /// is left unchanged. Errors: `InvalidInput` (NaN activation or load, bad step size or state),
    /// `Unstable` (a vertebra node's lateral deflection beyond the bound), `NewtonFailed`.
    pub fn advance(
        &self,
        state: &mut PlantState,
        inputs: &PlantInputs,
        h_s: f64,
    ) -> Result<StepReport, PlantError> {
        Self::check_step(inputs, h_s)?;
        let (act, clamped) = Self::clamp_activations(inputs)?;
        self.check_state(state)?;
        let mut report = StepReport {
            warnings: Self::first_clamp_warnings(inputs, &clamped, &state.clamp_reported),
            ..StepReport::default()
        };
        if h_s > 0.0 {
            self.with_workspace(|ws| {
                self.load_state(ws, state, &mut report);
                self.integrate(
                    ws,
                    &act,
                    &inputs.extra_loads(),
                    state.time_s,
                    h_s,
                    &mut report,
                )?;
                Self::store_state(ws, state, h_s);
                Ok::<(), PlantError>(())
            })?;
        }
        for m in 0..N_MUSCLES {
            state.clamp_reported[m] |= clamped[m];
        }
        Ok(report)
    }

    /// Checks the step size and the extra loads of one `advance` call.
    fn check_step(inputs: &PlantInputs, h_s: f64) -> Result<(), PlantError> {
        if !(h_s.is_finite() && h_s >= 0.0) {
            return Err(PlantError::invalid_input(
                "h_s",
                h_s,
                "a finite step size >= 0 s",
            ));
        }
        for (i, &p) in inputs.extra_load_n.iter().enumerate() {
            if !p.is_finite() {
                return Err(PlantError::invalid_input(
                    &format!("extra_load_n[{i}] ({})", NODE_NAMES[i]),
                    p,
                    "a finite load (N)",
                ));
            }
        }
        for (i, &m) in inputs.extra_moment_nmm.iter().enumerate() {
            if !m.is_finite() {
                return Err(PlantError::invalid_input(
                    &format!("extra_moment_nmm[{i}] ({})", NODE_NAMES[i]),
                    m,
                    "a finite moment (N.mm)",
                ));
            }
        }
        Ok(())
    }

    /// One warning per muscle whose activation is clamped now and was not reported before.
    fn first_clamp_warnings(
        inputs: &PlantInputs,
        clamped: &[bool; N_MUSCLES],
        reported: &[bool; N_MUSCLES],
    ) -> Vec<String> {
        (0..N_MUSCLES)
            .filter(|&m| clamped[m] && !reported[m])
            .map(|m| {
                format!(
                    "activation of {} = {} clamped to [0, 1] (reported once)",
                    MUSCLE_NAMES[m], inputs.activation[m]
                )
            })
            .collect()
    }

    /// Runs `f` on the plant's scratch storage, or on a private one when another thread is
    /// stepping with this plant (or a panic poisoned the lock).
    fn with_workspace<R>(&self, f: impl FnOnce(&mut Workspace) -> R) -> R {
        match self.workspace.try_lock() {
            Ok(mut guard) => f(&mut guard),
            Err(_) => f(&mut Workspace::new(self.n_dofs())),
        }
    }

    /// Copies the state's u, v, a into the workspace and makes its iteration matrix the one the
    /// state's key names: kept if it was built there, rebuilt otherwise, none without a key.
    fn load_state(&self, ws: &mut Workspace, state: &PlantState, report: &mut StepReport) {
        ws.un.copy_from_slice(&state.displacement);
        ws.vn.copy_from_slice(&state.velocity);
        ws.an.copy_from_slice(&state.acceleration);
        match &state.newton_matrix {
            Some(key)
                if key.displacement.len() == self.n_dofs()
                    && key.velocity.len() == self.n_dofs()
                    && key.step_s > 0.0 =>
            {
                if !ws.matches(key) {
                    self.rebuild_matrix(ws, key);
                    report.tangent_updates += 1;
                }
            }
            _ => {
                ws.key_valid = false;
                ws.factorised = false;
            }
        }
    }

    /// Integrates the workspace's (un, vn, an) from `t0_s` over `h_s` seconds in sub-steps of
    /// at most `max_substep_s`: a failed Newton iteration halves the sub-step (an error below
    /// `min_substep_s`), and each success doubles it back toward the nominal size. The work is
    /// bounded: more than [`MAX_DOF_RESIDUALS_PER_ADVANCE`] residual evaluations times dofs is an
    /// error.
    fn integrate(
        &self,
        ws: &mut Workspace,
        act: &[f64; N_MUSCLES],
        extra: &ExtraLoads,
        t0_s: f64,
        h_s: f64,
        report: &mut StepReport,
    ) -> Result<(), PlantError> {
        let p = &self.params;
        let n_sub = (h_s / p.max_substep_s - 1e-9).ceil().max(1.0);
        let dt_nom = h_s / n_sub;
        let t_end = t0_s + h_s;
        let mut t = t0_s;
        let mut dt = dt_nom;
        let ref_force: f64 = p.loads_n.iter().map(|x| x.abs()).sum::<f64>()
            + extra.force_n.iter().map(|x| x.abs()).sum::<f64>()
            + extra.moment_nmm.iter().map(|x| x.abs()).sum::<f64>()
            + p.f_max_n
                * (1.5 * act.iter().sum::<f64>() + if p.passive_force { 10.0 } else { 0.0 });
        // Converged at the requested tolerance, with the loads' and muscle forces' round-off.
        let tol = p.newton_tolerance_n + 1e-13 * ref_force;
        loop {
            let remaining = t_end - t;
            if remaining <= 1e-12 * dt_nom {
                return Ok(());
            }
            let mut dt_try = dt.min(remaining);
            if remaining - dt_try < 1e-9 * dt_nom {
                dt_try = remaining;
            }
            let work = report.residual_evaluations as f64 * self.n_dofs() as f64;
            if work > MAX_DOF_RESIDUALS_PER_ADVANCE {
                return Err(PlantError::WorkLimit {
                    time_s: t,
                    step_s: h_s,
                    residual_evaluations: report.residual_evaluations,
                    dofs: self.n_dofs(),
                    substep_s: dt_try,
                });
            }
            match self.substep(ws, act, extra, t, dt_try, tol, report) {
                Ok(()) => {
                    t += dt_try;
                    report.substeps += 1;
                    std::mem::swap(&mut ws.un, &mut ws.u);
                    std::mem::swap(&mut ws.vn, &mut ws.v);
                    std::mem::swap(&mut ws.an, &mut ws.a);
                    if dt < dt_nom {
                        dt = (2.0 * dt).min(dt_nom);
                    }
                }
                Err(StepFailure::Unstable { level, deflection }) => {
                    return Err(PlantError::Unstable {
                        time_s: t + dt_try,
                        node: NODE_NAMES[level].to_string(),
                        deflection_mm: deflection,
                    });
                }
                Err(StepFailure::Newton { residual }) => {
                    let half = 0.5 * dt_try;
                    if half < p.min_substep_s {
                        return Err(PlantError::NewtonFailed {
                            time_s: t,
                            substep_s: dt_try,
                            residual_n: residual,
                        });
                    }
                    dt = half;
                }
            }
        }
    }

    /// Writes the integrated (un, vn, an) back into `state`, `h_s` later, with the key of the
    /// iteration matrix the workspace now holds (reusing the key's vectors when they fit).
    fn store_state(ws: &Workspace, state: &mut PlantState, h_s: f64) {
        state.displacement.copy_from_slice(&ws.un);
        state.velocity.copy_from_slice(&ws.vn);
        state.acceleration.copy_from_slice(&ws.an);
        state.time_s += h_s;
        if !ws.key_valid {
            state.newton_matrix = None;
            return;
        }
        match &mut state.newton_matrix {
            Some(k)
                if k.displacement.len() == ws.key_u.len() && k.velocity.len() == ws.key_v.len() =>
            {
                k.displacement.copy_from_slice(&ws.key_u);
                k.velocity.copy_from_slice(&ws.key_v);
                k.activation = ws.key_act;
                k.step_s = ws.key_h;
            }
            slot => {
                *slot = Some(NewtonMatrixKey {
                    displacement: ws.key_u.clone(),
                    velocity: ws.key_v.clone(),
                    activation: ws.key_act,
                    step_s: ws.key_h,
                })
            }
        }
    }

    /// One generalised-α step of size `h` from (ws.un, ws.vn, ws.an) at time `t` into
    /// (ws.u, ws.v, ws.a), converged at the residual tolerance `tol` (N).
    fn substep(
        &self,
        ws: &mut Workspace,
        act: &[f64; N_MUSCLES],
        extra: &ExtraLoads,
        t: f64,
        h: f64,
        tol: f64,
        report: &mut StepReport,
    ) -> Result<(), StepFailure> {
        let GeneralisedAlpha {
            alpha_f: af,
            gamma: g,
            beta: b,
            ..
        } = self.integrator;
        let p = &self.params;
        let t_alpha = t + (1.0 - af) * h;
        let bh2 = b * h * h;
        // Predictor: same acceleration.
        predict(&mut ws.u, &ws.un, &ws.vn, &ws.an, h);
        // Coarse bound of the residual's round-off: the inertia term m a, formed from
        // (u - u_n - h v_n)/βh², with the largest lumped mass and (1 mm + |u|), at 1e-14 relative.
        let inertia_round_off = 1e-14 * self.max_mass / bh2;
        let mut prev_norm = f64::INFINITY;
        let mut last_solve_fresh = false;
        let mut stale_iters = 0usize;
        for it in 0..=p.max_newton_iterations {
            // Kinematics of the iterate and α-point quantities.
            Self::kinematics(ws, h, af, g, b);
            let refresh = !ws.usable_for(h) || stale_iters >= 6;
            self.residual(ws, act, extra, t_alpha, false, h);
            report.residual_evaluations += 1;
            if refresh {
                ws.defer_matrix_here(act, h);
            }
            let norm = inf_norm(&ws.r);
            if !norm.is_finite() {
                return Err(StepFailure::Newton { residual: norm });
            }
            // The predictor is accepted at `tol`. Once iterating, go on to tol/10 (one cheap
            // modified-Newton iteration, usually) so that the next steps start below `tol` and
            // need no iteration at all; accept at `tol` when the iterates stagnate.
            let target = if it == 0 { tol } else { 0.1 * tol };
            let stagnating = norm > 0.5 * prev_norm || it == p.max_newton_iterations;
            // Below the round-off of its terms the residual cannot go: a correction from a matrix
            // built at the previous iterate that no longer halves it means the iterate is there,
            // and it is accepted if within the bound of that round-off. The round-off is detected,
            // not added to `tol`: a bound sized for the largest mass (a rotary inertia, in
            // t·mm²) and a 1 mm motion, added to every dof's tolerance, would let a small
            // vibration's residual do work comparable to its energy.
            let at_round_off = last_solve_fresh
                && stagnating
                && norm <= tol + inertia_round_off * (1.0 + inf_norm(&ws.u));
            if norm <= target || (norm <= tol && stagnating) || at_round_off {
                return self.check_deflection(ws);
            }
            if it == p.max_newton_iterations {
                return Err(StepFailure::Newton { residual: norm });
            }
            last_solve_fresh = refresh;
            if !refresh && norm > 0.25 * prev_norm {
                // Stale matrix contracting too slowly: rebuild at this iterate.
                ws.defer_matrix_here(act, h);
                stale_iters = 0;
                last_solve_fresh = true;
            } else if !refresh {
                stale_iters += 1;
            } else {
                stale_iters = 0;
            }
            if !ws.factorised {
                self.factorise_deferred(ws, act, extra, t_alpha, h, report);
            }
            if !ws.usable_for(h) {
                return Err(StepFailure::Newton { residual: norm });
            }
            prev_norm = norm;
            ws.jac.solve(&mut ws.r);
            report.newton_iterations += 1;
            add_assign(&mut ws.u, &ws.r);
            // Increment criterion: a correction below `newton_increment_tolerance_mm` from a
            // residual already near the tolerance ends the iteration without another assembly.
            if norm <= 100.0 * tol && inf_norm(&ws.r) <= p.newton_increment_tolerance_mm {
                Self::kinematics(ws, h, af, g, b);
                return self.check_deflection(ws);
            }
        }
        Err(StepFailure::Newton {
            residual: prev_norm,
        })
    }

    /// Builds the deferred iteration matrix (`key_*`, not yet factorised) before an iteration
    /// uses it, leaving ws.r the residual at the current iterate. At the current iterate (the
    /// refresh of this iteration) one assembly with the tangent recomputes the same residual;
    /// at an earlier point (a key carried over from a sub-step that needed no iteration) the
    /// matrix is rebuilt there and the current residual assembled again. A singular matrix at an
    /// earlier point is replaced by one at the current iterate, as an immediate refresh there.
    fn factorise_deferred(
        &self,
        ws: &mut Workspace,
        act: &[f64; N_MUSCLES],
        extra: &ExtraLoads,
        t_alpha: f64,
        h: f64,
        report: &mut StepReport,
    ) {
        if ws.key_is_current(act, h) {
            self.residual(ws, act, extra, t_alpha, true, h);
            report.residual_evaluations += 1;
            report.tangent_updates += 1;
            return;
        }
        ws.ua.copy_from_slice(&ws.key_u);
        ws.va.copy_from_slice(&ws.key_v);
        let (key_act, key_h) = (ws.key_act, ws.key_h);
        self.residual(ws, &key_act, &ExtraLoads::NONE, 0.0, true, key_h);
        report.residual_evaluations += 1;
        report.tangent_updates += 1;
        let GeneralisedAlpha {
            alpha_f: af,
            gamma: g,
            beta: b,
            ..
        } = self.integrator;
        Self::kinematics(ws, h, af, g, b);
        let tangent = !ws.key_valid;
        self.residual(ws, act, extra, t_alpha, tangent, h);
        report.residual_evaluations += 1;
        report.tangent_updates += tangent as usize;
    }

    /// Rebuilds the iteration matrix at a stored key (the residual computed on the way is
    /// discarded). Same arithmetic as when the key was made, so the same matrix, bit for bit.
    fn rebuild_matrix(&self, ws: &mut Workspace, key: &NewtonMatrixKey) {
        ws.ua.copy_from_slice(&key.displacement);
        ws.va.copy_from_slice(&key.velocity);
        self.residual(
            ws,
            &key.activation,
            &ExtraLoads::NONE,
            0.0,
            true,
            key.step_s,
        );
    }

    /// Newmark kinematics of the iterate ws.u: a, v and the α-point values ua, va.
    #[inline]
    fn kinematics(ws: &mut Workspace, h: f64, af: f64, g: f64, b: f64) {
        newmark_kinematics(
            &ws.un,
            &ws.vn,
            &ws.an,
            &ws.u,
            &mut ws.a,
            &mut ws.v,
            &mut ws.ua,
            &mut ws.va,
            (h, af, g, b),
        );
    }

    /// Dynamic residual R = f_net(uα, vα) - C0 vα - M aα into ws.r; with `tangent`, also the
    /// factorised iteration matrix -∂R/∂u_{n+1} into ws.jac, built at (ws.ua, ws.va, act, h),
    /// which become the key (invalid if the matrix is singular).
    fn residual(
        &self,
        ws: &mut Workspace,
        act: &[f64; N_MUSCLES],
        extra: &ExtraLoads,
        t_alpha: f64,
        tangent: bool,
        h: f64,
    ) {
        let GeneralisedAlpha {
            alpha_m: am,
            alpha_f: af,
            gamma: g,
            beta: b,
        } = self.integrator;
        let n = self.n_dofs();
        if tangent {
            ws.jac.clear();
            let kc = 1.0 - af;
            let cc = (1.0 - af) * g / (b * h);
            let mc = (1.0 - am) / (b * h * h);
            self.assemble(
                &ws.ua,
                Some(&ws.va),
                act,
                t_alpha,
                extra,
                &mut ws.r,
                Some(TangentRequest {
                    sink: &mut ws.jac,
                    stiffness_scale: kc,
                    damping_scale: cc,
                }),
            );
            ws.jac.add_scaled(cc, &self.damping0);
            for i in 0..n {
                ws.jac.add(i, i, mc * self.mass[i]);
            }
            ws.key_valid = ws.jac.factor();
            ws.factorised = true;
            ws.key_u.copy_from_slice(&ws.ua);
            ws.key_v.copy_from_slice(&ws.va);
            ws.key_act = *act;
            ws.key_h = h;
        } else {
            self.assemble::<BandMatrix>(&ws.ua, Some(&ws.va), act, t_alpha, extra, &mut ws.r, None);
        }
        if self.damping_is_diagonal {
            diagonal_damping_force(
                &mut ws.cv,
                &self.mass,
                &ws.va,
                self.params.rayleigh_alpha_per_s,
            );
        } else {
            self.damping0.mul_vec(&ws.va, &mut ws.cv);
        }
        subtract_damping_and_inertia(&mut ws.r, &ws.cv, &self.mass, &ws.a, &ws.an, am);
    }

    /// The instability check on the converged (ws.u) state.
    fn check_deflection(&self, ws: &Workspace) -> Result<(), StepFailure> {
        let mut worst = (0usize, 0.0f64);
        for level in 0..N_LEVELS {
            let dz = ws.u[self.vertebra_dof[level] + 1];
            if dz.abs() > worst.1.abs() {
                worst = (level, dz);
            }
        }
        if worst.1.abs() > self.params.lateral_deflection_bound_mm {
            return Err(StepFailure::Unstable {
                level: worst.0,
                deflection: worst.1,
            });
        }
        if !(all_finite(&ws.u) && all_finite(&ws.v)) {
            return Err(StepFailure::Newton { residual: f64::NAN });
        }
        Ok(())
    }
}

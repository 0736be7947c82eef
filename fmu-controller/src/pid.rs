//! A conventional controller on the same ports: one PID loop per level driving its left or right muscle.
//!
//! Per level: e = Z_target − Z (mm), ė = −Ż (mm/s), u = Kp e + Ki ∫e + Kd ė (1). u > 0 asks to move the
//! node toward +Z, which the `_right` muscle does (origin at Z = +D): α_right = clip(u, 0, 1),
//! α_left = clip(−u, 0, 1), so the pair never co-activates. Anti-windup by conditional integration: while
//! |u| ≥ 1 (one muscle saturated) and e would drive u further out, ∫e is frozen.
//!
//! Pre-activation: the integrator starts preloaded, ∫e(0) = u₀ / Ki with u₀ = α₀_right − α₀_left, so
//! that on target at rest the first activations are the initial ones. The pair never co-activates,
//! so at most one muscle of a level may start active, and a level that starts active needs Ki > 0.

use crate::controller::Controller;
use crate::error::ControllerError;
use crate::measurement::{Measurement, validate_step};
use crate::names::{LEVEL_NAMES, MUSCLE_NAMES, N_LEVELS, TABLE2_TARGET_Z_MM};
use crate::parameters::{Parameter, Parameters, real};
use crate::units::{PER_MM, PER_MM_S, S_PER_MM};
use fmi_export::units;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Gains and targets of the five PID loops (index 0 = L1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PidParams {
    /// Target Z of L1..L5 (mm); default Table 2.
    pub target_z_mm: [f64; 5],
    /// Proportional gains Kp (1/mm).
    pub kp_per_mm: [f64; 5],
    /// Integral gains Ki (1/(mm·s)).
    pub ki_per_mm_s: [f64; 5],
    /// Derivative gains Kd (s/mm).
    pub kd_s_per_mm: [f64; 5],
    /// Pre-activation: the activation each muscle starts at (1, in [0, 1],
    /// [`crate::names::MUSCLE_NAMES`] order), by the integrator's initial value. Default 0 for all
    /// (zero integrals, as the paper's controller starts from zero activation); the report's
    /// envelope sweeps it beside the neuro-fuzzy controller's.
    #[serde(default)]
    pub initial_activation: [f64; 10],
}

impl Default for PidParams {
    fn default() -> Self {
        PidParams {
            target_z_mm: TABLE2_TARGET_Z_MM,
            kp_per_mm: [0.5, 0.1, 0.1, 0.1, 0.1],
            ki_per_mm_s: [2.0; 5],
            kd_s_per_mm: [0.001; 5],
            initial_activation: [0.0; 10],
        }
    }
}

impl PidParams {
    /// The initial command u₀ = α₀_right − α₀_left of each level (1).
    fn initial_commands(&self) -> [f64; 5] {
        std::array::from_fn(|l| self.initial_activation[2 * l + 1] - self.initial_activation[2 * l])
    }

    /// Checks the ranges and what the pre-activation needs: one side per level, Ki > 0 there.
    fn check(&self) -> Result<(), ControllerError> {
        self.validate()?;
        for (l, u0) in self.initial_commands().iter().enumerate() {
            let (left, right) = (
                self.initial_activation[2 * l],
                self.initial_activation[2 * l + 1],
            );
            if left > 0.0 && right > 0.0 {
                return Err(ControllerError::InvalidParameter {
                    name: format!("controller.{}.initial_activation", MUSCLE_NAMES[2 * l + 1]),
                    value: right.to_string(),
                    allowed: format!(
                        "0 while controller.{}.initial_activation = {left} (the PID drives one muscle of a \
                         level, never both)",
                        MUSCLE_NAMES[2 * l]
                    ),
                });
            }
            if *u0 != 0.0 && self.ki_per_mm_s[l] <= 0.0 {
                return Err(ControllerError::InvalidParameter {
                    name: format!("pid.{}.ki", LEVEL_NAMES[l]),
                    value: self.ki_per_mm_s[l].to_string(),
                    allowed: format!(
                        "> 0 while a muscle of {} starts active (the pre-activation is the integrator's \
                         initial value)",
                        LEVEL_NAMES[l]
                    ),
                });
            }
        }
        Ok(())
    }
}

const TARGET_DOC: &str =
    "target lateral coordinate Z of the node (decided: Table 2, the paper's target posture)";
const KP_DOC: &str = "proportional gain Kp of the level's PID loop, activation per mm of error";
const KI_DOC: &str =
    "integral gain Ki of the level's PID loop, activation per mm.s of error integral";
const KD_DOC: &str =
    "derivative gain Kd of the level's PID loop, activation per mm/s of error rate";
const INITIAL_ACTIVATION_DOC: &str = "pre-activation: the activation the muscle starts at, by the integrator's initial value int(e)(0) = (a_right - a_left) / Ki (one muscle of a level at most, Ki > 0 there); fixed, default 0 (zero integrals)";

/// Range of every gain (its unit per entry).
const GAIN_RANGE: (f64, f64) = (0.0, 1.0e4);

fn table() -> Vec<Parameter<PidParams>> {
    type P = PidParams;
    let levels = || LEVEL_NAMES.iter().enumerate();
    let mut t = Vec::new();
    for (l, node) in levels() {
        t.push(real!(
            P,
            format!("target.{node}.z"),
            units::MM,
            (-100.0, 100.0),
            TARGET_DOC,
            |p| p.target_z_mm[l]
        ));
    }
    for (l, node) in levels() {
        t.push(real!(
            P,
            format!("pid.{node}.kp"),
            PER_MM,
            GAIN_RANGE,
            KP_DOC,
            |p| p.kp_per_mm[l]
        ));
    }
    for (l, node) in levels() {
        t.push(real!(
            P,
            format!("pid.{node}.ki"),
            PER_MM_S,
            GAIN_RANGE,
            KI_DOC,
            |p| p.ki_per_mm_s[l]
        ));
    }
    for (l, node) in levels() {
        t.push(real!(
            P,
            format!("pid.{node}.kd"),
            S_PER_MM,
            GAIN_RANGE,
            KD_DOC,
            |p| p.kd_s_per_mm[l]
        ));
    }
    for (muscle, name) in MUSCLE_NAMES.iter().enumerate() {
        t.push(
            real!(
                P,
                format!("controller.{name}.initial_activation"),
                units::ONE,
                (0.0, 1.0),
                INITIAL_ACTIVATION_DOC,
                |p| p.initial_activation[muscle]
            )
            .fixed(),
        );
    }
    t
}

impl Parameters for PidParams {
    fn table() -> &'static [Parameter<Self>] {
        static TABLE: OnceLock<Vec<Parameter<PidParams>>> = OnceLock::new();
        TABLE.get_or_init(table)
    }
}

/// The PID loops' state; serialisable by value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PidState {
    /// ∫e of L1..L5 (mm·s).
    pub error_integral_mm_s: [f64; 5],
}

impl PidState {
    /// The initial state of loops with parameters `p`: the integrals preloaded with the
    /// pre-activation, u₀ / Ki (zero without pre-activation).
    pub fn initial(p: &PidParams) -> Self {
        let u0 = p.initial_commands();
        PidState {
            error_integral_mm_s: std::array::from_fn(|l| {
                if u0[l] == 0.0 {
                    0.0
                } else {
                    u0[l] / p.ki_per_mm_s[l]
                }
            }),
        }
    }
}

/// Five PID loops, one per level, each driving the muscle on the side it needs.
#[derive(Clone, Debug, PartialEq)]
pub struct PidController {
    params: PidParams,
    state: PidState,
    /// True until the first step or restored state: the state is still the initial one of the
    /// parameters, and follows them when they change (before initialisation ends, the order in
    /// which an importer sets Ki and the pre-activation must not matter).
    initial: bool,
}

impl PidController {
    /// PID loops with parameters `params` (checked), their integrals preloaded with the
    /// pre-activation (zero by default).
    pub fn new(params: PidParams) -> Result<Self, ControllerError> {
        params.check()?;
        Ok(PidController {
            state: PidState::initial(&params),
            params,
            initial: true,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PidParams {
        &self.params
    }

    /// Replaces the parameters (checked). The integrals are kept once the loops have stepped,
    /// unless the pre-activation changes; before, they are the new parameters' initial ones.
    pub fn set_params(&mut self, params: PidParams) -> Result<(), ControllerError> {
        params.check()?;
        if self.initial || params.initial_activation != self.params.initial_activation {
            self.state = PidState::initial(&params);
            self.initial = true;
        }
        self.params = params;
        Ok(())
    }

    /// The state.
    pub fn state(&self) -> &PidState {
        &self.state
    }

    /// Restores a state (integrals must be finite).
    pub fn set_state(&mut self, state: PidState) -> Result<(), ControllerError> {
        if state.error_integral_mm_s.iter().any(|v| !v.is_finite()) {
            return Err(ControllerError::InvalidState {
                reason: "error integrals must be finite".into(),
            });
        }
        self.state = state;
        self.initial = false;
        Ok(())
    }

    /// e (mm) and ė (mm/s) of level `level` for measurement `m`.
    fn errors(&self, m: &Measurement, level: usize) -> (f64, f64) {
        (
            self.params.target_z_mm[level] - m.z_mm[level],
            -m.z_dot_mm_per_s[level],
        )
    }

    /// The unclipped command u = Kp e + Ki ∫e + Kd ė (1) of every level for measurement `m`.
    pub fn commands(&self, m: &Measurement) -> Result<[f64; 5], ControllerError> {
        m.validate()?;
        Ok(std::array::from_fn(|level| self.command(m, level)))
    }

    /// The activations (1, in [0, 1]) of the ten muscles for commands `u` (one per level): the
    /// right muscle takes a positive command, the left a negative one.
    pub fn activations_of(u: &[f64; 5]) -> [f64; 10] {
        std::array::from_fn(|muscle| {
            let u = u[muscle / 2];
            // `+ 0.0` turns the −0.0 of clamping −0.0 into +0.0, so that "off" reads as 0.
            if muscle % 2 == 1 {
                u.clamp(0.0, 1.0) + 0.0
            } else {
                (-u).clamp(0.0, 1.0) + 0.0
            }
        })
    }

    fn command(&self, m: &Measurement, level: usize) -> f64 {
        let (e, e_dot) = self.errors(m, level);
        let p = &self.params;
        p.kp_per_mm[level] * e
            + p.ki_per_mm_s[level] * self.state.error_integral_mm_s[level]
            + p.kd_s_per_mm[level] * e_dot
    }
}

impl Controller for PidController {
    fn activations(&self, m: &Measurement) -> Result<[f64; 10], ControllerError> {
        Ok(Self::activations_of(&self.commands(m)?))
    }

    fn step(&mut self, m: &Measurement, h_s: f64) -> Result<(), ControllerError> {
        m.validate()?;
        validate_step(h_s)?;
        for level in 0..N_LEVELS {
            let u = self.command(m, level);
            let (e, _) = self.errors(m, level);
            let winding_up = u.abs() >= 1.0 && (self.params.ki_per_mm_s[level] * e) * u > 0.0;
            if !winding_up {
                self.state.error_integral_mm_s[level] += e * h_s;
            }
        }
        self.initial = false;
        Ok(())
    }

    fn reset(&mut self) {
        self.state = PidState::initial(&self.params);
        self.initial = true;
    }
}

//! A conventional controller on the same ports: one PID loop per level driving its left or right muscle.
//!
//! Per level: e = Z_target − Z (mm), ė = −Ż (mm/s), u = Kp e + Ki ∫e + Kd ė (1). u > 0 asks to move the
//! node toward +Z, which the `_right` muscle does (origin at Z = +D): α_right = clip(u, 0, 1),
//! α_left = clip(−u, 0, 1), so the pair never co-activates. Anti-windup by conditional integration: while
//! |u| ≥ 1 (one muscle saturated) and e would drive u further out, ∫e is frozen.

use crate::controller::Controller;
use crate::error::ControllerError;
use crate::measurement::{Measurement, validate_step};
use crate::names::{N_LEVELS, TABLE2_TARGET_Z_MM};
use crate::param_spec::{ParamKind, ParamSpec, ParameterSet};
use serde::{Deserialize, Serialize};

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
}

/// Default Kp (1/mm) of L1..L5.
pub const DEFAULT_KP_PER_MM: [f64; 5] = [0.5, 0.1, 0.1, 0.1, 0.1];
/// Default Ki (1/(mm·s)) of L1..L5.
pub const DEFAULT_KI_PER_MM_S: [f64; 5] = [2.0, 2.0, 2.0, 2.0, 2.0];
/// Default Kd (s/mm) of L1..L5.
pub const DEFAULT_KD_S_PER_MM: [f64; 5] = [0.001, 0.001, 0.001, 0.001, 0.001];

impl Default for PidParams {
    fn default() -> Self {
        PidParams {
            target_z_mm: TABLE2_TARGET_Z_MM,
            kp_per_mm: DEFAULT_KP_PER_MM,
            ki_per_mm_s: DEFAULT_KI_PER_MM_S,
            kd_s_per_mm: DEFAULT_KD_S_PER_MM,
        }
    }
}

const TARGET_DOC: &str =
    "target lateral coordinate Z of the node (decided: Table 2, the paper's target posture)";
const KP_DOC: &str = "proportional gain Kp of the level's PID loop, activation per mm of error";
const KI_DOC: &str =
    "integral gain Ki of the level's PID loop, activation per mm.s of error integral";
const KD_DOC: &str =
    "derivative gain Kd of the level's PID loop, activation per mm/s of error rate";

const fn spec(
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    default: f64,
    description: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        min,
        max,
        default,
        kind: ParamKind::Real,
        tunable: true,
        description,
    }
}

static SPECS: [ParamSpec; 20] = [
    spec(
        "target.L1.z",
        "mm",
        -100.0,
        100.0,
        TABLE2_TARGET_Z_MM[0],
        TARGET_DOC,
    ),
    spec(
        "target.L2.z",
        "mm",
        -100.0,
        100.0,
        TABLE2_TARGET_Z_MM[1],
        TARGET_DOC,
    ),
    spec(
        "target.L3.z",
        "mm",
        -100.0,
        100.0,
        TABLE2_TARGET_Z_MM[2],
        TARGET_DOC,
    ),
    spec(
        "target.L4.z",
        "mm",
        -100.0,
        100.0,
        TABLE2_TARGET_Z_MM[3],
        TARGET_DOC,
    ),
    spec(
        "target.L5.z",
        "mm",
        -100.0,
        100.0,
        TABLE2_TARGET_Z_MM[4],
        TARGET_DOC,
    ),
    spec(
        "pid.L1.kp",
        "1/mm",
        0.0,
        1.0e4,
        DEFAULT_KP_PER_MM[0],
        KP_DOC,
    ),
    spec(
        "pid.L2.kp",
        "1/mm",
        0.0,
        1.0e4,
        DEFAULT_KP_PER_MM[1],
        KP_DOC,
    ),
    spec(
        "pid.L3.kp",
        "1/mm",
        0.0,
        1.0e4,
        DEFAULT_KP_PER_MM[2],
        KP_DOC,
    ),
    spec(
        "pid.L4.kp",
        "1/mm",
        0.0,
        1.0e4,
        DEFAULT_KP_PER_MM[3],
        KP_DOC,
    ),
    spec(
        "pid.L5.kp",
        "1/mm",
        0.0,
        1.0e4,
        DEFAULT_KP_PER_MM[4],
        KP_DOC,
    ),
    spec(
        "pid.L1.ki",
        "1/(mm.s)",
        0.0,
        1.0e4,
        DEFAULT_KI_PER_MM_S[0],
        KI_DOC,
    ),
    spec(
        "pid.L2.ki",
        "1/(mm.s)",
        0.0,
        1.0e4,
        DEFAULT_KI_PER_MM_S[1],
        KI_DOC,
    ),
    spec(
        "pid.L3.ki",
        "1/(mm.s)",
        0.0,
        1.0e4,
        DEFAULT_KI_PER_MM_S[2],
        KI_DOC,
    ),
    spec(
        "pid.L4.ki",
        "1/(mm.s)",
        0.0,
        1.0e4,
        DEFAULT_KI_PER_MM_S[3],
        KI_DOC,
    ),
    spec(
        "pid.L5.ki",
        "1/(mm.s)",
        0.0,
        1.0e4,
        DEFAULT_KI_PER_MM_S[4],
        KI_DOC,
    ),
    spec(
        "pid.L1.kd",
        "s/mm",
        0.0,
        1.0e4,
        DEFAULT_KD_S_PER_MM[0],
        KD_DOC,
    ),
    spec(
        "pid.L2.kd",
        "s/mm",
        0.0,
        1.0e4,
        DEFAULT_KD_S_PER_MM[1],
        KD_DOC,
    ),
    spec(
        "pid.L3.kd",
        "s/mm",
        0.0,
        1.0e4,
        DEFAULT_KD_S_PER_MM[2],
        KD_DOC,
    ),
    spec(
        "pid.L4.kd",
        "s/mm",
        0.0,
        1.0e4,
        DEFAULT_KD_S_PER_MM[3],
        KD_DOC,
    ),
    spec(
        "pid.L5.kd",
        "s/mm",
        0.0,
        1.0e4,
        DEFAULT_KD_S_PER_MM[4],
        KD_DOC,
    ),
];

fn split_level(name: &str) -> Option<(usize, &str, &str)> {
    let (head, rest) = name.split_once('.')?;
    let (level, field) = rest.split_once('.')?;
    let index = ["L1", "L2", "L3", "L4", "L5"]
        .iter()
        .position(|l| *l == level)?;
    Some((index, head, field))
}

impl PidParams {
    fn slot(&mut self, name: &str) -> Result<&mut f64, ControllerError> {
        let unknown = || ControllerError::UnknownParameter { name: name.into() };
        let (level, head, field) = split_level(name).ok_or_else(unknown)?;
        match (head, field) {
            ("target", "z") => Ok(&mut self.target_z_mm[level]),
            ("pid", "kp") => Ok(&mut self.kp_per_mm[level]),
            ("pid", "ki") => Ok(&mut self.ki_per_mm_s[level]),
            ("pid", "kd") => Ok(&mut self.kd_s_per_mm[level]),
            _ => Err(unknown()),
        }
    }
}

impl ParameterSet for PidParams {
    fn specs() -> &'static [ParamSpec] {
        &SPECS
    }

    fn get(&self, name: &str) -> Result<f64, ControllerError> {
        let mut copy = self.clone();
        copy.slot(name).map(|v| *v)
    }

    fn set(&mut self, name: &str, value: f64) -> Result<(), ControllerError> {
        Self::spec(name)?.check(value)?;
        *self.slot(name)? = value;
        Ok(())
    }
}

/// The PID loops' state; serialisable by value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PidState {
    /// ∫e of L1..L5 (mm·s).
    pub error_integral_mm_s: [f64; 5],
}

/// Five PID loops, one per level, each driving the muscle on the side it needs.
#[derive(Clone, Debug, PartialEq)]
pub struct PidController {
    params: PidParams,
    state: PidState,
}

impl PidController {
    /// PID loops with parameters `params` (checked) and zero integrals.
    pub fn new(params: PidParams) -> Result<Self, ControllerError> {
        params.validate()?;
        Ok(PidController {
            params,
            state: PidState::default(),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PidParams {
        &self.params
    }

    /// Replaces the parameters (checked); the integrals are kept.
    pub fn set_params(&mut self, params: PidParams) -> Result<(), ControllerError> {
        params.validate()?;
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
        let u = self.commands(m)?;
        Ok(std::array::from_fn(|muscle| {
            let u = u[muscle / 2];
            // `+ 0.0` turns the −0.0 of clamping −0.0 into +0.0, so that "off" reads as 0.
            if muscle % 2 == 1 {
                u.clamp(0.0, 1.0) + 0.0
            } else {
                (-u).clamp(0.0, 1.0) + 0.0
            }
        }))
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
        Ok(())
    }

    fn reset(&mut self) {
        self.state = PidState::default();
    }
}

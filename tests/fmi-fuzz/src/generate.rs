//! The generator of call sequences: from (seed, FMU, sequence number) alone, so that a finding is
//! reproduced from those three. It predicts each instance's state as if every call succeeded and
//! mostly picks a call that state allows, with values mostly near what the FMU declares, so that
//! sequences reach deep states (initialised, stepped, saved and restored); the rest are illegal
//! calls, extreme and non-finite values, bad handles and corrupted buffers. The sequences of an
//! FMI 3.0 FMU are made by the same rules; where FMI 3.0 has other functions (no status queries
//! but variable dependencies, other unsupported functions, its own ways to instantiate wrongly) the
//! generator draws from that version's list with the same random numbers, so an FMI 2.0 sequence
//! is the same as before FMI 3.0 was fuzzed.

use crate::ops::{
    BufferSize, Corruption, DependencyCount, Instantiation, NullArray, Op, StateRef,
    StatusFunction, StepTime, Unsupported,
};
use crate::rng::Rng;
use crate::target::{Declared, Version};
use fmi_export::Causality;
use fmi_export::variables::ScalarType;
use fmi_testkit::layout::{Layout, Variable};

/// The most instances one sequence uses.
pub const MAX_INSTANCES: usize = 3;

/// The most operations in one sequence.
pub const MAX_OPS: usize = 60;

/// Finite values at the edges of f64 and of physical sense.
const EXTREMES: [f64; 16] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN,
    5e-324,
    -5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    1e200,
    -1e200,
    1e154,
    1e-12,
];

/// What the generator knows of the FMU: its variables, FMI version and the step sizes it declares.
pub struct Generator<'a> {
    layout: &'a Layout,
    version: Version,
    /// FMI 3.0's independent variable `time`, which may be read but not set.
    time_vr: Option<u32>,
    /// The default communication step, s.
    step_s: f64,
    /// The largest communication step the FMU declares, s.
    max_step_s: Option<f64>,
    real_inputs: Vec<&'a Variable>,
    real_parameters: Vec<&'a Variable>,
    real_outputs: Vec<u32>,
    others: Vec<&'a Variable>,
}

/// The generator's guess of an instance's state, assuming every call succeeds as intended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Predicted {
    Empty,
    Instantiated,
    Initialising,
    Stepping,
    Terminated,
    Failed,
}

impl<'a> Generator<'a> {
    /// A generator for the FMU with `layout` and `declared` version, time variable and steps.
    pub fn new(layout: &'a Layout, declared: &Declared) -> Generator<'a> {
        let select = |c: Causality| layout.select(c, ScalarType::Real);
        Generator {
            layout,
            version: declared.version,
            time_vr: declared.time_vr,
            step_s: declared.step_s,
            max_step_s: declared.max_step_s,
            real_inputs: select(Causality::Input),
            real_parameters: select(Causality::Parameter),
            real_outputs: layout.real_outputs(),
            others: layout
                .variables
                .iter()
                .filter(|v| v.ty != ScalarType::Real)
                .collect(),
        }
    }

    /// Sequence `index` of FMU `fmu_id` in the campaign seeded `seed`.
    pub fn sequence(&self, seed: u64, fmu_id: &str, index: u64) -> Vec<Op> {
        let mut rng = Rng::for_sequence(seed, fmu_id, index);
        let instances = 1 + rng.weighted(&[70, 20, 10]);
        let length = match rng.weighted(&[30, 50, 20]) {
            0 => 3 + rng.below(8),
            1 => 10 + rng.below(25),
            _ => 35 + rng.below(MAX_OPS - 34),
        };
        let illegal = *rng.pick(&[0.02, 0.1, 0.3]);
        let mut state = [Predicted::Empty; MAX_INSTANCES];
        let mut ops = Vec::with_capacity(length);
        let mut saved = false;
        for _ in 0..length {
            let slot = rng.below(instances);
            let op = if rng.chance(illegal) {
                self.any(&mut rng, slot)
            } else {
                self.legal(&mut rng, slot, state[slot], saved)
            };
            state[slot] = predict(state[slot], &op);
            saved |= matches!(op, Op::GetFmuState { .. });
            ops.push(op);
        }
        ops
    }

    /// A call the predicted state allows, mostly with sensible arguments; now and then a Reset or a
    /// restored state (allowed in every state), which recovers an instance an unforeseen error
    /// left in the error state.
    /// `saved`: whether the sequence took an FMU state before (the ones that restore one need it).
    fn legal(&self, rng: &mut Rng, slot: usize, state: Predicted, saved: bool) -> Op {
        use Predicted::*;
        if state != Empty && rng.chance(0.06) {
            return if !saved || rng.chance(0.5) {
                Op::Reset { slot }
            } else {
                Op::SetFmuState {
                    slot,
                    state: StateRef::Obtained(rng.below(8)),
                }
            };
        }
        match state {
            Empty => Op::Instantiate {
                slot,
                how: *rng.pick(&[
                    Instantiation::Correct,
                    Instantiation::Correct,
                    Instantiation::Correct,
                    Instantiation::LoggingOn,
                    Instantiation::NoResources,
                ]),
            },
            Instantiated => match rng.weighted(&[30, 25, 5, 40]) {
                0 => Op::SetupExperiment {
                    slot,
                    tolerance: rng.chance(0.2).then_some(1e-6),
                    start_s: if rng.chance(0.9) { 0.0 } else { self.time(rng) },
                    stop_s: rng.chance(0.3).then_some(20.0),
                },
                1 => self.set_real(rng, slot, true, true),
                2 => self.set_other(rng, slot),
                _ => Op::EnterInitializationMode { slot },
            },
            Initialising => match rng.weighted(&[20, 15, 65]) {
                0 => self.set_real(rng, slot, true, true),
                1 => self.get_real(rng, slot),
                _ => Op::ExitInitializationMode { slot },
            },
            Stepping => match rng.weighted(&[
                40,
                20,
                15,
                5,
                if saved { 4 } else { 0 },
                if saved { 4 } else { 0 },
                if saved { 3 } else { 0 },
                3,
                2,
                2,
                if saved { 2 } else { 0 },
            ]) {
                0 => self.step(rng, slot, true),
                1 => self.set_real(rng, slot, false, true),
                2 => self.get_real(rng, slot),
                3 => Op::GetFmuState {
                    slot,
                    overwrite: rng.chance(0.2).then(|| rng.below(8)),
                },
                4 => Op::SetFmuState {
                    slot,
                    state: StateRef::Obtained(rng.below(8)),
                },
                5 => Op::SerializeFmuState {
                    slot,
                    state: StateRef::Obtained(rng.below(8)),
                    size: BufferSize::Exact,
                },
                6 => self.deserialize(rng, slot),
                7 => self.query(rng, slot),
                8 => Op::Terminate { slot },
                9 => Op::Reset { slot },
                _ => Op::FreeFmuState {
                    slot,
                    state: StateRef::Obtained(rng.below(8)),
                },
            },
            Terminated | Failed => {
                match rng.weighted(&[30, if saved { 20 } else { 0 }, 20, 15, 15]) {
                    0 => Op::Reset { slot },
                    1 => Op::SetFmuState {
                        slot,
                        state: StateRef::Obtained(rng.below(8)),
                    },
                    2 => self.get_real(rng, slot),
                    3 => Op::FreeInstance { slot },
                    _ => self.query(rng, slot),
                }
            }
        }
    }

    /// Any call, with any arguments.
    fn any(&self, rng: &mut Rng, slot: usize) -> Op {
        match rng.below(24) {
            0 => Op::Instantiate {
                slot,
                how: *rng.pick(self.pick(
                    &[
                        Instantiation::Correct,
                        Instantiation::LoggingOn,
                        Instantiation::NoResources,
                        Instantiation::ForeignResources,
                        Instantiation::WrongGuid,
                        Instantiation::ModelExchange,
                        Instantiation::NullCallbacks,
                        Instantiation::NullName,
                        Instantiation::NullGuid,
                    ],
                    &[
                        Instantiation::Correct,
                        Instantiation::LoggingOn,
                        Instantiation::NoResources,
                        Instantiation::ForeignResources,
                        Instantiation::WrongGuid,
                        Instantiation::ModelExchange,
                        Instantiation::NullCallbacks,
                        Instantiation::NullName,
                        Instantiation::NullGuid,
                        Instantiation::EventMode,
                        Instantiation::ScheduledExecution,
                    ],
                )),
            },
            1 => Op::FreeInstance { slot },
            2 => Op::SetupExperiment {
                slot,
                tolerance: rng.chance(0.5).then(|| self.extreme(rng)),
                start_s: self.time(rng),
                stop_s: rng.chance(0.5).then(|| self.time(rng)),
            },
            3 => Op::EnterInitializationMode { slot },
            4 => Op::ExitInitializationMode { slot },
            5 => Op::Terminate { slot },
            6 => Op::Reset { slot },
            7 => {
                let before_init = rng.chance(0.5);
                self.set_real(rng, slot, before_init, false)
            }
            8 => Op::GetReal {
                slot,
                vrs: (0..1 + rng.below(4)).map(|_| self.any_vr(rng)).collect(),
            },
            9 => self.set_other(rng, slot),
            10 => {
                let vr = self.any_vr(rng);
                match rng.below(3) {
                    0 => Op::GetInteger { slot, vr },
                    1 => Op::GetBoolean { slot, vr },
                    _ => Op::GetString { slot, vr },
                }
            }
            11 => {
                const BOTH: [NullArray; 8] = [
                    NullArray::GetRealReferences,
                    NullArray::GetRealValues,
                    NullArray::SetRealValues,
                    NullArray::GetIntegerValues,
                    NullArray::SetBooleanReferences,
                    NullArray::GetStringValues,
                    NullArray::GetFmuState,
                    NullArray::SerializedSize,
                ];
                let mut fmi3 = BOTH.to_vec();
                fmi3.extend([NullArray::StepFlags, NullArray::DependencyCount]);
                Op::NullArray {
                    slot,
                    call: *rng.pick(self.pick(&BOTH, &fmi3)),
                }
            }
            12 | 13 => self.step(rng, slot, false),
            14 => Op::GetFmuState {
                slot,
                overwrite: rng.chance(0.5).then(|| rng.below(8)),
            },
            15 => Op::SetFmuState {
                slot,
                state: self.state_ref(rng),
            },
            16 => Op::FreeFmuState {
                slot,
                state: self.state_ref(rng),
            },
            17 => Op::SerializeFmuState {
                slot,
                state: self.state_ref(rng),
                size: *rng.pick(&[
                    BufferSize::Exact,
                    BufferSize::Short,
                    BufferSize::Long,
                    BufferSize::Null,
                ]),
            },
            18 | 19 => self.deserialize(rng, slot),
            20 => self.query(rng, slot),
            21 => Op::SetDebugLogging {
                slot,
                on: rng.chance(0.5),
                categories: (0..rng.below(3))
                    .map(|_| {
                        rng.pick(&[
                            "logEvents",
                            "logStatusError",
                            "logAll",
                            "",
                            "noSuchCategory",
                        ])
                        .to_string()
                    })
                    .collect(),
            },
            _ => Op::Unsupported {
                slot,
                function: *rng.pick(self.pick(
                    &[
                        Unsupported::DirectionalDerivative,
                        Unsupported::SetInputDerivatives,
                        Unsupported::GetOutputDerivatives,
                        Unsupported::CancelStep,
                    ],
                    &[
                        Unsupported::DirectionalDerivative,
                        Unsupported::GetOutputDerivatives,
                        Unsupported::EnterEventMode,
                        Unsupported::EnterConfigurationMode,
                        Unsupported::UpdateDiscreteStates,
                        Unsupported::AdjointDerivative,
                        Unsupported::GetFloat32,
                        Unsupported::GetClock,
                    ],
                )),
            },
        }
    }

    /// `fmi2`'s choices or `fmi3`'s, by the FMU's version.
    fn pick<'b, T>(&self, fmi2: &'b [T], fmi3: &'b [T]) -> &'b [T] {
        match self.version {
            Version::Fmi2 => fmi2,
            Version::Fmi3 => fmi3,
        }
    }

    fn state_ref(&self, rng: &mut Rng) -> StateRef {
        if rng.chance(0.1) {
            StateRef::Null
        } else {
            StateRef::Obtained(rng.below(8))
        }
    }

    /// A time: mostly small, sometimes absurd.
    fn time(&self, rng: &mut Rng) -> f64 {
        match rng.weighted(&[50, 20, 30]) {
            0 => 0.0,
            1 => rng.unit() * 100.0,
            _ => self.extreme(rng),
        }
    }

    /// An extreme or non-finite number.
    fn extreme(&self, rng: &mut Rng) -> f64 {
        match rng.weighted(&[70, 10, 10, 10]) {
            0 => *rng.pick(&EXTREMES),
            1 => f64::NAN,
            2 => f64::INFINITY,
            3 => f64::NEG_INFINITY,
            _ => unreachable!(),
        }
    }

    /// A value for `v`: near its start or inside its range mostly; at a bound, just outside one,
    /// extreme, non-finite or of random magnitude otherwise.
    fn value(&self, rng: &mut Rng, v: &Variable, sane: bool) -> f64 {
        let start = v.start.unwrap_or(0.0);
        let weights: &[u32] = if sane {
            &[95, 2, 0, 1, 1, 1, 0]
        } else {
            &[30, 10, 12, 16, 10, 7, 15]
        };
        match rng.weighted(weights) {
            0 => match (v.min, v.max) {
                (Some(lo), Some(hi)) if rng.chance(0.3) && (hi - lo).is_finite() => {
                    lo + rng.unit() * (hi - lo)
                }
                _ => start + start.abs().max(1.0) * 0.2 * (rng.unit() - 0.5),
            },
            1 => v.min.or(v.max).unwrap_or(start),
            2 => match (v.min, v.max) {
                (Some(lo), _) if rng.chance(0.5) => next_down(lo),
                (_, Some(hi)) => next_up(hi),
                (Some(lo), None) => next_down(lo),
                (None, None) => start,
            },
            3 => *rng.pick(&EXTREMES),
            4 => f64::NAN,
            5 => *rng.pick(&[f64::INFINITY, f64::NEG_INFINITY]),
            _ => {
                let magnitude = 10f64.powf(-320.0 + rng.unit() * 628.0);
                if rng.chance(0.5) {
                    magnitude
                } else {
                    -magnitude
                }
            }
        }
    }

    /// `fmi2SetReal` of 1-4 Real variables: parameters and inputs before initialisation
    /// (`before_init`), inputs after, and sometimes any variable; with values near the declared
    /// ones when `sane`.
    fn set_real(&self, rng: &mut Rng, slot: usize, before_init: bool, sane: bool) -> Op {
        let n = 1 + rng.below(4);
        let mut vrs = Vec::with_capacity(n);
        let mut values = Vec::with_capacity(n);
        for _ in 0..n {
            let pool: &[&Variable] = if before_init && rng.chance(0.6) {
                &self.real_parameters
            } else {
                &self.real_inputs
            };
            let v = if pool.is_empty() || (!sane && rng.chance(0.1)) {
                rng.pick(&self.layout.variables)
            } else {
                *rng.pick(pool)
            };
            vrs.push(if !sane && rng.chance(0.05) {
                self.any_vr(rng)
            } else {
                v.vr
            });
            values.push(self.value(rng, v, sane));
        }
        Op::SetReal { slot, vrs, values }
    }

    fn get_real(&self, rng: &mut Rng, slot: usize) -> Op {
        let vrs = if rng.chance(0.5) || self.real_outputs.is_empty() {
            self.real_outputs.clone()
        } else {
            (0..1 + rng.below(6))
                .map(|_| {
                    if rng.chance(0.8) {
                        *rng.pick(&self.real_outputs)
                    } else {
                        self.any_vr(rng)
                    }
                })
                .collect()
        };
        Op::GetReal { slot, vrs }
    }

    /// Set an Integer, Boolean or String variable (or a Real one through the wrong function).
    fn set_other(&self, rng: &mut Rng, slot: usize) -> Op {
        let v = if self.others.is_empty() || rng.chance(0.1) {
            rng.pick(&self.layout.variables)
        } else {
            *rng.pick(&self.others)
        };
        let vr = if rng.chance(0.05) {
            self.any_vr(rng)
        } else {
            v.vr
        };
        match v.ty {
            ScalarType::Integer | ScalarType::Real => {
                let value = match rng.weighted(&[60, 10, 10, 20]) {
                    0 => match (v.min, v.max) {
                        (Some(lo), Some(hi)) => {
                            (lo + rng.unit() * (hi - lo + 1.0)).floor().min(hi) as i32
                        }
                        _ => v.start.unwrap_or(0.0) as i32,
                    },
                    1 => v.min.map_or(i32::MIN, |lo| lo as i32 - 1),
                    2 => v.max.map_or(i32::MAX, |hi| hi as i32 + 1),
                    _ => *rng.pick(&[i32::MIN, i32::MAX, 0, -1, 4096, 1 << 20]),
                };
                Op::SetInteger { slot, vr, value }
            }
            ScalarType::Boolean => Op::SetBoolean {
                slot,
                vr,
                value: rng.chance(0.5),
            },
            ScalarType::String => Op::SetString {
                slot,
                vr,
                value: rng
                    .pick(&["", "x", "\u{1F9B4}", "../../etc/passwd"])
                    .to_string(),
            },
        }
    }

    /// A value reference: mostly one the FMU has, sometimes one it has not (or FMI 3.0's `time`).
    fn any_vr(&self, rng: &mut Rng) -> u32 {
        if let Some(time) = self.time_vr
            && rng.chance(0.05)
        {
            return time;
        }
        let n = self.layout.variables.len();
        match rng.weighted(&[85, 10, 5]) {
            0 => self.layout.variables[rng.below(n)].vr,
            1 => self.layout.unknown_vr() + rng.below(10) as u32,
            _ => u32::MAX - rng.below(2) as u32,
        }
    }

    /// `fmi2DoStep`: a usual step at the instance's time when `usual`, else anything.
    fn step(&self, rng: &mut Rng, slot: usize, usual: bool) -> Op {
        let usual_h = self.step_s * *rng.pick(&[1.0, 1.0, 1.0, 2.0, 0.5, 10.0]);
        if usual && rng.chance(0.95) {
            return Op::DoStep {
                slot,
                time: StepTime::Current,
                h_s: usual_h,
                no_set_prior: rng.chance(0.1),
            };
        }
        let max = self.max_step_s.unwrap_or(1e6);
        let h_s = match rng.weighted(&[30, 3, 8, 8, 8, 8, 15, 20]) {
            0 => usual_h,
            // Rare: the largest step costs up to a fraction of a second in the plant.
            1 => max,
            2 => max * (1.0 + 4.0 * f64::EPSILON),
            3 => 1e308,
            4 => *rng.pick(&[0.0, -0.0, -self.step_s, -1e308]),
            5 => *rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]),
            6 => *rng.pick(&[5e-324, 1e-300, 1e-15, 1e-9]),
            _ => self.step_s * 10f64.powf(rng.unit() * 3.0 - 2.0),
        };
        let time = match rng.weighted(&[70, 15, 15]) {
            0 => StepTime::Current,
            1 => StepTime::Offset(*rng.pick(&[self.step_s, -self.step_s, 1e-12, 1.0, 1e300])),
            _ => StepTime::Absolute(self.time(rng)),
        };
        Op::DoStep {
            slot,
            time,
            h_s,
            no_set_prior: rng.chance(0.5),
        }
    }

    fn deserialize(&self, rng: &mut Rng, slot: usize) -> Op {
        let corruption = match rng.weighted(&[30, 8, 12, 5, 3, 3, 6, 15, 8, 5, 5]) {
            0 => Corruption::Intact,
            1 => Corruption::Truncate(rng.unit()),
            2 => Corruption::FlipBit(rng.next_u64()),
            3 => Corruption::Append(
                (0..1 + rng.below(16))
                    .map(|_| rng.below(256) as u8)
                    .collect(),
            ),
            4 => Corruption::Empty,
            5 => Corruption::NullBuffer,
            6 => Corruption::Random {
                len: rng.below(4096),
                seed: rng.next_u64(),
            },
            7 => Corruption::EditPayload {
                at: rng.next_u64(),
                value: self.extreme(rng),
            },
            8 => Corruption::EditTime {
                time_s: self.time(rng),
                last_successful_s: self.time(rng),
            },
            9 => Corruption::EditLifecycle(rng.below(12) as u8),
            _ => Corruption::WrongGuid,
        };
        Op::DeSerializeFmuState {
            slot,
            buffer: rng.below(8),
            corruption,
            overwrite: rng.chance(0.2).then(|| rng.below(8)),
        }
    }

    /// A query of the instance: a status (FMI 2.0) or a variable's dependencies (FMI 3.0).
    fn query(&self, rng: &mut Rng, slot: usize) -> Op {
        if self.version == Version::Fmi3 {
            let vr = if self.real_outputs.is_empty() || rng.chance(0.2) {
                self.any_vr(rng)
            } else {
                *rng.pick(&self.real_outputs)
            };
            let count = match rng.weighted(&[40, 50, 10]) {
                0 => DependencyCount::Number,
                1 => DependencyCount::Exact,
                _ => DependencyCount::OneMore,
            };
            return Op::VariableDependencies { slot, vr, count };
        }
        Op::GetStatus {
            slot,
            function: *rng.pick(&[
                StatusFunction::Status,
                StatusFunction::Real,
                StatusFunction::Integer,
                StatusFunction::Boolean,
                StatusFunction::String,
            ]),
            kind: *rng.pick(&[0, 1, 2, 3, -1, 4, i32::MAX]),
        }
    }
}

/// The state after `op` if it succeeds as the generator meant it.
fn predict(state: Predicted, op: &Op) -> Predicted {
    use Predicted::*;
    match op {
        Op::Instantiate { how, .. } => match how {
            Instantiation::Correct
            | Instantiation::LoggingOn
            | Instantiation::NoResources
            | Instantiation::ForeignResources => Instantiated,
            _ => Empty,
        },
        Op::FreeInstance { .. } => Empty,
        Op::EnterInitializationMode { .. } if state == Instantiated => Initialising,
        Op::ExitInitializationMode { .. } if state == Initialising => Stepping,
        Op::Terminate { .. } if state == Stepping => Terminated,
        Op::Reset { .. } if state != Empty => Instantiated,
        Op::SetFmuState { .. } | Op::DeSerializeFmuState { .. } => state,
        Op::NullArray { .. }
        | Op::Unsupported { .. }
        | Op::VariableDependencies {
            count: DependencyCount::OneMore,
            ..
        } if state != Empty => Failed,
        _ if state == Empty => Empty,
        _ => state,
    }
}

/// The next f64 below `x`.
fn next_down(x: f64) -> f64 {
    if x.is_nan() || x == f64::NEG_INFINITY {
        return x;
    }
    if x == 0.0 {
        return -5e-324;
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits - 1 } else { bits + 1 })
}

/// The next f64 above `x`.
fn next_up(x: f64) -> f64 {
    -next_down(-x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn next_up_and_down_step_one_ulp() {
        assert_eq!(next_up(1.0), 1.0 + f64::EPSILON);
        assert!(next_down(1.0) < 1.0 && next_down(1.0) > 1.0 - f64::EPSILON);
        assert_eq!(next_down(0.0), -5e-324);
        assert_eq!(next_up(0.0), 5e-324);
        assert_eq!(next_up(f64::MAX), f64::INFINITY);
    }

    #[test]
    fn setting_is_not_a_transition() {
        let op = Op::SetReal {
            slot: 0,
            vrs: vec![],
            values: vec![],
        };
        assert_eq!(predict(Predicted::Stepping, &op), Predicted::Stepping);
        assert_eq!(predict(Predicted::Empty, &op), Predicted::Empty);
    }
}

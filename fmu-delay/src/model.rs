//! The TransportDelay model: its parameters as set through FMI, the inputs of the current step and
//! the delay line built from the parameters when initialisation ends.

use crate::delay::{CHANNELS, DelayLine, MAX_DELAY_S};
use fmi_export::units;
use fmi_export::variables::Kind;
use fmi_export::{Context, DefaultExperiment, Model, ModelError, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// Default delay (s): 10 ms, a placeholder of the order of the communication steps the spine loop
/// is studied at, not a physiological value; set it for the loop studied.
pub const DEFAULT_DELAY_S: f64 = 0.01;

/// One TransportDelay instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransportDelay {
    delay_s: f64,
    initial_output: [f64; CHANNELS],
    input: [f64; CHANNELS],
    /// Built when initialisation ends; before, the outputs are the initial outputs.
    line: Option<DelayLine>,
}

impl TransportDelay {
    /// The outputs at the current time.
    fn output(&self) -> &[f64; CHANNELS] {
        match &self.line {
            Some(line) => line.output(),
            None => &self.initial_output,
        }
    }
}

/// The largest communication step (s): the delay's own bound. A step longer than the delay is
/// well defined (the output is then the input of the step that started one delay earlier), and
/// time arithmetic stays exact far beyond it.
pub const MAX_COMMUNICATION_STEP_S: f64 = MAX_DELAY_S;

const PAYLOAD_VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct Saved {
    version: u32,
    model: TransportDelay,
}

impl Model for TransportDelay {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "TransportDelay",
            model_identifier: "TransportDelay",
            description: "Ten real signals delayed by a fixed time: y[k](t) = u[k](t - delay), the initial \
                          output held until one delay after the start",
            author: "spine-cosim",
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 20.0,
                tolerance: None,
                // The spine system's default exchange step (fmu_plant::DEFAULT_EXCHANGE_STEP_S);
                // harness/tests/default_step.rs keeps the two equal.
                step_size: Some(1e-4),
            },
            can_handle_variable_communication_step_size: true,
            max_communication_step_size_s: MAX_COMMUNICATION_STEP_S,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut v = vec![
            Variable::real_parameter(
                "delay",
                format!(
                    "Transport delay d (s, > 0, <= {MAX_DELAY_S}): y[k](t) = u[k](t - d), u held over each \
                     communication step; exact for d a multiple of the step"
                ),
                units::S,
                |m: &TransportDelay| m.delay_s,
                |m, d| {
                    if d > 0.0 && d <= MAX_DELAY_S {
                        m.delay_s = d;
                        Ok(())
                    } else {
                        Err(format!("delay {d} s: allowed > 0 and <= {MAX_DELAY_S} s"))
                    }
                },
            )
            .range(Some(0.0), Some(MAX_DELAY_S)),
        ];
        for k in 0..CHANNELS {
            v.push(Variable::real_parameter(
                format!("y_start[{}]", k + 1),
                format!(
                    "Initial output of channel {}: y[{}] until one delay after the start time",
                    k + 1,
                    k + 1
                ),
                units::ONE,
                move |m: &TransportDelay| m.initial_output[k],
                move |m, y| {
                    m.initial_output[k] = y;
                    Ok(())
                },
            ));
        }
        for k in 0..CHANNELS {
            v.push(Variable::real_input(
                format!("u[{}]", k + 1),
                format!(
                    "Input of channel {}, held over each communication step",
                    k + 1
                ),
                units::ONE,
                move |m: &TransportDelay| m.input[k],
                move |m, u| {
                    m.input[k] = u;
                    Ok(())
                },
            ));
        }
        for k in 0..CHANNELS {
            v.push(
                Variable::real_output(
                    format!("y[{}]", k + 1),
                    format!(
                        "Output of channel {}: u[{}] one delay earlier",
                        k + 1,
                        k + 1
                    ),
                    units::ONE,
                    move |m: &TransportDelay| m.output()[k],
                )
                // The output at t is the input held before t − d: it reads no input of the same
                // instant.
                .depends_on(Vec::<String>::new()),
            );
        }
        // The channels carry whatever their source carries (mm, mm/s, ...): no unit, so that a
        // master connects them to any signal without a unit conversion.
        for channel in v.iter_mut().skip(1) {
            if let Kind::Real { unit, .. } = &mut channel.kind {
                *unit = None;
            }
        }
        v
    }

    fn new() -> Self {
        TransportDelay {
            delay_s: DEFAULT_DELAY_S,
            initial_output: [0.0; CHANNELS],
            input: [0.0; CHANNELS],
            line: None,
        }
    }

    fn exit_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        let line = DelayLine::new(self.delay_s, self.initial_output).map_err(ModelError::error)?;
        self.line = Some(line);
        Ok(())
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step: f64,
        _ctx: &mut Context,
    ) -> Result<(), ModelError> {
        let Some(line) = self.line.as_mut() else {
            return Err(ModelError::error(
                "fmi2DoStep before the delay line was built at the end of initialisation",
            ));
        };
        if let Some(k) = self.input.iter().position(|u| !u.is_finite()) {
            return Err(ModelError::error(format!(
                "u[{}] is {}: the delay line carries finite signals only (the value would come out \
                 one delay later as an output that is not a number); set a finite input",
                k + 1,
                self.input[k]
            )));
        }
        line.step(current_time, step, &self.input);
        Ok(())
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        let saved = Saved {
            version: PAYLOAD_VERSION,
            model: self.clone(),
        };
        // Plain finite numbers (setters reject NaN): serialising into a Vec cannot fail; if it ever
        // did, the bytes would not parse back and `read_state` would say so.
        if let Err(e) = serde_json::to_writer(&mut *out, &saved) {
            out.extend_from_slice(format!("unserialisable: {e}").as_bytes());
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let saved: Saved = serde_json::from_slice(bytes)
            .map_err(|e| format!("TransportDelay state payload: {e}"))?;
        if saved.version != PAYLOAD_VERSION {
            return Err(format!(
                "TransportDelay state payload is version {}; this FMU reads version {PAYLOAD_VERSION}",
                saved.version
            ));
        }
        let model = saved.model;
        if let Some(line) = &model.line {
            line.validate()
                .map_err(|e| format!("TransportDelay saved state: {e}"))?;
            if line.delay_s() != model.delay_s {
                return Err(
                    "TransportDelay saved state: the line's delay is not the parameter's".into(),
                );
            }
        }
        let finite = |v: &[f64; CHANNELS]| v.iter().all(|x| x.is_finite());
        if !finite(&model.input) || !finite(&model.initial_output) {
            return Err(
                "TransportDelay saved state: inputs and initial outputs must be finite".into(),
            );
        }
        *self = model;
        Ok(())
    }
}

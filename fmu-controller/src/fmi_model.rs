//! The FMI model of any controller core (feature `fmi`): one generic [`ControllerFmu`] over the
//! [`FmiController`] trait, so that both controller FMUs have exactly the same ports (the swap contract of
//! the architecture page) and differ only in their parameters and diagnostic outputs.
//!
//! Variables, in value-reference order: the controller's parameters (from its [`Parameters`] table; all
//! tunable except the structural ones), the inputs `node.Li.z` (mm, start = Table 2) and `node.Li.z_dot`
//! (mm/s, start 0), the outputs `muscle.<Li_side>.activation` (1), then the controller's diagnostic outputs.
//! The outputs are direct feed-through of the inputs: α(t) = α(state(t), inputs(t)).
//!
//! The FMU state (`fmi2GetFMUstate` / serialisation) is the whole model: parameters, inputs and the
//! controller's state, serialised as JSON with exact float round trip.

use crate::controller::Controller;
use crate::error::ControllerError;
use crate::measurement::Measurement;
use crate::names::{LEVEL_NAMES, MUSCLE_NAMES, TABLE2_TARGET_Z_MM};
use crate::parameters::{Field, Parameter, Parameters};
use fmi_export::units::{self, Unit};
use fmi_export::{Context, DefaultExperiment, Finiteness, Model, ModelError, ModelInfo, Variable};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// Name, identifier and description of a controller FMU.
#[derive(Clone, Copy, Debug)]
pub struct Identity {
    /// `modelName`.
    pub model_name: &'static str,
    /// `modelIdentifier` (= the shared library's name).
    pub model_identifier: &'static str,
    /// `description`.
    pub description: &'static str,
}

/// A diagnostic output of a controller: name, unit and meaning.
#[derive(Clone, Debug)]
pub struct DiagnosticSpec {
    /// Variable name, e.g. `controller.L1_left.r_e`.
    pub name: String,
    /// Unit.
    pub unit: Unit,
    /// One line: what it is.
    pub description: String,
    /// The inputs (by name, e.g. `node.L1.z`) its value reads directly, without a step in between.
    pub direct_inputs: Vec<String>,
}

/// The inputs a controller of level `level` (< 5) reads: its node's Z and dZ/dt.
pub fn level_inputs(level: usize) -> Vec<String> {
    let node = LEVEL_NAMES[level];
    vec![format!("node.{node}.z"), format!("node.{node}.z_dot")]
}

/// What a controller core provides to become an FMU.
pub trait FmiController: Controller + Clone + Send + Sync + 'static {
    /// Its parameter set.
    type Params: Parameters
        + Clone
        + Default
        + PartialEq
        + Serialize
        + DeserializeOwned
        + Send
        + Sync
        + 'static;
    /// Its serialisable state.
    type State: Clone + Serialize + DeserializeOwned;
    /// Name, identifier, description.
    fn identity() -> Identity;
    /// A controller with parameters `params` in its initial state.
    fn from_params(params: Self::Params) -> Result<Self, ControllerError>;
    /// Current parameters.
    fn parameters(&self) -> &Self::Params;
    /// Replaces the parameters (checked).
    fn set_parameters(&mut self, params: Self::Params) -> Result<(), ControllerError>;
    /// A copy of the state.
    fn state_copy(&self) -> Self::State;
    /// Restores a state (checked).
    fn restore_state(&mut self, state: Self::State) -> Result<(), ControllerError>;
    /// The diagnostic outputs, in order.
    fn diagnostic_specs() -> Vec<DiagnosticSpec>;
    /// Writes the outputs for measurement `m`, allocating nothing: the activations (as
    /// [`Controller::activations`]) to `activations` and the values of the diagnostic outputs to
    /// `diagnostics` (same order and length as the specs), both from one evaluation.
    fn outputs(
        &self,
        m: &Measurement,
        activations: &mut [f64; 10],
        diagnostics: &mut [f64],
    ) -> Result<(), ControllerError>;
}

/// One controller FMU instance's model: the controller, its inputs and its current outputs.
#[derive(Clone, Debug)]
pub struct ControllerFmu<C> {
    controller: C,
    measurement: Measurement,
    activations: [f64; 10],
    diagnostics: Vec<f64>,
    /// Whether `activations` and `diagnostics` are those of the current controller and measurement
    /// (an importer reads the outputs far more often than it changes what they depend on).
    outputs_current: bool,
}

impl<C: FmiController> ControllerFmu<C> {
    /// The controller core.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The inputs as last set.
    pub fn measurement(&self) -> &Measurement {
        &self.measurement
    }

    fn refresh_outputs(&mut self) -> Result<(), ControllerError> {
        self.outputs_current = false;
        self.controller.outputs(
            &self.measurement,
            &mut self.activations,
            &mut self.diagnostics,
        )?;
        self.outputs_current = true;
        Ok(())
    }

    /// Applies `change` to a copy of the parameters and hands the copy to the controller, which checks it.
    fn change_parameters(&mut self, change: impl FnOnce(&mut C::Params)) -> Result<(), String> {
        let mut params = self.controller.parameters().clone();
        change(&mut params);
        self.outputs_current = false;
        self.controller
            .set_parameters(params)
            .map_err(|e| e.to_string())
    }
}

fn parameter_variable<C: FmiController>(
    p: &'static Parameter<C::Params>,
) -> Variable<ControllerFmu<C>> {
    let description = format!("{} {}", p.description, p.range_text());
    let variable = match &p.field {
        Field::Real { min, max, get, set } => Variable::real_parameter(
            p.name.as_str(),
            description,
            p.unit,
            move |m: &ControllerFmu<C>| get(m.controller.parameters()),
            move |m, v| m.change_parameters(|params| set(params, v)),
        )
        .range(Some(*min), Some(*max)),
        Field::Count { min, max, get, set } => {
            let bound = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
            Variable::integer_parameter(
                p.name.as_str(),
                description,
                move |m: &ControllerFmu<C>| {
                    i32::try_from(get(m.controller.parameters())).unwrap_or(i32::MAX)
                },
                move |m, v| {
                    let n = usize::try_from(v)
                        .map_err(|_| format!("\"{}\" = {v} is negative", p.name))?;
                    m.change_parameters(|params| set(params, n))
                },
            )
            .int_range(bound(*min), bound(*max))
        }
    };
    if p.tunable {
        variable.tunable()
    } else {
        variable
    }
}

/// The variable table shared by every controller FMU (see the module documentation for the order).
pub fn controller_variables<C: FmiController>() -> Vec<Variable<ControllerFmu<C>>> {
    let mut v: Vec<Variable<ControllerFmu<C>>> = C::Params::table()
        .iter()
        .map(parameter_variable::<C>)
        .collect();
    for (level, node) in LEVEL_NAMES.iter().enumerate() {
        v.push(Variable::real_input(
            format!("node.{node}.z"),
            format!("lateral coordinate Z of node {node} (+ = right), from the plant"),
            units::MM,
            move |m: &ControllerFmu<C>| m.measurement.z_mm[level],
            move |m, x| {
                m.measurement.z_mm[level] = x;
                m.outputs_current = false;
                Ok(())
            },
        ));
    }
    for (level, node) in LEVEL_NAMES.iter().enumerate() {
        v.push(Variable::real_input(
            format!("node.{node}.z_dot"),
            format!("lateral velocity dZ/dt of node {node}, from the plant"),
            units::MM_PER_S,
            move |m: &ControllerFmu<C>| m.measurement.z_dot_mm_per_s[level],
            move |m, x| {
                m.measurement.z_dot_mm_per_s[level] = x;
                m.outputs_current = false;
                Ok(())
            },
        ));
    }
    for (muscle, name) in MUSCLE_NAMES.iter().enumerate() {
        v.push(
            Variable::real_output(
                format!("muscle.{name}.activation"),
                format!("activation of muscle {name} in [0, 1], to the plant"),
                units::ONE,
                move |m: &ControllerFmu<C>| m.activations[muscle],
            )
            .depends_on(level_inputs(crate::names::level_of_muscle(muscle))),
        );
    }
    for (k, spec) in C::diagnostic_specs().into_iter().enumerate() {
        v.push(
            Variable::real_output(
                spec.name,
                spec.description,
                spec.unit,
                move |m: &ControllerFmu<C>| m.diagnostics.get(k).copied().unwrap_or(f64::NAN),
            )
            .depends_on(spec.direct_inputs),
        );
    }
    v
}

/// The name of output `k`: the activations in muscle order, then the diagnostics in their order.
#[cold]
fn output_name<C: FmiController>(k: usize) -> String {
    match MUSCLE_NAMES.get(k) {
        Some(name) => format!("output muscle.{name}.activation"),
        None => C::diagnostic_specs()
            .into_iter()
            .nth(k - MUSCLE_NAMES.len())
            .map_or_else(|| format!("output {k}"), |s| format!("output {}", s.name)),
    }
}

/// Version of the serialised model payload.
const PAYLOAD_VERSION: u32 = 1;

/// The largest communication step (s) both controllers declare. Their steps are exact for any step
/// (zero-order hold), but the exact weight step has a term in h² and the error integral grows by e h:
/// at 1e6 s and the parameter tables' bounds (η ≤ 1e6 /s, k_e ≤ 1e4 /mm², h1, h3 ≤ 1e3, e_c ≤ 1e3 mm)
/// the h² term stays below 1e31, far from overflow, where 1e308 s made it infinite.
pub const MAX_COMMUNICATION_STEP_S: f64 = 1e6;

#[derive(Serialize, Deserialize)]
#[serde(bound = "P: Serialize + DeserializeOwned, S: Serialize + DeserializeOwned")]
struct Saved<P, S> {
    version: u32,
    model: String,
    params: P,
    measurement: Measurement,
    state: S,
}

fn model_error(e: ControllerError) -> ModelError {
    ModelError::error(e.to_string())
}

impl<C: FmiController> Model for ControllerFmu<C> {
    fn info() -> ModelInfo {
        let id = C::identity();
        ModelInfo {
            model_name: id.model_name,
            model_identifier: id.model_identifier,
            description: id.description,
            author: "spine-cosim",
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 20.0,
                tolerance: None,
                // The spine system's default exchange (fmu_plant::DEFAULT_EXCHANGE_STEP_S; a
                // harness test keeps the three FMUs, the SSD and the CLI equal).
                step_size: Some(1e-4),
            },
            can_handle_variable_communication_step_size: true,
            max_communication_step_size_s: MAX_COMMUNICATION_STEP_S,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        controller_variables::<C>()
    }

    fn new() -> Self {
        // The default parameters are in range by construction (unit test `defaults_are_valid`), so this
        // cannot fail; should it ever, `Described` would fail its own check of the start values.
        let controller = C::from_params(C::Params::default())
            .unwrap_or_else(|e| panic!("default parameters: {e}"));
        let mut model = ControllerFmu {
            controller,
            measurement: Measurement::at_rest(TABLE2_TARGET_Z_MM),
            activations: [0.0; 10],
            diagnostics: vec![0.0; C::diagnostic_specs().len()],
            outputs_current: false,
        };
        let _ = model.refresh_outputs();
        model
    }

    fn prepare_outputs(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        if self.outputs_current {
            return Ok(());
        }
        self.refresh_outputs().map_err(model_error)
    }

    fn exit_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        // Parameters are applied as they are set; the state is the initial one (zero weights/integrals).
        self.refresh_outputs().map_err(model_error)
    }

    fn do_step(
        &mut self,
        _current_time: f64,
        step: f64,
        _ctx: &mut Context,
    ) -> Result<(), ModelError> {
        // The core validates everything before it changes anything, so on error the state is unchanged.
        // An output that the step makes non-finite is refused after the step
        // (`finiteness_after_step`).
        self.controller
            .step(&self.measurement, step)
            .map_err(model_error)?;
        self.refresh_outputs().map_err(model_error)
    }

    /// The step computes every output (activations and diagnostics): each is finite.
    fn finiteness_after_step(&self) -> Finiteness {
        let outputs = || self.activations.iter().chain(&self.diagnostics);
        if outputs().fold(true, |ok, x| ok & x.is_finite()) {
            return Finiteness::Vouched;
        }
        match outputs().enumerate().find(|(_, x)| !x.is_finite()) {
            None => Finiteness::Vouched,
            Some((k, x)) => Finiteness::NotFinite {
                quantity: output_name::<C>(k),
                value: *x,
            },
        }
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        let saved = Saved {
            version: PAYLOAD_VERSION,
            model: C::identity().model_identifier.to_string(),
            params: self.controller.parameters().clone(),
            measurement: self.measurement,
            state: self.controller.state_copy(),
        };
        // Plain finite numbers and vectors (setters reject NaN): serialising into a Vec cannot fail; if it
        // ever did, the bytes would not parse back and `read_state` would say so.
        if let Err(e) = serde_json::to_writer(&mut *out, &saved) {
            out.extend_from_slice(format!("unserialisable: {e}").as_bytes());
        }
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let id = C::identity().model_identifier;
        let saved: Saved<C::Params, C::State> =
            serde_json::from_slice(bytes).map_err(|e| format!("{id} state payload: {e}"))?;
        if saved.version != PAYLOAD_VERSION || saved.model != id {
            return Err(format!(
                "{id} state payload is version {} of model {:?}; this FMU reads version {PAYLOAD_VERSION} of {id:?}",
                saved.version, saved.model
            ));
        }
        saved.measurement.validate().map_err(|e| e.to_string())?;
        let mut controller =
            C::from_params(saved.params).map_err(|e| format!("saved parameters: {e}"))?;
        controller
            .restore_state(saved.state)
            .map_err(|e| format!("saved state: {e}"))?;
        let mut model = ControllerFmu {
            controller,
            measurement: saved.measurement,
            activations: [0.0; 10],
            diagnostics: vec![0.0; C::diagnostic_specs().len()],
            outputs_current: false,
        };
        model.refresh_outputs().map_err(|e| e.to_string())?;
        *self = model;
        Ok(())
    }
}

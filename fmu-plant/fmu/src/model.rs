//! The SpinePlant model: parameters and inputs as set through FMI, the plant built from them when
//! initialisation ends, its state, and the outputs of the current state and inputs.

use crate::saved_state;
use fmi_export::{
    Context, DefaultExperiment, Experiment, Finiteness, Model, ModelError, ModelInfo, Variable,
};
use fmu_plant::names::{N_LEVELS, N_MUSCLES, N_SEGMENTS, NODE_NAMES};
use fmu_plant::{
    MuscleOutput, NewtonMatrixKey, NodeOutput, Plant, PlantError, PlantInputs, PlantParams,
    PlantState, SegmentOutput,
};
use std::cell::OnceCell;
use std::sync::Arc;

/// The muscle and segment outputs of a state and inputs.
#[derive(Clone, Debug, Default)]
pub(crate) struct Loads {
    /// Per muscle.
    pub(crate) muscles: [MuscleOutput; N_MUSCLES],
    /// Per segment.
    pub(crate) segments: [SegmentOutput; N_SEGMENTS],
}

/// One SpinePlant instance's model.
#[derive(Clone, Debug)]
pub struct SpinePlant {
    /// Parameters as set (validated when the plant is built).
    pub(crate) params: PlantParams,
    /// Inputs held over the next step.
    pub(crate) inputs: PlantInputs,
    /// Experiment start time (s): the load ramp starts here.
    pub(crate) start_time_s: f64,
    /// The plant built from `params` (None until needed or after a parameter changed).
    pub(crate) plant: Option<Arc<Plant>>,
    /// The plant's state (None until the plant is built).
    pub(crate) state: Option<PlantState>,
    /// Node outputs of `state` (valid when `outputs_valid`).
    pub(crate) nodes: [NodeOutput; N_LEVELS],
    pub(crate) outputs_valid: bool,
    /// Muscle and segment outputs of `state` and `inputs`, computed when first read after a step or
    /// a change: a master exchanges the node outputs every step but reads these only when it
    /// records them.
    pub(crate) loads: OnceCell<Loads>,
}

impl SpinePlant {
    /// Parameters in effect.
    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    /// Mark the plant for rebuilding after a parameter changed.
    pub(crate) fn parameter_changed(&mut self) {
        self.plant = None;
        self.state = None;
        self.outputs_changed();
    }

    /// Mark the outputs that depend on the inputs stale after an input changed: the muscle
    /// outputs (the node outputs are those of the state alone).
    pub(crate) fn input_changed(&mut self) {
        self.loads.take();
    }

    /// Mark every output stale.
    pub(crate) fn outputs_changed(&mut self) {
        self.outputs_valid = false;
        self.loads.take();
    }

    /// The muscle and segment outputs of the current state and inputs (zero without a plant).
    pub(crate) fn loads(&self) -> &Loads {
        self.loads.get_or_init(|| match (&self.plant, &self.state) {
            (Some(plant), Some(state)) => Loads {
                muscles: plant.muscle_outputs(state, &self.inputs),
                segments: plant.segment_outputs(state),
            },
            _ => Loads::default(),
        })
    }

    /// Build the plant (if needed) and bring the outputs up to date.
    fn ensure_plant_and_outputs(&mut self) -> Result<(), ModelError> {
        if self.plant.is_none() {
            let plant = Plant::new(self.params.clone()).map_err(|e| {
                ModelError::error(format!(
                    "the plant cannot be built from the parameters: {e}"
                ))
            })?;
            let mut state = plant.initial_state();
            state.time_s = 0.0;
            // Storage for the iteration matrix's key, so that the first fmi2DoStep allocates
            // nothing either; a step of 0 s marks it as not built yet, which `advance` treats as
            // no key (it builds the matrix at its first step, exactly as without one).
            state.newton_matrix = Some(NewtonMatrixKey {
                displacement: vec![0.0; plant.n_dofs()],
                velocity: vec![0.0; plant.n_dofs()],
                activation: [0.0; N_MUSCLES],
                step_s: 0.0,
            });
            self.state = Some(state);
            self.plant = Some(Arc::new(plant));
            self.outputs_changed();
        }
        if !self.outputs_valid {
            let (Some(plant), Some(state)) = (&self.plant, &self.state) else {
                return Err(ModelError::error("internal error: plant without state"));
            };
            self.nodes = plant.node_outputs(state);
            self.outputs_valid = true;
        }
        Ok(())
    }
}

/// The largest communication step (s) SpinePlant declares: with the default mesh (15 dofs) and
/// sub-step (1 ms) it is 1e5 sub-steps, 1.5e6 dof-sub-steps, within [`MAX_DOF_SUBSTEPS_PER_STEP`].
pub const MAX_COMMUNICATION_STEP_S: f64 = 100.0;

/// The most work one `fmi2DoStep` may take, in sub-steps times dofs: 2e6, about 0.2-0.6 s at the
/// measured 110-290 ns per dof and sub-step of a converging Newton iteration (the plant at opt-level 2,
/// 15 to 15 360 dofs, on this project's shared machine). A step that needs more is refused before any work, naming what to
/// change, instead of running for minutes.
pub const MAX_DOF_SUBSTEPS_PER_STEP: f64 = 2e6;

/// Refuses a step of `step_s` (s) whose sub-steps would exceed [`MAX_DOF_SUBSTEPS_PER_STEP`] or would
/// not change the plant's time `time_s` (s).
fn check_step_cost(plant: &Plant, time_s: f64, step_s: f64) -> Result<(), ModelError> {
    let p = plant.params();
    let substeps = (step_s / p.max_substep_s).ceil().max(1.0);
    let work = substeps * plant.n_dofs() as f64;
    if work > MAX_DOF_SUBSTEPS_PER_STEP {
        return Err(ModelError::error(format!(
            "a step of {step_s:e} s is {substeps:e} sub-steps of at most integrator.max_substep = {:e} s \
             on {} dofs, more than the {MAX_DOF_SUBSTEPS_PER_STEP:e} dof-sub-steps one call affords; \
             take steps of at most {:e} s, or raise integrator.max_substep or lower \
             beam.elements_per_segment",
            p.max_substep_s,
            plant.n_dofs(),
            MAX_DOF_SUBSTEPS_PER_STEP / plant.n_dofs() as f64 * p.max_substep_s
        )));
    }
    let substep = step_s / substeps;
    if time_s + substep <= time_s {
        return Err(ModelError::error(format!(
            "a sub-step of {substep:e} s does not change the plant's time {time_s:e} s (the resolution \
             of f64 there); take longer steps"
        )));
    }
    Ok(())
}

/// The node output names, in the order of [`node_values`].
const NODE_OUTPUTS: [&str; 6] = ["x", "z", "theta", "x_dot", "z_dot", "theta_dot"];

fn node_values(o: &NodeOutput) -> [f64; 6] {
    [
        o.x_mm,
        o.z_mm,
        o.theta_rad,
        o.x_dot_mm_per_s,
        o.z_dot_mm_per_s,
        o.theta_dot_rad_per_s,
    ]
}

/// Whether every value is finite, without a branch per value (this runs after every step).
fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, x| ok & x.is_finite())
}

/// The first quantity that is not finite, named, of a state that [`all_finite`] refused.
#[cold]
fn first_non_finite(
    time_s: f64,
    vectors: &[(&str, &Vec<f64>)],
    nodes: impl Iterator<Item = [f64; 6]>,
) -> Finiteness {
    let not_finite = |quantity: String, value: f64| Finiteness::NotFinite { quantity, value };
    if !time_s.is_finite() {
        return not_finite("time (s)".into(), time_s);
    }
    for (name, values) in vectors {
        if let Some(k) = values.iter().position(|x| !x.is_finite()) {
            return not_finite(format!("{name} of dof {k}"), values[k]);
        }
    }
    for (node, values) in NODE_NAMES.iter().zip(nodes) {
        if let Some(k) = values.iter().position(|x| !x.is_finite()) {
            return not_finite(format!("output node.{node}.{}", NODE_OUTPUTS[k]), values[k]);
        }
    }
    Finiteness::Unchecked
}

fn step_failure(e: PlantError) -> ModelError {
    match e {
        PlantError::Unstable { .. } => ModelError::discard(format!(
            "the spine became unstable, the simulation must stop: {e}"
        )),
        PlantError::NewtonFailed { .. } => ModelError::discard(format!(
            "the plant's implicit integrator failed (typically a collapsing spine), the simulation must stop: {e}"
        )),
        PlantError::WorkLimit { .. } => ModelError::discard(format!(
            "the plant's implicit integrator gave up, the simulation must stop: {e}"
        )),
        other => ModelError::error(other.to_string()),
    }
}

impl Model for SpinePlant {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "SpinePlant",
            model_identifier: "SpinePlant",
            description: "2D corotational beam-column FE model of the lumbar spine (frontal plane, L1-S1) \
                          with ten Hill muscles and ramped gravity loads (Sharifzadeh-Kermani et al. 2020)",
            author: "spine-cosim",
            version: env!("CARGO_PKG_VERSION"),
            license: "MIT OR Apache-2.0",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 20.0,
                tolerance: None,
                step_size: Some(fmu_plant::DEFAULT_EXCHANGE_STEP_S),
            },
            can_handle_variable_communication_step_size: true,
            max_communication_step_size_s: MAX_COMMUNICATION_STEP_S,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        crate::variables::table()
    }

    fn new() -> Self {
        SpinePlant {
            params: PlantParams::default(),
            inputs: PlantInputs::default(),
            start_time_s: 0.0,
            plant: None,
            state: None,
            nodes: Default::default(),
            outputs_valid: false,
            loads: OnceCell::new(),
        }
    }

    fn setup_experiment(
        &mut self,
        experiment: &Experiment,
        _ctx: &mut Context,
    ) -> Result<(), ModelError> {
        self.start_time_s = experiment.start_time;
        Ok(())
    }

    fn prepare_outputs(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        self.ensure_plant_and_outputs()
    }

    fn exit_initialization(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        self.ensure_plant_and_outputs()?;
        if let Some(plant) = &self.plant {
            ctx.event(&format!(
                "plant built: {} free dofs, loads {:?} N, D = {} mm, {:?} beams",
                plant.n_dofs(),
                self.params.loads_n,
                self.params.origin_distance_mm,
                self.params.theory
            ));
        }
        Ok(())
    }

    fn do_step(
        &mut self,
        _current_time: f64,
        step: f64,
        ctx: &mut Context,
    ) -> Result<(), ModelError> {
        self.ensure_plant_and_outputs()?;
        let (Some(plant), Some(state)) = (&self.plant, &mut self.state) else {
            return Err(ModelError::error("internal error: plant without state"));
        };
        check_step_cost(plant, state.time_s, step)?;
        let report = plant
            .advance(state, &self.inputs, step)
            .map_err(step_failure)?;
        for w in &report.warnings {
            ctx.warning(w);
        }
        self.nodes = plant.node_outputs(state);
        self.outputs_valid = true;
        self.loads.take();
        Ok(())
    }

    /// The state (time, displacements, velocities, accelerations) and the node outputs the step
    /// computed are finite; the muscle and segment outputs, computed from them and the inputs when
    /// first read, are checked there.
    fn finiteness_after_step(&self) -> Finiteness {
        let Some(state) = &self.state else {
            return Finiteness::Unchecked;
        };
        let vectors = [
            ("displacement", &state.displacement),
            ("velocity", &state.velocity),
            ("acceleration", &state.acceleration),
        ];
        let nodes = self.nodes.iter().map(node_values);
        if state.time_s.is_finite()
            && vectors.iter().all(|(_, v)| all_finite(v))
            && nodes.clone().all(|v| all_finite(&v))
        {
            return Finiteness::Vouched;
        }
        first_non_finite(state.time_s, &vectors, nodes)
    }

    fn write_state(&self, out: &mut Vec<u8>) {
        saved_state::write(self, out);
    }

    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        saved_state::read(self, bytes)
    }
}

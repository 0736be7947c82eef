//! A system set up for a fixed-step run: FMUs loaded, connections checked, instances
//! instantiated, parameters applied, initialised; and the stepping, one communication step at a
//! time ([`Simulation::step`]) or to the stop time ([`Simulation::run`]).

use std::sync::Arc;

use super::exchange::{ExchangeError, InputPlan};
use super::order::{derived_order, given_order};
use super::recording::Recording;
use super::{Algorithm, Experiment, MasterError, StepFailure, StepStop};
use crate::fmi::{
    Causality, Fmu, Instance, LogSink, ModelDescription, Status, StepReport, Value, Variability,
};
use crate::results::{Column, ResultSink};
use crate::ssp::{ResolvedConnection, System, SystemError, find_variable, resolve_connections};

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// Communication steps completed.
    pub steps: usize,
    /// The last communication point reached (s).
    pub end_time: f64,
    /// Why the run stopped early, if it did (then the results are incomplete).
    pub failure: Option<StepFailure>,
}

impl RunOutcome {
    /// True if the run reached the stop time.
    pub fn is_complete(&self) -> bool {
        self.failure.is_none()
    }
}

/// A system ready to run (see the module documentation).
pub struct Simulation {
    names: Vec<String>,
    // Declared before `fmus`: instances are freed before their libraries may be unloaded.
    instances: Vec<Instance>,
    fmus: Vec<Fmu>,
    connections: Vec<ResolvedConnection>,
    plans: Vec<InputPlan>,
    plan_of: Vec<Option<usize>>,
    order: Vec<usize>,
    experiment: Experiment,
    recording: Recording,
    /// Communication steps completed: the simulation is at point t_n with n = `steps_done`.
    steps_done: usize,
    /// The step or reading that stopped the simulation, if one did.
    stopped: Option<StepFailure>,
    /// Whether the instances were terminated.
    terminated: bool,
}

fn parse_parameter(
    target: &str,
    value: &str,
    variable: &crate::fmi::ScalarVariable,
) -> Result<Value, SystemError> {
    let fail = |message: String| SystemError::Parameter {
        target: target.to_string(),
        value: value.to_string(),
        message,
    };
    match variable.causality {
        Causality::Parameter | Causality::Input | Causality::Local => {}
        other => {
            return Err(fail(format!(
                "the variable has causality {other:?} (allowed: parameter, input, local)"
            )));
        }
    }
    if variable.variability == Variability::Constant {
        return Err(fail("the variable is a constant".into()));
    }
    Value::parse(variable.kind, value).ok_or_else(|| fail(format!("not a {} value", variable.kind)))
}

impl Simulation {
    /// Loads the FMUs of `system`, checks its connections and parameters and the experiment,
    /// instantiates every component (messages to `log`), calls fmi2SetupExperiment (FMI 3.0: the
    /// same values go to fmi3EnterInitializationMode), applies the parameter values, and
    /// initialises (enter and exit initialisation mode). FMI 2.0 and 3.0 components mix freely.
    pub fn new(
        system: &System,
        experiment: Experiment,
        log: Arc<dyn LogSink>,
    ) -> Result<Simulation, MasterError> {
        experiment.validate()?;
        if system.components.is_empty() {
            return Err(MasterError::Experiment(format!(
                "system `{}` has no components",
                system.name
            )));
        }
        let mut fmus: Vec<Fmu> = Vec::with_capacity(system.components.len());
        for (i, component) in system.components.iter().enumerate() {
            if system.components[..i]
                .iter()
                .any(|c| c.name == component.name)
            {
                return Err(MasterError::Experiment(format!(
                    "two components are called `{}`",
                    component.name
                )));
            }
            let shared = system.components[..i]
                .iter()
                .position(|c| c.source == component.source)
                .map(|j| fmus[j].clone());
            let fmu = match shared {
                Some(fmu) => fmu,
                None => Fmu::load(&component.source).map_err(SystemError::from)?,
            };
            fmus.push(fmu);
        }
        let descriptions: Vec<&ModelDescription> = fmus.iter().map(|f| f.description()).collect();
        let connections = resolve_connections(system, &descriptions)?;
        let mut parameters = Vec::with_capacity(system.parameters.len());
        for binding in &system.parameters {
            let context = format!("parameter {}", binding.target);
            let (index, variable) =
                find_variable(system, &descriptions, &binding.target, &context)?;
            let value = parse_parameter(&binding.target.qualified(), &binding.value, variable)?;
            parameters.push((index, binding.target.variable.clone(), value));
        }
        let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
        let order = match &experiment.algorithm {
            Algorithm::GaussSeidel { order: Some(order) } => given_order(&names, order)?,
            _ => derived_order(names.len(), &connections),
        };
        let recording = Recording::all_outputs(&names, &descriptions);
        let plans = InputPlan::build(names.len(), &connections);
        let mut plan_of = vec![None; names.len()];
        for (p, plan) in plans.iter().enumerate() {
            plan_of[plan.component] = Some(p);
        }

        let mut instances = Vec::with_capacity(names.len());
        for (name, fmu) in names.iter().zip(&fmus) {
            instances.push(fmu.instantiate(name, Arc::clone(&log), true)?);
        }
        for instance in &mut instances {
            instance.setup_experiment(
                experiment.tolerance,
                experiment.start,
                Some(experiment.stop),
            )?;
        }
        for (index, variable, value) in &parameters {
            instances[*index].set_by_name(variable, value)?;
        }
        for instance in &mut instances {
            instance.enter_initialization_mode()?;
        }
        for instance in &mut instances {
            instance.exit_initialization_mode()?;
        }
        Ok(Simulation {
            names,
            instances,
            fmus,
            connections,
            plans,
            plan_of,
            order,
            experiment,
            recording,
            steps_done: 0,
            stopped: None,
            terminated: false,
        })
    }

    /// Component names, in declaration order.
    pub fn component_names(&self) -> &[String] {
        &self.names
    }

    /// The checked connections.
    pub fn connections(&self) -> &[ResolvedConnection] {
        &self.connections
    }

    /// The Gauss-Seidel stepping order (component indices).
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    /// The recorded columns (every output of every component).
    pub fn columns(&self) -> &[Column] {
        &self.recording.columns
    }

    /// The experiment.
    pub fn experiment(&self) -> &Experiment {
        &self.experiment
    }

    /// The loaded FMU of component `index`.
    pub fn fmu(&self, index: usize) -> &Fmu {
        &self.fmus[index]
    }

    /// The instance called `name` (e.g. to read values after a run).
    pub fn instance_mut(&mut self, name: &str) -> Option<&mut Instance> {
        let index = self.names.iter().position(|n| n == name)?;
        Some(&mut self.instances[index])
    }

    fn failure(&self, component: usize, time: f64, status: Status, reason: String) -> StepFailure {
        StepFailure {
            instance: self.names[component].clone(),
            time,
            status,
            reason,
            stop: StepStop::Failed,
            version: self.instances[component].fmi_version(),
        }
    }

    fn exchange_failure(&self, error: ExchangeError, time: f64) -> StepFailure {
        self.failure(
            error.component,
            time,
            Status::Error,
            error.error.to_string(),
        )
    }

    fn step_failure(&self, component: usize, time: f64, report: StepReport) -> StepFailure {
        let reason = match (report.status, self.instances[component].last_message()) {
            (Status::Pending, _) => "asynchronous steps (fmi2Pending) are not supported".into(),
            (_, Some(message)) => message.message,
            (_, None) => "the FMU logged no reason".into(),
        };
        let mut failure = self.failure(component, time, report.status, reason);
        // A failed status says it all; else the flags say why a successful call fell short.
        if report.status.is_success() {
            let last_successful_time = report.last_successful_time.unwrap_or(time);
            failure.stop = if report.terminate_simulation {
                StepStop::TerminateRequested {
                    last_successful_time,
                }
            } else {
                StepStop::EarlyReturn {
                    last_successful_time,
                }
            };
        }
        failure
    }

    /// The current communication point t_n (s): the start time before the first step, the stop
    /// time after the last.
    pub fn time(&self) -> f64 {
        self.experiment.time(self.steps_done)
    }

    /// Communication steps completed so far (n of the current point t_n).
    pub fn steps_done(&self) -> usize {
        self.steps_done
    }

    /// True once the stop time is reached (no step is left).
    pub fn is_finished(&self) -> bool {
        self.steps_done >= self.experiment.step_count()
    }

    /// One communication step from the current point t_n to t_{n+1}: the connected values are
    /// exchanged as the algorithm says, then every component does fmi2DoStep / fmi3DoStep.
    ///
    /// Between steps the caller may read any variable and set inputs through
    /// [`Simulation::instance_mut`] (for instance a load applied from a chosen time on); a value
    /// set on a connected input is overwritten by the next exchange. Recording is the caller's
    /// choice too ([`Simulation::record`]).
    ///
    /// Fails with [`MasterError::Step`] when an FMU does not complete the step (Discard, Error,
    /// Fatal, fmi2Pending; for FMI 3.0 also an early return or a request to terminate, see
    /// [`StepStop`]) or a connected value cannot be read or set: the simulation stays at t_n and
    /// every later call returns the same failure. Fails with
    /// [`MasterError::Experiment`] when the stop time is already reached.
    pub fn step(&mut self) -> Result<(), MasterError> {
        if let Some(failure) = &self.stopped {
            return Err(MasterError::Step(failure.clone()));
        }
        if self.is_finished() {
            return Err(MasterError::Experiment(format!(
                "the simulation is at its stop time {} s: no step is left",
                self.experiment.stop
            )));
        }
        self.advance().map_err(MasterError::Step)
    }

    /// Reads every recorded output ([`Simulation::columns`]) at the current point and writes one
    /// row to `sink` (whose `begin` the caller has called once with the columns). A value that
    /// cannot be read fails with [`MasterError::Step`], as a failed step does.
    pub fn record(&mut self, sink: &mut dyn ResultSink) -> Result<(), MasterError> {
        match self.record_row(sink)? {
            Some(failure) => Err(MasterError::Step(failure)),
            None => Ok(()),
        }
    }

    /// fmi2Terminate / fmi3Terminate on every instance, once (when the caller is done stepping; [`Simulation::run`]
    /// calls it when it reaches the stop time). Later calls do nothing.
    pub fn terminate(&mut self) -> Result<(), MasterError> {
        if self.terminated {
            return Ok(());
        }
        self.terminated = true;
        for instance in &mut self.instances {
            instance.terminate()?;
        }
        Ok(())
    }

    /// Runs from the current point to the stop time (from the start, if no step was taken),
    /// recording every output at the current point, at every point t_n with n a multiple of
    /// `record_every`, and at the stop time into `sink` (its `begin` is called first);
    /// `progress` receives the time (s) at each recorded point. A step that an FMU does not
    /// complete (Discard, Error, Fatal, an FMI 3.0 early return or request to terminate) stops the
    /// run: the outcome names it with the FMU's reason, and the rows so far are in the sink. At the stop time the instances are
    /// terminated.
    pub fn run(
        &mut self,
        sink: &mut dyn ResultSink,
        progress: &mut dyn FnMut(f64),
    ) -> Result<RunOutcome, MasterError> {
        sink.begin(&self.recording.columns).map_err(results_error)?;
        if let Some(failure) = self.stopped.clone() {
            return Ok(self.outcome(Some(failure)));
        }
        if let Some(failure) = self.record_row(sink)? {
            return Ok(self.outcome(Some(failure)));
        }
        progress(self.time());
        let count = self.experiment.step_count();
        let every = self.experiment.record_every;
        while !self.is_finished() {
            if let Err(failure) = self.advance() {
                return Ok(self.outcome(Some(failure)));
            }
            let done = self.steps_done;
            if done.is_multiple_of(every) || done == count {
                if let Some(failure) = self.record_row(sink)? {
                    return Ok(self.outcome(Some(failure)));
                }
                progress(self.time());
            }
        }
        self.terminate()?;
        Ok(self.outcome(None))
    }

    fn outcome(&self, failure: Option<StepFailure>) -> RunOutcome {
        RunOutcome {
            steps: self.steps_done,
            end_time: self.time(),
            failure,
        }
    }

    /// Samples the outputs and writes the row; a value that cannot be read is the simulation's
    /// failure (returned, and remembered so that no further step is taken).
    fn record_row(
        &mut self,
        sink: &mut dyn ResultSink,
    ) -> Result<Option<StepFailure>, MasterError> {
        let time = self.time();
        if let Err((component, error)) = self.recording.sample(&mut self.instances) {
            let failure = self.failure(component, time, Status::Error, error.to_string());
            self.stopped = Some(failure.clone());
            return Ok(Some(failure));
        }
        sink.row(time, &self.recording.row).map_err(results_error)?;
        Ok(None)
    }

    /// One communication step from the current point; on failure the simulation stays there and
    /// remembers why.
    fn advance(&mut self) -> Result<(), StepFailure> {
        let n = self.steps_done;
        let result = match self.experiment.algorithm {
            Algorithm::Jacobi => self.jacobi_step(n),
            Algorithm::GaussSeidel { .. } => self.gauss_seidel_step(n),
        };
        match result {
            Ok(()) => {
                self.steps_done = n + 1;
                Ok(())
            }
            Err(failure) => {
                self.stopped = Some(failure.clone());
                Err(failure)
            }
        }
    }

    /// Jacobi: every connected output at t_n is read, then every input set, then every
    /// component steps.
    fn jacobi_step(&mut self, n: usize) -> Result<(), StepFailure> {
        let time = self.experiment.time(n);
        let step = self.experiment.time(n + 1) - time;
        for p in 0..self.plans.len() {
            if let Err(e) = self.plans[p].pull(&mut self.instances) {
                return Err(self.exchange_failure(e, time));
            }
        }
        for p in 0..self.plans.len() {
            if let Err(e) = self.plans[p].push(&mut self.instances) {
                return Err(self.exchange_failure(e, time));
            }
        }
        for i in 0..self.instances.len() {
            self.do_step(i, time, step)?;
        }
        Ok(())
    }

    /// Gauss-Seidel: in the stepping order, each component receives its inputs (the outputs of
    /// those before it already at t_{n+1}) and steps.
    fn gauss_seidel_step(&mut self, n: usize) -> Result<(), StepFailure> {
        let time = self.experiment.time(n);
        let step = self.experiment.time(n + 1) - time;
        for k in 0..self.order.len() {
            let i = self.order[k];
            if let Some(p) = self.plan_of[i] {
                let plan = &mut self.plans[p];
                if let Err(e) = plan
                    .pull(&mut self.instances)
                    .and_then(|()| plan.push(&mut self.instances))
                {
                    return Err(self.exchange_failure(e, time));
                }
            }
            self.do_step(i, time, step)?;
        }
        Ok(())
    }

    fn do_step(&mut self, component: usize, time: f64, step: f64) -> Result<(), StepFailure> {
        let report = self.instances[component].step(time, step, true);
        if report.is_complete() {
            Ok(())
        } else {
            Err(self.step_failure(component, time, report))
        }
    }
}

fn results_error(error: std::io::Error) -> MasterError {
    MasterError::Results {
        path: "results".into(),
        error,
    }
}

//! Fixed-step co-simulation algorithms (Jacobi, Gauss-Seidel) over connected FMU instances.
//!
//! ```no_run
//! use std::sync::Arc;
//! use fmi_master::fmi::StderrSink;
//! use fmi_master::master::{Algorithm, Experiment, Simulation};
//! use fmi_master::results::Table;
//! use fmi_master::ssp::{Component, System, Wiring};
//! let system = System {
//!     name: "plant and controller".into(),
//!     components: vec![
//!         Component { name: "plant".into(), source: "dist/SpinePlant.fmu".into() },
//!         Component { name: "controller".into(), source: "dist/NeuroFuzzyController.fmu".into() },
//!     ],
//!     wiring: Wiring::IdenticalNames,
//!     parameters: vec![],
//! };
//! let experiment = Experiment { start: 0.0, stop: 20.0, step: 0.001, algorithm: Algorithm::Jacobi,
//!                               record_every: 10, tolerance: None };
//! let mut simulation = Simulation::new(&system, experiment, Arc::new(StderrSink::default()))?;
//! let mut table = Table::default();
//! let outcome = simulation.run(&mut table, &mut |_t| {})?;
//! assert!(outcome.is_complete());
//! # Ok::<(), fmi_master::master::MasterError>(())
//! ```
//!
//! [`Simulation::run`] is the whole experiment in one call. To act between communication
//! steps, step it yourself: [`Simulation::step`] advances one step (same exchange, same
//! algorithm), [`Simulation::time`] is the current point, [`Simulation::instance_mut`] reads and
//! sets variables in between, [`Simulation::record`] writes a row when you want one. For
//! instance, a 100 N load on the plant's input `load.L1.extra` from 20 s to 20.5 s:
//!
//! ```no_run
//! # use std::sync::Arc;
//! # use fmi_master::fmi::NullSink;
//! # use fmi_master::master::{Experiment, Simulation};
//! # use fmi_master::ssp::System;
//! # fn example(system: &System, experiment: Experiment) -> Result<(), fmi_master::master::MasterError> {
//! let mut simulation = Simulation::new(system, experiment, Arc::new(NullSink))?;
//! let plant = simulation.component_names().iter().position(|n| n == "plant").unwrap();
//! let extra = simulation.fmu(plant).description().variable("load.L1.extra").unwrap().value_reference;
//! while !simulation.is_finished() {
//!     let t = simulation.time();
//!     let load = if (20.0..20.5).contains(&t) { 100.0 } else { 0.0 };
//!     simulation.instance_mut("plant").unwrap().set_real(&[extra], &[load])?;
//!     simulation.step()?;
//! }
//! simulation.terminate()?;
//! # Ok(()) }
//! ```

mod error;
mod exchange;
mod experiment;
mod order;
mod recording;
mod simulation;

pub use error::{MasterError, StepFailure, StepStop};
pub use experiment::{Algorithm, Experiment};
pub use order::{derived_order, given_order};
pub use simulation::{RunOutcome, Simulation};

//! Fixed-step co-simulation algorithms (Jacobi, Gauss-Seidel) over connected FMU instances.
//!
//! ```no_run
//! use std::sync::Arc;
//! use harness::master::{Algorithm, Experiment, Simulation};
//! use harness::results::Table;
//! use harness::ssp::spine_system;
//! let system = spine_system("dist/SpinePlant.fmu".as_ref(), "dist/NeuroFuzzyController.fmu".as_ref(), vec![]);
//! let experiment = Experiment { start: 0.0, stop: 20.0, step: 0.001, algorithm: Algorithm::Jacobi,
//!                               record_every: 10, tolerance: None };
//! let mut simulation = Simulation::new(&system, experiment, Arc::new(harness::fmi::StderrSink::default()))?;
//! let mut table = Table::default();
//! let outcome = simulation.run(&mut table, &mut |_t| {})?;
//! assert!(outcome.is_complete());
//! # Ok::<(), harness::master::MasterError>(())
//! ```

mod error;
mod exchange;
mod experiment;
mod order;
mod recording;
mod simulation;

pub use error::{MasterError, StepFailure};
pub use experiment::{Algorithm, Experiment};
pub use order::{derived_order, given_order};
pub use simulation::{RunOutcome, Simulation};

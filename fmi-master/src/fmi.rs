//! Loading FMI 2.0 and FMI 3.0 co-simulation FMUs: archive extraction, modelDescription parsing,
//! binary loading, and one safe API over the instances of both standards. Every input is bounded
//! ([`limits`]) and checked before it is used, whatever its standard; only a binary inside the FMU
//! is ever loaded ([`loading`]).
//!
//! ```no_run
//! use std::sync::Arc;
//! use fmi_master::fmi::{Fmu, StderrSink};
//! let fmu = Fmu::load("dist/SpinePlant.fmu".as_ref())?;
//! let mut plant = fmu.instantiate("plant", Arc::new(StderrSink::default()), false)?;
//! plant.setup_experiment(None, 0.0, Some(20.0))?;
//! plant.enter_initialization_mode()?;
//! plant.exit_initialization_mode()?;
//! let status = plant.do_step(0.0, 0.001, true);
//! # Ok::<(), fmi_master::fmi::FmiError>(())
//! ```

pub mod archive;
pub mod binary;
mod description_rules;
mod error;
mod fmu;
mod instance;
pub mod limits;
pub mod loading;
pub mod logger;
pub mod model_description;
mod status;
pub(crate) mod xml;

pub use binary::preload_global;
pub use error::{FmiError, InvalidAttribute};
pub(crate) use fmu::FmuInner;
pub use fmu::{Fmu, PLATFORM, PLATFORM3, file_uri, platform};
pub use instance::{FmuState, Instance, StepReport};
pub use logger::{CollectingSink, LogMessage, LogSink, NullSink, StderrSink};
pub use model_description::{
    Causality, FmiVersion, Initial, ModelDescription, ModelStructure, ScalarVariable, Unknown,
    Value, Variability, VariableType,
};
pub use status::Status;

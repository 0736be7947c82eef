//! The FFI test kit of the workspace's FMUs (a dev-dependency): load a built FMU shared library as an
//! importer does ([`Fmu::load`]), or bind the functions `fmi_export::export_fmi2!` generated in the test
//! binary itself ([`linked_api!`]); drive instances through the raw FMI 2.0 calls with a recording
//! logger ([`Instance`]); and run the generic batteries on any of them ([`battery`]): bad calls and
//! illegal sequences, NaN and infinite values, instances in threads, FMU-state round trips, memory.
//! The batteries that both FMI versions share are generic over [`Importer`] / [`Session`]; [`Fmu3`]
//! (module [`fmi3`]) binds the `fmi3*` functions of an FMI 3.0 library for them, and
//! [`ffi_batteries3!`] runs them on an FMI 3.0 FMU crate.
//!
//! A test of an FMU crate loads its library with `Fmu::load::<ItsModel>("its_crate_name")`, describes
//! a run with a [`battery::Scenario`] (step, parameters, inputs of step k along a trajectory), and calls
//! the batteries; `tests/ffi_batteries.rs` of each FMU crate does exactly that.

pub mod api;
pub mod battery;
pub mod driver;
pub mod fmi3;
pub mod instance;
pub mod layout;
pub mod log;

pub use api::{Api, library_path};
pub use driver::{Importer, Session, Status};
pub use fmi3::{Fmu3, Instance3};
pub use instance::{
    Args, CO_SIMULATION, DISCARD, ERROR, Fmu, FmuState, Instance, MODEL_EXCHANGE, OK, WARNING,
};
pub use layout::Layout;
pub use log::Message;

/// For [`linked_api!`]: the abi types by a path the calling crate need not depend on.
#[doc(hidden)]
pub use fmi_export;

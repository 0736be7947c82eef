//! A seeded fuzzer of FMI call sequences over packaged FMUs (issue: hostile inputs).
//!
//! [`generate`] makes sequence i of an FMU from (seed, FMU, i) alone: legal and illegal orders,
//! extreme and non-finite values, FMU states got, set, freed, serialised and deserialised from
//! corrupted buffers, up to [`generate::MAX_INSTANCES`] instances. [`driver`] executes one and
//! checks each answer against a shadow of the instance, through the functions of the FMU's FMI
//! version: [`fmi2`] (the kit's FFI loader) or [`fmi3`] (its own bindings of the `fmi3*`
//! functions), each with its version's state table; [`campaign`] runs batches of sequences in
//! worker processes, so that a crash or a hang is caught, and writes the seeds and call lists of
//! every finding. The operations ([`ops`]), the generator and the checks are shared by both
//! versions; the few functions only one version has are generated only for it.

pub mod campaign;
pub mod driver;
pub mod fmi2;
pub mod fmi3;
pub mod generate;
pub mod ops;
pub mod rng;
pub mod target;

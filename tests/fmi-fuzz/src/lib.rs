//! A seeded fuzzer of FMI call sequences over packaged FMUs (issue: hostile inputs).
//!
//! [`generate`] makes sequence i of an FMU from (seed, FMU, i) alone: legal and illegal orders,
//! extreme and non-finite values, FMU states got, set, freed, serialised and deserialised from
//! corrupted buffers, up to [`generate::MAX_INSTANCES`] instances. [`fmi2`] executes one through the
//! kit's FFI loader and checks each answer against a shadow of the instance; [`campaign`] runs
//! batches of sequences in worker processes, so that a crash or a hang is caught, and writes the
//! seeds and call lists of every finding. The operations ([`ops`]) are independent of the FMI
//! version: a driver for FMI 3.0 executes the same sequences with its own functions and state table.

pub mod campaign;
pub mod fmi2;
pub mod generate;
pub mod ops;
pub mod rng;
pub mod target;

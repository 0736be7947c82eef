//! FMI 2.0 co-simulation master: FMU loading, SSP systems, fixed-step algorithms, results, and the
//! `spine-cosim` CLI.

pub mod cli;
pub mod fmi;
pub mod master;
pub mod report;
pub mod results;
pub mod ssp;
pub mod summary;

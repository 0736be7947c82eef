//! FMI 2.0 and 3.0 co-simulation importer and fixed-step master: FMU loading ([`fmi`]), system
//! descriptions in SSP 1.0 ([`ssp`]), the Jacobi and Gauss-Seidel algorithms ([`master`]) and
//! recorded results ([`results`]).
//!
//! The crate knows only FMI: no model, no physics, no variable names of any particular system.
//! Applications (such as the `spine-cosim` harness) build their systems on top of it.

pub mod fmi;
pub mod master;
pub mod results;
pub mod ssp;

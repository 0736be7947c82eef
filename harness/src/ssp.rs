//! System descriptions: the built-in spine system and SSP 1.0 (.ssp / .ssd), and the checks of
//! their connections against the FMUs.

mod error;
mod resolve;
mod spine;
mod ssd;
mod system;

pub use error::SystemError;
pub use resolve::{
    ResolvedConnection, find_variable, identical_name_connections, resolve_connections,
    unit_conversion,
};
pub use spine::{CONTROLLER, PLANT, spine_system};
pub use ssd::{SystemFile, parse_ssd, read_ssv};
pub use system::{Component, Connection, Endpoint, ParameterBinding, System, Wiring};

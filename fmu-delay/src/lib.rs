//! TransportDelay FMU: [`CHANNELS`] real inputs `u[k]` to real outputs `y[k]`, each output the input
//! delayed by the fixed parameter `delay` (s), behind the FMI 2.0 co-simulation interface of
//! [`fmi_export`], model identifier `TransportDelay`.
//!
//! Placed between the SpinePlant's node outputs and a controller's inputs (`systems/spine-delayed.ssd`),
//! it models the neural delay of the loop without changing either FMU. See [`delay`] for the exact
//! behaviour and `documentation/_main.html` for the user's view.

pub mod delay;
pub mod documentation;
mod model;

pub use delay::{CHANNELS, DelayLine};
pub use model::TransportDelay;

fmi_export::export_fmi2!(TransportDelay);

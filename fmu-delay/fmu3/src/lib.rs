//! TransportDelay as an FMI 3.0 co-simulation FMU: the same model, variable table and saved state as
//! the FMI 2.0 FMU (`transport-delay-fmu`), compiled from the same source files, behind the FMI 3.0
//! interface of [`fmi_export::fmi3`]. The files are included rather than the FMI 2.0 crate linked
//! because a cdylib exports the `#[no_mangle]` functions of the crates it links: linking the FMI 2.0
//! crate would put its 34 `fmi2*` functions into this binary too.

#[path = "../../src/delay.rs"]
pub mod delay;
#[path = "../../src/model.rs"]
mod model;

pub use delay::{CHANNELS, DelayLine};
pub use model::TransportDelay;

fmi_export::export_fmi3!(TransportDelay);

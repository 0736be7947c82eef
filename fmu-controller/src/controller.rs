//! What every controller core offers: the swap contract of the controller FMUs, without FFI.

use crate::error::ControllerError;
use crate::measurement::Measurement;

/// A controller of the ten muscles from the five nodes' lateral position and velocity.
///
/// Time model (FMI co-simulation, zero-order hold): [`Controller::activations`] is the output for the
/// current state and the given measurement (direct feedthrough); [`Controller::step`] advances the internal
/// state over `h_s` seconds with that measurement held constant.
pub trait Controller {
    /// Muscle activations (1, in [0, 1]) in [`crate::names::MUSCLE_NAMES`] order.
    fn activations(&self, measurement: &Measurement) -> Result<[f64; 10], ControllerError>;
    /// Advances the internal state over `h_s` (s) with `measurement` held; on error the state is unchanged.
    fn step(&mut self, measurement: &Measurement, h_s: f64) -> Result<(), ControllerError>;
    /// Returns to the initial state of the parameters (the pre-activated one; zero integrals and
    /// weights by default); parameters are kept.
    fn reset(&mut self);
}

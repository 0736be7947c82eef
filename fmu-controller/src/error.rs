//! Errors of the controller cores.

use thiserror::Error;

/// What went wrong in a controller core; `Display` is one readable line naming the culprit and what is allowed.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ControllerError {
    /// A parameter value is out of its range (or not finite).
    #[error("parameter `{name}` = {value} is invalid: allowed {allowed}")]
    InvalidParameter {
        /// Parameter name (as in the FMU's variable table).
        name: String,
        /// The rejected value, formatted.
        value: String,
        /// The allowed values.
        allowed: String,
    },
    /// No parameter of this name exists.
    #[error("unknown parameter `{name}`")]
    UnknownParameter {
        /// The name asked for.
        name: String,
    },
    /// An input (measurement or step size) is not acceptable.
    #[error("input `{name}` = {value} is invalid: allowed {allowed}")]
    InvalidInput {
        /// Input name (e.g. `node.L3.z`, `step_size`).
        name: String,
        /// The rejected value, formatted.
        value: String,
        /// The allowed values.
        allowed: String,
    },
    /// A state given to `set_state` does not fit this controller's parameters.
    #[error("state does not fit the controller: {reason}")]
    InvalidState {
        /// What does not fit.
        reason: String,
    },
}

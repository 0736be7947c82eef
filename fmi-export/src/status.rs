//! `fmi2Status` as a Rust enum, ordered by severity.

use crate::abi::fmi2Status;

/// The status an FMI function returns; the order is the severity (Ok < Warning < ... < Fatal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// fmi2OK.
    Ok,
    /// fmi2Warning.
    Warning,
    /// fmi2Discard.
    Discard,
    /// fmi2Error.
    Error,
    /// fmi2Fatal.
    Fatal,
    /// fmi2Pending (never returned by this layer; listed for `fmi2GetStatus`).
    Pending,
}

impl Status {
    /// The C value.
    pub fn code(self) -> fmi2Status {
        match self {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
            Status::Pending => 5,
        }
    }

    /// The status of a C value, if it is one.
    pub fn from_code(code: fmi2Status) -> Option<Status> {
        [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ]
        .into_iter()
        .find(|s| s.code() == code)
    }
}

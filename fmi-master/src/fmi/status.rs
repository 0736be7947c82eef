//! `fmi2Status` and `fmi3Status` as one Rust enum.

use std::ffi::c_int;

use super::FmiVersion;

/// The status an FMI function returns (FMI 3.0 has the same ones but Pending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// fmi2OK: all well.
    Ok,
    /// fmi2Warning: done, but something is questionable (see the log).
    Warning,
    /// fmi2Discard: the step was not completed (e.g. the FMU cannot reach the end of it).
    Discard,
    /// fmi2Error: the call failed; the instance may only be read, reset or freed.
    Error,
    /// fmi2Fatal: the FMU is unusable.
    Fatal,
    /// fmi2Pending: an asynchronous step is still running.
    Pending,
}

impl Status {
    /// Converts the C value; values outside the enumeration count as fmi2Fatal.
    pub fn from_raw(raw: c_int) -> Status {
        match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }

    /// Converts the C value of an `fmi3Status`; values outside the enumeration count as
    /// fmi3Fatal.
    pub fn from_raw3(raw: c_int) -> Status {
        match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            _ => Status::Fatal,
        }
    }

    /// The name used in the standard of `version`, e.g. `fmi3Discard`.
    pub fn name_in(self, version: FmiVersion) -> &'static str {
        match version {
            FmiVersion::Fmi2 => self.as_str(),
            FmiVersion::Fmi3 => match self {
                Status::Ok => "fmi3OK",
                Status::Warning => "fmi3Warning",
                Status::Discard => "fmi3Discard",
                Status::Error => "fmi3Error",
                Status::Fatal => "fmi3Fatal",
                Status::Pending => "fmi3Pending (not an FMI 3.0 status)",
            },
        }
    }

    /// The name used in the FMI 2.0 standard, e.g. `fmi2Discard`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }

    /// True for OK and Warning: the call did what was asked.
    pub fn is_success(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

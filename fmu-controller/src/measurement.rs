//! The controllers' inputs: lateral position and velocity of the five lumbar nodes.

use crate::error::ControllerError;
use crate::names::LEVEL_NAMES;
use serde::{Deserialize, Serialize};

/// Lateral coordinate and its rate at L1..L5 (index 0 = L1), as the plant outputs them
/// (`node.Li.z`, `node.Li.z_dot`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// Z of each node (mm), +Z = the subject's right.
    pub z_mm: [f64; 5],
    /// Ż of each node (mm/s).
    pub z_dot_mm_per_s: [f64; 5],
}

impl Measurement {
    /// The measurement of a spine resting exactly at `z_mm` (mm) with zero velocity.
    pub fn at_rest(z_mm: [f64; 5]) -> Self {
        Measurement {
            z_mm,
            z_dot_mm_per_s: [0.0; 5],
        }
    }

    /// Checks that every value is finite; the error names the FMU input (`node.Li.z` / `node.Li.z_dot`).
    pub fn validate(&self) -> Result<(), ControllerError> {
        let mut values = self.z_mm.iter().chain(&self.z_dot_mm_per_s);
        if values.all(|v| v.is_finite()) {
            Ok(())
        } else {
            self.first_invalid()
        }
    }

    /// The error of [`Measurement::validate`] for the first value that is not finite.
    #[cold]
    #[inline(never)]
    fn first_invalid(&self) -> Result<(), ControllerError> {
        for (level, name) in LEVEL_NAMES.iter().enumerate() {
            for (value, what) in [
                (self.z_mm[level], "z"),
                (self.z_dot_mm_per_s[level], "z_dot"),
            ] {
                if !value.is_finite() {
                    return Err(ControllerError::InvalidInput {
                        name: format!("node.{name}.{what}"),
                        value: format!("{value}"),
                        allowed: "a finite number".into(),
                    });
                }
            }
        }
        Ok(())
    }
}

/// Checks a communication step size (s): finite and > 0.
pub fn validate_step(h_s: f64) -> Result<(), ControllerError> {
    if h_s.is_finite() && h_s > 0.0 {
        Ok(())
    } else {
        Err(ControllerError::InvalidInput {
            name: "step_size".into(),
            value: format!("{h_s}"),
            allowed: "a finite step > 0 s".into(),
        })
    }
}

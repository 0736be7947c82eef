//! Self-description of tunable constants: name, unit, range, default and meaning.
//!
//! The FMUs build their parameter variables from these tables, so every constant the paper gives and every
//! one we decided is visible, with its unit and allowed range, in the modelDescription and the documentation.

use crate::error::ControllerError;

/// The FMI type a parameter is exposed as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// `Real` (f64).
    Real,
    /// `Integer` (a whole number stored as f64 in the table).
    Integer,
}

/// One named parameter of a controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Variable name, e.g. `target.L1.z`, `controller.eta`.
    pub name: &'static str,
    /// Unit symbol as declared in the modelDescription's UnitDefinitions (`mm`, `mm/s`, `s`, `1/s`, `1`, ...).
    pub unit: &'static str,
    /// Smallest allowed value (inclusive).
    pub min: f64,
    /// Largest allowed value (inclusive).
    pub max: f64,
    /// Default value.
    pub default: f64,
    /// FMI type.
    pub kind: ParamKind,
    /// Whether it may change during the simulation (tunable) or only before it (fixed, e.g. network size).
    pub tunable: bool,
    /// One line: what it is and where it comes from (paper equation/table, or "decided").
    pub description: &'static str,
}

impl ParamSpec {
    /// Checks `value` against this parameter's range and kind; the error names the parameter and the range.
    pub fn check(&self, value: f64) -> Result<(), ControllerError> {
        let whole = self.kind == ParamKind::Real || value.fract() == 0.0;
        if value.is_finite() && value >= self.min && value <= self.max && whole {
            Ok(())
        } else {
            let kind = match self.kind {
                ParamKind::Real => "",
                ParamKind::Integer => "an integer ",
            };
            Err(ControllerError::InvalidParameter {
                name: self.name.into(),
                value: format!("{value}"),
                allowed: format!("{kind}in [{}, {}] {}", self.min, self.max, self.unit),
            })
        }
    }
}

/// A parameter set addressable by name, as the FMU's parameter variables address it.
pub trait ParameterSet {
    /// Every parameter, in the order the FMU declares them.
    fn specs() -> &'static [ParamSpec];
    /// The current value of parameter `name`.
    fn get(&self, name: &str) -> Result<f64, ControllerError>;
    /// Sets parameter `name` after checking its range.
    fn set(&mut self, name: &str, value: f64) -> Result<(), ControllerError>;
    /// The spec of parameter `name`.
    fn spec(name: &str) -> Result<&'static ParamSpec, ControllerError> {
        Self::specs()
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| ControllerError::UnknownParameter { name: name.into() })
    }
    /// Checks every parameter against its spec.
    fn validate(&self) -> Result<(), ControllerError> {
        for spec in Self::specs() {
            spec.check(self.get(spec.name)?)?;
        }
        Ok(())
    }
}

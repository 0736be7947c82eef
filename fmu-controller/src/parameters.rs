//! The controllers' parameter tables: one entry per tunable constant, bound to its field of the parameter
//! struct, with its FMI name, typed unit, range, variability and meaning.
//!
//! The same table checks a parameter set ([`Parameters::validate`]), sets a parameter by its FMU name
//! ([`Parameters::set`], for command lines), and gives the FMUs their parameter variables and the
//! documentation's parameter table. Defaults are not in the table: they are the struct's `Default`, read
//! through the field binding.

use crate::error::ControllerError;
use fmi_export::units::Unit;

/// Reads a field of the parameter struct `P`.
type Get<P, T> = Box<dyn Fn(&P) -> T + Send + Sync>;
/// Writes a field of the parameter struct `P`.
type Set<P, T> = Box<dyn Fn(&mut P, T) + Send + Sync>;

/// The field a parameter is bound to, with its type and allowed range (inclusive).
pub enum Field<P> {
    /// A real number (FMI Real).
    Real {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// Reads the field.
        get: Get<P, f64>,
        /// Writes the field (the value is checked first).
        set: Set<P, f64>,
    },
    /// A count (FMI Integer), e.g. the number of membership functions.
    Count {
        /// Smallest allowed value.
        min: usize,
        /// Largest allowed value.
        max: usize,
        /// Reads the field.
        get: Get<P, usize>,
        /// Writes the field (the value is checked first).
        set: Set<P, usize>,
    },
}

/// One parameter of a controller: an FMI parameter variable bound to one field of `P`.
pub struct Parameter<P> {
    /// FMU variable name, e.g. `target.L1.z`, `controller.eta`.
    pub name: String,
    /// Unit (of the value in the field; `ONE` for counts).
    pub unit: Unit,
    /// Whether it may change between steps (tunable) or only before initialisation ends (fixed).
    pub tunable: bool,
    /// One line: what it is and where it comes from (paper equation/table, or "decided").
    pub description: &'static str,
    /// The bound field and its range.
    pub field: Field<P>,
}

impl<P> Parameter<P> {
    /// A tunable real parameter in `[min, max]` `unit`, reading and writing the field `get`/`set` bind.
    pub fn real(
        name: impl Into<String>,
        unit: Unit,
        (min, max): (f64, f64),
        description: &'static str,
        get: impl Fn(&P) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut P, f64) + Send + Sync + 'static,
    ) -> Self {
        Parameter {
            name: name.into(),
            unit,
            tunable: true,
            description,
            field: Field::Real {
                min,
                max,
                get: Box::new(get),
                set: Box::new(set),
            },
        }
    }

    /// A fixed count parameter in `[min, max]` (dimensionless).
    pub fn count(
        name: impl Into<String>,
        (min, max): (usize, usize),
        description: &'static str,
        get: impl Fn(&P) -> usize + Send + Sync + 'static,
        set: impl Fn(&mut P, usize) + Send + Sync + 'static,
    ) -> Self {
        Parameter {
            name: name.into(),
            unit: fmi_export::units::ONE,
            tunable: false,
            description,
            field: Field::Count {
                min,
                max,
                get: Box::new(get),
                set: Box::new(set),
            },
        }
    }

    /// The same parameter, fixed: settable only before initialisation ends.
    pub fn fixed(mut self) -> Self {
        self.tunable = false;
        self
    }

    /// The allowed range as text, e.g. `[0, 1000] 1/s` (the FMU appends it to the description).
    pub fn range_text(&self) -> String {
        match &self.field {
            Field::Real { min, max, .. } => format!("[{min}, {max}] {}", self.unit.name),
            Field::Count { min, max, .. } => format!("[{min}, {max}] {}", self.unit.name),
        }
    }

    /// The value in `params`, as a real number.
    pub fn value(&self, params: &P) -> f64 {
        match &self.field {
            Field::Real { get, .. } => get(params),
            Field::Count { get, .. } => get(params) as f64,
        }
    }

    fn invalid(&self, value: f64) -> ControllerError {
        let kind = match self.field {
            Field::Real { .. } => "",
            Field::Count { .. } => "an integer ",
        };
        ControllerError::InvalidParameter {
            name: self.name.clone(),
            value: format!("{value}"),
            allowed: format!("{kind}in {}", self.range_text()),
        }
    }

    /// Checks the value in `params` against the range; the error names the parameter and the range.
    pub fn check(&self, params: &P) -> Result<(), ControllerError> {
        let ok = match &self.field {
            Field::Real { min, max, get, .. } => {
                let v = get(params);
                v.is_finite() && v >= *min && v <= *max
            }
            Field::Count { min, max, get, .. } => (*min..=*max).contains(&get(params)),
        };
        if ok {
            Ok(())
        } else {
            Err(self.invalid(self.value(params)))
        }
    }

    /// Checks `value` against the range (and, for a count, that it is whole), then writes it into `params`.
    pub fn set(&self, params: &mut P, value: f64) -> Result<(), ControllerError> {
        match &self.field {
            Field::Real { min, max, set, .. } => {
                if !(value.is_finite() && value >= *min && value <= *max) {
                    return Err(self.invalid(value));
                }
                set(params, value);
            }
            Field::Count { min, max, set, .. } => {
                let whole = value.is_finite() && value.fract() == 0.0;
                if !(whole && value >= *min as f64 && value <= *max as f64) {
                    return Err(self.invalid(value));
                }
                set(params, value as usize);
            }
        }
        Ok(())
    }
}

/// A parameter struct described by a table.
pub trait Parameters: Sized + 'static {
    /// Every parameter, in the order the FMU declares them (built once).
    fn table() -> &'static [Parameter<Self>];

    /// The table entry named `name`.
    fn parameter(name: &str) -> Result<&'static Parameter<Self>, ControllerError> {
        Self::table()
            .iter()
            .find(|p| p.name == name)
            .ok_or_else(|| ControllerError::UnknownParameter { name: name.into() })
    }

    /// The current value of parameter `name` (a count as a real number).
    fn get(&self, name: &str) -> Result<f64, ControllerError> {
        Ok(Self::parameter(name)?.value(self))
    }

    /// Sets parameter `name` after checking its range.
    fn set(&mut self, name: &str, value: f64) -> Result<(), ControllerError> {
        Self::parameter(name)?.set(self, value)
    }

    /// Checks every parameter against its range.
    fn validate(&self) -> Result<(), ControllerError> {
        Self::table().iter().try_for_each(|p| p.check(self))
    }
}

/// A real parameter bound to one field expression of the parameter struct `P`:
/// `real!(P, name, unit, (min, max), description, |p| p.field)` reads and writes `p.field`, so the field
/// is named once.
macro_rules! real {
    ($ty:ty, $name:expr, $unit:expr, $range:expr, $desc:expr, |$p:ident| $field:expr) => {
        $crate::parameters::Parameter::real(
            $name,
            $unit,
            $range,
            $desc,
            move |$p: &$ty| $field,
            move |$p: &mut $ty, v: f64| $field = v,
        )
    };
}
pub(crate) use real;

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::units;

    #[derive(Default)]
    struct P {
        x: f64,
        n: usize,
    }

    impl Parameters for P {
        fn table() -> &'static [Parameter<P>] {
            static TABLE: std::sync::OnceLock<Vec<Parameter<P>>> = std::sync::OnceLock::new();
            TABLE.get_or_init(|| {
                vec![
                    real!(P, "p.x", units::MM, (-1.0, 2.0), "x", |p| p.x),
                    Parameter::count("p.n", (2, 15), "n", |p: &P| p.n, |p, n| p.n = n),
                ]
            })
        }
    }

    #[test]
    fn set_checks_the_range_and_writes_the_bound_field() {
        let mut p = P { x: 0.0, n: 2 };
        p.set("p.x", 1.5).unwrap();
        assert_eq!(p.x, 1.5);
        p.set("p.n", 7.0).unwrap();
        assert_eq!(p.n, 7);
        for (name, bad) in [("p.x", 2.5), ("p.x", f64::NAN), ("p.n", 7.5), ("p.n", 1.0)] {
            let err = p.set(name, bad).unwrap_err().to_string();
            assert!(err.contains(name), "{err}");
        }
        assert_eq!((p.x, p.n), (1.5, 7), "a refused value changes nothing");
        assert!(matches!(
            p.set("p.y", 0.0),
            Err(ControllerError::UnknownParameter { .. })
        ));
    }

    #[test]
    fn validate_names_the_field_out_of_range() {
        let p = P { x: 3.0, n: 2 };
        let err = p.validate().unwrap_err().to_string();
        assert_eq!(
            err, "parameter `p.x` = 3 is invalid: allowed in [-1, 2] mm",
            "{err}"
        );
        let p = P { x: 0.0, n: 16 };
        assert!(
            p.validate()
                .unwrap_err()
                .to_string()
                .contains("an integer in [2, 15] 1")
        );
        assert_eq!(P::default().get("p.n").unwrap(), 0.0);
    }
}

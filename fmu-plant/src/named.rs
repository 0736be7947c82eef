//! The plant's parameters by the names the SpinePlant FMU gives them (`beam.EI`, `load.L1.P`,
//! `mass.vertebra`, ...), so that a tool taking FMU variable names (the static analyses' command
//! line) sets the same [`PlantParams`] field the FMU sets. A test of the FMU crate keeps this list
//! and the FMU's variable table equal, name by name and field by field.

use crate::names::NODE_NAMES;
use crate::{BeamTheory, PlantParams};

/// A parameter name or value that cannot be applied. `Display` is one readable line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NamedParameterError {
    /// No plant parameter has this name.
    #[error("the plant has no parameter `{name}`{hint}")]
    Unknown {
        /// The name given.
        name: String,
        /// " (did you mean ...?)" or empty.
        hint: String,
    },
    /// The text is not a value of the parameter's type.
    #[error("{name} = {text}: expected {expected}")]
    BadValue {
        /// The parameter's name.
        name: String,
        /// The text given.
        text: String,
        /// What the parameter takes.
        expected: &'static str,
    },
}

/// Where a named parameter lives in [`PlantParams`], typed as the FMU declares it.
enum Field<'a> {
    /// fmi2Real.
    Real(&'a mut f64),
    /// fmi2Integer counting something (≥ 0).
    Count(&'a mut usize),
    /// fmi2Boolean.
    Flag(&'a mut bool),
    /// fmi2Integer 0 (Timoshenko) or 1 (Euler-Bernoulli).
    Theory(&'a mut BeamTheory),
}

/// The per-level parameters' name patterns: `load.{L}.P`, `geometry.{L}.X`, `geometry.{L}.Z`.
fn level_field<'a>(params: &'a mut PlantParams, name: &str) -> Option<Field<'a>> {
    let mut parts = name.split('.');
    let (group, node, what) = (parts.next()?, parts.next()?, parts.next()?);
    if parts.next().is_some() {
        return None;
    }
    let k = NODE_NAMES.iter().position(|n| *n == node)?;
    Some(Field::Real(match (group, what) {
        ("load", "P") => &mut params.loads_n[k],
        ("geometry", "X") => &mut params.node_x_mm[k],
        ("geometry", "Z") => &mut params.node_z_mm[k],
        _ => return None,
    }))
}

fn field<'a>(params: &'a mut PlantParams, name: &str) -> Option<Field<'a>> {
    use Field::{Count, Flag, Real, Theory};
    Some(match name {
        "load.ramp_time" => Real(&mut params.ramp_time_s),
        "muscle.origin_distance" => Real(&mut params.origin_distance_mm),
        "muscle.f_max" => Real(&mut params.f_max_n),
        "muscle.passive" => Flag(&mut params.passive_force),
        "beam.EI" => Real(&mut params.ei_nmm2),
        "beam.A" => Real(&mut params.area_mm2),
        "beam.I" => Real(&mut params.second_moment_mm4),
        "beam.stiffness_factor" => Real(&mut params.stiffness_factor),
        "beam.poisson_ratio" => Real(&mut params.poisson_ratio),
        "beam.shear_coefficient" => Real(&mut params.shear_coefficient),
        "beam.theory" => Theory(&mut params.theory),
        "beam.elements_per_segment" => Count(&mut params.elements_per_segment),
        "mass.density" => Real(&mut params.density_t_per_mm3),
        "mass.vertebra" => Real(&mut params.vertebra_mass_t),
        "mass.carried_from_loads" => Flag(&mut params.carried_mass_from_loads),
        "mass.vertebra_radius_of_gyration" => Real(&mut params.vertebra_radius_of_gyration_mm),
        "damping.rayleigh_alpha" => Real(&mut params.rayleigh_alpha_per_s),
        "damping.rayleigh_beta" => Real(&mut params.rayleigh_beta_s),
        "integrator.rho_infinity" => Real(&mut params.rho_infinity),
        "integrator.max_substep" => Real(&mut params.max_substep_s),
        "integrator.min_substep" => Real(&mut params.min_substep_s),
        "integrator.newton_tolerance" => Real(&mut params.newton_tolerance_n),
        "integrator.newton_increment_tolerance" => Real(&mut params.newton_increment_tolerance_mm),
        "integrator.max_newton_iterations" => Count(&mut params.max_newton_iterations),
        "stability.lateral_deflection_bound" => Real(&mut params.lateral_deflection_bound_mm),
        _ => return level_field(params, name),
    })
}

/// Every parameter name, in the FMU's order of declaration.
pub fn parameter_names() -> Vec<String> {
    let mut names: Vec<String> = NODE_NAMES.iter().map(|n| format!("load.{n}.P")).collect();
    names.extend(
        [
            "load.ramp_time",
            "muscle.origin_distance",
            "muscle.f_max",
            "muscle.passive",
            "beam.EI",
            "beam.A",
            "beam.I",
            "beam.stiffness_factor",
            "beam.poisson_ratio",
            "beam.shear_coefficient",
            "beam.theory",
            "beam.elements_per_segment",
        ]
        .map(String::from),
    );
    for n in NODE_NAMES {
        names.push(format!("geometry.{n}.X"));
        names.push(format!("geometry.{n}.Z"));
    }
    names.extend(
        [
            "mass.density",
            "mass.vertebra",
            "mass.carried_from_loads",
            "mass.vertebra_radius_of_gyration",
            "damping.rayleigh_alpha",
            "damping.rayleigh_beta",
            "integrator.rho_infinity",
            "integrator.max_substep",
            "integrator.min_substep",
            "integrator.newton_tolerance",
            "integrator.newton_increment_tolerance",
            "integrator.max_newton_iterations",
            "stability.lateral_deflection_bound",
        ]
        .map(String::from),
    );
    names
}

/// Sets the parameter called `name` (its SpinePlant FMU variable name) to the value written in
/// `text`, in the parameter's unit (the FMU's: mm, N, s, t, ...). Reals take any number; the
/// Integers (`beam.elements_per_segment`, `integrator.max_newton_iterations`, `beam.theory`) a
/// whole number (also written as `3.0`); the Booleans `true`, `false`, `1` or `0`. Ranges are
/// not checked here: [`PlantParams::validate`] does that for the whole set.
pub fn set_parameter(
    params: &mut PlantParams,
    name: &str,
    text: &str,
) -> Result<(), NamedParameterError> {
    let bad = |expected| NamedParameterError::BadValue {
        name: name.to_string(),
        text: text.to_string(),
        expected,
    };
    let text = text.trim();
    let Some(field) = field(params, name) else {
        return Err(NamedParameterError::Unknown {
            name: name.to_string(),
            hint: hint(name),
        });
    };
    match field {
        Field::Real(f) => *f = text.parse().map_err(|_| bad("a number"))?,
        Field::Count(n) => {
            *n = whole(text)
                .and_then(|w| usize::try_from(w).ok())
                .ok_or_else(|| bad("a whole number ≥ 0"))?
        }
        Field::Flag(b) => {
            *b = match text {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("true, false, 1 or 0")),
            }
        }
        Field::Theory(t) => {
            *t = match whole(text) {
                Some(0) => BeamTheory::Timoshenko,
                Some(1) => BeamTheory::EulerBernoulli,
                _ => return Err(bad("0 (Timoshenko) or 1 (Euler-Bernoulli)")),
            }
        }
    }
    Ok(())
}

/// A whole number written as an integer or as a float with no fractional part.
fn whole(text: &str) -> Option<i64> {
    if let Ok(n) = text.parse::<i64>() {
        return Some(n);
    }
    let x: f64 = text.parse().ok()?;
    (x.fract() == 0.0 && x.abs() < 9.0e15).then_some(x as i64)
}

/// " (did you mean A, B?)" for the names sharing the given name's group and differing little.
fn hint(name: &str) -> String {
    let group = name.split('.').next().unwrap_or("");
    let close: Vec<String> = parameter_names()
        .into_iter()
        .filter(|n| n.split('.').next() == Some(group) || n.to_lowercase() == name.to_lowercase())
        .collect();
    if close.is_empty() {
        String::new()
    } else {
        format!(" (the plant's {group}.* parameters: {})", close.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_name_is_settable_and_unknown_names_are_refused() {
        for name in parameter_names() {
            let mut p = PlantParams::default();
            let text = match name.as_str() {
                "muscle.passive" => "true",
                "mass.carried_from_loads" => "false",
                "beam.theory" => "1",
                "beam.elements_per_segment" | "integrator.max_newton_iterations" => "3",
                _ => "3.25",
            };
            set_parameter(&mut p, &name, text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_ne!(p, PlantParams::default(), "{name} changed nothing");
        }
        let error = set_parameter(&mut PlantParams::default(), "beam.EJ", "1").unwrap_err();
        assert!(error.to_string().contains("beam.EI"), "{error}");
        assert!(set_parameter(&mut PlantParams::default(), "load.L6.P", "1").is_err());
        assert!(set_parameter(&mut PlantParams::default(), "load.L1.P.x", "1").is_err());
    }

    #[test]
    fn values_are_parsed_by_the_parameters_type() {
        let mut p = PlantParams::default();
        set_parameter(&mut p, "beam.elements_per_segment", "4.0").unwrap();
        assert_eq!(p.elements_per_segment, 4);
        for (name, text) in [
            ("beam.elements_per_segment", "2.5"),
            ("beam.elements_per_segment", "-1"),
            ("beam.theory", "2"),
            ("muscle.passive", "yes"),
            ("beam.EI", "stiff"),
        ] {
            let error = set_parameter(&mut p, name, text).unwrap_err();
            assert!(
                matches!(error, NamedParameterError::BadValue { .. }),
                "{name} = {text}: {error}"
            );
        }
        set_parameter(&mut p, "geometry.L3.Z", "-2.5").unwrap();
        assert_eq!(p.node_z_mm[2], -2.5);
    }
}

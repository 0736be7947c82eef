//! Checking a system's connections against its FMUs' model descriptions, and turning them into
//! value references with unit conversions.
//!
//! A connection must start at an output and end at an input, with the same type on both ends and
//! units that agree: the same unit name, one end without a declared unit, or two units of the
//! same SI dimension that convert by their `BaseUnit` factor and offset (`mm` to `m`, `degC` to
//! `K`). Every input is fed by at most one connection.

use super::SystemError;
use super::system::{Connection, Endpoint, System, Wiring};
use crate::fmi::{Causality, ModelDescription, ScalarVariable, VariableType};

/// A checked connection between two components of a system.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedConnection {
    /// The source, by name.
    pub start: Endpoint,
    /// The destination, by name.
    pub end: Endpoint,
    /// Index of the source component in the system.
    pub start_component: usize,
    /// Value reference of the source output.
    pub start_reference: u32,
    /// Index of the destination component.
    pub end_component: usize,
    /// Value reference of the destination input.
    pub end_reference: u32,
    /// Type accessed on both ends (Enumeration counts as Integer).
    pub kind: VariableType,
    /// Unit conversion: `end = factor · start + offset` (1 and 0 unless the units differ).
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

fn dimension(exponents: &[i32; 8]) -> String {
    let parts: Vec<String> = exponents
        .iter()
        .zip(BASE_NAMES)
        .filter(|(e, _)| **e != 0)
        .map(|(e, n)| {
            if *e == 1 {
                n.to_string()
            } else {
                format!("{n}^{e}")
            }
        })
        .collect();
    if parts.is_empty() {
        "1".into()
    } else {
        parts.join("·")
    }
}

/// The conversion `(factor, offset)` from a value in unit `from` (defined in `from_model`) to
/// unit `to` (defined in `to_model`), or why there is none.
pub fn unit_conversion(
    from_model: &ModelDescription,
    from: Option<&str>,
    to_model: &ModelDescription,
    to: Option<&str>,
) -> Result<(f64, f64), String> {
    let (Some(from), Some(to)) = (from, to) else {
        return Ok((1.0, 0.0));
    };
    if from == to {
        return Ok((1.0, 0.0));
    }
    let base = |model: &ModelDescription, unit: &str| {
        model
            .unit(unit)
            .and_then(|u| u.base_unit.clone())
            .ok_or_else(|| {
                format!(
                    "units `{from}` and `{to}` differ and `{unit}` has no <BaseUnit> in {}'s UnitDefinitions, so they cannot be converted",
                    model.model_name
                )
            })
    };
    let a = base(from_model, from)?;
    let b = base(to_model, to)?;
    if a.exponents != b.exponents {
        return Err(format!(
            "units `{from}` ({}) and `{to}` ({}) have different dimensions (allowed: the same unit, or units that convert)",
            dimension(&a.exponents),
            dimension(&b.exponents)
        ));
    }
    Ok((a.factor / b.factor, (a.offset - b.offset) / b.factor))
}

fn lookup<'a>(
    system: &System,
    descriptions: &'a [&'a ModelDescription],
    endpoint: &Endpoint,
    context: &str,
) -> Result<(usize, &'a ScalarVariable), SystemError> {
    let index = system
        .components
        .iter()
        .position(|c| c.name == endpoint.component)
        .ok_or_else(|| SystemError::UnknownComponent {
            context: context.to_string(),
            component: endpoint.component.clone(),
            known: system
                .components
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        })?;
    let model = descriptions[index];
    let variable =
        model
            .variable(&endpoint.variable)
            .ok_or_else(|| SystemError::UnknownVariable {
                context: context.to_string(),
                component: endpoint.component.clone(),
                model: model.model_name.clone(),
                variable: endpoint.variable.clone(),
            })?;
    Ok((index, variable))
}

/// Finds a component's variable by endpoint: (component index, variable).
pub fn find_variable<'a>(
    system: &System,
    descriptions: &'a [&'a ModelDescription],
    endpoint: &Endpoint,
    context: &str,
) -> Result<(usize, &'a ScalarVariable), SystemError> {
    lookup(system, descriptions, endpoint, context)
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::StructuralParameter => "structuralParameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// Every output of one component connected to the input of the same name in each other
/// component ([`Wiring::IdenticalNames`](super::Wiring::IdenticalNames)).
pub fn identical_name_connections(
    system: &System,
    descriptions: &[&ModelDescription],
) -> Vec<Connection> {
    let mut connections = Vec::new();
    for (i, source) in descriptions.iter().enumerate() {
        for output in source
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            for (j, target) in descriptions.iter().enumerate() {
                if i == j {
                    continue;
                }
                if target
                    .variable(&output.name)
                    .is_some_and(|v| v.causality == Causality::Input)
                {
                    connections.push(Connection {
                        start: Endpoint {
                            component: system.components[i].name.clone(),
                            variable: output.name.clone(),
                        },
                        end: Endpoint {
                            component: system.components[j].name.clone(),
                            variable: output.name.clone(),
                        },
                    });
                }
            }
        }
    }
    connections
}

/// Checks every connection of `system` (whose component `i` has model description
/// `descriptions[i]`) and resolves it.
pub fn resolve_connections(
    system: &System,
    descriptions: &[&ModelDescription],
) -> Result<Vec<ResolvedConnection>, SystemError> {
    assert_eq!(system.components.len(), descriptions.len());
    let derived;
    let connections = match &system.wiring {
        Wiring::Explicit(list) => list,
        Wiring::IdenticalNames => {
            derived = identical_name_connections(system, descriptions);
            &derived
        }
    };
    let mut resolved: Vec<ResolvedConnection> = Vec::with_capacity(connections.len());
    for connection in connections {
        let context = format!("connection {} -> {}", connection.start, connection.end);
        let fail = |message: String| SystemError::Connection {
            start: connection.start.qualified(),
            end: connection.end.qualified(),
            message,
        };
        let (start_component, start) = lookup(system, descriptions, &connection.start, &context)?;
        let (end_component, end) = lookup(system, descriptions, &connection.end, &context)?;
        if start.causality != Causality::Output {
            return Err(fail(format!(
                "the start has causality {} (allowed: output)",
                causality_name(start.causality)
            )));
        }
        if end.causality != Causality::Input {
            return Err(fail(format!(
                "the end has causality {} (allowed: input)",
                causality_name(end.causality)
            )));
        }
        let kind = start.kind.access_type();
        if let Some(unsupported) = [start.kind, end.kind]
            .into_iter()
            .find(|k| !k.is_supported())
        {
            return Err(fail(format!(
                "variables of type {unsupported} cannot be exchanged by this master (allowed: Real/Float64, Integer/Int32, Boolean)"
            )));
        }
        if kind != end.kind.access_type() {
            return Err(fail(format!(
                "types differ: {} -> {} (allowed: the same type on both ends)",
                start.kind, end.kind
            )));
        }
        if let Some(previous) = resolved
            .iter()
            .find(|r| r.end_component == end_component && r.end_reference == end.value_reference)
        {
            return Err(fail(format!(
                "the input is already connected from {} (an input takes one connection)",
                previous.start
            )));
        }
        let (factor, offset) = if kind == VariableType::Real {
            unit_conversion(
                descriptions[start_component],
                start.unit.as_deref(),
                descriptions[end_component],
                end.unit.as_deref(),
            )
            .map_err(fail)?
        } else {
            (1.0, 0.0)
        };
        resolved.push(ResolvedConnection {
            start: connection.start.clone(),
            end: connection.end.clone(),
            start_component,
            start_reference: start.value_reference,
            end_component,
            end_reference: end.value_reference,
            kind,
            factor,
            offset,
        });
    }
    Ok(resolved)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(units: &str) -> ModelDescription {
        let text = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <UnitDefinitions>{units}</UnitDefinitions>
  <ModelVariables/>
</fmiModelDescription>"#
        );
        ModelDescription::parse(&text, "m.xml").unwrap()
    }

    #[test]
    fn converts_units_of_one_dimension_and_refuses_others() {
        let a = model(
            r#"<Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
               <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
               <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>"#,
        );
        let b = model(
            r#"<Unit name="m"><BaseUnit m="1"/></Unit><Unit name="K"><BaseUnit K="1"/></Unit>"#,
        );
        assert_eq!(
            unit_conversion(&a, Some("mm"), &b, Some("m")),
            Ok((0.001, 0.0))
        );
        let (f, o) = unit_conversion(&b, Some("m"), &a, Some("mm")).unwrap();
        assert!((f - 1000.0).abs() < 1e-9 && o == 0.0);
        assert_eq!(
            unit_conversion(&a, Some("degC"), &b, Some("K")),
            Ok((1.0, 273.15))
        );
        assert_eq!(unit_conversion(&a, Some("mm"), &b, None), Ok((1.0, 0.0)));
        assert_eq!(
            unit_conversion(&a, Some("x"), &a, Some("x")),
            Ok((1.0, 0.0))
        );
        let err = unit_conversion(&a, Some("N"), &b, Some("m")).unwrap_err();
        assert!(err.contains("different dimensions"), "{err}");
        let err = unit_conversion(&a, Some("furlong"), &b, Some("m")).unwrap_err();
        assert!(err.contains("has no <BaseUnit>"), "{err}");
    }
}

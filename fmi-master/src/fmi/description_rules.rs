//! Rules of FMI 2.0 (section 2.2) and FMI 3.0 (section 2.4) that a parsed model description must
//! follow and that no single element shows: value references and their aliases, ModelStructure
//! indices, finite values.
//!
//! Aliases: FMI 2.0 lets variables of one base type (Real, Integer/Enumeration, Boolean, String)
//! share a value reference when they always have the same value. Such a set may contain at most
//! one variable the importer sets (an input or a parameter; the standard's clarification in
//! modelica/fmi-standard issue 436); an output in the set of an input or a parameter would only
//! echo what the importer set, so that pair is refused; the independent variable has no aliases.
//! Outputs, locals and calculated parameters may alias each other freely, as Modelica tools do.
//!
//! FMI 3.0 has no shared value references: another name for a variable is an `<Alias>` element
//! inside it, so every value reference names one variable; and it has exactly one independent
//! variable (time). Its `<ModelStructure>` refers to
//! variables by value reference, checked while it is read (`model_description::fmi3`).

use super::model_description::{Causality, ModelDescription, ScalarVariable, Unknown, Value};

/// Most violations listed in one error; the rest are counted.
pub const MAX_REPORTED_VIOLATIONS: usize = 20;

/// The causality as the standard spells it.
pub(crate) fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Parameter => "parameter",
        Causality::StructuralParameter => "structuralParameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn is_set_by_importer(v: &ScalarVariable) -> bool {
    matches!(v.causality, Causality::Input | Causality::Parameter)
}

fn finite_values(md: &ModelDescription, problems: &mut Vec<String>) {
    for v in &md.variables {
        if let Some(Value::Real(start)) = v.start
            && !start.is_finite()
        {
            problems.push(format!(
                "variable `{}` (line {}): start = {start} is not a finite number (a Real start value must be finite)",
                v.name, v.line
            ));
        }
    }
    if let Some(experiment) = &md.default_experiment {
        for (attribute, value) in [
            ("startTime", experiment.start_time),
            ("stopTime", experiment.stop_time),
            ("tolerance", experiment.tolerance),
            ("stepSize", experiment.step_size),
        ] {
            if let Some(value) = value
                && !value.is_finite()
            {
                problems.push(format!(
                    "<DefaultExperiment> {attribute} = {value} is not a finite number"
                ));
            }
        }
    }
}

fn aliases(md: &ModelDescription, problems: &mut Vec<String>) {
    let base_type = |v: &ScalarVariable| v.kind.access_type().as_str();
    // Sorted by (base type, value reference, position): each alias set is a run, in document
    // order within it.
    let mut order: Vec<&ScalarVariable> = md.variables.iter().collect();
    order.sort_by_key(|v| (base_type(v), v.value_reference, v.line));
    let mut shared: Vec<&[&ScalarVariable]> = order
        .chunk_by(|a, b| base_type(a) == base_type(b) && a.value_reference == b.value_reference)
        .filter(|set| set.len() > 1)
        .collect();
    // Report in document order.
    shared.sort_by_key(|set| set[0].line);
    for set in shared {
        let (kind, vr) = (set[0].kind.access_type(), set[0].value_reference);
        let pair = |a: &ScalarVariable, b: &ScalarVariable| {
            format!(
                "variables `{}` ({}) and `{}` ({}) share {kind} value reference {vr}",
                a.name,
                causality_name(a.causality),
                b.name,
                causality_name(b.causality)
            )
        };
        if let Some(independent) = set.iter().find(|v| v.causality == Causality::Independent) {
            let other = set.iter().find(|v| v.name != independent.name).unwrap();
            problems.push(format!(
                "{}: the independent variable cannot have aliases",
                pair(independent, other)
            ));
            continue;
        }
        let set_by_importer: Vec<_> = set.iter().filter(|v| is_set_by_importer(v)).collect();
        if set_by_importer.len() > 1 {
            problems.push(format!(
                "{}: an alias set may hold at most one variable the importer sets (input or parameter)",
                pair(set_by_importer[0], set_by_importer[1])
            ));
            continue;
        }
        if let Some(setter) = set_by_importer.first()
            && let Some(output) = set.iter().find(|v| v.causality == Causality::Output)
        {
            problems.push(format!(
                "{}: an output cannot be an alias of a variable the importer sets ({}), it would only echo that value",
                pair(setter, output),
                causality_name(setter.causality)
            ));
        }
    }
}

fn structure(md: &ModelDescription, problems: &mut Vec<String>) {
    let count = md.variables.len();
    let allowed = if count == 0 {
        "there are no variables".to_string()
    } else {
        format!("allowed: 1 to {count}")
    };
    let lists: [(&str, &[Unknown]); 3] = [
        ("Outputs", &md.model_structure.outputs),
        ("Derivatives", &md.model_structure.derivatives),
        ("InitialUnknowns", &md.model_structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        for unknown in unknowns {
            let place = || format!("<ModelStructure><{list}> line {}", unknown.line);
            let Some(variable) = unknown
                .index
                .checked_sub(1)
                .and_then(|i| md.variables.get(i))
            else {
                problems.push(format!(
                    "{}: index {} is not the index of a variable ({allowed})",
                    place(),
                    unknown.index
                ));
                continue;
            };
            if list == "Outputs" && variable.causality != Causality::Output {
                problems.push(format!(
                    "{}: index {} is `{}` (causality {}); only outputs are listed there",
                    place(),
                    unknown.index,
                    variable.name,
                    causality_name(variable.causality)
                ));
            }
            for &dependency in unknown.dependencies.iter().flatten() {
                if dependency == 0 || dependency > count {
                    problems.push(format!(
                        "{}: `{}` depends on index {dependency}, which is not the index of a variable ({allowed})",
                        place(),
                        variable.name
                    ));
                }
            }
        }
    }
}

fn one_independent_variable(md: &ModelDescription, problems: &mut Vec<String>) {
    let independent: Vec<&str> = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Independent)
        .map(|v| v.name.as_str())
        .collect();
    if independent.len() != 1 {
        let found = if independent.is_empty() {
            "none".to_string()
        } else {
            independent
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        problems.push(format!(
            "FMI 3.0 needs exactly one variable with causality independent (found: {found})"
        ));
    }
}

fn unique_value_references(md: &ModelDescription, problems: &mut Vec<String>) {
    let mut order: Vec<&ScalarVariable> = md.variables.iter().collect();
    order.sort_by_key(|v| (v.value_reference, v.line));
    let mut shared: Vec<&[&ScalarVariable]> = order
        .chunk_by(|a, b| a.value_reference == b.value_reference)
        .filter(|set| set.len() > 1)
        .collect();
    shared.sort_by_key(|set| set[0].line);
    for set in shared {
        problems.push(format!(
            "variables `{}` ({}) and `{}` ({}) share value reference {}: FMI 3.0 value references are unique (another name for a variable is an <Alias>)",
            set[0].name,
            causality_name(set[0].causality),
            set[1].name,
            causality_name(set[1].causality),
            set[0].value_reference
        ));
    }
}

/// Every violation of the rules above in `md`, one line each naming the variable (or the
/// element and its line); at most [`MAX_REPORTED_VIOLATIONS`], then a count of the rest.
/// `fmi3_structure` is `Some` for a description in FMI 3.0's layout, with the violations found
/// while its `<ModelStructure>` was read.
pub(crate) fn violations(
    md: &ModelDescription,
    fmi3_structure: Option<Vec<String>>,
) -> Vec<String> {
    let mut problems = Vec::new();
    finite_values(md, &mut problems);
    if let Some(found_while_reading) = fmi3_structure {
        one_independent_variable(md, &mut problems);
        unique_value_references(md, &mut problems);
        problems.extend(found_while_reading);
    } else {
        aliases(md, &mut problems);
        structure(md, &mut problems);
    }
    if problems.len() > MAX_REPORTED_VIOLATIONS {
        let more = problems.len() - MAX_REPORTED_VIOLATIONS;
        problems.truncate(MAX_REPORTED_VIOLATIONS);
        problems.push(format!("and {more} more"));
    }
    problems
}

#[cfg(test)]
mod tests {
    use crate::fmi::{FmiError, ModelDescription};

    fn description(variables: &str, structure: &str) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
{variables}
  </ModelVariables>
  <ModelStructure>{structure}</ModelStructure>
</fmiModelDescription>"#
        )
    }

    const U_Y: &str = r#"    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="x" valueReference="3"><Real start="1"/></ScalarVariable>"#;

    fn problems(text: &str) -> Vec<String> {
        match ModelDescription::parse(text, "m.xml") {
            Err(FmiError::InvalidDescription { file, problems, .. }) => {
                assert_eq!(file, "m.xml");
                problems
            }
            Ok(_) => Vec::new(),
            Err(other) => panic!("unexpected error: {other}"),
        }
    }

    #[test]
    fn a_valid_description_has_no_violations() {
        let md = description(
            U_Y,
            r#"<Outputs><Unknown index="2" dependencies="1 3"/></Outputs>"#,
        );
        assert_eq!(problems(&md), Vec::<String>::new());
    }

    #[test]
    fn non_finite_start_values_are_named() {
        for bad in ["NaN", "INF", "-INF", "inf", "nan"] {
            let md = description(
                &U_Y.replace(r#"<Real start="1"/>"#, &format!(r#"<Real start="{bad}"/>"#)),
                r#"<Outputs><Unknown index="2"/></Outputs>"#,
            );
            let found = problems(&md);
            assert_eq!(found.len(), 1, "{bad}: {found:?}");
            assert!(
                found[0].starts_with("variable `x` (line 7): start = ")
                    && found[0]
                        .ends_with("is not a finite number (a Real start value must be finite)"),
                "{bad}: {found:?}"
            );
        }
        let md = description(U_Y, r#"<Outputs><Unknown index="2"/></Outputs>"#).replace(
            "<ModelVariables>",
            r#"<DefaultExperiment stopTime="NaN"/><ModelVariables>"#,
        );
        assert_eq!(
            problems(&md),
            ["<DefaultExperiment> stopTime = NaN is not a finite number"]
        );
    }

    #[test]
    fn an_input_and_an_output_may_not_share_a_value_reference() {
        let md = description(
            &U_Y.replace(
                r#"name="y" valueReference="2""#,
                r#"name="y" valueReference="1""#,
            ),
            r#"<Outputs><Unknown index="2"/></Outputs>"#,
        );
        assert_eq!(
            problems(&md),
            [
                "variables `u` (input) and `y` (output) share Real value reference 1: an output cannot be an alias of a variable the importer sets (input), it would only echo that value"
            ]
        );
    }

    #[test]
    fn two_settable_variables_may_not_share_a_value_reference() {
        let md = description(
            &format!(
                "{U_Y}\n    <ScalarVariable name=\"k\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Real start=\"2\"/></ScalarVariable>"
            ),
            r#"<Outputs><Unknown index="2"/></Outputs>"#,
        );
        let found = problems(&md);
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(
            found[0].starts_with("variables `u` (input) and `k` (parameter) share Real value reference 1: an alias set may hold at most one"),
            "{found:?}"
        );
    }

    #[test]
    fn aliases_the_standard_allows_are_accepted() {
        // An output aliasing a local (a Modelica `y = x`), a local aliasing an input, and the same
        // value reference used by variables of different base types.
        let md = description(
            r#"    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="u_alias" valueReference="1"><Real/></ScalarVariable>
    <ScalarVariable name="x" valueReference="2"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="1" causality="input"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1" causality="output"><Boolean/></ScalarVariable>"#,
            r#"<Outputs><Unknown index="4"/><Unknown index="6"/></Outputs>"#,
        );
        assert_eq!(problems(&md), Vec::<String>::new());
        // Integer and Enumeration are one base type.
        let md = description(
            r#"    <ScalarVariable name="n" valueReference="1" causality="input"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="1" causality="output"><Enumeration declaredType="E"/></ScalarVariable>"#,
            r#"<Outputs><Unknown index="2"/></Outputs>"#,
        )
        .replace(
            "<ModelVariables>",
            r#"<TypeDefinitions><SimpleType name="E"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType></TypeDefinitions><ModelVariables>"#,
        );
        assert_eq!(problems(&md).len(), 1, "{:?}", problems(&md));
    }

    #[test]
    fn model_structure_indices_must_be_in_range() {
        let md = description(
            U_Y,
            r#"
    <Outputs><Unknown index="2" dependencies="1 4"/><Unknown index="9"/></Outputs>
    <InitialUnknowns><Unknown index="0"/></InitialUnknowns>"#,
        );
        assert_eq!(
            problems(&md),
            [
                "<ModelStructure><Outputs> line 10: `y` depends on index 4, which is not the index of a variable (allowed: 1 to 3)",
                "<ModelStructure><Outputs> line 10: index 9 is not the index of a variable (allowed: 1 to 3)",
                "<ModelStructure><InitialUnknowns> line 11: index 0 is not the index of a variable (allowed: 1 to 3)",
            ]
        );
        let md = description(U_Y, r#"<Outputs><Unknown index="1"/></Outputs>"#);
        assert_eq!(
            problems(&md),
            [
                "<ModelStructure><Outputs> line 9: index 1 is `u` (causality input); only outputs are listed there"
            ]
        );
    }

    #[test]
    fn the_list_of_violations_is_capped() {
        let variables: String = (0..30)
            .map(|i| {
                format!(
                    "<ScalarVariable name=\"v{i}\" valueReference=\"{i}\"><Real start=\"NaN\"/></ScalarVariable>\n"
                )
            })
            .collect();
        let found = problems(&description(&variables, ""));
        assert_eq!(found.len(), super::MAX_REPORTED_VIOLATIONS + 1);
        assert_eq!(found.last().unwrap(), "and 10 more");
    }
}

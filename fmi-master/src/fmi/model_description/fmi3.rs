//! FMI 3.0's layout of `modelDescription.xml`, read into the same model as FMI 2.0's: variables
//! are elements named by their type (`<Float64>`, `<Int32>`, `<Boolean>`, `<String>`, ...) with
//! the attributes of FMI 2.0's `<ScalarVariable>` and its type element together; type
//! definitions are `<Float64Type>`, ...; `<ModelStructure>` lists `<Output>`,
//! `<ContinuousStateDerivative>` and `<InitialUnknown>` by value reference, which are turned into
//! indices into `<ModelVariables>` here; a value reference that names no variable (or not an
//! output, under `<Output>`) is a violation of the description, reported with the others.

use std::collections::HashMap;

use super::super::FmiError;
use super::{
    Causality, CoSimulation, Element, ModelStructure, Parser, ScalarVariable, SimpleType,
    TypeTable, Unknown, Value, VariableType,
};
use crate::fmi::loading::{PLAIN_FILE_NAME, is_plain_file_name};

/// The variable elements of FMI 3.0 and the type this master reads each as.
const VARIABLE_TYPES: [(&str, VariableType); 15] = [
    ("Float64", VariableType::Real),
    ("Int32", VariableType::Integer),
    ("Boolean", VariableType::Boolean),
    ("String", VariableType::String),
    ("Float32", VariableType::Unsupported("Float32")),
    ("Int8", VariableType::Unsupported("Int8")),
    ("UInt8", VariableType::Unsupported("UInt8")),
    ("Int16", VariableType::Unsupported("Int16")),
    ("UInt16", VariableType::Unsupported("UInt16")),
    ("UInt32", VariableType::Unsupported("UInt32")),
    ("Int64", VariableType::Unsupported("Int64")),
    ("UInt64", VariableType::Unsupported("UInt64")),
    ("Binary", VariableType::Unsupported("Binary")),
    ("Enumeration", VariableType::Unsupported("Enumeration")),
    ("Clock", VariableType::Unsupported("Clock")),
];

fn variable_type(element: &str) -> Option<VariableType> {
    VARIABLE_TYPES
        .iter()
        .find(|(name, _)| *name == element)
        .map(|(_, kind)| *kind)
}

/// The type a `<...Type>` definition element declares (`Float64Type` → Real).
fn defined_type(element: &str) -> Option<VariableType> {
    variable_type(element.strip_suffix("Type")?)
}

const STRUCTURE_LISTS: [&str; 3] = ["Output", "ContinuousStateDerivative", "InitialUnknown"];

/// Which elements of an FMI 3.0 description are stored, under the stored `parent`.
pub(super) fn wanted(parent: &Element, name: &str) -> bool {
    match parent.name.as_str() {
        "fmiModelDescription" => matches!(
            name,
            "CoSimulation"
                | "UnitDefinitions"
                | "TypeDefinitions"
                | "LogCategories"
                | "DefaultExperiment"
                | "ModelVariables"
                | "ModelStructure"
        ),
        "UnitDefinitions" => name == "Unit",
        "Unit" => name == "BaseUnit",
        "TypeDefinitions" => defined_type(name).is_some(),
        "LogCategories" => name == "Category",
        "ModelVariables" => variable_type(name).is_some(),
        "ModelStructure" => STRUCTURE_LISTS.contains(&name),
        variable if variable_type(variable).is_some() => matches!(name, "Start" | "Dimension"),
        _ => false,
    }
}

impl Parser<'_> {
    /// A `<...Type>` of `<TypeDefinitions>`.
    pub(super) fn simple_type3(&self, element: &Element) -> Result<SimpleType, FmiError> {
        let name = self.required(element, "name")?.to_string();
        let kind = defined_type(&element.name).expect("kept only for type definitions");
        Ok(SimpleType {
            name,
            kind,
            unit: element.attr("unit").map(str::to_string),
        })
    }

    /// A variable of `<ModelVariables>` (an element named by its type).
    pub(super) fn variable3(
        &self,
        element: &Element,
        types: &TypeTable,
    ) -> Result<ScalarVariable, FmiError> {
        let name = self.required(element, "name")?.to_string();
        let vr_text = self.required(element, "valueReference")?;
        let value_reference = vr_text.trim().parse::<u32>().map_err(|_| {
            self.invalid(
                element,
                "valueReference",
                vr_text,
                "an unsigned 32-bit integer",
            )
        })?;
        let causality = match element.attr("causality").unwrap_or("local") {
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            "structuralParameter" => Causality::StructuralParameter,
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            other => {
                return Err(self.invalid(
                    element,
                    "causality",
                    other,
                    "parameter, calculatedParameter, structuralParameter, input, output, local, independent",
                ));
            }
        };
        let variability = self.variability(element)?;
        let initial = self.initial(element)?;
        let declared_kind = variable_type(&element.name).expect("kept only for variables");
        let kind = if element.child("Dimension").is_some() {
            VariableType::Unsupported("array")
        } else {
            declared_kind
        };
        let declared_type = element.attr("declaredType").map(str::to_string);
        let declared = match &declared_type {
            Some(t) => Some(types.get(t).ok_or_else(|| {
                self.invalid(
                    element,
                    "declaredType",
                    t,
                    "the name of a type in <TypeDefinitions>, which comes before <ModelVariables>",
                )
            })?),
            None => None,
        };
        let start_text = match kind {
            VariableType::String => element.child("Start").and_then(|s| s.attr("value")),
            VariableType::Unsupported(_) => None,
            _ => element.attr("start"),
        };
        let start = match start_text {
            Some(text) => Some(Value::parse(kind, text).ok_or_else(|| {
                self.invalid(
                    element,
                    "start",
                    text,
                    &format!("a {} value", kind.name_in(super::FmiVersion::Fmi3)),
                )
            })?),
            None => None,
        };
        let unit = element
            .attr("unit")
            .map(str::to_string)
            .or_else(|| declared.and_then(|d| d.unit.clone()));
        Ok(ScalarVariable {
            name,
            value_reference,
            description: element.attr("description").map(str::to_string),
            causality,
            variability,
            initial,
            kind,
            start,
            unit,
            declared_type,
            line: element.line,
        })
    }

    /// FMI 3.0's `<CoSimulation>` (its flags are spelt `...FMUState` and
    /// `providesDirectionalDerivatives`).
    pub(super) fn co_simulation3(&self, cs: &Element) -> Result<CoSimulation, FmiError> {
        let model_identifier = self.required(cs, "modelIdentifier")?;
        if !is_plain_file_name(model_identifier) {
            return Err(self.invalid(
                cs,
                "modelIdentifier",
                &model_identifier.escape_debug().to_string(),
                PLAIN_FILE_NAME,
            ));
        }
        Ok(CoSimulation {
            model_identifier: model_identifier.to_string(),
            needs_execution_tool: self.boolean(cs, "needsExecutionTool")?,
            can_handle_variable_communication_step_size: self
                .boolean(cs, "canHandleVariableCommunicationStepSize")?,
            can_interpolate_inputs: self.boolean(cs, "canInterpolateInputs")?,
            max_output_derivative_order: self.integer(cs, "maxOutputDerivativeOrder")?.unwrap_or(0),
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: self
                .boolean(cs, "canBeInstantiatedOnlyOncePerProcess")?,
            can_not_use_memory_management_functions: false,
            can_get_and_set_fmu_state: self.boolean(cs, "canGetAndSetFMUState")?,
            can_serialize_fmu_state: self.boolean(cs, "canSerializeFMUState")?,
            provides_directional_derivative: self.boolean(cs, "providesDirectionalDerivatives")?,
            might_return_early_from_do_step: self.boolean(cs, "mightReturnEarlyFromDoStep")?,
            has_event_mode: self.boolean(cs, "hasEventMode")?,
        })
    }

    /// `<ModelStructure>` with its value references turned into 1-based indices into
    /// `variables`; what names no variable (or, under `<Output>`, no output) is left out and
    /// returned as a violation.
    pub(super) fn model_structure3(
        &self,
        structure: &Element,
        variables: &[ScalarVariable],
    ) -> Result<(ModelStructure, Vec<String>), FmiError> {
        // FMI 3.0 value references are unique; where two variables share one (itself a
        // violation, reported by the rules), the first is meant.
        let mut index_of: HashMap<u32, usize> = HashMap::with_capacity(variables.len());
        for (i, v) in variables.iter().enumerate() {
            index_of.entry(v.value_reference).or_insert(i + 1);
        }
        let mut structure_out = ModelStructure::default();
        let mut problems = Vec::new();
        for unknown in &structure.children {
            let list = unknown.name.as_str();
            let place = || format!("<ModelStructure><{list}> line {}", unknown.line);
            let text = self.required(unknown, "valueReference")?;
            let reference = text.trim().parse::<u32>().map_err(|_| {
                self.invalid(
                    unknown,
                    "valueReference",
                    text,
                    "an unsigned 32-bit integer",
                )
            })?;
            let dependencies = unknown
                .attr("dependencies")
                .map(|text| {
                    text.split_whitespace()
                        .map(|d| d.parse::<u32>())
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|_| {
                            self.invalid(
                                unknown,
                                "dependencies",
                                text,
                                "value references (unsigned 32-bit integers) separated by spaces",
                            )
                        })
                })
                .transpose()?;
            let Some(&index) = index_of.get(&reference) else {
                problems.push(format!(
                    "{}: value reference {reference} is not the value reference of a variable",
                    place()
                ));
                continue;
            };
            let variable = &variables[index - 1];
            if list == "Output" && variable.causality != Causality::Output {
                problems.push(format!(
                    "{}: value reference {reference} is `{}` (causality {}); only outputs are listed there",
                    place(),
                    variable.name,
                    super::super::description_rules::causality_name(variable.causality)
                ));
                continue;
            }
            let dependencies = dependencies.map(|references| {
                references
                    .into_iter()
                    .filter_map(|d| {
                        let found = index_of.get(&d).copied();
                        if found.is_none() {
                            problems.push(format!(
                                "{}: `{}` depends on value reference {d}, which is not the value reference of a variable",
                                place(),
                                variable.name
                            ));
                        }
                        found
                    })
                    .collect()
            });
            let entry = Unknown {
                index,
                dependencies,
                line: unknown.line,
            };
            match list {
                "Output" => structure_out.outputs.push(entry),
                "ContinuousStateDerivative" => structure_out.derivatives.push(entry),
                _ => structure_out.initial_unknowns.push(entry),
            }
        }
        Ok((structure_out, problems))
    }
}

#[cfg(test)]
mod tests {
    use crate::fmi::{
        Causality, FmiError, FmiVersion, ModelDescription, Value, Variability, VariableType,
    };

    const GOOD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Toy3" instantiationToken="{tok}" futureAttribute="x">
  <ModelExchange modelIdentifier="toy3"/>
  <CoSimulation modelIdentifier="toy3" canGetAndSetFMUState="true" canSerializeFMUState="true"
      canHandleVariableCommunicationStepSize="true" mightReturnEarlyFromDoStep="true" hasEventMode="false"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit><Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Length" unit="mm"/>
    <EnumerationType name="E"><Item name="a" value="1"/></EnumerationType>
  </TypeDefinitions>
  <LogCategories><Category name="logEvents"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <Float64 name="u" valueReference="10" causality="input" start="1.5"/>
    <Float64 name="y" valueReference="11" causality="output" declaredType="Length">
      <Alias name="y_alias"/>
    </Float64>
    <Int32 name="n" valueReference="12" causality="output" variability="discrete"/>
    <Boolean name="on" valueReference="13" causality="input" variability="discrete" start="true"/>
    <String name="label" valueReference="14" causality="parameter" variability="fixed"><Start value="hello"/></String>
    <Float32 name="f32" valueReference="15" causality="output"/>
    <Enumeration name="e" valueReference="16" declaredType="E" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="v" valueReference="17" causality="output"><Dimension start="3"/></Float64>
    <UInt64 name="size" valueReference="18" causality="structuralParameter" variability="fixed" start="3"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="11" dependencies="10" dependenciesKind="constant"/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="15"/>
    <Output valueReference="17"/>
    <InitialUnknown valueReference="11" dependencies="10"/>
    <EventIndicator valueReference="11"/>
  </ModelStructure>
</fmiModelDescription>"#;

    fn problems(text: &str) -> Vec<String> {
        match ModelDescription::parse(text, "m.xml") {
            Err(FmiError::InvalidDescription { problems, .. }) => problems,
            Ok(_) => Vec::new(),
            Err(other) => panic!("unexpected error: {other}"),
        }
    }

    #[test]
    fn reads_an_fmi3_description_into_the_common_model() {
        let md = ModelDescription::parse(GOOD, "m.xml").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(md.version, FmiVersion::Fmi3);
        assert_eq!(md.guid, "{tok}");
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "toy3");
        assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
        assert!(cs.might_return_early_from_do_step && !cs.has_event_mode);
        let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "time", "u", "y", "n", "on", "label", "f32", "e", "v", "size"
            ],
            "aliases are not variables of their own"
        );
        let y = md.variable("y").unwrap();
        assert_eq!(
            (y.kind, y.causality, y.unit.as_deref()),
            (VariableType::Real, Causality::Output, Some("mm"))
        );
        assert_eq!(md.variable("u").unwrap().start, Some(Value::Real(1.5)));
        assert_eq!(md.variable("n").unwrap().kind, VariableType::Integer);
        assert_eq!(md.variable("n").unwrap().variability, Variability::Discrete);
        assert_eq!(md.variable("on").unwrap().start, Some(Value::Boolean(true)));
        assert_eq!(
            md.variable("label").unwrap().start,
            Some(Value::String("hello".into()))
        );
        for (name, kind) in [
            ("f32", "Float32"),
            ("e", "Enumeration"),
            ("v", "array"),
            ("size", "UInt64"),
        ] {
            let v = md.variable(name).unwrap();
            assert_eq!(v.kind, VariableType::Unsupported(kind), "{name}");
            assert_eq!(v.start, None, "{name}");
        }
        assert_eq!(
            md.variable("size").unwrap().causality,
            Causality::StructuralParameter
        );
        let outputs: Vec<(usize, Option<Vec<usize>>)> = md
            .model_structure
            .outputs
            .iter()
            .map(|u| (u.index, u.dependencies.clone()))
            .collect();
        assert_eq!(
            outputs,
            [(3, Some(vec![2])), (4, Some(vec![])), (7, None), (9, None)],
            "value references turned into 1-based indices"
        );
        assert_eq!(md.model_structure.initial_unknowns.len(), 1);
    }

    #[test]
    fn value_references_must_name_variables_and_be_unique() {
        let md = GOOD
            .replace(
                r#"<Output valueReference="11" dependencies="10""#,
                r#"<Output valueReference="11" dependencies="10 99""#,
            )
            .replace(
                r#"<Output valueReference="15"/>"#,
                r#"<Output valueReference="77"/><Output valueReference="10"/>"#,
            )
            .replace(
                r#"name="n" valueReference="12""#,
                r#"name="n" valueReference="11""#,
            );
        assert_eq!(
            problems(&md),
            [
                "variables `y` (output) and `n` (output) share value reference 11: FMI 3.0 value references are unique (another name for a variable is an <Alias>)",
                "<ModelStructure><Output> line 28: `y` depends on value reference 99, which is not the value reference of a variable",
                "<ModelStructure><Output> line 29: value reference 12 is not the value reference of a variable",
                "<ModelStructure><Output> line 30: value reference 77 is not the value reference of a variable",
                "<ModelStructure><Output> line 30: value reference 10 is `u` (causality input); only outputs are listed there",
            ]
        );
    }

    #[test]
    fn non_finite_starts_and_bad_attributes_are_refused_as_in_fmi2() {
        let md = GOOD.replace(r#"start="1.5""#, r#"start="INF""#);
        assert_eq!(
            problems(&md),
            [
                "variable `u` (line 15): start = inf is not a finite number (a Real start value must be finite)"
            ]
        );
        let md = GOOD.replace(
            r#"<Float64 name="time" valueReference="0" causality="independent"/>"#,
            "",
        );
        assert_eq!(
            problems(&md),
            ["FMI 3.0 needs exactly one variable with causality independent (found: none)"]
        );
        let md = GOOD.replace(r#"start="1.5""#, r#"start="one""#);
        let message = ModelDescription::parse(&md, "m.xml")
            .unwrap_err()
            .to_string();
        assert!(
            message.contains(
                "<Float64> attribute `start` = \"one\" is invalid (allowed: a Float64 value)"
            ),
            "{message}"
        );
        let md = GOOD.replace(r#" instantiationToken="{tok}""#, "");
        let message = ModelDescription::parse(&md, "m.xml")
            .unwrap_err()
            .to_string();
        assert!(
            message
                .contains("<fmiModelDescription> has no required attribute `instantiationToken`"),
            "{message}"
        );
        let md = GOOD.replace(
            r#"modelIdentifier="toy3" can"#,
            r#"modelIdentifier="../x" can"#,
        );
        let message = ModelDescription::parse(&md, "m.xml")
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("<CoSimulation> attribute `modelIdentifier` = \"../x\" is invalid"),
            "{message}"
        );
    }
}

//! `modelDescription.xml` of FMI 2.0 and FMI 3.0: what a co-simulation master needs, read with
//! quick-xml into one model (FMI 3.0's layout is read by [`fmi3`]).
//!
//! Unknown attributes and elements are ignored (and not kept in memory); what is required and
//! missing, or malformed, is an [`FmiError`] naming the file, the element (with its line) and the
//! attribute. A description that parses is then checked against the rules of the standard that
//! span several elements ([`rules`](super::description_rules)).

use std::collections::HashMap;
use std::io::Read;

use super::FmiError;
use super::description_rules;
use super::error::InvalidAttribute;
use super::loading::{PLAIN_FILE_NAME, is_plain_file_name};
use super::xml::{self, Element, Failure, Visitor, XmlError};

mod fmi3;

/// The FMI standard a description follows (its `fmiVersion`), among those this master reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0 (`fmiVersion="2.0"`).
    Fmi2,
    /// FMI 3.0 (`fmiVersion="3.0"`, or a revision `3.0.x`).
    Fmi3,
}

impl FmiVersion {
    /// The version an `fmiVersion` attribute names, if it is one this master reads.
    pub fn from_attribute(text: &str) -> Option<FmiVersion> {
        match text {
            "2.0" => Some(FmiVersion::Fmi2),
            "3.0" => Some(FmiVersion::Fmi3),
            other
                if other.strip_prefix("3.0.").is_some_and(|revision| {
                    !revision.is_empty() && revision.bytes().all(|b| b.is_ascii_digit())
                }) =>
            {
                Some(FmiVersion::Fmi3)
            }
            _ => None,
        }
    }

    /// `2.0` or `3.0`.
    pub fn as_str(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "2.0",
            FmiVersion::Fmi3 => "3.0",
        }
    }

    /// The prefix of the standard's C names: `fmi2` or `fmi3`.
    pub fn prefix(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "fmi2",
            FmiVersion::Fmi3 => "fmi3",
        }
    }
}

impl std::fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FMI {}", self.as_str())
    }
}

/// Whether the root element `root` is written in FMI 3.0's layout (`fmiVersion` 3.x).
fn is_fmi3_layout(root: Option<&Element>) -> bool {
    root.and_then(|r| r.attr("fmiVersion"))
        .is_some_and(|v| v.trim_start().starts_with('3'))
}

/// The type of a scalar variable (FMI 2.0 `Real`, `Integer`, `Boolean`, `String`, `Enumeration`;
/// FMI 3.0's `Float64`, `Int32`, `Boolean`, `String` are read as `Real`, `Integer`, `Boolean`,
/// `String`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VariableType {
    /// 64-bit float (FMI 3.0 `Float64`).
    Real,
    /// 32-bit signed integer (FMI 3.0 `Int32`).
    Integer,
    /// Boolean (fmi2Boolean, an int; fmi3Boolean, a C `bool`).
    Boolean,
    /// Text.
    String,
    /// FMI 2.0 enumeration (accessed as Integer).
    Enumeration,
    /// A variable this master can neither get nor set, named as declared: FMI 3.0's other types
    /// (`Float32`, `Int8` ... `UInt64`, `Binary`, `Clock`, `Enumeration`, accessed through
    /// functions this master does not call) and arrays (`array`). It is read, listed and
    /// checked, but cannot be connected, recorded or given a value.
    Unsupported(&'static str),
}

impl VariableType {
    /// The type used to get and set it (Enumeration is accessed as Integer).
    pub fn access_type(self) -> VariableType {
        match self {
            VariableType::Enumeration => VariableType::Integer,
            other => other,
        }
    }

    /// The element name in modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            VariableType::Real => "Real",
            VariableType::Integer => "Integer",
            VariableType::Boolean => "Boolean",
            VariableType::String => "String",
            VariableType::Enumeration => "Enumeration",
            VariableType::Unsupported(name) => name,
        }
    }

    /// The element name in a description of `version` (FMI 3.0 says `Float64` and `Int32`).
    pub fn name_in(self, version: FmiVersion) -> &'static str {
        match (version, self) {
            (FmiVersion::Fmi3, VariableType::Real) => "Float64",
            (FmiVersion::Fmi3, VariableType::Integer) => "Int32",
            (_, other) => other.as_str(),
        }
    }

    /// Whether this master can get and set it.
    pub fn is_supported(self) -> bool {
        !matches!(self, VariableType::Unsupported(_))
    }
}

impl std::fmt::Display for VariableType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Causality of a variable (FMI 2.0's, and FMI 3.0's structural parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Independent parameter, set before initialisation.
    Parameter,
    /// FMI 3.0 structural parameter (sizes arrays; set in configuration mode, which this master
    /// does not enter).
    StructuralParameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set from outside during the run.
    Input,
    /// Read from outside during the run.
    Output,
    /// Internal (the default).
    Local,
    /// The independent variable (time).
    Independent,
}

/// FMI 2.0 variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at event instants, settable between steps.
    Tunable,
    /// Changes at event instants.
    Discrete,
    /// May change continuously (the default).
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the initial value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed during initialisation.
    Calculated,
}

/// A start value of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real value (in the variable's unit).
    Real(f64),
    /// Integer or enumeration value.
    Integer(i32),
    /// Boolean value.
    Boolean(bool),
    /// String value.
    String(String),
}

impl Value {
    /// Parses `text` as a value of type `kind` (Booleans: `true`/`false`/`1`/`0`).
    pub fn parse(kind: VariableType, text: &str) -> Option<Value> {
        let text = text.trim();
        match kind {
            VariableType::Real => text.parse().ok().map(Value::Real),
            VariableType::Integer | VariableType::Enumeration => {
                text.parse().ok().map(Value::Integer)
            }
            VariableType::Boolean => match text {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
            VariableType::String => Some(Value::String(text.to_string())),
            VariableType::Unsupported(_) => None,
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v}"),
            Value::Integer(v) => write!(f, "{v}"),
            Value::Boolean(v) => write!(f, "{v}"),
            Value::String(v) => write!(f, "{v}"),
        }
    }
}

/// The `<CoSimulation>` element: model identifier and capability flags.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CoSimulation {
    /// Name of the shared library (without `.so`) and prefix of nothing (the binaries export
    /// plain `fmi2*` / `fmi3*` names).
    pub model_identifier: String,
    /// Needs an external tool to run.
    pub needs_execution_tool: bool,
    /// Accepts a different step size at each DoStep.
    pub can_handle_variable_communication_step_size: bool,
    /// Can interpolate inputs given their derivatives.
    pub can_interpolate_inputs: bool,
    /// Highest order of output derivatives it provides.
    pub max_output_derivative_order: u32,
    /// Can return fmi2Pending from DoStep.
    pub can_run_asynchronuously: bool,
    /// Only one instance per process.
    pub can_be_instantiated_only_once_per_process: bool,
    /// Ignores the memory callbacks.
    pub can_not_use_memory_management_functions: bool,
    /// Implements fmi2GetFMUstate / fmi2SetFMUstate (FMI 3.0: canGetAndSetFMUState).
    pub can_get_and_set_fmu_state: bool,
    /// Implements state serialisation (FMI 3.0: canSerializeFMUState).
    pub can_serialize_fmu_state: bool,
    /// Implements fmi2GetDirectionalDerivative (FMI 3.0: providesDirectionalDerivatives).
    pub provides_directional_derivative: bool,
    /// FMI 3.0: fmi3DoStep may return before the end of the step (earlyReturn).
    pub might_return_early_from_do_step: bool,
    /// FMI 3.0: the FMU has an event mode in co-simulation (this master does not use it).
    pub has_event_mode: bool,
}

/// SI base-unit exponents, factor and offset of a unit: `value_SI = factor · value + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseUnit {
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    /// Scale to SI.
    pub factor: f64,
    /// Offset to SI.
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit {
            exponents: [0; 8],
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// A `<Unit>` of `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    /// The unit's name, as variables refer to it (e.g. `mm`).
    pub name: String,
    /// Its relation to SI, if declared.
    pub base_unit: Option<BaseUnit>,
}

/// A `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    /// Name that variables refer to via `declaredType`.
    pub name: String,
    /// The value type.
    pub kind: VariableType,
    /// Unit of a Real type.
    pub unit: Option<String>,
}

/// `<DefaultExperiment>`: suggested times (s) and tolerance.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    /// Start time (s).
    pub start_time: Option<f64>,
    /// Stop time (s).
    pub stop_time: Option<f64>,
    /// Relative tolerance.
    pub tolerance: Option<f64>,
    /// Step size (s).
    pub step_size: Option<f64>,
}

/// A `<ScalarVariable>` (FMI 3.0: a `<Float64>`, `<Int32>`, ... element of `<ModelVariables>`;
/// its `<Alias>` names are not read).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Unique name, e.g. `node.L1.z`.
    pub name: String,
    /// Value reference used in get/set calls.
    pub value_reference: u32,
    /// Description text.
    pub description: Option<String>,
    /// Causality (default local).
    pub causality: Causality,
    /// Variability (default continuous).
    pub variability: Variability,
    /// `initial`, if given.
    pub initial: Option<Initial>,
    /// The value type.
    pub kind: VariableType,
    /// Start value, if given.
    pub start: Option<Value>,
    /// Unit: the variable's own or that of its declared type.
    pub unit: Option<String>,
    /// The `declaredType`, if any.
    pub declared_type: Option<String>,
    /// 1-based line of the variable's element.
    pub line: usize,
}

/// An `<Unknown>` of `<ModelStructure>` (FMI 3.0: an `<Output>`, `<ContinuousStateDerivative>`
/// or `<InitialUnknown>`, whose value references are turned into indices): a variable and what
/// it depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    /// 1-based index into `<ModelVariables>` (as written; checked to be in range).
    pub index: usize,
    /// 1-based indices of the knowns it depends on; `None`: it may depend on all of them.
    pub dependencies: Option<Vec<usize>>,
    /// 1-based line of the element.
    pub line: usize,
}

/// `<ModelStructure>`: the ordered outputs, state derivatives and initial unknowns.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    /// `<Outputs>`: every variable with causality output.
    pub outputs: Vec<Unknown>,
    /// `<Derivatives>`: the continuous-state derivatives.
    pub derivatives: Vec<Unknown>,
    /// `<InitialUnknowns>`: what is computed during initialisation.
    pub initial_unknowns: Vec<Unknown>,
}

/// What a co-simulation master reads from `modelDescription.xml`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// `fmiVersion` as written (must be "2.0" or "3.0" to be loaded).
    pub fmi_version: String,
    /// The standard `fmi_version` names (a description of any other is refused).
    pub version: FmiVersion,
    /// `modelName`.
    pub model_name: String,
    /// `guid` (FMI 3.0: `instantiationToken`), passed to fmi2Instantiate /
    /// fmi3InstantiateCoSimulation.
    pub guid: String,
    /// `description`.
    pub description: Option<String>,
    /// `generationTool`.
    pub generation_tool: Option<String>,
    /// The co-simulation interface, if the FMU has one.
    pub co_simulation: Option<CoSimulation>,
    /// `<UnitDefinitions>`.
    pub units: Vec<Unit>,
    /// `<TypeDefinitions>`.
    pub types: Vec<SimpleType>,
    /// `<LogCategories>` names.
    pub log_categories: Vec<String>,
    /// `<DefaultExperiment>`.
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>` in order (index + 1 is the ModelStructure index).
    pub variables: Vec<ScalarVariable>,
    /// `<ModelStructure>` (empty lists if the element is absent).
    pub model_structure: ModelStructure,
}

/// The elements of modelDescription.xml this reader uses; everything else is read and checked
/// for well-formedness but not stored. `ancestors` are the open stored elements, outermost first.
fn wanted(ancestors: &[Element], name: &str) -> bool {
    let Some(parent) = ancestors.last() else {
        return true;
    };
    if is_fmi3_layout(ancestors.first()) {
        return fmi3::wanted(parent, name);
    }
    let is_type = matches!(
        name,
        "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
    );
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
        "TypeDefinitions" => name == "SimpleType",
        // Only the first type element counts.
        "SimpleType" | "ScalarVariable" => is_type && parent.children.is_empty(),
        "LogCategories" => name == "Category",
        "ModelVariables" => name == "ScalarVariable",
        "ModelStructure" => matches!(name, "Outputs" | "Derivatives" | "InitialUnknowns"),
        "Outputs" | "Derivatives" | "InitialUnknowns" => name == "Unknown",
        _ => false,
    }
}

impl ModelDescription {
    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The unit definition called `name`.
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.units.iter().find(|u| u.name == name)
    }

    /// Parses the text of a modelDescription.xml; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<ModelDescription, FmiError> {
        Self::read(text.as_bytes(), file)
    }

    /// Reads and parses a modelDescription.xml from `input` (streamed, within the bounds of
    /// [`limits`](super::limits)), then checks it against the rules of its standard (FMI 2.0 or
    /// 3.0); `file` names it in errors. A failure to read `input` is an [`FmiError::Io`] for the path `file`.
    pub fn read<R: Read>(input: R, file: &str) -> Result<ModelDescription, FmiError> {
        let mut reading = Reading {
            parser: Parser { file },
            types: TypeTable::default(),
            variables: Vec::new(),
        };
        let root = xml::parse_with(input, &mut reading).map_err(|e| match e {
            Failure::Visitor(error) => error,
            Failure::Xml(XmlError::Syntax { line, message }) => FmiError::XmlSyntax {
                file: file.to_string(),
                line,
                message,
            },
            Failure::Xml(XmlError::Limit { line, message }) => FmiError::XmlLimit {
                file: file.to_string(),
                line,
                message,
            },
            Failure::Xml(XmlError::Read(error)) => FmiError::Io {
                path: file.into(),
                error,
            },
        })?;
        let Reading {
            parser,
            types,
            variables,
        } = reading;
        let (description, structure_problems) =
            parser.model_description(&root, types.types, variables)?;
        let fmi3_layout = structure_problems.is_some();
        let problems = description_rules::violations(&description, structure_problems);
        if !problems.is_empty() {
            return Err(FmiError::InvalidDescription {
                file: file.to_string(),
                standard: if fmi3_layout { "FMI 3.0" } else { "FMI 2.0" },
                problems,
            });
        }
        Ok(description)
    }
}

struct Parser<'a> {
    file: &'a str,
}

/// The `<SimpleType>`s read so far, by name.
#[derive(Default)]
struct TypeTable {
    types: Vec<SimpleType>,
    by_name: HashMap<String, usize>,
}

impl TypeTable {
    fn get(&self, name: &str) -> Option<&SimpleType> {
        self.by_name.get(name).map(|&i| &self.types[i])
    }

    /// Adds a type; a later one of the same name is kept but not found by name.
    fn insert(&mut self, simple_type: SimpleType) {
        let index = self.types.len();
        self.by_name
            .entry(simple_type.name.clone())
            .or_insert(index);
        self.types.push(simple_type);
    }
}

/// Reads a description as its elements complete: the type definitions and the variables are
/// converted (and their elements dropped) one by one, so that a long `<ModelVariables>` never sits
/// in the tree; the rest of what [`wanted`] keeps stays in the tree for [`Parser`].
struct Reading<'a> {
    parser: Parser<'a>,
    types: TypeTable,
    variables: Vec<ScalarVariable>,
}

impl Visitor for Reading<'_> {
    type Error = FmiError;

    fn keep(&mut self, ancestors: &[Element], name: &str) -> bool {
        wanted(ancestors, name)
    }

    fn complete(
        &mut self,
        ancestors: &[Element],
        element: Element,
    ) -> Result<Option<Element>, FmiError> {
        let parent = ancestors.last().map(|p| p.name.as_str());
        if is_fmi3_layout(ancestors.first()) {
            return match parent {
                Some("TypeDefinitions") => {
                    let simple_type = self.parser.simple_type3(&element)?;
                    self.types.insert(simple_type);
                    Ok(None)
                }
                Some("ModelVariables") => {
                    let variable = self.parser.variable3(&element, &self.types)?;
                    self.variables.push(variable);
                    Ok(None)
                }
                _ => Ok(Some(element)),
            };
        }
        match (parent, element.name.as_str()) {
            (Some("TypeDefinitions"), "SimpleType") => {
                let simple_type = self.parser.simple_type(&element)?;
                self.types.insert(simple_type);
                Ok(None)
            }
            (Some("ModelVariables"), "ScalarVariable") => {
                let variable = self.parser.variable(&element, &self.types)?;
                self.variables.push(variable);
                Ok(None)
            }
            _ => Ok(Some(element)),
        }
    }
}

impl Parser<'_> {
    fn required<'e>(&self, element: &'e Element, attribute: &str) -> Result<&'e str, FmiError> {
        element
            .attr(attribute)
            .ok_or_else(|| FmiError::MissingAttribute {
                file: self.file.to_string(),
                element: element.name.clone(),
                line: element.line,
                attribute: attribute.to_string(),
            })
    }

    fn invalid(&self, element: &Element, attribute: &str, value: &str, allowed: &str) -> FmiError {
        FmiError::InvalidAttribute(Box::new(InvalidAttribute {
            file: self.file.to_string(),
            element: element.name.clone(),
            line: element.line,
            attribute: attribute.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }))
    }

    /// A variable element's `variability` (default continuous), as FMI 2.0 and 3.0 both define it.
    fn variability(&self, element: &Element) -> Result<Variability, FmiError> {
        match element.attr("variability").unwrap_or("continuous") {
            "constant" => Ok(Variability::Constant),
            "fixed" => Ok(Variability::Fixed),
            "tunable" => Ok(Variability::Tunable),
            "discrete" => Ok(Variability::Discrete),
            "continuous" => Ok(Variability::Continuous),
            other => Err(self.invalid(
                element,
                "variability",
                other,
                "constant, fixed, tunable, discrete, continuous",
            )),
        }
    }

    /// A variable element's `initial`, if it has one, as FMI 2.0 and 3.0 both define it.
    fn initial(&self, element: &Element) -> Result<Option<Initial>, FmiError> {
        match element.attr("initial") {
            None => Ok(None),
            Some("exact") => Ok(Some(Initial::Exact)),
            Some("approx") => Ok(Some(Initial::Approx)),
            Some("calculated") => Ok(Some(Initial::Calculated)),
            Some(other) => {
                Err(self.invalid(element, "initial", other, "exact, approx, calculated"))
            }
        }
    }

    fn boolean(&self, element: &Element, attribute: &str) -> Result<bool, FmiError> {
        match element.attr(attribute) {
            None => Ok(false),
            Some("true") | Some("1") => Ok(true),
            Some("false") | Some("0") => Ok(false),
            Some(other) => Err(self.invalid(element, attribute, other, "true, false")),
        }
    }

    fn real(&self, element: &Element, attribute: &str) -> Result<Option<f64>, FmiError> {
        element
            .attr(attribute)
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| self.invalid(element, attribute, v, "a real number"))
            })
            .transpose()
    }

    fn integer<T: std::str::FromStr>(
        &self,
        element: &Element,
        attribute: &str,
    ) -> Result<Option<T>, FmiError> {
        element
            .attr(attribute)
            .map(|v| {
                v.trim()
                    .parse::<T>()
                    .map_err(|_| self.invalid(element, attribute, v, "an integer"))
            })
            .transpose()
    }

    /// The description from the tree left by [`Reading`] (`root`) and what it took from it, and
    /// for FMI 3.0's layout the violations found while reading its `<ModelStructure>` (value
    /// references that name no variable, or the wrong one).
    fn model_description(
        &self,
        root: &Element,
        types: Vec<SimpleType>,
        variables: Vec<ScalarVariable>,
    ) -> Result<(ModelDescription, Option<Vec<String>>), FmiError> {
        if root.name != "fmiModelDescription" {
            return Err(FmiError::InvalidStructure {
                file: self.file.to_string(),
                message: format!(
                    "the root element is <{}>, expected <fmiModelDescription>",
                    root.name
                ),
            });
        }
        let fmi_version = self.required(root, "fmiVersion")?.to_string();
        let Some(version) = FmiVersion::from_attribute(&fmi_version) else {
            return Err(self.invalid(root, "fmiVersion", &fmi_version, "2.0, 3.0"));
        };
        let fmi3 = is_fmi3_layout(Some(root));
        let model_name = self.required(root, "modelName")?.to_string();
        let guid = self
            .required(root, if fmi3 { "instantiationToken" } else { "guid" })?
            .to_string();
        let co_simulation = root
            .child("CoSimulation")
            .map(|cs| {
                if fmi3 {
                    self.co_simulation3(cs)
                } else {
                    self.co_simulation(cs)
                }
            })
            .transpose()?;
        let units = match root.child("UnitDefinitions") {
            Some(defs) => defs
                .children_named("Unit")
                .map(|u| self.unit(u))
                .collect::<Result<_, _>>()?,
            None => Vec::new(),
        };
        let log_categories = match root.child("LogCategories") {
            Some(defs) => defs
                .children_named("Category")
                .map(|c| self.required(c, "name").map(str::to_string))
                .collect::<Result<_, _>>()?,
            None => Vec::new(),
        };
        let default_experiment = root
            .child("DefaultExperiment")
            .map(|d| {
                Ok::<_, FmiError>(DefaultExperiment {
                    start_time: self.real(d, "startTime")?,
                    stop_time: self.real(d, "stopTime")?,
                    tolerance: self.real(d, "tolerance")?,
                    step_size: self.real(d, "stepSize")?,
                })
            })
            .transpose()?;
        if root.child("ModelVariables").is_none() {
            return Err(FmiError::InvalidStructure {
                file: self.file.to_string(),
                message: "<fmiModelDescription> has no <ModelVariables>".into(),
            });
        }
        let mut seen = std::collections::HashSet::new();
        for v in &variables {
            if !seen.insert(v.name.as_str()) {
                return Err(FmiError::InvalidStructure {
                    file: self.file.to_string(),
                    message: format!("variable name `{}` is used twice", v.name),
                });
            }
        }
        let (model_structure, structure_problems) = match root.child("ModelStructure") {
            Some(structure) if fmi3 => {
                let (read, problems) = self.model_structure3(structure, &variables)?;
                (read, Some(problems))
            }
            Some(structure) => (self.model_structure(structure)?, None),
            None => (ModelStructure::default(), fmi3.then(Vec::new)),
        };
        let description = ModelDescription {
            version,
            fmi_version,
            model_name,
            guid,
            description: root.attr("description").map(str::to_string),
            generation_tool: root.attr("generationTool").map(str::to_string),
            co_simulation,
            units,
            types,
            log_categories,
            default_experiment,
            variables,
            model_structure,
        };
        Ok((description, structure_problems))
    }

    fn unknowns(&self, list: Option<&Element>) -> Result<Vec<Unknown>, FmiError> {
        let Some(list) = list else {
            return Ok(Vec::new());
        };
        list.children_named("Unknown")
            .map(|unknown| {
                let text = self.required(unknown, "index")?;
                let index = text
                    .trim()
                    .parse::<usize>()
                    .map_err(|_| self.invalid(unknown, "index", text, "a positive integer"))?;
                let dependencies = unknown
                    .attr("dependencies")
                    .map(|text| {
                        text.split_whitespace()
                            .map(|d| d.parse::<usize>())
                            .collect::<Result<Vec<_>, _>>()
                            .map_err(|_| {
                                self.invalid(
                                    unknown,
                                    "dependencies",
                                    text,
                                    "positive integers separated by spaces",
                                )
                            })
                    })
                    .transpose()?;
                Ok(Unknown {
                    index,
                    dependencies,
                    line: unknown.line,
                })
            })
            .collect()
    }

    fn model_structure(&self, structure: &Element) -> Result<ModelStructure, FmiError> {
        Ok(ModelStructure {
            outputs: self.unknowns(structure.child("Outputs"))?,
            derivatives: self.unknowns(structure.child("Derivatives"))?,
            initial_unknowns: self.unknowns(structure.child("InitialUnknowns"))?,
        })
    }

    fn co_simulation(&self, cs: &Element) -> Result<CoSimulation, FmiError> {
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
            can_run_asynchronuously: self.boolean(cs, "canRunAsynchronuously")?,
            can_be_instantiated_only_once_per_process: self
                .boolean(cs, "canBeInstantiatedOnlyOncePerProcess")?,
            can_not_use_memory_management_functions: self
                .boolean(cs, "canNotUseMemoryManagementFunctions")?,
            can_get_and_set_fmu_state: self.boolean(cs, "canGetAndSetFMUstate")?,
            can_serialize_fmu_state: self.boolean(cs, "canSerializeFMUstate")?,
            provides_directional_derivative: self.boolean(cs, "providesDirectionalDerivative")?,
            might_return_early_from_do_step: false,
            has_event_mode: false,
        })
    }

    fn unit(&self, element: &Element) -> Result<Unit, FmiError> {
        let name = self.required(element, "name")?.to_string();
        let base_unit = element
            .child("BaseUnit")
            .map(|b| {
                let mut exponents = [0; 8];
                for (i, key) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
                    .iter()
                    .enumerate()
                {
                    exponents[i] = self.integer(b, key)?.unwrap_or(0);
                }
                Ok::<_, FmiError>(BaseUnit {
                    exponents,
                    factor: self.real(b, "factor")?.unwrap_or(1.0),
                    offset: self.real(b, "offset")?.unwrap_or(0.0),
                })
            })
            .transpose()?;
        Ok(Unit { name, base_unit })
    }

    fn type_element<'e>(
        &self,
        parent: &'e Element,
    ) -> Result<(&'e Element, VariableType), FmiError> {
        for child in &parent.children {
            let kind = match child.name.as_str() {
                "Real" => VariableType::Real,
                "Integer" => VariableType::Integer,
                "Boolean" => VariableType::Boolean,
                "String" => VariableType::String,
                "Enumeration" => VariableType::Enumeration,
                _ => continue,
            };
            return Ok((child, kind));
        }
        Err(FmiError::InvalidStructure {
            file: self.file.to_string(),
            message: format!(
                "line {}: <{}> has no type element (allowed: Real, Integer, Boolean, String, Enumeration)",
                parent.line, parent.name
            ),
        })
    }

    fn simple_type(&self, element: &Element) -> Result<SimpleType, FmiError> {
        let name = self.required(element, "name")?.to_string();
        let (type_element, kind) = self.type_element(element)?;
        Ok(SimpleType {
            name,
            kind,
            unit: type_element.attr("unit").map(str::to_string),
        })
    }

    fn variable(&self, element: &Element, types: &TypeTable) -> Result<ScalarVariable, FmiError> {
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
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            other => {
                return Err(self.invalid(
                    element,
                    "causality",
                    other,
                    "parameter, calculatedParameter, input, output, local, independent",
                ));
            }
        };
        let variability = self.variability(element)?;
        let initial = self.initial(element)?;
        let (type_element, kind) = self.type_element(element)?;
        let declared_type = type_element.attr("declaredType").map(str::to_string);
        let declared = match &declared_type {
            Some(t) => Some(types.get(t).ok_or_else(|| {
                self.invalid(
                    type_element,
                    "declaredType",
                    t,
                    "the name of a <SimpleType> in <TypeDefinitions>, which comes before <ModelVariables>",
                )
            })?),
            None => None,
        };
        let start = match type_element.attr("start") {
            Some(text) => Some(Value::parse(kind, text).ok_or_else(|| {
                self.invalid(
                    type_element,
                    "start",
                    text,
                    &format!("a {} value", kind.as_str()),
                )
            })?),
            None => None,
        };
        let unit = type_element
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
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Toy" guid="{123}" vendorThing="ignored">
  <CoSimulation modelIdentifier="toy" canGetAndSetFMUstate="true" futureFlag="x"/>
  <UnitDefinitions>
    <Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Length"><Real unit="mm"/></SimpleType>
  </TypeDefinitions>
  <UnknownFutureElement><Whatever/></UnknownFutureElement>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="z" valueReference="1" causality="output" initial="calculated">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed">
      <Real start="2.5" unit="mm"/>
      <Annotations/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="3" causality="input"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4"><Integer start="-3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_what_a_master_needs_and_ignores_the_unknown() {
        let md = ModelDescription::parse(GOOD, "modelDescription.xml").unwrap();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, "Toy");
        assert_eq!(md.guid, "{123}");
        let cs = md.co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, "toy");
        assert!(cs.can_get_and_set_fmu_state);
        assert!(!cs.can_serialize_fmu_state);
        assert_eq!(
            md.unit("mm").unwrap().base_unit.as_ref().unwrap().factor,
            0.001
        );
        assert_eq!(
            md.unit("degC").unwrap().base_unit.as_ref().unwrap().offset,
            273.15
        );
        assert_eq!(
            md.default_experiment.as_ref().unwrap().step_size,
            Some(0.001)
        );
        let z = md.variable("z").unwrap();
        assert_eq!(z.causality, Causality::Output);
        assert_eq!(z.variability, Variability::Continuous);
        assert_eq!(z.initial, Some(Initial::Calculated));
        assert_eq!(
            z.unit.as_deref(),
            Some("mm"),
            "unit inherited from the declared type"
        );
        let k = md.variable("k").unwrap();
        assert_eq!(k.start, Some(Value::Real(2.5)));
        assert_eq!(k.variability, Variability::Fixed);
        assert_eq!(md.variable("on").unwrap().start, Some(Value::Boolean(true)));
        let n = md.variable("n").unwrap();
        assert_eq!(n.causality, Causality::Local);
        assert_eq!(n.start, Some(Value::Integer(-3)));
    }

    #[test]
    fn a_syntax_error_names_the_file_and_line() {
        let broken = GOOD.replace("</ModelVariables>", "</ModelVariable>");
        let message = ModelDescription::parse(&broken, "x/modelDescription.xml")
            .unwrap_err()
            .to_string();
        assert!(
            message.starts_with("x/modelDescription.xml: XML syntax error at line"),
            "{message}"
        );
    }

    #[test]
    fn a_missing_required_attribute_names_element_and_attribute() {
        let broken = GOOD.replace(r#"name="k" valueReference="2""#, r#"name="k""#);
        let message = ModelDescription::parse(&broken, "modelDescription.xml")
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("<ScalarVariable> has no required attribute `valueReference`"),
            "{message}"
        );
        let no_guid = GOOD.replace(r#"guid="{123}""#, "");
        let message = ModelDescription::parse(&no_guid, "modelDescription.xml")
            .unwrap_err()
            .to_string();
        assert!(message.contains("`guid`"), "{message}");
    }

    #[test]
    fn malformed_values_are_errors() {
        let bad = GOOD.replace(r#"start="2.5""#, r#"start="two""#);
        let message = ModelDescription::parse(&bad, "m.xml")
            .unwrap_err()
            .to_string();
        assert!(message.contains("`start` = \"two\""), "{message}");
        let bad = GOOD.replace(r#"causality="input""#, r#"causality="sideways""#);
        let message = ModelDescription::parse(&bad, "m.xml")
            .unwrap_err()
            .to_string();
        assert!(message.contains("causality"), "{message}");
        let bad = GOOD.replace(r#"declaredType="Length""#, r#"declaredType="Nope""#);
        assert!(ModelDescription::parse(&bad, "m.xml").is_err());
    }
}

//! The model's description built once from the variable table: value-reference dispatch data, the
//! `modelDescription.xml` text (quick-xml) and its deterministic GUID. An instance needs the
//! GUID, not the texts: those are written when first asked for.

use crate::lifecycle::{Lifecycle, StateMask};
use crate::logging::{Category, LOG_ALL, LOG_ALL_DESCRIPTION};
use crate::model::{Model, ModelInfo};
use crate::units::Unit;
use crate::variables::{Causality, DirectInputs, Initial, Kind, Variable};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io;
use std::sync::OnceLock;

/// Namespace of the GUIDs: UUID v5 of the name `spine-cosim/fmi-export/modelDescription`.
fn guid_namespace() -> uuid::Uuid {
    uuid::Uuid::new_v5(
        &uuid::Uuid::NAMESPACE_URL,
        b"urn:spine-cosim:fmi-export:modelDescription",
    )
}

/// Everything the adapter needs that does not change per instance: built once per process.
pub struct Described<M> {
    /// Identity and capabilities.
    pub info: ModelInfo,
    /// The table; value reference = index.
    pub variables: Vec<Variable<M>>,
    /// Per value reference: the value references of the inputs the variable reads directly,
    /// ascending (empty for every variable that is not an output).
    pub direct_inputs: Vec<Vec<u32>>,
    /// Per value reference: the lifecycle states in which the variable can be set
    /// ([`Variable::can_be_set_in`]), so that a set checks one bit per value.
    settable: Vec<StateMask>,
    xml: OnceLock<String>,
    xml3: OnceLock<String>,
    guid: String,
}

impl<M: Model> Described<M> {
    /// Build and check the description; `Err` names the first rule violation.
    pub fn try_new() -> Result<Self, String> {
        let info = M::info();
        let variables = M::variables();
        check_table(&info, &variables)?;
        let direct_inputs = resolve_direct_inputs(&variables)?;
        let defaults = M::new();
        let unguided = write_xml(&info, &variables, &direct_inputs, &defaults, "")
            .map_err(|e| e.to_string())?;
        let guid = format!(
            "{{{}}}",
            uuid::Uuid::new_v5(&guid_namespace(), unguided.as_bytes())
        );
        let settable = variables
            .iter()
            .map(|v| StateMask::filter(|state| v.can_be_set_in(state)))
            .collect();
        Ok(Described {
            info,
            variables,
            direct_inputs,
            settable,
            xml: OnceLock::new(),
            xml3: OnceLock::new(),
            guid,
        })
    }

    /// The `modelDescription.xml` text.
    pub fn model_description_xml(&self) -> &str {
        self.xml.get_or_init(|| {
            let defaults = M::new();
            write_xml(
                &self.info,
                &self.variables,
                &self.direct_inputs,
                &defaults,
                &self.guid,
            )
            .unwrap_or_else(written_once)
        })
    }

    /// The FMI 3.0 `modelDescription.xml` text (its instantiationToken is [`Described::guid`]).
    pub fn model_description_xml3(&self) -> &str {
        self.xml3.get_or_init(|| {
            let defaults = M::new();
            crate::fmi3::description::write_xml(
                &self.info,
                &self.variables,
                &self.direct_inputs,
                &defaults,
                &self.guid,
            )
            .unwrap_or_else(written_once)
        })
    }

    /// Build the description; panics (inside the adapter's `catch_unwind`) on a broken table, which the
    /// model's own drift test catches first.
    pub fn new() -> Self {
        match Self::try_new() {
            Ok(d) => d,
            Err(e) => panic!(
                "invalid variable table of {}: {e}",
                M::info().model_identifier
            ),
        }
    }
}

impl<M: Model> Default for Described<M> {
    fn default() -> Self {
        Self::new()
    }
}

/// Writing into memory fails only on a table the writer cannot express, which [`Described::try_new`]
/// has written once already (the text without its GUID); the texts are written outside the C
/// functions (tests, the build of the archives), where a panic names the model.
#[cold]
fn written_once(e: impl std::fmt::Display) -> String {
    panic!("the description written once at construction cannot be written again: {e}")
}

impl<M> Described<M> {
    /// The GUID: `{UUID v5}` of the modelDescription written with an empty guid.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The variable with value reference `vr`.
    #[inline]
    pub fn variable(&self, vr: u32) -> Option<&Variable<M>> {
        self.variables.get(vr as usize)
    }

    /// The variable with value reference `vr` if it can be set in `state` (else None).
    #[inline]
    pub(crate) fn settable_variable(&self, vr: u32, state: Lifecycle) -> Option<&Variable<M>> {
        match self.settable.get(vr as usize) {
            Some(mask) if mask.contains(state) => self.variables.get(vr as usize),
            _ => None,
        }
    }

    /// Value reference of the variable named `name`.
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }
}

fn check_table<M>(info: &ModelInfo, variables: &[Variable<M>]) -> Result<(), String> {
    if info.model_identifier.is_empty()
        || !info
            .model_identifier
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
        || info
            .model_identifier
            .starts_with(|c: char| c.is_ascii_digit())
    {
        return Err(format!(
            "modelIdentifier \"{}\" must be a C identifier (letters, digits, '_', not starting with a digit)",
            info.model_identifier
        ));
    }
    let h_max = info.max_communication_step_size_s;
    if !(h_max.is_finite() && h_max > 0.0) {
        return Err(format!(
            "max_communication_step_size_s = {h_max} must be finite and > 0 s"
        ));
    }
    let mut names = std::collections::HashSet::new();
    for v in variables {
        v.check_rules()?;
        if !names.insert(v.name.as_str()) {
            return Err(format!("variable name \"{}\" occurs twice", v.name));
        }
        if let Kind::Real {
            min: Some(lo),
            max: Some(hi),
            ..
        } = v.kind
            && lo > hi
        {
            return Err(format!("variable \"{}\": min {lo} > max {hi}", v.name));
        }
    }
    Ok(())
}

/// The value references of the inputs each output reads directly (see [`DirectInputs`]); `Err`
/// names an output that declares something other than an input of the table.
fn resolve_direct_inputs<M>(variables: &[Variable<M>]) -> Result<Vec<Vec<u32>>, String> {
    let inputs: Vec<u32> = (0..variables.len())
        .filter(|&i| variables[i].causality == Causality::Input)
        .map(|i| i as u32)
        .collect();
    variables
        .iter()
        .map(|v| {
            if v.causality != Causality::Output {
                return Ok(Vec::new());
            }
            let DirectInputs::Only(names) = &v.direct_inputs else {
                return Ok(inputs.clone());
            };
            let mut vrs = names
                .iter()
                .map(|name| {
                    inputs
                        .iter()
                        .copied()
                        .find(|&i| variables[i as usize].name == *name)
                        .ok_or_else(|| {
                            format!(
                                "output \"{}\" depends on \"{name}\", which is not an input of the table",
                                v.name
                            )
                        })
                })
                .collect::<Result<Vec<u32>, String>>()?;
            vrs.sort_unstable();
            vrs.dedup();
            Ok(vrs)
        })
        .collect()
}

/// Format a Real attribute: shortest text that reads back as the same f64.
pub(crate) fn real(x: f64) -> Result<String, io::Error> {
    if !x.is_finite() {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!("non-finite value {x} in modelDescription"),
        ));
    }
    Ok(format!("{x:?}"))
}

pub(crate) fn units_used<M>(variables: &[Variable<M>]) -> Vec<Unit> {
    let mut units: Vec<Unit> = Vec::new();
    for v in variables {
        if let Kind::Real { unit: Some(u), .. } = &v.kind
            && !units.iter().any(|x| x.name == u.name)
        {
            units.push(*u);
        }
    }
    units.sort_by(|a, b| a.name.cmp(b.name));
    units
}

pub(crate) fn start_value<M>(v: &Variable<M>, defaults: &M) -> Result<Option<String>, io::Error> {
    if !v.has_start() {
        return Ok(None);
    }
    Ok(Some(match &v.kind {
        Kind::Real { get, .. } => {
            let x = get(defaults);
            real(x)
                .map_err(|e| io::Error::new(e.kind(), format!("start of \"{}\": {e}", v.name)))?
        }
        Kind::Integer { get, .. } => get(defaults).to_string(),
        Kind::Boolean { get, .. } => (if get(defaults) { "true" } else { "false" }).to_string(),
        Kind::String { get, .. } => get(defaults),
    }))
}

pub(crate) type XmlWriter = Writer<Vec<u8>>;

/// The `modelDescription.xml` text of the table, with `guid` as the GUID attribute.
fn write_xml<M>(
    info: &ModelInfo,
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
    defaults: &M,
    guid: &str,
) -> io::Result<String> {
    let root = root_element(
        info,
        ("2.0", "guid", guid),
        &[("numberOfEventIndicators", "0")],
    );
    write_document(root, |w| {
        w.write_event(Event::Empty(co_simulation_element(info)))?;
        write_unit_definitions(w, &units_used(variables))?;
        write_log_categories(w)?;
        w.write_event(Event::Empty(default_experiment_element(info)?))?;
        write_vendor_annotations(w, info)?;
        write_model_variables(w, variables, defaults)?;
        write_model_structure(w, variables, direct_inputs)
    })
}

/// A whole description: the XML declaration, `root` around what `children` writes, indented by
/// two spaces, with a final newline.
pub(crate) fn write_document(
    root: BytesStart<'_>,
    children: impl FnOnce(&mut XmlWriter) -> io::Result<()>,
) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.write_event(Event::Start(root))?;
    children(&mut w)?;
    w.write_event(Event::End(BytesEnd::new("fmiModelDescription")))?;
    let mut text = String::from_utf8(w.into_inner())
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
    text.push('\n');
    Ok(text)
}

/// `<fmiModelDescription>` of either version: `fmiVersion`, the model's name, the identity
/// attribute (`guid` or `instantiationToken`) with `token`, the model's description, author,
/// version and license, the generation tool, the structured naming convention, then `extra`.
pub(crate) fn root_element<'a>(
    info: &'a ModelInfo,
    (fmi_version, identity, token): (&'a str, &'a str, &'a str),
    extra: &[(&'a str, &'a str)],
) -> BytesStart<'a> {
    let mut root = BytesStart::new("fmiModelDescription");
    for (k, v) in [
        ("fmiVersion", fmi_version),
        ("modelName", info.model_name),
        (identity, token),
        ("description", info.description),
        ("author", info.author),
        ("version", info.version),
        ("license", info.license),
        (
            "generationTool",
            concat!("fmi-export ", env!("CARGO_PKG_VERSION")),
        ),
        ("variableNamingConvention", "structured"),
    ]
    .into_iter()
    .chain(extra.iter().copied())
    {
        root.push_attribute((k, v));
    }
    root
}

/// The capabilities: what the adapter implements, the same for every model but the step-size flag.
fn co_simulation_element(info: &ModelInfo) -> BytesStart<'_> {
    let flag = |b: bool| if b { "true" } else { "false" };
    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", info.model_identifier),
        ("needsExecutionTool", "false"),
        (
            "canHandleVariableCommunicationStepSize",
            flag(info.can_handle_variable_communication_step_size),
        ),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    cs
}

pub(crate) fn write_unit_definitions(w: &mut XmlWriter, units: &[Unit]) -> io::Result<()> {
    if units.is_empty() {
        return Ok(());
    }
    w.write_event(Event::Start(BytesStart::new("UnitDefinitions")))?;
    for u in units {
        let mut unit = BytesStart::new("Unit");
        unit.push_attribute(("name", u.name));
        w.write_event(Event::Start(unit))?;
        w.write_event(Event::Empty(base_unit_element(u)?))?;
        w.write_event(Event::End(BytesEnd::new("Unit")))?;
    }
    w.write_event(Event::End(BytesEnd::new("UnitDefinitions")))?;
    Ok(())
}

/// `<BaseUnit>` with the non-zero exponents, and factor and offset where they differ from 1 and 0.
fn base_unit_element(u: &Unit) -> io::Result<BytesStart<'static>> {
    let mut base = BytesStart::new("BaseUnit");
    for (k, e) in [
        ("kg", u.kg),
        ("m", u.m),
        ("s", u.s),
        ("A", u.a),
        ("K", u.k),
        ("mol", u.mol),
        ("cd", u.cd),
        ("rad", u.rad),
    ] {
        if e != 0 {
            base.push_attribute((k, e.to_string().as_str()));
        }
    }
    if u.factor != 1.0 {
        base.push_attribute(("factor", real(u.factor)?.as_str()));
    }
    if u.offset != 0.0 {
        base.push_attribute(("offset", real(u.offset)?.as_str()));
    }
    Ok(base)
}

pub(crate) fn write_log_categories(w: &mut XmlWriter) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("LogCategories")))?;
    let categories = Category::ALL
        .iter()
        .map(|c| (c.name(), c.description()))
        .chain([(LOG_ALL, LOG_ALL_DESCRIPTION)]);
    for (name, description) in categories {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", name));
        c.push_attribute(("description", description));
        w.write_event(Event::Empty(c))?;
    }
    w.write_event(Event::End(BytesEnd::new("LogCategories")))?;
    Ok(())
}

pub(crate) fn default_experiment_element(info: &ModelInfo) -> io::Result<BytesStart<'static>> {
    let de = &info.default_experiment;
    let mut exp = BytesStart::new("DefaultExperiment");
    exp.push_attribute(("startTime", real(de.start_time)?.as_str()));
    exp.push_attribute(("stopTime", real(de.stop_time)?.as_str()));
    if let Some(t) = de.tolerance {
        exp.push_attribute(("tolerance", real(t)?.as_str()));
    }
    if let Some(h) = de.step_size {
        exp.push_attribute(("stepSize", real(h)?.as_str()));
    }
    Ok(exp)
}

/// The name under which the descriptions annotate what the standard has no attribute for: the
/// FMI 2.0 `<Tool name>` and the FMI 3.0 `<Annotation type>`.
pub(crate) const ANNOTATION_TOOL: &str = "fmi-export";

/// `<StepSizeLimits maxCommunicationStepSize="...">`: the largest communication step (s) `DoStep`
/// accepts, the content of the `fmi-export` annotation in both FMI versions.
pub(crate) fn step_size_limits_element(info: &ModelInfo) -> io::Result<BytesStart<'static>> {
    let mut limits = BytesStart::new("StepSizeLimits");
    limits.push_attribute((
        "maxCommunicationStepSize",
        real(info.max_communication_step_size_s)?.as_str(),
    ));
    Ok(limits)
}

/// `<VendorAnnotations>` with the limits FMI 2.0 has no attribute for: the largest communication
/// step (s) `fmi2DoStep` accepts.
fn write_vendor_annotations(w: &mut XmlWriter, info: &ModelInfo) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("VendorAnnotations")))?;
    let mut tool = BytesStart::new("Tool");
    tool.push_attribute(("name", ANNOTATION_TOOL));
    w.write_event(Event::Start(tool))?;
    w.write_event(Event::Empty(step_size_limits_element(info)?))?;
    w.write_event(Event::End(BytesEnd::new("Tool")))?;
    w.write_event(Event::End(BytesEnd::new("VendorAnnotations")))?;
    Ok(())
}

fn write_model_variables<M>(
    w: &mut XmlWriter,
    variables: &[Variable<M>],
    defaults: &M,
) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
    for (vr, v) in variables.iter().enumerate() {
        w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
            " index {} ",
            vr + 1
        ))))?;
        w.write_event(Event::Start(scalar_variable_element(vr, v)))?;
        w.write_event(Event::Empty(type_element(v, defaults)?))?;
        w.write_event(Event::End(BytesEnd::new("ScalarVariable")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;
    Ok(())
}

fn scalar_variable_element<M>(vr: usize, v: &Variable<M>) -> BytesStart<'_> {
    let mut sv = BytesStart::new("ScalarVariable");
    push_variable_attributes(&mut sv, vr, v);
    sv
}

/// The attributes of a variable both versions write on its element, in this order: name,
/// valueReference `vr`, description (if any), causality, variability, initial (if any).
pub(crate) fn push_variable_attributes<M>(e: &mut BytesStart<'_>, vr: usize, v: &Variable<M>) {
    e.push_attribute(("name", v.name.as_str()));
    e.push_attribute(("valueReference", vr.to_string().as_str()));
    if !v.description.is_empty() {
        e.push_attribute(("description", v.description.as_str()));
    }
    e.push_attribute(("causality", v.causality.name()));
    e.push_attribute(("variability", v.variability.name()));
    if let Some(i) = v.initial {
        e.push_attribute(("initial", i.name()));
    }
}

/// A variable's unit and range attributes (Real: unit, min, max; Integer: min, max), as both
/// versions write them.
pub(crate) fn push_range_attributes<M>(e: &mut BytesStart<'_>, kind: &Kind<M>) -> io::Result<()> {
    match kind {
        Kind::Real { unit, min, max, .. } => {
            if let Some(u) = unit {
                e.push_attribute(("unit", u.name));
            }
            if let Some(lo) = min {
                e.push_attribute(("min", real(*lo)?.as_str()));
            }
            if let Some(hi) = max {
                e.push_attribute(("max", real(*hi)?.as_str()));
            }
        }
        Kind::Integer { min, max, .. } => {
            if let Some(lo) = min {
                e.push_attribute(("min", lo.to_string().as_str()));
            }
            if let Some(hi) = max {
                e.push_attribute(("max", hi.to_string().as_str()));
            }
        }
        Kind::Boolean { .. } | Kind::String { .. } => {}
    }
    Ok(())
}

/// `<Real>`, `<Integer>`, `<Boolean>` or `<String>` with unit, range and start value.
fn type_element<M>(v: &Variable<M>, defaults: &M) -> io::Result<BytesStart<'static>> {
    let mut ty = BytesStart::new(v.kind.scalar_type().name());
    push_range_attributes(&mut ty, &v.kind)?;
    if let Some(start) = start_value(v, defaults)? {
        ty.push_attribute(("start", start.as_str()));
    }
    Ok(ty)
}

/// Outputs: every output, with the inputs it reads directly. InitialUnknowns: outputs with initial
/// approx/calculated and every calculatedParameter (FMI 2.0 section 2.2.8), with what they may
/// depend on during initialisation: their direct inputs and every parameter. Ascending index;
/// every dependency of kind `dependent` (no particular structure: the FMUs' outputs are nonlinear).
fn write_model_structure<M>(
    w: &mut XmlWriter,
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    let outputs: Vec<(usize, Vec<u32>)> = (0..variables.len())
        .filter(|&i| variables[i].causality == Causality::Output)
        .map(|i| (i, direct_inputs[i].clone()))
        .collect();
    let initial_unknowns = initial_unknowns(variables, direct_inputs);
    for (element, list) in [
        ("Outputs", &outputs),
        ("InitialUnknowns", &initial_unknowns),
    ] {
        if list.is_empty() {
            continue;
        }
        w.write_event(Event::Start(BytesStart::new(element)))?;
        for (i, knowns) in list {
            let mut u = BytesStart::new("Unknown");
            u.push_attribute(("index", (i + 1).to_string().as_str()));
            let indices: Vec<String> = knowns.iter().map(|vr| (vr + 1).to_string()).collect();
            u.push_attribute(("dependencies", indices.join(" ").as_str()));
            u.push_attribute((
                "dependenciesKind",
                vec!["dependent"; knowns.len()].join(" ").as_str(),
            ));
            w.write_event(Event::Empty(u))?;
        }
        w.write_event(Event::End(BytesEnd::new(element)))?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
    Ok(())
}

/// The initial unknowns of the table (FMI 2.0 section 2.2.8, FMI 3.0 section 2.4.8): every output
/// with initial approx or calculated and every calculatedParameter, ascending, each with what it may
/// depend on during initialisation: its direct inputs and every parameter, ascending (value
/// references).
pub(crate) fn initial_unknowns<M>(
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
) -> Vec<(usize, Vec<u32>)> {
    (0..variables.len())
        .filter(|&i| is_initial_unknown(&variables[i]))
        .map(|i| (i, initial_knowns(variables, direct_inputs, i)))
        .collect()
}

/// Whether `v` is an initial unknown: an output with initial approx or calculated, or a
/// calculatedParameter.
pub(crate) fn is_initial_unknown<M>(v: &Variable<M>) -> bool {
    (v.causality == Causality::Output
        && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
        || v.causality == Causality::CalculatedParameter
}

/// What variable `i` may depend on during initialisation: its direct inputs and every parameter,
/// ascending (value references).
pub(crate) fn initial_knowns<M>(
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
    i: usize,
) -> Vec<u32> {
    let parameters = (0..variables.len() as u32)
        .filter(|&k| variables[k as usize].causality == Causality::Parameter);
    let mut knowns: Vec<u32> = direct_inputs[i].iter().copied().chain(parameters).collect();
    knowns.sort_unstable();
    knowns
}

/// The drift check a model crate runs in a test: compare the code's modelDescription with the checked-in
/// file at `path`; with the environment variable `UPDATE_MODEL_DESCRIPTION=1` rewrite the file instead.
/// `Err` says how they differ and how to regenerate.
pub fn check_model_description_file<M: Model>(path: &std::path::Path) -> Result<(), String> {
    let described = Described::<M>::try_new()?;
    check_text_file(path, described.model_description_xml())
}

/// [`check_model_description_file`] for the FMI 3.0 modelDescription.
pub fn check_model_description3_file<M: Model>(path: &std::path::Path) -> Result<(), String> {
    let described = Described::<M>::try_new()?;
    check_text_file(path, described.model_description_xml3())
}

/// Checks that `M`'s FMI 3.0 description is its FMI 2.0 variable table: every variable under the
/// same value reference, the FMI 2.0 GUID as the instantiationToken, each output's `<Output>` with
/// the table's dependencies, and `time` as the independent variable one past the table. `Err`
/// names the first thing that differs.
pub fn check_fmi3_description_is_the_fmi2_table<M: Model>() -> Result<(), String> {
    let d = Described::<M>::try_new()?;
    let xml = d.model_description_xml3();
    if !xml.contains("fmiVersion=\"3.0\"") {
        return Err("the FMI 3.0 description does not say fmiVersion=\"3.0\"".into());
    }
    if !xml.contains(&format!("instantiationToken=\"{}\"", d.guid())) {
        return Err(format!(
            "instantiationToken is not the FMI 2.0 GUID {}",
            d.guid()
        ));
    }
    for (vr, v) in d.variables.iter().enumerate() {
        if !xml.contains(&format!("name=\"{}\" valueReference=\"{vr}\"", v.name)) {
            return Err(format!("{} (value reference {vr}) missing", v.name));
        }
        if v.causality == Causality::Output {
            let deps: Vec<String> = d.direct_inputs[vr].iter().map(u32::to_string).collect();
            if !xml.contains(&format!(
                "<Output valueReference=\"{vr}\" dependencies=\"{}\"",
                deps.join(" ")
            )) {
                return Err(format!("{}'s <Output>", v.name));
            }
        }
    }
    if !xml.contains(&format!(
        "name=\"time\" valueReference=\"{}\" description=\"Simulation time\" causality=\"independent\"",
        d.variables.len()
    )) {
        return Err("no independent variable `time` one past the table".into());
    }
    Ok(())
}

fn check_text_file(path: &std::path::Path, code: &str) -> Result<(), String> {
    if std::env::var("UPDATE_MODEL_DESCRIPTION").as_deref() == Ok("1") {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        return std::fs::write(path, code)
            .map_err(|e| format!("cannot write {}: {e}", path.display()));
    }
    let file = std::fs::read_to_string(path).map_err(|e| {
        format!(
            "cannot read {}: {e}; generate it with UPDATE_MODEL_DESCRIPTION=1 cargo test",
            path.display()
        )
    })?;
    if file == code {
        return Ok(());
    }
    let first = file
        .lines()
        .zip(code.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| file.lines().count().min(code.lines().count()));
    Err(format!(
        "{} differs from the code's variable table (first difference at line {}):\n  file: {}\n  code: {}\n\
         regenerate it with UPDATE_MODEL_DESCRIPTION=1 cargo test and commit the file",
        path.display(),
        first + 1,
        file.lines().nth(first).unwrap_or("<end of file>"),
        code.lines().nth(first).unwrap_or("<end of file>")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units;

    struct T;

    fn input(name: &str) -> Variable<T> {
        Variable::real_input(name, "", units::N, |_: &T| 0.0, |_, _| Ok(()))
    }

    fn output(name: &str) -> Variable<T> {
        Variable::real_output(name, "", units::N, |_: &T| 0.0)
    }

    #[test]
    fn direct_inputs_resolve_by_name_and_default_to_every_input() {
        let table = vec![
            input("u1"),
            input("u2"),
            output("y").depends_on(["u2"]),
            output("z"),
            output("w").depends_on(Vec::<String>::new()),
        ];
        assert_eq!(
            resolve_direct_inputs(&table).unwrap(),
            vec![vec![], vec![], vec![1], vec![0, 1], vec![]]
        );
    }

    #[test]
    fn a_dependency_on_what_is_not_an_input_is_refused() {
        let table = vec![input("u"), output("y"), output("z").depends_on(["y"])];
        let e = resolve_direct_inputs(&table).unwrap_err();
        assert!(e.contains("\"z\" depends on \"y\""), "{e}");
        let e = output("z")
            .depends_on(["u"])
            .check_rules()
            .map(|()| resolve_direct_inputs(&[output("z").depends_on(["nope"])]));
        assert!(matches!(e, Ok(Err(_))));
        let mut not_an_output = input("v");
        not_an_output.direct_inputs = DirectInputs::Only(vec![]);
        assert!(
            not_an_output
                .check_rules()
                .unwrap_err()
                .contains("only outputs")
        );
    }
}

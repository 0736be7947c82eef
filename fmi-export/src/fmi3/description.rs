//! The FMI 3.0 `modelDescription.xml` of the same variable table: the same value references, units,
//! start values and dependencies as the FMI 2.0 one, in FMI 3.0's elements (`<Float64>`, `<Int32>`,
//! `<Boolean>`, `<String>`, `<Output>`, `<InitialUnknown>`), plus the independent variable `time`
//! that FMI 3.0 requires (value reference [`time_value_reference`]: the first after the table).

use crate::description::{
    ANNOTATION_TOOL, XmlWriter, default_experiment_element, initial_unknowns,
    push_range_attributes, push_variable_attributes, root_element, start_value,
    step_size_limits_element, units_used, write_document, write_log_categories,
    write_unit_definitions,
};
use crate::model::ModelInfo;
use crate::variables::{Causality, Kind, Variable};
use quick_xml::events::{BytesEnd, BytesStart, Event};
use std::io;

/// Name of the independent variable.
pub const TIME_NAME: &str = "time";

/// The value reference of the independent variable `time` (s) of a table of `n_variables`.
pub fn time_value_reference(n_variables: usize) -> u32 {
    n_variables as u32
}

/// The FMI 3.0 `modelDescription.xml` text, with `token` as its instantiationToken.
pub(crate) fn write_xml<M>(
    info: &ModelInfo,
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
    defaults: &M,
    token: &str,
) -> io::Result<String> {
    let root = root_element(info, ("3.0", "instantiationToken", token), &[]);
    write_document(root, |w| {
        w.write_event(Event::Empty(co_simulation_element(info)))?;
        let mut units = units_used(variables);
        if !units.iter().any(|u| u.name == crate::units::S.name) {
            units.push(crate::units::S);
            units.sort_by(|a, b| a.name.cmp(b.name));
        }
        write_unit_definitions(w, &units)?;
        write_log_categories(w)?;
        w.write_event(Event::Empty(default_experiment_element(info)?))?;
        write_model_variables(w, variables, defaults)?;
        write_model_structure(w, variables, direct_inputs)?;
        write_annotations(w, info)
    })
}

/// The capabilities of the FMI 3.0 layer: co-simulation without event mode, intermediate update
/// or early return; FMU states get/set and serialisable.
fn co_simulation_element(info: &ModelInfo) -> BytesStart<'_> {
    let flag = |b: bool| if b { "true" } else { "false" };
    let mut cs = BytesStart::new("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", info.model_identifier),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("providesPerElementDependencies", "false"),
        (
            "canHandleVariableCommunicationStepSize",
            flag(info.can_handle_variable_communication_step_size),
        ),
        ("maxOutputDerivativeOrder", "0"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
        ("providesEvaluateDiscreteStates", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    cs
}

/// `<Annotations>`, the last child of the root, with the limits FMI 3.0 has no attribute for: the
/// largest communication step (s) `fmi3DoStep` accepts, as in the FMI 2.0 `<VendorAnnotations>`.
fn write_annotations(w: &mut XmlWriter, info: &ModelInfo) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("Annotations")))?;
    let mut annotation = BytesStart::new("Annotation");
    annotation.push_attribute(("type", ANNOTATION_TOOL));
    w.write_event(Event::Start(annotation))?;
    w.write_event(Event::Empty(step_size_limits_element(info)?))?;
    w.write_event(Event::End(BytesEnd::new("Annotation")))?;
    w.write_event(Event::End(BytesEnd::new("Annotations")))?;
    Ok(())
}

/// The FMI 3.0 element name of a variable's type.
fn element_name<M>(kind: &Kind<M>) -> &'static str {
    match kind {
        Kind::Real { .. } => "Float64",
        Kind::Integer { .. } => "Int32",
        Kind::Boolean { .. } => "Boolean",
        Kind::String { .. } => "String",
    }
}

fn write_model_variables<M>(
    w: &mut XmlWriter,
    variables: &[Variable<M>],
    defaults: &M,
) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("ModelVariables")))?;
    let mut time = BytesStart::new("Float64");
    let time_vr = time_value_reference(variables.len()).to_string();
    time.push_attribute(("name", TIME_NAME));
    time.push_attribute(("valueReference", time_vr.as_str()));
    time.push_attribute(("description", "Simulation time"));
    time.push_attribute(("causality", "independent"));
    time.push_attribute(("variability", "continuous"));
    time.push_attribute(("unit", crate::units::S.name));
    w.write_event(Event::Empty(time))?;
    for (vr, v) in variables.iter().enumerate() {
        let mut e = BytesStart::new(element_name(&v.kind));
        push_variable_attributes(&mut e, vr, v);
        push_range_attributes(&mut e, &v.kind)?;
        let start = start_value(v, defaults)?;
        match (&v.kind, start) {
            (Kind::String { .. }, Some(text)) => {
                w.write_event(Event::Start(e))?;
                let mut s = BytesStart::new("Start");
                s.push_attribute(("value", text.as_str()));
                w.write_event(Event::Empty(s))?;
                w.write_event(Event::End(BytesEnd::new("String")))?;
            }
            (_, start) => {
                if let Some(text) = start {
                    e.push_attribute(("start", text.as_str()));
                }
                w.write_event(Event::Empty(e))?;
            }
        }
    }
    w.write_event(Event::End(BytesEnd::new("ModelVariables")))?;
    Ok(())
}

/// `<Output>` per output with the inputs it reads directly, `<InitialUnknown>` per output with
/// initial approx/calculated and per calculatedParameter with its direct inputs and every
/// parameter (as the FMI 2.0 description); value references, kind `dependent`.
fn write_model_structure<M>(
    w: &mut XmlWriter,
    variables: &[Variable<M>],
    direct_inputs: &[Vec<u32>],
) -> io::Result<()> {
    w.write_event(Event::Start(BytesStart::new("ModelStructure")))?;
    let unknown = |w: &mut XmlWriter, element: &str, vr: usize, knowns: &[u32]| {
        let mut u = BytesStart::new(element);
        u.push_attribute(("valueReference", vr.to_string().as_str()));
        let vrs: Vec<String> = knowns.iter().map(u32::to_string).collect();
        u.push_attribute(("dependencies", vrs.join(" ").as_str()));
        u.push_attribute((
            "dependenciesKind",
            vec!["dependent"; knowns.len()].join(" ").as_str(),
        ));
        w.write_event(Event::Empty(u))
    };
    for (i, v) in variables.iter().enumerate() {
        if v.causality == Causality::Output {
            unknown(w, "Output", i, &direct_inputs[i])?;
        }
    }
    for (i, knowns) in initial_unknowns(variables, direct_inputs) {
        unknown(w, "InitialUnknown", i, &knowns)?;
    }
    w.write_event(Event::End(BytesEnd::new("ModelStructure")))?;
    Ok(())
}

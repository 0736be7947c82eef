//! The checked-in modelDescription.xml must be what the code's variable table generates.
//! Regenerate after a deliberate change with:
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p spine-plant-fmu --test model_description`

use fmi_export::{Described, check_model_description_file};
use spine_plant_fmu::SpinePlant;
use std::path::PathBuf;

fn checked_in() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/SpinePlant/modelDescription.xml")
}

#[test]
fn checked_in_model_description_matches_the_code() {
    if let Err(e) = check_model_description_file::<SpinePlant>(&checked_in()) {
        panic!("{e}");
    }
}

#[test]
fn description_has_the_architecture_names_and_rules() {
    let d = Described::<SpinePlant>::try_new().unwrap();
    let xml = d.model_description_xml();
    for name in [
        "node.L1.z",
        "node.L5.z_dot",
        "node.L3.x",
        "muscle.L1_left.activation",
        "muscle.L5_right.force",
        "segment.L1_L2.compression",
        "segment.L5_S1.follower_angle",
        "load.L3.extra",
        "load.L1.moment",
        "beam.stiffness_factor",
        "load.L1.P",
        "load.ramp_time",
        "muscle.origin_distance",
        "muscle.passive",
        "beam.elements_per_segment",
    ] {
        assert!(d.value_reference(name).is_some(), "missing variable {name}");
    }
    // 10 activations + 5 extra loads + 5 moments are the inputs; every output is listed in
    // ModelStructure.
    let inputs = xml.matches("causality=\"input\"").count();
    assert_eq!(inputs, 20);
    let outputs = xml.matches("causality=\"output\"").count();
    assert_eq!(outputs, 5 * 6 + 10 * 3 + 5 * 4);
    let outputs_section = xml
        .split("<Outputs>")
        .nth(1)
        .unwrap()
        .split("</Outputs>")
        .next()
        .unwrap();
    assert_eq!(outputs_section.matches("<Unknown").count(), outputs);
    assert!(xml.contains(&format!("guid=\"{}\"", d.guid())));
    assert!(xml.contains("<Unit name=\"N.mm\">"));
}

/// Every scalar leaf of `PlantParams` as (path, value) from its JSON form.
fn leaves(value: &serde_json::Value, path: String, out: &mut Vec<(String, serde_json::Value)>) {
    match value {
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                leaves(v, format!("{path}.{k}"), out);
            }
        }
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                leaves(v, format!("{path}[{i}]"), out);
            }
        }
        leaf => out.push((path, leaf.clone())),
    }
}

fn param_leaves(m: &SpinePlant) -> Vec<(String, serde_json::Value)> {
    let mut out = Vec::new();
    leaves(
        &serde_json::to_value(m.params()).unwrap(),
        String::new(),
        &mut out,
    );
    out
}

#[test]
fn every_plant_parameter_field_is_exactly_one_fmi_parameter() {
    use fmi_export::Model;
    use fmi_export::variables::Kind;
    let d = Described::<SpinePlant>::try_new().unwrap();
    let base = param_leaves(&SpinePlant::new());
    let mut covered = std::collections::BTreeSet::new();
    for v in d
        .variables
        .iter()
        .filter(|v| v.causality == fmi_export::Causality::Parameter)
    {
        let mut m = SpinePlant::new();
        match &v.kind {
            Kind::Real {
                get,
                set: Some(set),
                ..
            } => {
                let x = get(&m) * 1.5 + 0.25;
                set(&mut m, x).unwrap()
            }
            Kind::Integer {
                get,
                set: Some(set),
                ..
            } => {
                let k = get(&m) + 1;
                set(&mut m, k).unwrap()
            }
            Kind::Boolean {
                get,
                set: Some(set),
            } => {
                let b = !get(&m);
                set(&mut m, b).unwrap()
            }
            _ => panic!("parameter {} has no setter", v.name),
        }
        let changed: Vec<String> = base
            .iter()
            .zip(param_leaves(&m))
            .filter(|(a, b)| a.1 != b.1)
            .map(|(a, _)| a.0.clone())
            .collect();
        assert_eq!(changed.len(), 1, "{} changes {changed:?}", v.name);
        assert!(
            covered.insert(changed[0].clone()),
            "{} maps to {} again",
            v.name,
            changed[0]
        );
    }
    let all: std::collections::BTreeSet<String> = base.into_iter().map(|(p, _)| p).collect();
    let missing: Vec<&String> = all.difference(&covered).collect();
    assert!(
        missing.is_empty(),
        "PlantParams fields without an FMI parameter: {missing:?}"
    );
}

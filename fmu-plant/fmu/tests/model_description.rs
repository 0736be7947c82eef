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
        "load.L1.P",
        "load.ramp_time",
        "muscle.origin_distance",
        "muscle.passive",
        "beam.elements_per_segment",
    ] {
        assert!(d.value_reference(name).is_some(), "missing variable {name}");
    }
    // 10 activations + 5 extra loads are the inputs; every output is listed in ModelStructure.
    let inputs = xml.matches("causality=\"input\"").count();
    assert_eq!(inputs, 15);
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

//! The checked-in FMI 3.0 modelDescription.xml must be what the code's variable table generates.
//! Regenerate after a deliberate change with:
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p spine-plant-fmu3 --test model_description`

use fmi_export::{Described, check_model_description3_file};
use std::path::PathBuf;

type Fmu = spine_plant_fmu3::SpinePlant;

fn checked_in() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/SpinePlant/fmi3/modelDescription.xml")
}

#[test]
fn checked_in_model_description_matches_the_code() {
    if let Err(e) = check_model_description3_file::<Fmu>(&checked_in()) {
        panic!("{e}");
    }
}

/// The FMI 3.0 description has the FMI 2.0 one's variables under the same value references, with
/// the same token as the FMI 2.0 GUID, and the dependencies of the same table.
#[test]
fn the_fmi3_description_is_the_fmi2_table() {
    let d = Described::<Fmu>::try_new().unwrap();
    let xml = d.model_description_xml3();
    assert!(xml.contains("fmiVersion=\"3.0\""));
    assert!(xml.contains(&format!("instantiationToken=\"{}\"", d.guid())));
    for (vr, v) in d.variables.iter().enumerate() {
        assert!(
            xml.contains(&format!("name=\"{}\" valueReference=\"{vr}\"", v.name)),
            "{} (value reference {vr}) missing",
            v.name
        );
        if v.causality == fmi_export::Causality::Output {
            let deps: Vec<String> = d.direct_inputs[vr].iter().map(u32::to_string).collect();
            assert!(
                xml.contains(&format!(
                    "<Output valueReference=\"{vr}\" dependencies=\"{}\"",
                    deps.join(" ")
                )),
                "{}'s <Output>",
                v.name
            );
        }
    }
    assert!(xml.contains(&format!(
        "name=\"time\" valueReference=\"{}\" description=\"Simulation time\" causality=\"independent\"",
        d.variables.len()
    )));
}

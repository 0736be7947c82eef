//! The checked-in FMI 3.0 modelDescription.xml must be what the code's variable table generates.
//! Regenerate after a deliberate change with:
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p transport-delay-fmu3 --test model_description`

use fmi_export::{check_fmi3_description_is_the_fmi2_table, check_model_description3_file};
use std::path::PathBuf;

type Fmu = transport_delay_fmu3::TransportDelay;

fn checked_in() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/TransportDelay/fmi3/modelDescription.xml")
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
    if let Err(e) = check_fmi3_description_is_the_fmi2_table::<Fmu>() {
        panic!("{e}");
    }
}

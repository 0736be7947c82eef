//! The checked-in modelDescription.xml is what the code's variable table writes (regenerate with
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p transport-delay-fmu`).

use std::path::Path;
use transport_delay_fmu::TransportDelay;

#[test]
fn checked_in_model_description_matches_the_code() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../modelDescription/TransportDelay/modelDescription.xml");
    fmi_export::check_model_description_file::<TransportDelay>(&path).unwrap();
}

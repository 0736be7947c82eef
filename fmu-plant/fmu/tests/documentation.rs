//! The checked-in `documentation/_main.html` must be what the code generates (parameter tables come
//! from the variable table). Regenerate with
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test -p spine-plant-fmu --test documentation`.

use std::path::PathBuf;

#[test]
fn checked_in_main_html_matches_the_code() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("documentation/_main.html");
    let generated = spine_plant_fmu::documentation::main_html();
    if std::env::var("UPDATE_MODEL_DESCRIPTION").as_deref() == Ok("1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
    }
    let file = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        file == generated,
        "{} differs from the code; regenerate with UPDATE_MODEL_DESCRIPTION=1 cargo test -p spine-plant-fmu \
         --test documentation",
        path.display()
    );
    for needle in [
        "load.L1.P",
        "635.0",
        "beam.elements_per_segment",
        "muscle.passive",
        "fmi2Discard",
    ] {
        assert!(generated.contains(needle), "missing {needle}");
    }
}

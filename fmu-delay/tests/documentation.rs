//! The checked-in `documentation/_main.html` is what the code generates (its table comes from the
//! variable table). Regenerate with `UPDATE_MODEL_DESCRIPTION=1 cargo test -p transport-delay-fmu --test documentation`.

#[test]
fn checked_in_main_html_matches_the_code() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("documentation/_main.html");
    let generated = transport_delay_fmu::documentation::main_html();
    fmi_export::documentation::check_documentation_file(&path, &generated)
        .unwrap_or_else(|e| panic!("{e}"));
}

//! FMU loading and the safe instance API, on the tiny C FMU of `test_support` (`tests/support/src/toy_fmu.c`), and the bad
//! inputs a loader must reject with a clear error.

use std::sync::Arc;

use fmi_master::fmi::{CollectingSink, FmiError, Fmu, NullSink, Status, Value};
use test_support::{ToyUnits, toy_fmu, toy_fmu_with, toy_model_description, write_zip};

#[test]
fn loads_instantiates_steps_and_forwards_formatted_log_messages() {
    let path = toy_fmu("basic", "toy", &ToyUnits::default());
    let fmu = Fmu::load(&path).unwrap();
    assert_eq!(fmu.description().model_name, "Toy");
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
    assert!(fmu.resource_uri().starts_with("file:///") && fmu.resource_uri().ends_with("/"));
    let sink = Arc::new(CollectingSink::default());
    let mut toy = fmu.instantiate("toy1", sink.clone(), true).unwrap();
    let messages = sink.messages();
    assert_eq!(messages.len(), 1);
    // The printf-style arguments were formatted by the C shim, `%%` included.
    assert_eq!(
        messages[0].message,
        "instantiated toy1 with 100% of nothing"
    );
    assert_eq!(messages[0].instance, "toy1");
    assert_eq!(messages[0].category, "logEvents");
    assert_eq!(messages[0].status, Status::Ok);

    toy.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    toy.enter_initialization_mode().unwrap();
    toy.set_by_name("k", &Value::Real(2.0)).unwrap();
    toy.set_by_name("c", &Value::Integer(1)).unwrap();
    toy.set_by_name("u", &Value::Real(3.0)).unwrap();
    toy.set_by_name("label", &Value::String("hello".into()))
        .unwrap();
    toy.exit_initialization_mode().unwrap();
    assert_eq!(toy.get_by_name("y").unwrap(), Value::Real(6.0));
    assert_eq!(
        toy.get_by_name("label").unwrap(),
        Value::String("hello".into())
    );
    assert_eq!(toy.do_step(0.0, 0.5, true), Status::Ok);
    // y = k u + c t = 2·3 + 1·0.5
    assert_eq!(toy.get_by_name("y").unwrap(), Value::Real(6.5));
    assert_eq!(toy.get_by_name("steps").unwrap(), Value::Integer(1));
    toy.set_by_name("enabled", &Value::Boolean(false)).unwrap();
    assert_eq!(toy.get_by_name("enabled").unwrap(), Value::Boolean(false));
    let wrong = toy.set_by_name("enabled", &Value::Real(1.0)).unwrap_err();
    assert!(
        wrong.to_string().contains("`enabled` is Boolean, not Real"),
        "{wrong}"
    );
    let unknown = toy.get_by_name("nope").unwrap_err();
    assert!(
        unknown.to_string().contains("no variable called `nope`"),
        "{unknown}"
    );
    toy.terminate().unwrap();
}

#[test]
fn state_is_saved_restored_and_serialised() {
    let fmu = Fmu::load(&toy_fmu("state", "toy", &ToyUnits::default())).unwrap();
    let mut toy = fmu.instantiate("toy", Arc::new(NullSink), false).unwrap();
    toy.setup_experiment(None, 0.0, None).unwrap();
    toy.enter_initialization_mode().unwrap();
    toy.exit_initialization_mode().unwrap();
    assert_eq!(toy.do_step(0.0, 0.1, false), Status::Ok);
    let saved = toy.get_state().unwrap();
    let bytes = toy.serialize_state(&saved).unwrap();
    assert_eq!(toy.do_step(0.1, 0.1, false), Status::Ok);
    assert_eq!(toy.get_by_name("steps").unwrap(), Value::Integer(2));
    toy.set_state(&saved).unwrap();
    assert_eq!(toy.get_by_name("steps").unwrap(), Value::Integer(1));
    toy.free_state(saved).unwrap();
    let restored = toy.deserialize_state(&bytes).unwrap();
    assert_eq!(toy.do_step(0.1, 0.1, false), Status::Ok);
    toy.set_state(&restored).unwrap();
    assert_eq!(toy.get_by_name("steps").unwrap(), Value::Integer(1));
    // `restored` is freed with the instance.
}

#[test]
fn discard_is_a_status_with_the_fmus_reason() {
    let fmu = Fmu::load(&toy_fmu("discard", "toy", &ToyUnits::default())).unwrap();
    let mut toy = fmu.instantiate("toy", Arc::new(NullSink), false).unwrap();
    toy.setup_experiment(None, 0.0, None).unwrap();
    toy.enter_initialization_mode().unwrap();
    toy.set_by_name("fail_at", &Value::Real(0.25)).unwrap();
    toy.exit_initialization_mode().unwrap();
    assert_eq!(toy.do_step(0.0, 0.2, true), Status::Ok);
    assert_eq!(toy.do_step(0.2, 0.2, true), Status::Discard);
    let last = toy.last_message().unwrap();
    assert_eq!(last.message, "cannot step past 0.25 s");
    assert_eq!(last.status, Status::Discard);
    // A getter failing is an error naming the function and quoting the FMU.
    let err = toy.get_real(&[99], &mut [0.0]).unwrap_err();
    assert!(
        err.to_string()
            .contains("fmi2GetReal returned fmi2Error: no Real with vr 99"),
        "{err}"
    );
}

#[test]
fn two_instances_of_one_fmu_do_not_interfere() {
    let fmu = Fmu::load(&toy_fmu("two", "toy", &ToyUnits::default())).unwrap();
    let mut a = fmu.instantiate("a", Arc::new(NullSink), false).unwrap();
    let mut b = fmu.instantiate("b", Arc::new(NullSink), false).unwrap();
    for (i, t) in [&mut a, &mut b].into_iter().enumerate() {
        t.setup_experiment(None, 0.0, None).unwrap();
        t.enter_initialization_mode().unwrap();
        t.set_by_name("u", &Value::Real(i as f64 + 1.0)).unwrap();
        t.exit_initialization_mode().unwrap();
    }
    assert_eq!(a.get_by_name("y").unwrap(), Value::Real(1.0));
    assert_eq!(b.get_by_name("y").unwrap(), Value::Real(2.0));
    drop(fmu); // instances keep the library alive
    assert_eq!(a.do_step(0.0, 0.1, true), Status::Ok);
}

#[test]
fn a_wrong_guid_fails_instantiation_with_the_fmus_message() {
    let md = toy_model_description("toy", &ToyUnits::default()).replace("{toy-guid}", "{other}");
    let fmu = Fmu::load(&toy_fmu_with("guid", "toy", &md, false)).unwrap();
    let err = fmu.instantiate("x", Arc::new(NullSink), false).unwrap_err();
    assert_eq!(
        err.to_string(),
        "x: fmi2Instantiate failed: wrong guid {other}"
    );
}

fn load_error(path: &std::path::Path) -> String {
    let err: FmiError = Fmu::load(path).unwrap_err();
    let text = err.to_string();
    assert!(!text.contains('\n'), "one line: {text}");
    text
}

#[test]
fn a_missing_file_is_named() {
    let text = load_error(std::path::Path::new("/nonexistent/X.fmu"));
    assert!(text.starts_with("/nonexistent/X.fmu: "), "{text}");
}

#[test]
fn a_file_that_is_not_a_zip_is_not_an_fmu() {
    let path = test_support::scratch_path("text.fmu");
    std::fs::write(&path, "just text").unwrap();
    let text = load_error(&path);
    assert!(text.contains("not an FMU (not a zip archive"), "{text}");
}

#[test]
fn a_zip_without_model_description_is_not_an_fmu() {
    let path = test_support::scratch_path("empty.fmu");
    write_zip(&path, &[("readme.txt", b"hello")]);
    let text = load_error(&path);
    assert!(
        text.ends_with("not an FMU: it has no modelDescription.xml"),
        "{text}"
    );
}

#[test]
fn an_entry_with_dotdot_is_rejected_before_extraction() {
    let path = test_support::scratch_path("evil.fmu");
    let md = toy_model_description("toy", &ToyUnits::default());
    write_zip(
        &path,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("../../evil.txt", b"x"),
        ],
    );
    let text = load_error(&path);
    assert!(
        text.contains("entry \"../../evil.txt\" would be extracted outside"),
        "{text}"
    );
    assert!(!test_support::scratch_path("../evil.txt").exists());
    let absolute = test_support::scratch_path("absolute.fmu");
    write_zip(&absolute, &[("/tmp/evil.txt", b"x")]);
    assert!(load_error(&absolute).contains("outside the archive's folder"));
}

#[test]
fn a_model_description_syntax_error_names_file_and_line() {
    let md = toy_model_description("toy", &ToyUnits::default()).replace("</ModelVariables>", "");
    let text = load_error(&toy_fmu_with("syntax", "toy", &md, false));
    assert!(
        text.contains("syntax.fmu: modelDescription.xml: XML syntax error at line"),
        "{text}"
    );
}

#[test]
fn a_missing_required_attribute_is_named() {
    let md =
        toy_model_description("toy", &ToyUnits::default()).replace(" modelIdentifier=\"toy\"", "");
    let text = load_error(&toy_fmu_with("noid", "toy", &md, false));
    assert!(
        text.contains("<CoSimulation> has no required attribute `modelIdentifier`"),
        "{text}"
    );
}

#[test]
fn a_binary_missing_a_symbol_is_named() {
    let md = toy_model_description("toy", &ToyUnits::default());
    let text = load_error(&toy_fmu_with("partial", "toy", &md, true));
    assert!(
        text.ends_with("does not export the FMI 2.0 function `fmi2DoStep`"),
        "{text}"
    );
}

#[test]
fn a_missing_binary_names_the_expected_path() {
    let path = test_support::scratch_path("nobinary.fmu");
    let md = toy_model_description("toy", &ToyUnits::default());
    write_zip(&path, &[("modelDescription.xml", md.as_bytes())]);
    let text = load_error(&path);
    assert!(text.contains("it has no binaries/linux64/toy.so"), "{text}");
}

#[test]
fn model_exchange_only_and_other_fmi_versions_are_refused() {
    let md = toy_model_description("toy", &ToyUnits::default());
    let me = md.replace("<CoSimulation", "<ModelExchange");
    let text = load_error(&toy_fmu_with("me", "toy", &me, false));
    assert!(text.contains("no <CoSimulation> interface"), "{text}");
    let v1 = md.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    let text = load_error(&toy_fmu_with("v1", "toy", &v1, false));
    assert!(
        text.contains(
            "<fmiModelDescription> attribute `fmiVersion` = \"1.0\" is invalid (allowed: 2.0, 3.0)"
        ),
        "{text}"
    );
    // An FMI 2.0 description that only claims 3.0 is read as FMI 3.0 and misses what 3.0 needs.
    let v3 = md.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    let text = load_error(&toy_fmu_with("v3", "toy", &v3, false));
    assert!(
        text.contains("<fmiModelDescription> has no required attribute `instantiationToken`"),
        "{text}"
    );
}

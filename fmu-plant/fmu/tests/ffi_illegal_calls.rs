//! Illegal call sequences through the loaded library: each returns the right status, logs a message
//! that names the problem, and the process survives.

mod support;

use fmi_export::abi::*;
use support::*;

fn assert_logged(i: &Instance, status: fmi2Status, needle: &str) {
    let m = i.last();
    assert_eq!(m.status, status, "{m:?}");
    assert!(m.text.contains(needle), "expected \"{needle}\" in {m:?}");
}

#[test]
fn wrong_guid_wrong_type_null_arguments_give_null_with_a_reason() {
    let log = try_instantiate(Args {
        guid: "{not-the-guid}".into(),
        ..Args::default()
    })
    .err()
    .expect("NULL");
    assert!(
        log.iter()
            .any(|m| m.status == ERROR && m.text.contains("GUID")),
        "{log:?}"
    );

    let log = try_instantiate(Args {
        fmu_type: 0,
        ..Args::default()
    })
    .err()
    .expect("NULL");
    assert!(
        log.iter()
            .any(|m| m.status == ERROR && m.text.contains("co-simulation only")),
        "{log:?}"
    );

    let guid = std::ffi::CString::new(description().guid()).unwrap();
    let c = unsafe {
        (api().instantiate)(
            c"x".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "NULL callbacks must give NULL");
}

#[test]
fn resource_uris_of_both_spellings_are_accepted() {
    for uri in [
        "file:///tmp/a%20b/resources",
        "file:/tmp/a%20b/resources",
        "file://localhost/tmp/x",
    ] {
        let i = try_instantiate(Args {
            resources: Some(uri.into()),
            ..Args::default()
        })
        .expect(uri);
        assert!(
            i.messages().iter().all(|m| m.status == OK),
            "{uri}: {:?}",
            i.messages()
        );
    }
    let i = try_instantiate(Args {
        resources: Some("http://example.invalid/r".into()),
        ..Args::default()
    })
    .expect("a non-file URI only loses resources");
    assert_logged(&i, WARNING, "not a local file URI");
}

#[test]
fn null_instance_is_an_error_and_free_of_null_is_harmless() {
    unsafe {
        assert_eq!((api().do_step)(std::ptr::null_mut(), 0.0, 0.1, 0), ERROR);
        assert_eq!(
            (api().enter_initialization_mode)(std::ptr::null_mut()),
            ERROR
        );
        (api().free_instance)(std::ptr::null_mut());
    }
}

#[test]
fn do_step_before_initialisation_then_only_allowed_calls_after_the_error() {
    let i = instantiate();
    assert_eq!(i.step(0.0, 0.01), ERROR);
    assert_logged(&i, ERROR, "fmi2DoStep is not allowed in state instantiated");
    // In the error state: setters and initialisation are refused, getters allowed, Reset recovers.
    assert_eq!(i.set_reals(&["load.L1.P"], &[100.0]), ERROR);
    assert_logged(&i, ERROR, "not allowed in state error");
    assert_eq!(i.enter_init(), ERROR);
    assert_eq!(unsafe { (api().reset)(i.c) }, OK);
    i.initialize();
    assert_eq!(i.step(0.0, 0.01), OK, "{:?}", i.messages());
}

#[test]
fn set_after_terminate_and_step_after_terminate_are_errors() {
    let i = instantiate();
    i.initialize();
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(unsafe { (api().terminate)(i.c) }, OK);
    assert_eq!(i.set_reals(&["muscle.L1_left.activation"], &[0.5]), ERROR);
    assert_logged(&i, ERROR, "fmi2SetReal is not allowed in state terminated");
}

#[test]
fn unknown_and_mistyped_value_references() {
    let i = instantiate();
    i.initialize();
    let (s, _) = i.get_reals_vr(&[vr("node.L1.z"), 100_000]);
    assert_eq!(s, ERROR);
    assert_logged(&i, ERROR, "unknown value reference 100000");
    unsafe { (api().reset)(i.c) };
    i.initialize();
    let (s, _) = i.get_reals_vr(&[vr("beam.elements_per_segment")]);
    assert_eq!(s, ERROR);
    assert_logged(
        &i,
        ERROR,
        "is the Integer variable \"beam.elements_per_segment\", not a Real",
    );
}

#[test]
fn null_arrays_with_nonzero_length_are_errors_and_zero_length_is_fine() {
    let i = instantiate();
    i.initialize();
    let mut out = [0.0f64; 2];
    let s = unsafe { (api().get_real)(i.c, std::ptr::null(), 2, out.as_mut_ptr()) };
    assert_eq!(s, ERROR);
    assert_logged(&i, ERROR, "argument vr is NULL");
    unsafe { (api().reset)(i.c) };
    i.initialize();
    let vrs = [vr("node.L1.z")];
    assert_eq!(
        unsafe { (api().get_real)(i.c, vrs.as_ptr(), 1, std::ptr::null_mut()) },
        ERROR
    );
    assert_logged(&i, ERROR, "argument value is NULL");
    unsafe { (api().reset)(i.c) };
    i.initialize();
    assert_eq!(
        unsafe { (api().get_real)(i.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        OK
    );
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { (api().get_fmu_state)(i.c, std::ptr::null_mut()) },
        ERROR
    );
    unsafe { (api().reset)(i.c) };
    assert_eq!(
        unsafe { (api().free_fmu_state)(i.c, &mut state) },
        OK,
        "freeing a NULL state is a no-op"
    );
}

#[test]
fn nan_inputs_outputs_and_out_of_range_parameters_are_refused() {
    let i = instantiate();
    i.initialize();
    assert_eq!(
        i.set_reals(&["muscle.L2_right.activation"], &[f64::NAN]),
        ERROR
    );
    assert_logged(
        &i,
        ERROR,
        "\"muscle.L2_right.activation\" cannot be set to NaN",
    );

    let i = instantiate();
    i.initialize();
    assert_eq!(i.set_reals(&["node.L1.z"], &[1.0]), ERROR);
    assert_logged(&i, ERROR, "cannot be set");

    let i = instantiate();
    assert_eq!(i.set_reals(&["beam.poisson_ratio"], &[0.7]), ERROR);
    assert_logged(&i, ERROR, "outside its range [-1, 0.5]");

    let i = instantiate();
    i.initialize();
    assert_eq!(
        i.set_reals(&["load.L1.P"], &[10.0]),
        ERROR,
        "fixed parameter after initialisation"
    );
    assert_logged(&i, ERROR, "cannot be set in state stepComplete");
}

#[test]
fn a_plant_validation_error_at_exit_of_initialisation_is_logged() {
    let i = instantiate();
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(
        i.set_reals(
            &["integrator.min_substep", "integrator.max_substep"],
            &[1e-2, 1e-3]
        ),
        OK
    );
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert_logged(&i, ERROR, "min_substep_s");
}

#[test]
fn communication_point_must_follow_the_instance_time() {
    let i = instantiate();
    i.initialize();
    assert_eq!(i.step(0.0, 0.01), OK);
    // t0 + n*h computed by a master differs from 0 + 0.01 by far less than the tolerance.
    assert_eq!(i.step(1.0 * 0.01, 0.01), OK);
    assert_eq!(i.step(0.05, 0.01), ERROR);
    assert_logged(
        &i,
        ERROR,
        "currentCommunicationPoint 0.05 s differs from the instance's time 0.02 s",
    );
    let i = instantiate();
    i.initialize();
    assert_eq!(i.step(0.0, 0.0), ERROR);
    assert_logged(&i, ERROR, "communicationStepSize must be finite and > 0");
}

#[test]
fn debug_logging_categories_are_honoured_and_unknown_ones_rejected() {
    let i = instantiate(); // loggingOn = false: no logEvents
    i.initialize();
    assert!(
        i.messages().iter().all(|m| m.category != "logEvents"),
        "{:?}",
        i.messages()
    );
    let cats = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { (api().set_debug_logging)(i.c, 1, 1, cats.as_ptr()) },
        OK
    );
    unsafe { (api().terminate)(i.c) };
    unsafe { (api().reset)(i.c) };
    i.initialize();
    assert!(
        i.messages().iter().any(|m| m.category == "logEvents"),
        "{:?}",
        i.messages()
    );

    // Switching logStatusError off silences error messages, but the status is still returned.
    let i = instantiate();
    let cats = [c"logStatusError".as_ptr()];
    assert_eq!(
        unsafe { (api().set_debug_logging)(i.c, 0, 1, cats.as_ptr()) },
        OK
    );
    assert_eq!(i.step(0.0, 0.1), ERROR);
    assert!(i.messages().is_empty(), "{:?}", i.messages());

    let i = instantiate();
    let cats = [c"logEverything".as_ptr()];
    assert_eq!(
        unsafe { (api().set_debug_logging)(i.c, 1, 1, cats.as_ptr()) },
        ERROR
    );
    assert_logged(&i, ERROR, "unknown log category \"logEverything\"");
    let i = instantiate();
    assert_eq!(
        unsafe { (api().set_debug_logging)(i.c, 1, 1, std::ptr::null()) },
        ERROR
    );
    assert_logged(&i, ERROR, "argument categories is NULL");
}

#[test]
fn unsupported_functions_exist_and_say_why() {
    let i = instantiate();
    i.initialize();
    let s = unsafe {
        (api().get_directional_derivative)(
            i.c,
            std::ptr::null(),
            0,
            std::ptr::null(),
            0,
            std::ptr::null(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(s, ERROR);
    assert_logged(&i, ERROR, "providesDirectionalDerivative");
}

#[test]
fn status_getters_report_time_and_termination() {
    let i = instantiate();
    i.initialize();
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.terminated(), (OK, false));
    assert_eq!(i.last_successful_time(), (OK, 0.01));
    let mut st = 99;
    assert_eq!(
        unsafe { (api().get_status)(i.c, 0, &mut st) },
        DISCARD,
        "no pending asynchronous step"
    );
    assert_logged(&i, DISCARD, "no asynchronous step is pending");
    let mut b = 0;
    assert_eq!(unsafe { (api().get_boolean_status)(i.c, 2, &mut b) }, ERROR);
    assert_logged(
        &i,
        ERROR,
        "status kind 2 (fmi2LastSuccessfulTime) is not valid here",
    );
}

#[test]
fn garbage_and_wrong_size_serialized_states_are_refused() {
    let i = instantiate();
    i.initialize();
    assert_eq!(i.step(0.0, 0.01), OK);
    let s = i.get_state();
    let good = i.serialize(s);
    let (st, p) = i.deserialize(&good);
    assert_eq!(st, OK);
    i.free_state(p);
    for (what, bytes) in [
        ("truncated", good[..good.len() - 3].to_vec()),
        ("garbage", vec![0x5au8; good.len()]),
        ("empty", Vec::new()),
    ] {
        let i = instantiate();
        let (st, p) = i.deserialize(&bytes);
        assert_eq!(st, ERROR, "{what}");
        assert!(p.is_null(), "{what}");
        assert!(
            i.last().text.contains("serialized FMU state"),
            "{what}: {:?}",
            i.last()
        );
    }
    let mut small = vec![0u8; good.len() - 1];
    let st = unsafe { (api().serialize)(i.c, s, small.as_mut_ptr() as *mut fmi2Byte, small.len()) };
    assert_eq!(st, ERROR);
    assert_logged(&i, ERROR, "differs from the serialized size");
    unsafe { (api().reset)(i.c) };
    i.free_state(s);
}

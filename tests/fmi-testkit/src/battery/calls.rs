//! Bad calls and illegal call sequences: each returns what the standard says (NULL, Error,
//! Discard), logs a message that names the problem, and after an Error only what the standard
//! allows is accepted until Reset makes the instance usable again. Nothing crashes. The sequences
//! ([`illegal_sequences`]) run in both FMI versions; the rest of [`bad_calls`] calls FMI 2.0's
//! own functions.

use super::Scenario;
use crate::driver::{Importer, Session, Status};
use crate::instance::{
    Args, CO_SIMULATION, DISCARD, DO_STEP_STATUS, ERROR, Fmu, Instance, LAST_SUCCESSFUL_TIME,
    MODEL_EXCHANGE, OK, WARNING,
};
use crate::layout::Layout;
use fmi_export::abi::*;
use fmi_export::lifecycle::Lifecycle;
use fmi_export::variables::ScalarType;
use fmi_export::{Causality, Variability};

/// One call that must fail with Error, logging `needle`.
struct BadCall<'a, S> {
    what: &'static str,
    needle: String,
    call: Box<dyn Fn(&S) -> Status + 'a>,
}

/// Runs every check of this module (FMI 2.0).
pub fn bad_calls(fmu: &Fmu, scenario: &Scenario) {
    instantiation(fmu);
    null_instance(fmu);
    illegal_sequences(fmu, scenario);
    null_arrays(fmu, scenario);
    debug_logging(fmu, scenario);
    unsupported_functions(fmu, scenario);
    status_functions(fmu, scenario);
}

/// Wrong GUID, wrong fmuType, NULL callbacks or name give NULL, with the reason logged; the resource
/// URI spellings of the standard are accepted, another scheme only loses the resources.
fn instantiation(fmu: &Fmu) {
    let refused = |args: Args, needle: &str| {
        let log = fmu
            .try_instantiate(args)
            .err()
            .unwrap_or_else(|| panic!("fmi2Instantiate must return NULL ({needle})"));
        assert!(
            log.iter()
                .any(|m| m.status == ERROR && m.text.contains(needle)),
            "no error naming \"{needle}\": {log:?}"
        );
    };
    refused(
        Args {
            guid: Some("{00000000-0000-0000-0000-000000000000}".into()),
            ..Args::default()
        },
        "GUID",
    );
    refused(
        Args {
            fmu_type: MODEL_EXCHANGE,
            ..Args::default()
        },
        "co-simulation only",
    );
    let guid = std::ffi::CString::new(fmu.layout.guid.as_str()).expect("GUID");
    // SAFETY: NULL callbacks and a NULL name must be refused, not dereferenced.
    unsafe {
        let c = (fmu.api.instantiate)(
            c"x".as_ptr(),
            CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null(), "NULL callbacks must give NULL");
    }
    for uri in [
        "file:///tmp/a%20b/resources",
        "file:/tmp/a%20b/resources",
        "file://localhost/tmp/x",
    ] {
        let i = fmu
            .try_instantiate(Args {
                resources: Some(uri.into()),
                ..Args::default()
            })
            .unwrap_or_else(|log| panic!("{uri}: {log:?}"));
        assert!(
            i.messages().iter().all(|m| m.status == OK),
            "{uri}: {:?}",
            i.messages()
        );
    }
    let i = fmu
        .try_instantiate(Args {
            resources: Some("http://example.invalid/r".into()),
            ..Args::default()
        })
        .expect("a non-file URI only loses the resources");
    i.assert_logged(WARNING, "not a local file URI");
}

/// A NULL instance is an error for every function that takes one; freeing NULL is harmless.
fn null_instance(fmu: &Fmu) {
    let null = std::ptr::null_mut();
    let vr = 0u32;
    let mut x = 0.0;
    // SAFETY: a NULL instance must be rejected, not dereferenced.
    unsafe {
        assert_eq!((fmu.api.do_step)(null, 0.0, 0.1, 0), ERROR);
        assert_eq!((fmu.api.enter_initialization_mode)(null), ERROR);
        assert_eq!((fmu.api.get_real)(null, &vr, 1, &mut x), ERROR);
        assert_eq!((fmu.api.reset)(null), ERROR);
        (fmu.api.free_instance)(null);
    }
}

/// The illegal call sequences of either FMI version: calls out of order, refused calls that leave
/// only getters and Reset, parameters out of range, calls after Terminate.
pub fn illegal_sequences<F: Importer>(fmu: &F, scenario: &Scenario) {
    calls_out_of_order(fmu, scenario);
    refused_calls_leave_only_getters_and_reset(fmu, scenario);
    out_of_range_parameters(fmu);
    after_terminate(fmu, scenario);
}

/// DoStep before initialisation is an error; in the error state setters and initialisation are
/// refused, getters allowed, and Reset recovers.
fn calls_out_of_order<F: Importer>(fmu: &F, scenario: &Scenario) {
    let i = fmu.instantiate();
    assert_eq!(i.step(0.0, scenario.step_s), ERROR);
    i.assert_logged(
        ERROR,
        &format!(
            "{} is not allowed in state {}",
            fmu.c_name("fmi2DoStep"),
            fmu.state_name(Lifecycle::Instantiated)
        ),
    );
    let input = first_real(fmu.layout(), Causality::Input);
    assert_eq!(i.set_real(input.vr, input.start.unwrap_or(0.0)), ERROR);
    i.assert_logged(
        ERROR,
        &format!("not allowed in state {}", fmu.state_name(Lifecycle::Error)),
    );
    assert_eq!(i.enter_init(), ERROR);
    assert_eq!(i.reset(), OK, "Reset after an error");
    for &(vr, value) in &scenario.parameters {
        assert_eq!(i.set_real(vr, value), OK);
    }
    i.initialize();
    assert_eq!(i.step(0.0, scenario.step_s), OK, "{:?}", i.messages());
}

fn first_real(layout: &Layout, causality: Causality) -> &crate::layout::Variable {
    layout
        .select(causality, ScalarType::Real)
        .into_iter()
        .next()
        .unwrap_or_else(|| panic!("{} has no Real {causality:?}", layout.model_identifier))
}

/// The calls that must be refused on an initialised instance, from the FMU's own variables.
fn refused_calls<'a, S: Session>(
    layout: &'a Layout,
    scenario: &'a Scenario,
) -> Vec<BadCall<'a, S>> {
    let h = scenario.step_s;
    let unknown = layout.unknown_vr();
    let input = first_real(layout, Causality::Input);
    let output = first_real(layout, Causality::Output);
    let mut calls = vec![
        BadCall {
            what: "unknown value reference",
            needle: format!("unknown value reference {unknown}"),
            call: Box::new(move |i: &S| i.get_reals(&[unknown]).0),
        },
        BadCall {
            what: "a Real read as an Integer",
            needle: format!("is the Real variable \"{}\", not a Integer", output.name),
            call: Box::new(move |i: &S| i.get_integer(output.vr).0),
        },
        BadCall {
            what: "NaN input",
            needle: format!("\"{}\" cannot be set to NaN", input.name),
            call: Box::new(move |i: &S| i.set_real(input.vr, f64::NAN)),
        },
        BadCall {
            what: "an output set",
            needle: format!("\"{}\" (causality output) cannot be set", output.name),
            call: Box::new(move |i: &S| i.set_real(output.vr, 0.5)),
        },
        BadCall {
            what: "a communication point ahead of the instance's time",
            needle: "differs from the instance's time".into(),
            call: Box::new(move |i: &S| i.step(5.0, h)),
        },
        BadCall {
            what: "a zero step",
            needle: "communicationStepSize must be finite and > 0".into(),
            call: Box::new(|i: &S| i.step(0.0, 0.0)),
        },
        BadCall {
            what: "a NaN step",
            needle: "communicationStepSize must be finite and > 0".into(),
            call: Box::new(|i: &S| i.step(0.0, f64::NAN)),
        },
    ];
    if let Some(k) = layout
        .variables
        .iter()
        .find(|v| v.ty == ScalarType::Integer)
    {
        calls.push(BadCall {
            what: "an Integer read as a Real",
            needle: format!("is the Integer variable \"{}\", not a Real", k.name),
            call: Box::new(move |i: &S| i.get_reals(&[k.vr]).0),
        });
    }
    let parameters = layout.select(Causality::Parameter, ScalarType::Real);
    if let Some(p) = parameters
        .into_iter()
        .find(|p| p.variability == Variability::Fixed)
    {
        calls.push(BadCall {
            what: "a fixed parameter after initialisation",
            needle: "cannot be set in state stepComplete".into(),
            call: Box::new(move |i: &S| i.set_real(p.vr, p.start.unwrap_or(0.0))),
        });
    }
    calls
}

/// Each refused call returns fmi2Error and logs why; then DoStep is refused, getters are allowed, and
/// Reset with a new initialisation makes the instance usable again. Setting inputs and tunable
/// parameters between steps stays allowed.
fn refused_calls_leave_only_getters_and_reset<F: Importer>(fmu: &F, scenario: &Scenario) {
    let outputs = fmu.layout().real_outputs();
    let i = scenario.start(fmu);
    for bad in refused_calls(fmu.layout(), scenario) {
        let what = bad.what;
        assert_eq!((bad.call)(&i), ERROR, "{what}");
        let last = i.last();
        // Out-of-state calls after a refused setter log the state, so check the message first.
        assert!(
            last.status == ERROR && last.text.contains(&bad.needle),
            "{what}: expected \"{}\" in {last:?}",
            bad.needle
        );
        assert_eq!(
            i.step(0.0, scenario.step_s),
            ERROR,
            "after the error of {what}, only getters and Reset are allowed"
        );
        assert_eq!(
            i.get_reals(&outputs).0,
            OK,
            "getters stay allowed after {what}"
        );
        assert_eq!(i.reset(), OK, "Reset after {what}");
        for &(vr, value) in &scenario.parameters {
            assert_eq!(i.set_real(vr, value), OK);
        }
        assert_eq!(i.initialise(), [OK; 3], "usable again after Reset ({what})");
    }
    assert_eq!(i.step(0.0, scenario.step_s), OK, "{:?}", i.messages());
    for p in fmu.layout().select(Causality::Parameter, ScalarType::Real) {
        if p.variability == Variability::Tunable {
            assert_eq!(
                i.set_real(p.vr, p.start.unwrap_or(0.0)),
                OK,
                "the tunable parameter {} between steps",
                p.name
            );
        }
    }
}

/// Every bounded parameter refuses a value just outside each bound before initialisation, naming the
/// variable, the value and the range.
fn out_of_range_parameters<F: Importer>(fmu: &F) {
    for p in &fmu.layout().variables {
        if p.causality != Causality::Parameter {
            continue;
        }
        // 1 beyond the bound, and for a Real a millionth of it more, as 1 is lost in rounding at 1e22.
        let margin = |bound: f64| match p.ty {
            ScalarType::Real => bound.abs().mul_add(1e-6, 1.0),
            _ => 1.0,
        };
        let outside = [
            p.min.map(|lo| lo - margin(lo)),
            p.max.map(|hi| hi + margin(hi)),
        ];
        for value in outside.into_iter().flatten() {
            let i = fmu.instantiate();
            let status = match p.ty {
                ScalarType::Real => i.set_real(p.vr, value),
                ScalarType::Integer => i.set_integer(p.vr, value as i32),
                _ => continue,
            };
            assert_eq!(status, ERROR, "{} = {value}", p.name);
            i.assert_logged(ERROR, &format!("\"{}\" = {value}", p.name));
            i.assert_logged(ERROR, "is outside its range");
        }
    }
}

/// After Terminate, setters and DoStep are refused; Reset recovers.
fn after_terminate<F: Importer>(fmu: &F, scenario: &Scenario) {
    let i = scenario.start(fmu);
    assert_eq!(i.step(0.0, scenario.step_s), OK);
    assert_eq!(i.terminate(), OK);
    let input = first_real(fmu.layout(), Causality::Input);
    assert_eq!(i.set_real(input.vr, input.start.unwrap_or(0.0)), ERROR);
    i.assert_logged(
        ERROR,
        &format!(
            "{} is not allowed in state {}",
            fmu.c_name("fmi2SetReal"),
            fmu.state_name(Lifecycle::Terminated)
        ),
    );
    assert_eq!(i.step(scenario.step_s, scenario.step_s), ERROR);
    i.assert_logged(ERROR, "not allowed in state");
    assert_eq!(i.reset(), OK);
    i.initialize();
}

/// NULL arrays with a non-zero length are errors naming the argument; with length 0 they are fine.
fn null_arrays(fmu: &Fmu, scenario: &Scenario) {
    let api = &fmu.api;
    let vrs = [first_real(&fmu.layout, Causality::Output).vr];
    let i = scenario.start(fmu);
    let mut out = [0.0f64; 2];
    // SAFETY: the NULL arrays must be rejected before anything reads them.
    unsafe {
        assert_eq!(
            (api.get_real)(i.c, std::ptr::null(), 2, out.as_mut_ptr()),
            ERROR
        );
        i.assert_logged(ERROR, "argument vr is NULL");
        assert_eq!(i.reset(), OK);
        i.initialize();
        assert_eq!(
            (api.get_real)(i.c, vrs.as_ptr(), 1, std::ptr::null_mut()),
            ERROR
        );
        i.assert_logged(ERROR, "argument value is NULL");
        assert_eq!(i.reset(), OK);
        i.initialize();
        assert_eq!(
            (api.set_real)(i.c, vrs.as_ptr(), 1, std::ptr::null()),
            ERROR
        );
        assert_eq!(i.reset(), OK);
        i.initialize();
        assert_eq!(
            (api.get_real)(i.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK,
            "zero-length NULL arrays"
        );
        assert_eq!((api.get_fmu_state)(i.c, std::ptr::null_mut()), ERROR);
        assert_eq!(i.reset(), OK);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            (api.free_fmu_state)(i.c, &mut state),
            OK,
            "freeing a NULL state is a no-op"
        );
    }
}

/// Categories: logEvents off unless asked for; an unknown category or NULL array is an error; a status
/// category switched off silences its messages but not the status.
fn debug_logging(fmu: &Fmu, scenario: &Scenario) {
    let i = fmu.instantiate();
    i.initialize();
    assert!(
        i.messages().iter().all(|m| m.category != "logEvents"),
        "loggingOn = false: {:?}",
        i.messages()
    );
    assert_eq!(i.set_debug_logging(true, &[c"logEvents"]), OK);
    assert_eq!(i.reset(), OK);
    i.initialize();
    assert!(
        i.messages().iter().any(|m| m.category == "logEvents"),
        "{:?}",
        i.messages()
    );

    let i = fmu.instantiate();
    assert_eq!(i.set_debug_logging(false, &[c"logStatusError"]), OK);
    assert_eq!(i.step(0.0, scenario.step_s), ERROR);
    assert!(i.messages().is_empty(), "{:?}", i.messages());

    let i = fmu.instantiate();
    assert_eq!(i.set_debug_logging(true, &[c"logEverything"]), ERROR);
    i.assert_logged(ERROR, "unknown log category \"logEverything\"");
    let i = fmu.instantiate();
    // SAFETY: a NULL category array with n = 1 must be rejected.
    let s = unsafe { (fmu.api.set_debug_logging)(i.c, 1, 1, std::ptr::null()) };
    assert_eq!(s, ERROR);
    i.assert_logged(ERROR, "argument categories is NULL");
}

/// The functions of capabilities the FMUs declare false exist and refuse with the reason.
fn unsupported_functions(fmu: &Fmu, scenario: &Scenario) {
    let api = &fmu.api;
    type Call<'a> = Box<dyn Fn(&Instance) -> fmi2Status + 'a>;
    let unsupported: [(&str, &str, Call); 4] = [
        (
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative",
            // SAFETY (all four): a refused call reads none of its NULL arguments.
            Box::new(|i| unsafe {
                (api.get_directional_derivative)(
                    i.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                )
            }),
        ),
        (
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs",
            Box::new(|i| unsafe {
                (api.set_real_input_derivatives)(
                    i.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null(),
                )
            }),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder",
            Box::new(|i| unsafe {
                (api.get_real_output_derivatives)(
                    i.c,
                    std::ptr::null(),
                    0,
                    std::ptr::null(),
                    std::ptr::null_mut(),
                )
            }),
        ),
        (
            "fmi2CancelStep",
            "fmi2CancelStep is not allowed in state stepComplete",
            Box::new(|i| unsafe { (api.cancel_step)(i.c) }),
        ),
    ];
    for (function, needle, call) in &unsupported {
        let i = scenario.start(fmu);
        assert_eq!(call(&i), ERROR, "{function}");
        i.assert_logged(ERROR, needle);
    }
}

/// The status functions report time and termination and refuse kinds they do not define; the version
/// functions give the standard's strings.
fn status_functions(fmu: &Fmu, scenario: &Scenario) {
    let api = &fmu.api;
    let i = scenario.start(fmu);
    assert_eq!(i.step(0.0, scenario.step_s), OK);
    assert_eq!(i.terminated(), (OK, false));
    assert_eq!(i.last_successful_time(), (OK, scenario.step_s));
    let mut st = 99;
    // SAFETY: valid out-pointers.
    unsafe {
        assert_eq!((api.get_status)(i.c, DO_STEP_STATUS, &mut st), DISCARD);
        i.assert_logged(DISCARD, "no asynchronous step is pending");
        let mut b = 0;
        assert_eq!(
            (api.get_boolean_status)(i.c, LAST_SUCCESSFUL_TIME, &mut b),
            ERROR
        );
        i.assert_logged(
            ERROR,
            "status kind 2 (fmi2LastSuccessfulTime) is not valid here",
        );
    }
    // SAFETY: both return static NUL-terminated strings.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr((api.get_version)()), c"2.0");
        assert_eq!(
            std::ffi::CStr::from_ptr((api.get_types_platform)()),
            c"default"
        );
    }
}

//! NaN and infinite values: NaN is refused for every Real input and parameter (fmi2Error, naming it);
//! an infinite input or parameter is either refused, or makes the next call that uses it fail
//! (fmi2Error or fmi2Discard), or leaves every output finite. An FMU never reports success with a
//! non-finite output.

use super::Scenario;
use crate::driver::{Importer, Session};
use crate::instance::{DISCARD, ERROR, OK, WARNING};
use crate::layout::Variable;
use fmi_export::Causality;
use fmi_export::variables::ScalarType;

/// Runs every check of this module.
pub fn non_finite_values<F: Importer>(fmu: &F, scenario: &Scenario) {
    let layout = fmu.layout();
    let inputs = layout.select(Causality::Input, ScalarType::Real);
    let parameters = layout.select(Causality::Parameter, ScalarType::Real);
    for v in inputs.iter().chain(&parameters) {
        let i = fmu.instantiate();
        assert_eq!(i.set_real(v.vr, f64::NAN), ERROR, "NaN into {}", v.name);
        i.assert_logged(ERROR, &format!("\"{}\" cannot be set to NaN", v.name));
    }
    for v in &inputs {
        for x in [f64::INFINITY, f64::NEG_INFINITY] {
            infinite_input(fmu, scenario, v, x);
        }
    }
    for v in &parameters {
        for x in [f64::INFINITY, f64::NEG_INFINITY] {
            infinite_parameter(fmu, scenario, v, x);
        }
    }
}

/// Whether every Real output of `i` can be read and is finite; panics if a read succeeds with a
/// non-finite value.
fn outputs_finite(i: &impl Session, what: &str) -> bool {
    let (s, values) = i.get_reals(&i.layout().real_outputs());
    if s > WARNING {
        return false;
    }
    let layout = i.layout();
    for (vr, x) in layout.real_outputs().iter().zip(&values) {
        assert!(
            x.is_finite(),
            "{what}: fmi2GetReal returned {s} with {} = {x}",
            layout.variables[*vr as usize].name
        );
    }
    true
}

fn infinite_input<F: Importer>(fmu: &F, scenario: &Scenario, v: &Variable, x: f64) {
    let what = format!("{} = {x} as input", v.name);
    let i = scenario.start(fmu);
    let s = i.set_real(v.vr, x);
    if s == ERROR {
        return;
    }
    assert!(s <= WARNING, "{what}: {s}");
    if !outputs_finite(&i, &what) {
        return;
    }
    let s = i.step(0.0, scenario.step_s);
    assert!(
        matches!(s, OK | WARNING | DISCARD | ERROR),
        "{what}: DoStep returned {s}"
    );
    if s == ERROR || s == DISCARD {
        assert!(
            i.messages().iter().any(|m| m.status == s),
            "{what}: DoStep returned {s} without saying why: {:?}",
            i.messages()
        );
        return;
    }
    outputs_finite(&i, &format!("{what}, after a step"));
}

fn infinite_parameter<F: Importer>(fmu: &F, scenario: &Scenario, v: &Variable, x: f64) {
    let what = format!("{} = {x} as parameter", v.name);
    let i = fmu.instantiate();
    assert_eq!(i.setup(0.0), OK);
    for &(vr, value) in &scenario.parameters {
        assert_eq!(i.set_real(vr, value), OK);
    }
    let s = i.set_real(v.vr, x);
    if s == ERROR {
        return;
    }
    assert!(s <= WARNING, "{what}: {s}");
    assert_eq!(i.enter_init(), OK, "{what}: {:?}", i.messages());
    let s = i.exit_init();
    if s == ERROR {
        i.assert_logged(ERROR, "");
        return;
    }
    assert!(
        s <= WARNING,
        "{what}: fmi2ExitInitializationMode returned {s}"
    );
    if !outputs_finite(&i, &what) {
        return;
    }
    let s = i.step(0.0, scenario.step_s);
    if s == ERROR || s == DISCARD {
        return;
    }
    assert!(s <= WARNING, "{what}: DoStep returned {s}");
    outputs_finite(&i, &format!("{what}, after a step"));
}

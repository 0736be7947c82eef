//! Communication steps an FMU cannot take: beyond the largest step it declares (h = 1e308 made the
//! NeuroFuzzyController's activations and costs NaN under fmi2OK) or too short to change the time
//! are fmi2Error with the reason; the declared maximum itself is accepted as any step is, and inputs
//! at the extremes of f64 give finite outputs or a refusal, never fmi2OK with a non-finite output.

use super::Scenario;
use crate::driver::{Importer, Session, Status};
use crate::instance::{DISCARD, ERROR, OK, WARNING};
use fmi_export::Causality;
use fmi_export::variables::ScalarType;

/// Runs every check of this module; `max_step_s` is the largest communication step (s) the FMU
/// declares (`ModelInfo::max_communication_step_size_s`).
pub fn absurd_steps<F: Importer>(fmu: &F, scenario: &Scenario, max_step_s: f64) {
    for h in [1e308, 1e200, max_step_s * (1.0 + f64::EPSILON)] {
        let i = scenario.start(fmu);
        assert_eq!(i.step(0.0, h), ERROR, "h = {h:e}");
        i.assert_logged(ERROR, "largest communication step");
    }
    let i = scenario.start(fmu);
    let s = i.step(0.0, max_step_s);
    settled(&i, s, "the declared maximum step");

    let i = fmu.instantiate();
    assert_eq!(i.setup(1e300), OK);
    for &(vr, value) in &scenario.parameters {
        assert_eq!(i.set_real(vr, value), OK);
    }
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    assert_eq!(
        i.step(1e300, scenario.step_s),
        ERROR,
        "1e300 s + h is 1e300 s"
    );
    i.assert_logged(ERROR, "not representable");

    let inputs = fmu.layout().select(Causality::Input, ScalarType::Real);
    for x in [1e308, -1e308, 1e154] {
        for h in [scenario.step_s, max_step_s] {
            let context = format!("every Real input = {x:e}, h = {h:e} s");
            let i = scenario.start(fmu);
            let mut refused = false;
            for v in &inputs {
                let s = i.set_real(v.vr, x);
                assert!(s == OK || s == ERROR, "{context}: {} set: {s}", v.name);
                refused |= s == ERROR;
            }
            if refused {
                continue;
            }
            finite_outputs(&i, &context);
            let mut t = 0.0;
            for _ in 0..3 {
                let s = i.step(t, h);
                if !settled(&i, s, &context) {
                    break;
                }
                t += h;
            }
        }
    }
}

/// After a step that returned `s`: true (and every output finite) if it succeeded; false if it was
/// refused or discarded with a logged reason.
fn settled(i: &impl Session, s: Status, context: &str) -> bool {
    match s {
        OK | WARNING => {
            finite_outputs(i, context);
            true
        }
        DISCARD | ERROR => {
            assert!(
                i.messages().iter().any(|m| m.status == s),
                "{context}: DoStep returned {s} without saying why"
            );
            false
        }
        other => panic!("{context}: DoStep returned {other}"),
    }
}

/// Every Real output finite when fmi2GetReal succeeds.
fn finite_outputs(i: &impl Session, context: &str) {
    let vrs = i.layout().real_outputs();
    let (s, values) = i.get_reals(&vrs);
    if s > WARNING {
        return;
    }
    for (vr, x) in vrs.iter().zip(values) {
        assert!(
            x.is_finite(),
            "{context}: fmi2GetReal returned {s} with {} = {x}",
            i.layout().variables[*vr as usize].name
        );
    }
}

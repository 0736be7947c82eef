//! The adapter driven through the extern "C" functions that `export_fmi2!` generates for a small test
//! model (in this test binary): panic containment, discard and termination, warnings, the setting
//! rules, strings, and the modelDescription written from the table.

use fmi_export::abi::*;
use fmi_export::{
    Context, DefaultExperiment, Described, Model, ModelError, ModelInfo, StateReader, Variable,
    units,
};
use fmi_testkit::{Fmu, Instance};
use std::ffi::CStr;
use std::sync::OnceLock;

/// A test model; `V` selects a variant of its description (0 = exported, 1 = renamed, 2 = broken).
#[derive(Clone, Debug)]
struct Probe<const V: u8> {
    gain: f64,
    offset: f64,
    mode: i32,
    flag: bool,
    label: String,
    u: f64,
    y: f64,
    count: i32,
}

impl<const V: u8> Model for Probe<V> {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: if V == 1 { "ProbeRenamed" } else { "Probe" },
            model_identifier: "Probe",
            description: "test model",
            author: "tests",
            version: "1",
            license: "MIT",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 20.0,
                tolerance: None,
                step_size: Some(0.5),
            },
            can_handle_variable_communication_step_size: true,
            max_communication_step_size_s: 1e3,
        }
    }
    fn variables() -> Vec<Variable<Self>> {
        let mut v = vec![
            Variable::real_parameter(
                "gain",
                "gain",
                units::ONE,
                |m: &Self| m.gain,
                |m, x| {
                    m.gain = x;
                    Ok(())
                },
            )
            .range(Some(0.0), Some(10.0)),
            Variable::real_parameter(
                "offset",
                "offset",
                units::MM,
                |m: &Self| m.offset,
                |m, x| {
                    m.offset = x;
                    Ok(())
                },
            )
            .tunable(),
            Variable::integer_parameter(
                "mode",
                "mode",
                |m: &Self| m.mode,
                |m, x| {
                    m.mode = x;
                    Ok(())
                },
            )
            .int_range(0, 3),
            Variable::boolean_parameter(
                "flag",
                "flag",
                |m: &Self| m.flag,
                |m, x| {
                    m.flag = x;
                    Ok(())
                },
            ),
            Variable::string_parameter(
                "label",
                "label",
                |m: &Self| m.label.clone(),
                |m, x| {
                    m.label = x;
                    Ok(())
                },
            ),
            Variable::real_input(
                "u",
                "input",
                units::N,
                |m: &Self| m.u,
                |m, x| {
                    m.u = x;
                    Ok(())
                },
            ),
            Variable::real_output("y", "output", units::MM, |m: &Self| m.y),
            Variable::integer_output("count", "steps done", |m: &Self| m.count),
            Variable::boolean_output("positive", "y > 0", |m: &Self| m.y > 0.0),
        ];
        if V == 2 {
            v.push(Variable::real_output(
                "y",
                "again",
                units::MM,
                |m: &Self| m.y,
            ));
        }
        v
    }
    fn new() -> Self {
        Probe {
            gain: 2.0,
            offset: 0.0,
            mode: 1,
            flag: true,
            label: "probe".into(),
            u: 0.0,
            y: 0.0,
            count: 0,
        }
    }
    fn exit_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, ctx: &mut Context) -> Result<(), ModelError> {
        if self.u > 100.0 {
            panic!("boom at u = {}", self.u);
        }
        if self.u < -100.0 {
            return Err(ModelError::discard(format!("diverged at u = {}", self.u)));
        }
        if self.u == 42.0 {
            ctx.warning("u is 42");
        }
        self.y += self.gain * self.u * h + self.offset;
        self.count += 1;
        Ok(())
    }
    fn write_state(&self, out: &mut Vec<u8>) {
        for x in [self.gain, self.offset, self.u, self.y] {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&(self.count as u64).to_le_bytes());
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = StateReader::new(bytes);
        self.gain = r.f64()?;
        self.offset = r.f64()?;
        self.u = r.f64()?;
        self.y = r.f64()?;
        self.count = r.u64()? as i32;
        r.finish()
    }
}

fmi_export::export_fmi2!(Probe<0>);

/// The functions the macro generated above, bound through the FFI test kit.
fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| Fmu::with_api::<Probe<0>>(fmi_testkit::linked_api!()))
}

/// The Real value of `vr`, asserting fmi2OK.
fn get(i: &Instance, vr: u32) -> f64 {
    let (s, v) = i.get_reals(&[vr]);
    assert_eq!(s, 0, "{:?}", i.messages());
    v[0]
}

/// Status, category and text of the last message.
fn last(i: &Instance) -> (fmi2Status, String, String) {
    let m = i.last();
    (m.status, m.category, m.text)
}

const GAIN: u32 = 0;
const OFFSET: u32 = 1;
const MODE: u32 = 2;
const FLAG: u32 = 3;
const LABEL: u32 = 4;
const U: u32 = 5;
const Y: u32 = 6;
const COUNT: u32 = 7;
const POSITIVE: u32 = 8;

#[test]
fn a_panic_in_the_model_becomes_an_error_and_reset_recovers() {
    let f = fmu().instantiate();
    f.initialize();
    assert_eq!(f.set_real(U, 1000.0), 0);
    assert_eq!(f.step(0.0, 0.5), 3);
    let (status, category, text) = last(&f);
    assert_eq!((status, category.as_str()), (3, "logStatusError"));
    assert!(
        text.contains("the model panicked: boom at u = 1000"),
        "{text}"
    );
    assert_eq!(f.step(0.0, 0.5), 3, "after an error, no step");
    assert_eq!(get(&f, Y), 0.0, "getters stay allowed after an error");
    assert_eq!(unsafe { (fmu().api.reset)(f.c) }, 0);
    f.initialize();
    assert_eq!(f.set_real(U, 1.0), 0);
    assert_eq!(f.step(0.0, 0.5), 0);
    assert_eq!(get(&f, Y), 1.0);
}

#[test]
fn discard_sets_terminated_and_keeps_the_last_successful_time() {
    let f = fmu().instantiate();
    f.initialize();
    assert_eq!(f.set_real(U, 1.0), 0);
    assert_eq!(f.step(0.0, 0.5), 0);
    assert_eq!(f.set_real(U, -1000.0), 0);
    assert_eq!(f.step(0.5, 0.5), 2);
    assert!(last(&f).2.contains("diverged"), "{:?}", last(&f));
    assert_eq!(last(&f).1, "logStatusDiscard");
    let mut terminated = 0;
    assert_eq!(
        unsafe { (fmu().api.get_boolean_status)(f.c, 3, &mut terminated) },
        0
    );
    assert_eq!(terminated, 1);
    let mut t = 0.0;
    assert_eq!(unsafe { (fmu().api.get_real_status)(f.c, 2, &mut t) }, 0);
    assert_eq!(t, 0.5);
    assert_eq!(unsafe { (fmu().api.terminate)(f.c) }, 0);
}

#[test]
fn a_model_warning_makes_the_call_return_warning() {
    let f = fmu().instantiate();
    f.initialize();
    assert_eq!(f.set_real(U, 42.0), 0);
    assert_eq!(f.step(0.0, 0.5), 1);
    assert_eq!(last(&f), (1, "logStatusWarning".into(), "u is 42".into()));
}

#[test]
fn setting_rules_ranges_and_every_type() {
    let f = fmu().instantiate();
    assert_eq!(f.set_real(GAIN, 11.0), 3, "gain is limited to [0, 10]");
    assert!(
        last(&f).2.contains("outside its range [0, 10]"),
        "{:?}",
        last(&f)
    );
    let f = fmu().instantiate();
    let mode = 5;
    assert_eq!(unsafe { (fmu().api.set_integer)(f.c, &MODE, 1, &mode) }, 3);
    let f = fmu().instantiate();
    let (flag, label) = (0, c"renamed".as_ptr());
    assert_eq!(unsafe { (fmu().api.set_boolean)(f.c, &FLAG, 1, &flag) }, 0);
    assert_eq!(unsafe { (fmu().api.set_string)(f.c, &LABEL, 1, &label) }, 0);
    f.initialize();
    let mut b = 7;
    assert_eq!(unsafe { (fmu().api.get_boolean)(f.c, &FLAG, 1, &mut b) }, 0);
    assert_eq!(b, 0);
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(unsafe { (fmu().api.get_string)(f.c, &LABEL, 1, &mut s) }, 0);
    assert_eq!(unsafe { CStr::from_ptr(s) }.to_str().unwrap(), "renamed");
    // After initialisation: tunable parameter and input yes, fixed parameter no.
    assert_eq!(f.set_real(OFFSET, 1.5), 0);
    assert_eq!(f.set_real(U, 2.0), 0);
    assert_eq!(f.step(0.0, 0.5), 0);
    assert_eq!(get(&f, Y), 2.0 * 2.0 * 0.5 + 1.5);
    let mut n = 0;
    assert_eq!(
        unsafe { (fmu().api.get_integer)(f.c, &COUNT, 1, &mut n) },
        0
    );
    assert_eq!(n, 1);
    assert_eq!(
        unsafe { (fmu().api.get_boolean)(f.c, &POSITIVE, 1, &mut b) },
        0
    );
    assert_eq!(b, 1);
    assert_eq!(f.set_real(GAIN, 1.0), 3);
    assert!(
        last(&f).2.contains("cannot be set in state stepComplete"),
        "{:?}",
        last(&f)
    );
}

#[test]
fn getters_before_initialisation_and_foreign_states_are_errors() {
    let f = fmu().instantiate();
    let mut x = 0.0;
    assert_eq!(unsafe { (fmu().api.get_real)(f.c, &Y, 1, &mut x) }, 3);
    assert!(
        last(&f)
            .2
            .contains("fmi2GetReal is not allowed in state instantiated"),
        "{:?}",
        last(&f)
    );
    let f = fmu().instantiate();
    f.initialize();
    let mut foreign = [0u64; 16];
    assert_eq!(
        unsafe { (fmu().api.set_fmu_state)(f.c, foreign.as_mut_ptr() as fmi2FMUstate) },
        3
    );
    assert!(
        last(&f).2.contains("not made by this FMU"),
        "{:?}",
        last(&f)
    );
}

#[test]
fn state_pointers_are_checked_against_the_instances_live_states_before_any_read() {
    let f = fmu().instantiate();
    f.initialize();
    let g = fmu().instantiate();
    g.initialize();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { (fmu().api.get_fmu_state)(f.c, &mut s) }, 0);
    assert!(!s.is_null());
    // The state itself where fmi2FreeFMUstate wants a pointer to it (an importer did this): an error
    // naming the mistake, and the state stays usable.
    assert_eq!(
        unsafe { (fmu().api.free_fmu_state)(f.c, s as *mut fmi2FMUstate) },
        3
    );
    assert!(
        last(&f).2.contains("not a pointer to one"),
        "{:?}",
        last(&f)
    );
    let f = fmu().instantiate();
    f.initialize();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { (fmu().api.get_fmu_state)(f.c, &mut s) }, 0);
    assert_eq!(
        unsafe { (fmu().api.get_fmu_state)(f.c, s as *mut fmi2FMUstate) },
        3
    );
    assert!(
        last(&f).2.contains("not a pointer to one"),
        "{:?}",
        last(&f)
    );
    // A NULL state, and a state another instance made: errors with the reason.
    let f = fmu().instantiate();
    f.initialize();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { (fmu().api.get_fmu_state)(f.c, &mut s) }, 0);
    assert_eq!(
        unsafe { (fmu().api.set_fmu_state)(f.c, std::ptr::null_mut()) },
        3
    );
    assert!(last(&f).2.contains("NULL"), "{:?}", last(&f));
    let g = fmu().instantiate();
    g.initialize();
    assert_eq!(unsafe { (fmu().api.set_fmu_state)(g.c, s) }, 3);
    assert!(
        last(&g).2.contains("not made by this FMU"),
        "{:?}",
        last(&g)
    );
    let mut n = 0;
    assert_eq!(
        unsafe { (fmu().api.serialized_fmu_state_size)(g.c, s, &mut n) },
        3
    );
    // Its owner frees it; a second free through a stale copy of the pointer is refused, not a
    // double free.
    let stale = s;
    let f = fmu().instantiate();
    f.initialize();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { (fmu().api.get_fmu_state)(f.c, &mut s) }, 0);
    let mut copy = s;
    assert_eq!(unsafe { (fmu().api.free_fmu_state)(f.c, &mut s) }, 0);
    assert!(s.is_null());
    assert_eq!(unsafe { (fmu().api.free_fmu_state)(f.c, &mut copy) }, 3);
    assert!(last(&f).2.contains("already freed"), "{:?}", last(&f));
    assert_eq!(unsafe { (fmu().api.set_fmu_state)(f.c, copy) }, 3);
    // States left unfreed die with their instance (the instances above are dropped with `stale`
    // and the first states still registered; nothing is read through `stale` here).
    let _ = stale;
}

#[test]
fn state_round_trip_through_bytes() {
    let f = fmu().instantiate();
    f.initialize();
    assert_eq!(f.set_real(U, 1.0), 0);
    assert_eq!(f.step(0.0, 0.5), 0);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { (fmu().api.get_fmu_state)(f.c, &mut s) }, 0);
    let mut n = 0;
    assert_eq!(
        unsafe { (fmu().api.serialized_fmu_state_size)(f.c, s, &mut n) },
        0
    );
    let mut bytes = vec![0 as fmi2Byte; n];
    assert_eq!(
        unsafe { (fmu().api.serialize_fmu_state)(f.c, s, bytes.as_mut_ptr(), n) },
        0
    );
    assert_eq!(f.step(0.5, 0.5), 0);
    let y1 = get(&f, Y);
    let g = fmu().instantiate();
    let mut t: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { (fmu().api.deserialize_fmu_state)(g.c, bytes.as_ptr(), n, &mut t) },
        0
    );
    assert_eq!(
        unsafe { (fmu().api.set_fmu_state)(g.c, t) },
        0,
        "restoring is allowed right after instantiation"
    );
    assert_eq!(
        g.step(0.5, 0.5),
        0,
        "the restored state is initialised, at t = 0.5 s"
    );
    assert_eq!(get(&g, Y).to_bits(), y1.to_bits());
    unsafe {
        assert_eq!((fmu().api.free_fmu_state)(f.c, &mut s), 0);
        assert_eq!((fmu().api.free_fmu_state)(g.c, &mut t), 0);
    }
}

#[test]
fn model_description_follows_the_table() {
    let d = Described::<Probe<0>>::try_new().unwrap();
    let xml = d.model_description_xml();
    // Start values come from Model::new(); outputs are calculated and have none.
    assert!(
        xml.contains(r#"<Real unit="1" min="0.0" max="10.0" start="2.0"/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"name="offset" valueReference="1" description="offset" causality="parameter" variability="tunable" initial="exact""#));
    assert!(xml.contains(r#"<String start="probe"/>"#));
    assert!(xml.contains(r#"<Boolean start="true"/>"#));
    assert!(xml.contains(r#"name="u" valueReference="5" description="input" causality="input" variability="continuous">"#));
    assert!(xml.contains(r#"causality="output" variability="continuous" initial="calculated">"#));
    assert!(xml.contains(r#"<Real unit="mm"/>"#));
    // ModelStructure: outputs y, count, positive (indices 7, 8, 9) in both lists; declaring no
    // direct inputs, each depends on every input (u, index 6), and during initialisation also on
    // every parameter (indices 1 to 5).
    let structure = xml.split("<ModelStructure>").nth(1).unwrap();
    let outputs = structure.split("<InitialUnknowns>").next().unwrap();
    let initial = structure.split("<InitialUnknowns>").nth(1).unwrap();
    for index in 7..=9 {
        let output =
            format!(r#"<Unknown index="{index}" dependencies="6" dependenciesKind="dependent"/>"#);
        assert!(outputs.contains(&output), "{structure}");
        let initial_unknown = format!(
            r#"<Unknown index="{index}" dependencies="1 2 3 4 5 6" dependenciesKind="{}"/>"#,
            ["dependent"; 6].join(" ")
        );
        assert!(initial.contains(&initial_unknown), "{structure}");
    }
    // Only the units used are defined, each with its SI exponents.
    assert!(xml.contains("<Unit name=\"N\">\n      <BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>"));
    assert!(!xml.contains("<Unit name=\"s\">"));
    assert_eq!(xml.matches("<Category ").count(), 6);
    assert!(xml.contains(r#"<DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.5"/>"#));
    // The GUID is deterministic and depends on the description.
    assert_eq!(Described::<Probe<0>>::try_new().unwrap().guid(), d.guid());
    assert_ne!(Described::<Probe<1>>::try_new().unwrap().guid(), d.guid());
    assert!(d.guid().starts_with('{') && d.guid().ends_with('}') && d.guid().len() == 38);
    // A broken table is refused with the reason.
    let err = Described::<Probe<2>>::try_new()
        .err()
        .expect("duplicate name refused");
    assert!(err.contains("variable name \"y\" occurs twice"), "{err}");
}

/// The Probe's one input, oscillating (|u| ≤ 1, far from its panic and discard triggers).
fn probe_scenario() -> fmi_testkit::battery::Scenario {
    fmi_testkit::battery::Scenario::around_start(fmu(), 0.5, 20, vec![], |_| 1.0)
}

#[test]
fn the_kit_batteries_pass_on_the_export_layer() {
    fmi_testkit::battery::bad_calls(fmu(), &probe_scenario());
    fmi_testkit::battery::threads(fmu(), &probe_scenario());
    fmi_testkit::battery::states(fmu(), &probe_scenario());
}

//! The export layer's own guards, through the extern "C" functions `export_fmi2!` generates for a
//! model whose outputs can be made non-finite on purpose: fmi2DoStep refuses a step beyond the
//! declared maximum or one that does not change the time, and an output that is not a finite number
//! is an fmi2Error naming the variable, never a value: after the step when the model does not vouch
//! for its state (the adapter then checks every output), or when read when the model vouches for a
//! finite state and the output is computed lazily from it.

use fmi_export::abi::*;
use fmi_export::{
    Context, DefaultExperiment, Described, Finiteness, Model, ModelError, ModelInfo, StateReader,
    Variable, units,
};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

/// The largest step the test model declares (s).
const H_MAX: f64 = 10.0;

/// y = sqrt(u) after each step (NaN for u < 0), z = 1 / k from initialisation on (inf for k = 0),
/// w = 1 / (u - 3) computed when read (inf for u = 3). With `vouch` the model vouches for y after a
/// step (its state); without, the adapter checks every output.
#[derive(Clone, Debug)]
struct Fragile {
    vouch: bool,
    k: f64,
    u: f64,
    y: f64,
    z: f64,
    steps: u64,
}

impl Model for Fragile {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Fragile",
            model_identifier: "Fragile",
            description: "test model with outputs that can be made non-finite",
            author: "tests",
            version: "1",
            license: "MIT",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: None,
                step_size: Some(0.1),
            },
            can_handle_variable_communication_step_size: true,
            max_communication_step_size_s: H_MAX,
        }
    }
    fn variables() -> Vec<Variable<Self>> {
        vec![
            Variable::real_parameter(
                "k",
                "divisor",
                units::ONE,
                |m: &Self| m.k,
                |m, x| {
                    m.k = x;
                    Ok(())
                },
            )
            .range(Some(0.0), Some(10.0)),
            Variable::real_input(
                "u",
                "input",
                units::ONE,
                |m: &Self| m.u,
                |m, x| {
                    m.u = x;
                    Ok(())
                },
            ),
            Variable::real_output("y", "sqrt(u)", units::ONE, |m: &Self| m.y),
            Variable::real_output("z", "1 / k", units::ONE, |m: &Self| m.z),
            Variable::real_output("w", "1 / (u - 3), when read", units::ONE, |m: &Self| {
                1.0 / (m.u - 3.0)
            }),
            Variable::boolean_parameter(
                "vouch",
                "the model vouches for its state after a step",
                |m: &Self| m.vouch,
                |m, x| {
                    m.vouch = x;
                    Ok(())
                },
            ),
        ]
    }
    fn new() -> Self {
        Fragile {
            vouch: false,
            k: 1.0,
            u: 0.0,
            y: 0.0,
            z: 1.0,
            steps: 0,
        }
    }
    fn exit_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> {
        self.z = 1.0 / self.k;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _ctx: &mut Context) -> Result<(), ModelError> {
        self.y = self.u.sqrt();
        self.steps += 1;
        Ok(())
    }
    fn finiteness_after_step(&self) -> Finiteness {
        match (self.vouch, self.y.is_finite()) {
            (false, _) => Finiteness::Unchecked,
            (true, true) => Finiteness::Vouched,
            (true, false) => Finiteness::NotFinite {
                quantity: "output \"y\"".into(),
                value: self.y,
            },
        }
    }
    fn write_state(&self, out: &mut Vec<u8>) {
        for x in [self.k, self.u, self.y, self.z] {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&self.steps.to_le_bytes());
        out.push(u8::from(self.vouch));
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = StateReader::new(bytes);
        let (k, u, y, z, steps) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.u64()?);
        let vouch = r.bool()?;
        r.finish()?;
        *self = Fragile {
            vouch,
            k,
            u,
            y,
            z,
            steps,
        };
        Ok(())
    }
}

fmi_export::export_fmi2!(Fragile);

unsafe extern "C" {
    fn fmi2Instantiate(
        name: fmi2String,
        fmu_type: fmi2Type,
        guid: fmi2String,
        resources: fmi2String,
        functions: *const fmi2CallbackFunctions,
        visible: fmi2Boolean,
        logging_on: fmi2Boolean,
    ) -> fmi2Component;
    fn fmi2FreeInstance(c: fmi2Component);
    fn fmi2SetupExperiment(
        c: fmi2Component,
        a: fmi2Boolean,
        b: fmi2Real,
        c0: fmi2Real,
        d: fmi2Boolean,
        e: fmi2Real,
    ) -> fmi2Status;
    fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
    fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
    fn fmi2GetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *mut fmi2Real,
    ) -> fmi2Status;
    fn fmi2SetReal(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2Real,
    ) -> fmi2Status;
    fn fmi2SetBoolean(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        n: usize,
        v: *const fmi2Boolean,
    ) -> fmi2Status;
    fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_set: fmi2Boolean) -> fmi2Status;
    fn fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real) -> fmi2Status;
}

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;
const K: u32 = 0;
const U: u32 = 1;
const Y: u32 = 2;
const Z: u32 = 3;
const W: u32 = 4;
const VOUCH: u32 = 5;

type Log = Mutex<Vec<(fmi2Status, String)>>;

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    message: fmi2String,
) {
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    let log = unsafe { &*(env as *const Log) };
    log.lock().unwrap().push((status, text));
}

/// The recording logger as the variadic FMI type: the FMU passes no variadic arguments, and on x86-64
/// System V a non-variadic callee reads the fixed arguments as a variadic one would.
fn logger() -> fmi2CallbackLogger {
    type Plain = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    Some(unsafe { std::mem::transmute::<Plain, Variadic>(record as Plain) })
}

struct Fmu {
    c: fmi2Component,
    log: Box<Log>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// An instance in initialisation mode, its experiment starting at `start` s.
    fn initialising(start: f64) -> Fmu {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*log as *const Log as *mut _,
        });
        let guid = CString::new(Described::<Fragile>::try_new().unwrap().guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"fragile".as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let fmu = Fmu {
            c,
            log,
            _callbacks: callbacks,
        };
        unsafe {
            assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, start, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
        }
        fmu
    }
    /// An initialised instance at `start` s.
    fn initialised(start: f64) -> Fmu {
        let fmu = Fmu::initialising(start);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
        fmu
    }
    /// An initialised instance at 0 s that vouches for its state after a step.
    fn vouching() -> Fmu {
        let fmu = Fmu::initialising(0.0);
        assert_eq!(unsafe { fmi2SetBoolean(fmu.c, &VOUCH, 1, &1) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
        fmu
    }
    fn set(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }
    fn get(&self, vr: u32) -> (fmi2Status, f64) {
        let mut x = -12345.0;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        (s, x)
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }
    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi2GetRealStatus(self.c, 2, &mut t) }, OK);
        t
    }
    fn last(&self) -> (fmi2Status, String) {
        self.log.lock().unwrap().last().cloned().expect("a message")
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

#[test]
fn a_step_beyond_the_declared_maximum_is_refused_before_the_model_runs() {
    let fmu = Fmu::initialised(0.0);
    assert_eq!(fmu.step(0.0, H_MAX), OK, "the maximum itself is allowed");
    for h in [H_MAX * (1.0 + f64::EPSILON), 1e6, 1e308] {
        let fmu = Fmu::initialised(0.0);
        assert_eq!(fmu.step(0.0, h), ERROR, "h = {h:e}");
        let (status, text) = fmu.last();
        assert_eq!(status, ERROR);
        assert!(
            text.contains("largest communication step") && text.contains("1e1 s"),
            "{text}"
        );
    }
}

#[test]
fn a_step_that_does_not_change_the_time_or_overflows_it_is_refused() {
    // The spacing of f64 at 1e16 is 2: half of it and less is lost when added.
    for (start, h) in [(1e16, 1.0), (1e16, 1e-3), (1e300, 10.0), (f64::MAX, 10.0)] {
        let fmu = Fmu::initialised(start);
        assert_eq!(fmu.step(start, h), ERROR, "t = {start:e}, h = {h:e}");
        assert!(
            fmu.last().1.contains("not representable"),
            "{:?}",
            fmu.last()
        );
    }
    let fmu = Fmu::initialised(1e16);
    assert_eq!(fmu.step(1e16, 2.0), OK, "2 s is resolved at 1e16 s");
    assert_eq!(fmu.time(), 1e16 + 2.0);
}

#[test]
fn a_non_finite_output_after_a_step_is_an_error_naming_it_and_never_read() {
    let fmu = Fmu::initialised(0.0);
    assert_eq!(fmu.set(U, 4.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), OK);
    assert_eq!(fmu.get(Y), (OK, 2.0));
    assert_eq!(fmu.set(U, -1.0), OK);
    assert_eq!(fmu.step(0.1, 0.1), ERROR);
    let (status, text) = fmu.last();
    assert_eq!(status, ERROR);
    assert!(text.contains("\"y\"") && text.contains("NaN"), "{text}");
    let (status, value) = fmu.get(Y);
    assert_eq!(status, ERROR, "reading the NaN output is an error");
    assert_eq!(value, -12345.0, "and nothing is written");
    assert_eq!(
        fmu.step(0.1, 0.1),
        ERROR,
        "the instance is in the error state"
    );
}

#[test]
fn a_non_finite_lazy_output_is_an_error_after_the_step_of_a_model_that_does_not_vouch() {
    let fmu = Fmu::initialised(0.0);
    assert_eq!(fmu.set(U, 3.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), ERROR, "the adapter computes w = inf");
    let (_, text) = fmu.last();
    assert!(text.contains("\"w\"") && text.contains("inf"), "{text}");
}

#[test]
fn a_state_the_model_does_not_vouch_for_is_an_error_after_the_step_naming_it() {
    let fmu = Fmu::vouching();
    assert_eq!(fmu.set(U, 4.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), OK);
    assert_eq!(fmu.get(Y), (OK, 2.0));
    assert_eq!(fmu.set(U, -1.0), OK);
    assert_eq!(fmu.step(0.1, 0.1), ERROR);
    let (status, text) = fmu.last();
    assert_eq!(status, ERROR);
    assert!(text.contains("\"y\"") && text.contains("NaN"), "{text}");
    assert_eq!(fmu.get(Y).0, ERROR, "reading the NaN output is an error");
    assert_eq!(
        fmu.step(0.1, 0.1),
        ERROR,
        "the instance is in the error state"
    );
}

#[test]
fn a_lazy_output_of_a_vouched_state_is_checked_when_read() {
    let fmu = Fmu::vouching();
    assert_eq!(fmu.set(U, 3.0), OK);
    assert_eq!(
        fmu.step(0.0, 0.1),
        OK,
        "y = sqrt(3) is finite; w is not computed"
    );
    let (status, value) = fmu.get(W);
    assert_eq!(status, ERROR, "w = 1 / 0 is an error when read");
    assert_eq!(value, -12345.0, "and nothing is written");
    let (_, text) = fmu.last();
    assert!(text.contains("\"w\"") && text.contains("inf"), "{text}");
    assert_eq!(
        fmu.step(0.1, 0.1),
        ERROR,
        "the instance is in the error state"
    );
}

#[test]
fn a_non_finite_output_at_the_end_of_initialisation_is_an_error_naming_it() {
    let fmu = Fmu::initialising(0.0);
    assert_eq!(fmu.set(K, 0.0), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, ERROR);
    let (_, text) = fmu.last();
    assert!(text.contains("\"z\"") && text.contains("inf"), "{text}");
    assert_eq!(fmu.get(Z).0, ERROR);
}

#[test]
fn the_declared_maximum_step_is_in_the_model_description() {
    let d = Described::<Fragile>::try_new().unwrap();
    let xml = d.model_description_xml();
    assert!(
        xml.contains(
            "<VendorAnnotations>\n    <Tool name=\"fmi-export\">\n      <StepSizeLimits maxCommunicationStepSize=\"10.0\"/>"
        ),
        "{xml}"
    );
    let annotations = xml.find("<VendorAnnotations>").unwrap();
    assert!(xml.find("<DefaultExperiment").unwrap() < annotations);
    assert!(annotations < xml.find("<ModelVariables>").unwrap());
}

#[test]
fn the_declared_maximum_step_is_in_the_fmi3_model_description_as_an_annotation() {
    let d = Described::<Fragile>::try_new().unwrap();
    let xml = d.model_description_xml3();
    let annotations = "  <Annotations>\n    <Annotation type=\"fmi-export\">\n      \
                       <StepSizeLimits maxCommunicationStepSize=\"10.0\"/>\n    </Annotation>\n  \
                       </Annotations>\n</fmiModelDescription>\n";
    assert!(
        xml.ends_with(annotations),
        "the fmi-export annotation must be the root's last child:\n{xml}"
    );
    assert!(!xml.contains("VendorAnnotations"), "{xml}");
}

//! The export layer's bad-call, thread and state checks, run on a controller FMU's built cdylib.
#![allow(dead_code)]

use super::ffi::{CO_SIMULATION, ERROR, Fmu, Instance, MODEL_EXCHANGE, OK, null_component};
use fmi_export::variables::Kind;
use fmi_export::{Causality, Described, Model, Variability};

/// Value references the checks use.
pub struct Layout {
    pub guid: String,
    pub z: [u32; 5],
    pub z_dot: [u32; 5],
    pub outputs: Vec<u32>,
    /// A Real parameter with a lower bound (value reference, bound).
    pub bounded: (u32, f64),
    /// A tunable Real parameter (value reference, a valid value).
    pub tunable: (u32, f64),
    /// An Integer parameter that is fixed, if the FMU has one (value reference, a valid value).
    pub fixed_integer: Option<(u32, i32)>,
}

impl Layout {
    /// Reads the layout from the FMU's own description.
    pub fn of<M: Model>() -> Layout {
        let d = Described::<M>::new();
        let vr = |name: String| {
            d.value_reference(&name)
                .unwrap_or_else(|| panic!("no variable {name}"))
        };
        let levels = ["L1", "L2", "L3", "L4", "L5"];
        let mut bounded = None;
        let mut tunable = None;
        let mut fixed_integer = None;
        let mut outputs = Vec::new();
        for (i, v) in d.variables.iter().enumerate() {
            let i = i as u32;
            match (&v.kind, v.causality, v.variability) {
                (Kind::Real { .. }, Causality::Output, _) => outputs.push(i),
                (Kind::Real { min: Some(lo), .. }, Causality::Parameter, _)
                    if bounded.is_none() =>
                {
                    bounded = Some((i, *lo))
                }
                _ => {}
            }
            if v.name == "target.L1.z" {
                tunable = Some((i, 9.5));
            }
            if let (Kind::Integer { min: Some(lo), .. }, Causality::Parameter, Variability::Fixed) =
                (&v.kind, v.causality, v.variability)
            {
                fixed_integer = Some((i, *lo));
            }
        }
        Layout {
            guid: d.guid().to_string(),
            z: levels.map(|l| vr(format!("node.{l}.z"))),
            z_dot: levels.map(|l| vr(format!("node.{l}.z_dot"))),
            outputs,
            bounded: bounded.expect("a bounded Real parameter"),
            tunable: tunable.expect("target.L1.z"),
            fixed_integer,
        }
    }
}

/// Table 2 Z (mm).
const TARGET: [f64; 5] = [10.0, 6.2, 3.0, 1.7, 0.4];

/// Inputs at step k of a reproducible trajectory that keeps every controller busy: each node oscillates
/// around its target by up to ±0.6 mm, with `phase` shifting the pattern.
pub fn inputs_at(k: usize, phase: f64) -> ([f64; 5], [f64; 5]) {
    let t = k as f64 * 1e-3;
    let z = std::array::from_fn(|l| TARGET[l] + 0.6 * (7.0 * t + phase + l as f64).sin());
    let z_dot = std::array::from_fn(|l| 4.2 * (7.0 * t + phase + l as f64).cos());
    (z, z_dot)
}

/// Runs `inst` (initialised, at time `k0`·1 ms) for `n` steps of 1 ms along [`inputs_at`]; returns the
/// bits of every output after every step.
pub fn run(inst: &Instance, layout: &Layout, k0: usize, n: usize, phase: f64) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in k0..k0 + n {
        let (z, z_dot) = inputs_at(k, phase);
        for l in 0..5 {
            assert_eq!(inst.set_real(layout.z[l], z[l]), OK);
            assert_eq!(inst.set_real(layout.z_dot[l], z_dot[l]), OK);
        }
        assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3), OK, "step {k}");
        let (s, values) = inst.get_reals(&layout.outputs);
        assert_eq!(s, OK);
        bits.extend(values.iter().map(|v| v.to_bits()));
    }
    bits
}

fn fresh<'a>(fmu: &'a Fmu, layout: &Layout) -> Instance<'a> {
    let inst = fmu
        .instantiate_cs("check", &layout.guid, CO_SIMULATION)
        .expect("instantiate");
    assert_eq!(inst.initialise(), [OK; 3]);
    inst
}

/// One call that must fail with fmi2Error.
type BadCall<'a> = Box<dyn Fn(&Instance) -> u32 + 'a>;

/// Wrong GUID, wrong type, calls out of order, unknown references, NaN, out-of-range and fixed
/// parameters, a wrong communication point, a null instance: each returns fmi2Error (or NULL), nothing
/// crashes, and Reset makes the instance usable again.
pub fn bad_calls(lib: &str, layout: &Layout) {
    let fmu = Fmu::load(lib);
    assert!(
        fmu.instantiate_cs("x", "{00000000-0000-0000-0000-000000000000}", CO_SIMULATION)
            .is_none()
    );
    assert!(
        fmu.instantiate_cs("x", &layout.guid, MODEL_EXCHANGE)
            .is_none()
    );

    let inst = fmu
        .instantiate_cs("bad", &layout.guid, CO_SIMULATION)
        .expect("instantiate");
    assert_eq!(
        inst.do_step(0.0, 1e-3),
        ERROR,
        "DoStep before initialisation"
    );
    assert_eq!(inst.reset(), OK, "Reset after an error");
    assert_eq!(inst.initialise(), [OK; 3]);
    let checks: Vec<(&str, BadCall)> = vec![
        (
            "unknown value reference",
            Box::new(|i| i.get_reals(&[99_999]).0),
        ),
        ("NaN input", Box::new(|i| i.set_real(layout.z[0], f64::NAN))),
        (
            "parameter below its minimum",
            Box::new(|i| i.set_real(layout.bounded.0, layout.bounded.1 - 1.0)),
        ),
        (
            "wrong communication point",
            Box::new(|i| i.do_step(5.0, 1e-3)),
        ),
        ("zero step", Box::new(|i| i.do_step(0.0, 0.0))),
        (
            "output set as input",
            Box::new(|i| i.set_real(layout.outputs[0], 0.5)),
        ),
    ];
    for (what, call) in &checks {
        assert_eq!(call(&inst), ERROR, "{what}");
        assert_eq!(
            inst.do_step(0.0, 1e-3),
            ERROR,
            "after the error of {what}, only getters/Reset are allowed"
        );
        assert_eq!(
            inst.get_reals(&layout.outputs).0,
            OK,
            "getters stay allowed after {what}"
        );
        assert_eq!(inst.reset(), OK);
        assert_eq!(
            inst.initialise(),
            [OK; 3],
            "usable again after Reset ({what})"
        );
    }
    assert_eq!(
        inst.set_real(layout.tunable.0, layout.tunable.1),
        OK,
        "a tunable parameter between steps"
    );
    if let Some((vr, value)) = layout.fixed_integer {
        assert_eq!(
            inst.set_integer(vr, value),
            ERROR,
            "a fixed parameter after initialisation"
        );
    }
    // SAFETY: a null instance must be rejected, not dereferenced.
    unsafe {
        assert_eq!((fmu.do_step)(null_component(), 0.0, 1e-3, 1), ERROR);
        let vr = 0u32;
        let mut v = 0.0;
        assert_eq!((fmu.get_real)(null_component(), &vr, 1, &mut v), ERROR);
        assert_eq!(
            (fmu.get_real)(inst.c, &vr, 1, std::ptr::null_mut()),
            ERROR,
            "null value array"
        );
    }
}

/// Four instances in four threads, each along its own input trajectory, give bit-identical outputs to
/// the same trajectories run one after another in one thread.
pub fn threads(lib: &str, layout: &Layout) {
    let fmu = Fmu::load(lib);
    let phases = [0.0, 0.7, 1.9, 2.6];
    let sequential: Vec<Vec<u64>> = phases
        .iter()
        .map(|&p| run(&fresh(&fmu, layout), layout, 0, 300, p))
        .collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = phases
            .iter()
            .map(|&p| {
                let fmu = &fmu;
                s.spawn(move || run(&fresh(fmu, layout), layout, 0, 300, p))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    assert_eq!(sequential, parallel);
    assert_ne!(
        sequential[0], sequential[1],
        "different trajectories must give different outputs"
    );
}

/// GetFMUstate / SetFMUstate and serialisation: after restoring a state (in the same instance, or
/// deserialised into another instance) the run continues bit-identically; corrupt bytes are rejected.
pub fn states(lib: &str, layout: &Layout) {
    let fmu = Fmu::load(lib);
    let a = fresh(&fmu, layout);
    run(&a, layout, 0, 200, 0.3);
    let (s, saved) = a.get_state();
    assert_eq!(s, OK);
    let continued = run(&a, layout, 200, 100, 0.3);
    assert_eq!(a.set_state(saved), OK);
    assert_eq!(
        run(&a, layout, 200, 100, 0.3),
        continued,
        "SetFMUstate in the same instance"
    );

    let (s, bytes) = a.serialize(saved);
    assert_eq!(s, OK);
    assert!(!bytes.is_empty());
    let b = fresh(&fmu, layout);
    let (s, restored) = b.deserialize(&bytes);
    assert_eq!(s, OK);
    assert_eq!(b.set_state(restored), OK);
    assert_eq!(
        run(&b, layout, 200, 100, 0.3),
        continued,
        "deserialised into another instance"
    );

    let mut corrupt = bytes.clone();
    let mid = corrupt.len() / 2;
    corrupt.truncate(mid);
    assert_eq!(b.deserialize(&corrupt).0, ERROR, "truncated state bytes");
    assert_eq!(b.free_state(restored), OK);
    assert_eq!(a.free_state(saved), OK);
}

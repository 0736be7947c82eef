//! Hostile but representable values through the loaded library: a parameter value outside its
//! declared range is refused when it is set, naming the variable; at either declared bound, what
//! follows either works with finite outputs or fails with a reason, never fmi2OK with a NaN; absurd
//! communication steps and doctored saved states are refused.

use fmi_export::Causality;
use fmi_export::abi::fmi2Status;
use fmi_export::variables::ScalarType;
use fmi_testkit::{ERROR, Fmu, Instance, OK, WARNING};
use std::sync::OnceLock;

/// The built SpinePlant library, loaded once.
fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| Fmu::load::<spine_plant_fmu::SpinePlant>("spine_plant_fmu"))
}

fn instantiate() -> Instance<'static> {
    fmu().instantiate()
}

/// Instantiated, experiment set up at `start` s, in initialisation mode.
fn in_initialisation(start: f64) -> Instance<'static> {
    let i = instantiate();
    assert_eq!(i.setup(start), OK, "{:?}", i.messages());
    assert_eq!(i.enter_init(), OK, "{:?}", i.messages());
    i
}

/// Every Real output, or the failing status of fmi2GetReal.
fn outputs(i: &Instance) -> Result<Vec<f64>, fmi2Status> {
    let (s, values) = i.get_reals(&fmu().layout.real_outputs());
    if s <= WARNING { Ok(values) } else { Err(s) }
}

fn assert_all_finite(i: &Instance, context: &str) {
    if let Ok(values) = outputs(i) {
        for (vr, x) in fmu().layout.real_outputs().into_iter().zip(values) {
            assert!(
                x.is_finite(),
                "{context}: fmi2GetReal returned OK with {} = {x}",
                fmu().layout.variables[vr as usize].name
            );
        }
    }
}

/// The findings of issue 13 for SpinePlant's parameters: each was accepted and gave NaN outputs under
/// fmi2OK. Each is outside the declared range now, so fmi2SetReal refuses it and names the variable.
#[test]
fn extreme_beam_geometry_and_origin_values_are_refused_when_set() {
    let mut cases: Vec<(String, f64)> = vec![
        ("beam.EI".into(), 1e308),
        ("beam.EI".into(), 5e-324),
        ("beam.A".into(), 1e308),
        ("beam.A".into(), 5e-324),
        ("beam.I".into(), 1e-300),
        ("beam.I".into(), 5e-324),
        ("beam.shear_coefficient".into(), 5e-324),
        ("beam.poisson_ratio".into(), -1.0),
        ("muscle.origin_distance".into(), 1e200),
        ("muscle.origin_distance".into(), 1e308),
    ];
    for node in ["L1", "L2", "L3", "L4", "L5"] {
        for axis in ["X", "Z"] {
            for value in [1e200, -1e200, 1e308] {
                cases.push((format!("geometry.{node}.{axis}"), value));
            }
        }
    }
    for (name, value) in cases {
        let i = in_initialisation(0.0);
        assert_eq!(
            i.set_named(&[&name], &[value]),
            ERROR,
            "{name} = {value:e} was accepted: {:?}",
            i.messages()
        );
        let m = i.last();
        assert!(
            m.text.contains(&name) && m.text.contains("outside its range"),
            "{name} = {value:e}: {m:?}"
        );
    }
}

/// Parameters that must be > 0 declare a positive minimum (FMI's `min` is inclusive), the Poisson
/// ratio one above -1, and every Real and Integer parameter declares both bounds.
#[test]
fn every_parameter_declares_both_bounds_and_positive_ones_exclude_zero() {
    let must_be_positive = [
        "muscle.origin_distance",
        "beam.EI",
        "beam.A",
        "beam.I",
        "beam.shear_coefficient",
        "integrator.max_substep",
        "integrator.min_substep",
        "integrator.newton_tolerance",
        "integrator.newton_increment_tolerance",
        "stability.lateral_deflection_bound",
    ];
    let layout = &fmu().layout;
    for v in layout.variables.iter().filter(|v| {
        v.causality == Causality::Parameter
            && matches!(v.ty, ScalarType::Real | ScalarType::Integer)
    }) {
        let (Some(lo), Some(hi)) = (v.min, v.max) else {
            panic!("{} declares min {:?}, max {:?}", v.name, v.min, v.max);
        };
        if must_be_positive.contains(&v.name.as_str()) {
            assert!(lo > 0.0, "{} must be > 0 but declares min {lo}", v.name);
        }
        if v.name == "beam.poisson_ratio" {
            assert!(lo > -1.0, "poisson_ratio declares min {lo}");
        }
        assert!(lo.is_finite() && hi.is_finite() && lo <= hi, "{}", v.name);
    }
    for name in must_be_positive {
        assert_eq!(layout.variable(name).causality, Causality::Parameter);
    }
}

/// One parameter at a bound of its range, the others at their defaults: the value is accepted when
/// set, and initialisation and three steps then either succeed with finite outputs or fail with a
/// logged reason (a combination can still violate a derived bound such as E = EI / I), never fmi2OK
/// with a non-finite output. A Real parameter that declares no bound may be set to any f64, so the
/// test takes -f64::MAX or f64::MAX for it (before the bounds were declared, the first case to fail
/// here was muscle.origin_distance = f64::MAX: a NaN muscle force under fmi2OK).
#[test]
fn every_parameter_at_either_declared_bound_gives_finite_outputs_or_a_reason() {
    let (mut cases, mut stepped_all) = (0, 0);
    for v in &fmu().layout.variables {
        if v.causality != Causality::Parameter {
            continue;
        }
        let bounds: Vec<f64> = match v.ty {
            ScalarType::Real => vec![v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX)],
            ScalarType::Integer => [v.min, v.max].into_iter().flatten().collect(),
            ScalarType::Boolean | ScalarType::String => continue,
        };
        for x in bounds {
            let context = format!("{} (vr {}) = {x:e}", v.name, v.vr);
            let i = in_initialisation(0.0);
            let set = match v.ty {
                ScalarType::Real => i.set_real(v.vr, x),
                ScalarType::Integer => i.set_integer(v.vr, x as i32),
                ScalarType::Boolean | ScalarType::String => continue,
            };
            assert_eq!(set, OK, "{context}: {:?}", i.messages());
            let s = i.exit_init();
            if s > WARNING {
                assert!(!i.messages().is_empty(), "{context}: {s} without a reason");
                eprintln!("{context}: initialisation {s}: {}", i.last().text);
                continue;
            }
            assert_all_finite(&i, &context);
            let mut stepped = 0;
            for k in 0..3 {
                let s = i.step(k as f64 * 0.01, 0.01);
                if s > WARNING {
                    assert!(!i.messages().is_empty(), "{context}: {s} without a reason");
                    eprintln!("{context}: step {k} {s}: {}", i.last().text);
                    break;
                }
                assert_all_finite(&i, &format!("{context}, step {k}"));
                stepped += 1;
            }
            cases += 1;
            stepped_all += usize::from(stepped == 3);
        }
    }
    eprintln!("{stepped_all} of {cases} initialised bound cases took three steps");
    assert!(
        2 * stepped_all > cases,
        "most bounds must reach the steps, or the test checks little"
    );
}

/// A mesh whose next step takes longer than any importer waits (4096 elements per segment, 61 440
/// dofs) is outside the declared range.
#[test]
fn a_mesh_beyond_the_declared_maximum_is_refused() {
    let i = in_initialisation(0.0);
    assert_eq!(
        i.set_integer(fmu().vr("beam.elements_per_segment"), 4096),
        ERROR,
        "{:?}",
        i.messages()
    );
    assert!(i.last().text.contains("beam.elements_per_segment"));
}

/// h = 1e308 overflowed the sub-step count into a 0 s sub-step reported as a collapsing spine
/// (fmi2Discard); h = 1e6 s did not return. Both are beyond the step the FMU declares; at t = 1e17 s
/// a step of 1 ms does not change the time; each is an fmi2Error with the reason.
#[test]
fn absurd_communication_steps_are_errors_with_a_reason() {
    for (start, h, needle) in [
        (0.0, 1e308, "largest communication step"),
        (0.0, 1e6, "largest communication step"),
        (1e17, 1e-3, "not representable"),
    ] {
        let i = in_initialisation(start);
        assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
        assert_eq!(i.step(start, h), ERROR, "t = {start:e}, h = {h:e}");
        let m = i.last();
        assert!(
            m.text.contains(needle),
            "t = {start:e}, h = {h:e}: expected \"{needle}\" in {m:?}"
        );
    }
}

/// A step within the declared maximum whose sub-steps (h / integrator.max_substep, times the dofs)
/// exceed what one call affords is refused before any work, naming the parameter to change.
#[test]
fn a_step_needing_more_sub_steps_than_one_call_affords_is_refused() {
    let i = in_initialisation(0.0);
    assert_eq!(
        i.set_named(
            &["integrator.max_substep", "integrator.min_substep"],
            &[1e-9, 1e-9]
        ),
        OK,
        "{:?}",
        i.messages()
    );
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    assert_eq!(i.step(0.0, 10.0), ERROR);
    assert!(
        i.last().text.contains("integrator.max_substep"),
        "{:?}",
        i.last()
    );
}

/// Found by the call-sequence fuzzer (fmi-fuzz, seed 20261216, sequence 4324, on the 50 kg
/// vertebrae of the defaults then): loads far beyond
/// any body's on a fine mesh (56 elements per segment, 840 dofs) make Newton fail at the nominal
/// sub-step, and the sub-step halves, succeeds, doubles and fails again, thousands of times: one
/// step of 0.1 s, which the sub-step count check admits (100 sub-steps), ran for 25 s and returned
/// fmi2OK. The integrator now stops a step whose residual evaluations exceed what one call affords:
/// the step is discarded with the reason, after a bounded amount of work.
#[test]
fn a_step_whose_sub_steps_keep_halving_is_discarded_after_a_bounded_amount_of_work() {
    let i = instantiate();
    assert_eq!(i.setup(0.0), OK);
    // The masses of the finding's FMU (before the physical defaults): 50 kg per vertebra, radius
    // of gyration 35/√6 mm (with the 1.8 kg slices the spine deflects past its bound first). Since
    // the Newton iteration is judged at its tolerance, the halving reaches the smallest sub-step
    // sooner: the smallest sub-step allowed (1e-12 s) and 1000 iterations keep it halving, as the
    // finding's did, until the work bound stops it.
    let named = [
        ("mass.vertebra", 5e-2),
        ("mass.vertebra_radius_of_gyration", 35.0 / 6f64.sqrt()),
        ("integrator.min_substep", 1e-12),
        ("load.L3.extra", 47321.09080540229),
        ("load.L1.extra", 0.08057923545627024),
        ("load.L2.P", 27893.91087571616),
        ("beam.I", 116715.24270224561),
        ("muscle.f_max", 822.8802833517258),
        ("geometry.L4.X", 72.47863404978503),
    ];
    for (name, value) in named {
        assert_eq!(
            i.set_named(&[name], &[value]),
            OK,
            "{name}: {:?}",
            i.messages()
        );
    }
    assert_eq!(i.set_integer(fmu().vr("beam.elements_per_segment"), 56), OK);
    assert_eq!(
        i.set_integer(fmu().vr("integrator.max_newton_iterations"), 1000),
        OK
    );
    assert_eq!(i.enter_init(), OK, "{:?}", i.messages());
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    let s = i.step(0.0, 0.1);
    assert_eq!(s, fmi_testkit::DISCARD, "{:?}", i.messages());
    assert!(
        i.last().text.contains("residual evaluations"),
        "{:?}",
        i.last()
    );
}

/// FNV-1a-64, the checksum of a serialised FMU state (anyone can recompute it).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// A serialised state: the bytes before the payload length, and the payload.
struct Layout {
    header: Vec<u8>,
    payload: Vec<u8>,
}

/// Splits a serialised state (layout in `fmi_export::fmu_state`) into the bytes before the payload
/// (without the payload length) and the payload.
fn split(bytes: &[u8]) -> Layout {
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let lifecycle_at = 16 + guid_len;
    let len_at = lifecycle_at + 1 + 8 + 8 + 1;
    let len = u64::from_le_bytes(bytes[len_at..len_at + 8].try_into().unwrap()) as usize;
    Layout {
        header: bytes[..len_at].to_vec(),
        payload: bytes[len_at + 8..len_at + 8 + len].to_vec(),
    }
}

/// Reassembles a state with a valid length and checksum.
fn join(layout: &Layout) -> Vec<u8> {
    let mut out = layout.header.clone();
    out.extend_from_slice(&(layout.payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&layout.payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// A state after one step, serialised.
fn stepped_state_bytes(i: &Instance) -> Vec<u8> {
    i.initialize();
    assert!(i.step(0.0, 0.01) <= WARNING, "{:?}", i.messages());
    let (status, s) = i.get_state();
    assert_eq!(status, OK);
    let (status, bytes) = i.serialize(s);
    assert_eq!(status, OK);
    assert_eq!(i.free_state(s), (OK, true));
    bytes
}

/// Deserialising then restoring `bytes`, then one step: an error or discard at any call, or finite
/// outputs after each.
fn restore_gives_error_or_finite_outputs(bytes: &[u8], context: &str) {
    let j = instantiate();
    let (s, state) = j.deserialize(bytes);
    if s > WARNING || j.set_state(state) > WARNING {
        return;
    }
    assert_all_finite(&j, context);
    if j.step(0.01, 0.01) <= WARNING {
        assert_all_finite(&j, &format!("{context}, then a step"));
    }
}

/// A serialised state re-checksummed after one displacement was set to -1e308 was accepted, and the
/// outputs were NaN afterwards. The restored state must pass the checks a computed one does: at any
/// dof, -1e308 is refused when deserialised. Other absurd but finite entries are refused, or restore
/// a state whose outputs and next step are never fmi2OK with a non-finite output.
#[test]
fn a_re_checksummed_state_with_an_absurd_displacement_is_refused() {
    let i = instantiate();
    let bytes = stepped_state_bytes(&i);
    let mut layout = split(&bytes);
    assert_eq!(join(&layout), bytes, "the test's layout matches the FMU's");
    let payload: serde_json::Value = serde_json::from_slice(&layout.payload).unwrap();
    let n = payload["state"]["displacement"].as_array().unwrap().len();
    let mut doctor = |field: &str, k: usize, value: f64| {
        let mut edited = payload.clone();
        edited["state"][field][k] = serde_json::json!(value);
        layout.payload = serde_json::to_vec(&edited).unwrap();
        join(&layout)
    };
    for k in 0..n {
        let j = instantiate();
        let (s, _) = j.deserialize(&doctor("displacement", k, -1e308));
        assert_eq!(s, ERROR, "state.displacement[{k}] = -1e308 was accepted");
        assert!(j.last().text.contains("saved"), "{:?}", j.last());
    }
    for (field, value) in [
        ("displacement", 1e300),
        ("velocity", 1e308),
        ("velocity", -1e200),
        ("acceleration", -1e308),
    ] {
        for k in [0, n / 2, n - 1] {
            let context = format!("state.{field}[{k}] = {value:e}");
            restore_gives_error_or_finite_outputs(&doctor(field, k, value), &context);
        }
    }
}

/// The adapter's own part of a state: a re-checksummed time that is not finite is refused.
#[test]
fn a_re_checksummed_state_with_a_non_finite_time_is_refused() {
    let i = instantiate();
    let bytes = stepped_state_bytes(&i);
    let layout = split(&bytes);
    let time_at = layout.header.len() - 1 - 8 - 8;
    for (offset, value) in [(0, f64::NAN), (0, f64::INFINITY), (8, f64::NAN)] {
        let mut edited = Layout {
            header: layout.header.clone(),
            payload: layout.payload.clone(),
        };
        edited.header[time_at + offset..time_at + offset + 8].copy_from_slice(&value.to_le_bytes());
        let j = instantiate();
        let (s, _) = j.deserialize(&join(&edited));
        assert_eq!(s, ERROR, "time field at +{offset} = {value} was accepted");
    }
}

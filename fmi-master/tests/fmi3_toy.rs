//! FMI 3.0 co-simulation FMUs through the importer and the master: the toy of `toy_fmu3.c` (the
//! FMI 2.0 toy's twin) loaded, called and stepped; fmi3DoStep's early return and request to
//! terminate stopping a run with a typed failure and the results so far; statuses and calls
//! named in FMI 3.0's terms; the FMU's log messages routed like FMI 2.0's; and systems mixing FMI
//! 2.0 and 3.0 components giving the all-FMI-2.0 results bit for bit.

use std::sync::Arc;

use fmi_master::fmi::{CollectingSink, FmiError, FmiVersion, Fmu, NullSink, Status};
use fmi_master::master::{Algorithm, Experiment, MasterError, Simulation, StepStop};
use fmi_master::results::Table;
use fmi_master::ssp::{Component, Connection, Endpoint, ParameterBinding, System, Wiring};
use test_support::{ToyStandard, ToyUnits, toy_fmu, toy_loop_system_of, toy3_fmu};

fn toy3(stem: &str) -> std::path::PathBuf {
    toy3_fmu(stem, "toy3", &ToyUnits::default())
}

#[test]
fn loads_instantiates_and_calls_an_fmi3_fmu() {
    let fmu = Fmu::load(&toy3("fmi3-calls")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(fmu.fmi_version(), FmiVersion::Fmi3);
    assert_eq!(fmu.version(), "3.0");
    assert_eq!(
        fmu.types_platform(),
        "",
        "FMI 3.0 has no fmi3GetTypesPlatform"
    );
    let location = fmu.resource_location();
    assert!(
        location.starts_with('/') && location.ends_with("/resources/"),
        "resourcePath is a plain absolute path ending in a slash: {location}"
    );
    let sink = Arc::new(CollectingSink::default());
    let mut toy = fmu.instantiate("t3", sink.clone(), true).unwrap();
    // The FMU formats its own messages in FMI 3.0; the instance name comes from the environment.
    let first = &sink.messages()[0];
    assert_eq!(
        (
            first.instance.as_str(),
            first.status,
            first.category.as_str(),
            first.message.as_str()
        ),
        (
            "t3",
            Status::Ok,
            "logEvents",
            "instantiated t3 with 100% of nothing"
        )
    );
    toy.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    toy.set_real(&[2, 3], &[3.0, 0.5]).unwrap();
    toy.enter_initialization_mode().unwrap();
    toy.exit_initialization_mode().unwrap();
    toy.set_real(&[0], &[2.0]).unwrap();
    let report = toy.step(0.0, 0.5, true);
    assert!(report.is_complete(), "{report:?}");
    assert_eq!(report.last_successful_time, Some(0.5));
    let mut y = [0.0];
    toy.get_real(&[1], &mut y).unwrap();
    assert_eq!(y[0], 3.0 * 2.0 + 0.5 * 0.5);
    let mut steps = [0];
    toy.get_integer(&[6], &mut steps).unwrap();
    assert_eq!(steps[0], 1);
    toy.set_boolean(&[7], &[false]).unwrap();
    let mut enabled = [true];
    toy.get_boolean(&[7], &mut enabled).unwrap();
    assert!(!enabled[0]);
    toy.set_string(8, "renamed").unwrap();
    assert_eq!(toy.get_string(8).unwrap(), "renamed");

    // State saved, serialised, restored: the step after it is replayed exactly.
    toy.set_boolean(&[7], &[true]).unwrap();
    let saved = toy.get_state().unwrap();
    let bytes = toy.serialize_state(&saved).unwrap();
    assert_eq!(toy.do_step(0.5, 0.25, false), Status::Ok);
    toy.get_real(&[1], &mut y).unwrap();
    let after = y[0];
    let restored = toy.deserialize_state(&bytes).unwrap();
    toy.set_state(&restored).unwrap();
    assert_eq!(toy.do_step(0.5, 0.25, false), Status::Ok);
    toy.get_real(&[1], &mut y).unwrap();
    assert_eq!(y[0].to_bits(), after.to_bits());
    toy.free_state(saved).unwrap();
    // A state of another instance is refused before the FMU sees it, in FMI 3.0's terms.
    let mut other = fmu.instantiate("other", Arc::new(NullSink), false).unwrap();
    let foreign = other.get_state().unwrap();
    assert_eq!(
        toy.set_state(&foreign).unwrap_err().to_string(),
        "t3: fmi3SetFMUState returned fmi3Error: the state was saved by another instance (not called: a state is only valid with the instance that saved it)"
    );
    toy.terminate().unwrap();
}

#[test]
fn a_failed_fmi3_call_is_named_in_fmi3_terms_with_the_fmus_reason() {
    let fmu = Fmu::load(&toy3("fmi3-errors")).unwrap();
    let mut toy = fmu.instantiate("t3", Arc::new(NullSink), false).unwrap();
    let message = toy.set_real(&[1], &[1.0]).unwrap_err().to_string();
    assert_eq!(
        message,
        "t3: fmi3SetFloat64 returned fmi3Error: cannot set Float64 vr 1"
    );
    let wrong_token = test_support::toy3_model_description("toy3", &ToyUnits::default()).replace(
        "instantiationToken=\"{toy3-token}\"",
        "instantiationToken=\"{other}\"",
    );
    let fmu = Fmu::load(&test_support::toy3_fmu_with(
        "fmi3-token",
        "toy3",
        &wrong_token,
    ))
    .unwrap();
    let message = fmu
        .instantiate("t3", Arc::new(NullSink), false)
        .unwrap_err()
        .to_string();
    assert_eq!(
        message,
        "t3: fmi3InstantiateCoSimulation failed: wrong instantiationToken"
    );
}

fn single(fmu: std::path::PathBuf, parameters: &[(&str, &str)]) -> System {
    System {
        name: "one".into(),
        components: vec![Component {
            name: "toy".into(),
            source: fmu,
        }],
        wiring: Wiring::Explicit(vec![]),
        parameters: parameters
            .iter()
            .map(|(target, value)| ParameterBinding {
                target: Endpoint::parse(&format!("toy.{target}")).unwrap(),
                value: value.to_string(),
            })
            .collect(),
    }
}

fn experiment() -> Experiment {
    Experiment {
        start: 0.0,
        stop: 1.0,
        step: 0.1,
        algorithm: Algorithm::Jacobi,
        record_every: 1,
        tolerance: None,
    }
}

/// Runs `system`, returning the table, the outcome, and the failure's message.
fn run_to_failure(system: &System) -> (Table, fmi_master::master::StepFailure) {
    let mut simulation = Simulation::new(system, experiment(), Arc::new(NullSink)).unwrap();
    let mut table = Table::default();
    let outcome = simulation.run(&mut table, &mut |_| {}).unwrap();
    let failure = outcome.failure.clone().expect("the run stops early");
    assert_eq!(
        outcome.steps, 4,
        "steps to 0.4 s complete, the fifth does not"
    );
    assert!((outcome.end_time - 0.4).abs() < 1e-12, "{outcome:?}");
    // A later step reports the same failure.
    match simulation.step() {
        Err(MasterError::Step(again)) => assert_eq!(again, failure),
        other => panic!("expected the same failure, got {other:?}"),
    }
    (table, failure)
}

#[test]
fn an_early_return_stops_the_run_with_a_typed_failure_and_the_results_so_far() {
    let system = single(
        toy3("fmi3-early"),
        &[("return_early_at", "0.45"), ("k", "0")],
    );
    let (table, failure) = run_to_failure(&system);
    assert_eq!(failure.status, Status::Ok);
    assert_eq!(
        failure.stop,
        StepStop::EarlyReturn {
            last_successful_time: 0.45
        }
    );
    assert_eq!(
        failure.to_string(),
        "toy stopped the run at t = 0.4 s: fmi3DoStep returned fmi3OK early (earlyReturn) at t = 0.45 s: returning early at 0.45 s"
    );
    assert_eq!(table.times, [0.0, 0.1, 0.2, 0.1 * 3.0, 0.4]);
}

#[test]
fn a_request_to_terminate_stops_the_run_too() {
    let system = single(toy3("fmi3-terminate"), &[("terminate_at", "0.45")]);
    let (table, failure) = run_to_failure(&system);
    assert_eq!(
        failure.stop,
        StepStop::TerminateRequested {
            last_successful_time: 0.5
        }
    );
    assert!(
        failure
            .to_string()
            .contains("fmi3DoStep returned fmi3OK asking to end the simulation (terminateSimulation) at t = 0.5 s: asking to terminate after 0.45 s"),
        "{failure}"
    );
    assert_eq!(table.len(), 5);
}

#[test]
fn a_discard_or_error_from_fmi3_do_step_is_named_fmi3() {
    for (status, name, category) in [
        ("2", "fmi3Discard", Status::Discard),
        ("3", "fmi3Error", Status::Error),
    ] {
        let system = single(
            toy3(&format!("fmi3-fail-{status}")),
            &[("fail_at", "0.45"), ("fail_status", status)],
        );
        let (table, failure) = run_to_failure(&system);
        assert_eq!((failure.status, failure.stop), (category, StepStop::Failed));
        assert_eq!(
            failure.to_string(),
            format!("toy stopped the run at t = 0.4 s with {name}: cannot step past 0.45 s")
        );
        assert_eq!(table.len(), 5);
    }
}

fn run_table(system: &System, algorithm: Algorithm) -> Table {
    let experiment = Experiment {
        algorithm,
        ..experiment()
    };
    let mut simulation = Simulation::new(system, experiment, Arc::new(NullSink)).unwrap();
    let mut table = Table::default();
    let outcome = simulation.run(&mut table, &mut |_| {}).unwrap();
    assert!(outcome.is_complete(), "{:?}", outcome.failure);
    table
}

fn bits(table: &Table) -> Vec<u64> {
    table
        .times
        .iter()
        .chain(&table.values)
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn mixed_fmi2_and_fmi3_systems_give_the_fmi2_results_bit_for_bit() {
    use ToyStandard::{Fmi2, Fmi3};
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel { order: None }] {
        let with_parameters = |source, gain, stem: &str| {
            let mut system = toy_loop_system_of(stem, source, gain);
            // A gain below one and an offset growing with time, so the loop's values change at
            // every step and through the unit conversion (m → mm).
            system.parameters = vec![
                ParameterBinding {
                    target: Endpoint::parse("gain.k").unwrap(),
                    value: "0.0005".into(),
                },
                ParameterBinding {
                    target: Endpoint::parse("source.c").unwrap(),
                    value: "0.25".into(),
                },
            ];
            run_table(&system, algorithm.clone())
        };
        let reference = with_parameters(Fmi2, Fmi2, "mixed-22");
        assert!(
            reference.values.iter().any(|v| *v != 0.0),
            "the loop carries values"
        );
        for (source, gain, stem) in [
            (Fmi3, Fmi2, "mixed-32"),
            (Fmi2, Fmi3, "mixed-23"),
            (Fmi3, Fmi3, "mixed-33"),
        ] {
            let table = with_parameters(source, gain, stem);
            assert_eq!(table.columns, reference.columns, "{stem}");
            assert_eq!(bits(&table), bits(&reference), "{stem} {algorithm:?}");
        }
    }
}

#[test]
fn variables_of_types_the_master_cannot_exchange_are_refused_by_name() {
    let md = test_support::toy3_model_description("toy3", &ToyUnits::default()).replace(
        r#"<Float64 name="y" valueReference="1" causality="output" initial="calculated"/>"#,
        r#"<Float32 name="y" valueReference="1" causality="output" initial="calculated"/>"#,
    );
    let narrow = test_support::toy3_fmu_with("fmi3-float32", "toy3", &md);
    let system = System {
        name: "narrow".into(),
        components: vec![
            Component {
                name: "source".into(),
                source: narrow,
            },
            Component {
                name: "gain".into(),
                source: toy_fmu("fmi3-float32-gain", "toy", &ToyUnits::default()),
            },
        ],
        wiring: Wiring::Explicit(vec![Connection {
            start: Endpoint::parse("source.y").unwrap(),
            end: Endpoint::parse("gain.u").unwrap(),
        }]),
        parameters: vec![],
    };
    let message = match Simulation::new(&system, experiment(), Arc::new(NullSink)) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("a Float32 output cannot be connected"),
    };
    assert_eq!(
        message,
        "connection source.y -> gain.u: variables of type Float32 cannot be exchanged by this master (allowed: Real/Float64, Integer/Int32, Boolean)"
    );
    // Alone, the FMU loads and runs: the Float32 output is listed but not recorded.
    let fmu = Fmu::load(&test_support::toy3_fmu_with(
        "fmi3-float32-alone",
        "toy3",
        &md,
    ))
    .unwrap();
    let mut toy = fmu.instantiate("t", Arc::new(NullSink), false).unwrap();
    let message = toy.get_by_name("y").unwrap_err().to_string();
    assert!(
        matches!(toy.get_by_name("y"), Err(FmiError::WrongType { .. })),
        "{message}"
    );
    assert!(message.contains("variable `y` is Float32"), "{message}");
}

#[test]
fn an_unpacked_fmi3_fmu_named_by_a_relative_path_gets_an_absolute_resource_path() {
    // The toy refuses a resourcePath that is not absolute and slash-terminated.
    let folder = test_support::scratch_path("fmi3-unpacked-relative");
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(folder.join("binaries/x86_64-linux")).unwrap();
    std::fs::write(
        folder.join("modelDescription.xml"),
        test_support::toy3_model_description("toy3", &ToyUnits::default()),
    )
    .unwrap();
    std::fs::copy(
        test_support::toy3_library(),
        folder.join("binaries/x86_64-linux/toy3.so"),
    )
    .unwrap();
    let cwd = std::env::current_dir().unwrap();
    let mut relative = std::path::PathBuf::new();
    for _ in cwd.components().skip(1) {
        relative.push("..");
    }
    relative.push(folder.strip_prefix("/").unwrap());
    assert!(relative.is_relative() && relative.is_dir(), "{relative:?}");
    let fmu = Fmu::load(&relative).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        fmu.resource_location(),
        format!("{}/resources/", folder.canonicalize().unwrap().display())
    );
    fmu.instantiate("t3", Arc::new(NullSink), false)
        .unwrap_or_else(|e| panic!("{e}"));
}

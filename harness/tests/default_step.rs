//! One default exchange step everywhere: the four FMUs' DefaultExperiment (their checked-in
//! modelDescription.xml, which drift tests keep equal to what the FMUs generate), the SSP systems'
//! OMSimulator annotations and `spine-cosim` all say `fmu_plant::DEFAULT_EXCHANGE_STEP_S`.

use std::path::Path;

use fmi_master::fmi::ModelDescription;
use fmu_plant::DEFAULT_EXCHANGE_STEP_S;

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn the_fmus_the_ssd_and_the_cli_share_the_default_exchange_step() {
    for id in [
        "SpinePlant",
        "NeuroFuzzyController",
        "PidController",
        "TransportDelay",
    ] {
        let file = repo().join(format!("modelDescription/{id}/modelDescription.xml"));
        let text = std::fs::read_to_string(&file).unwrap();
        let md = ModelDescription::parse(&text, &file.display().to_string()).unwrap();
        let step = md.default_experiment.and_then(|d| d.step_size);
        assert_eq!(
            step,
            Some(DEFAULT_EXCHANGE_STEP_S),
            "{id}'s DefaultExperiment"
        );
    }
    for system in ["systems/spine.ssd", "systems/spine-delayed.ssd"] {
        let ssd = std::fs::read_to_string(repo().join(system)).unwrap();
        let steps: Vec<f64> = ssd
            .split("stepSize=\"")
            .skip(1)
            .map(|rest| rest.split('"').next().unwrap().parse().unwrap())
            .collect();
        assert!(!steps.is_empty(), "{system} names no stepSize");
        for step in steps {
            assert_eq!(step, DEFAULT_EXCHANGE_STEP_S, "{system} stepSize");
        }
    }
    assert_eq!(harness::cli::run::DEFAULT_STEP_S, DEFAULT_EXCHANGE_STEP_S);
    assert_eq!(
        harness::report::cosim::CosimSettings::default().step_s,
        DEFAULT_EXCHANGE_STEP_S
    );
}

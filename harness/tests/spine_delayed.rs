//! `systems/spine-delayed.ssd` is the system `spine::delayed_spine_system` builds: the same
//! components, the same connections (every plant output a controller reads through its channel of
//! the TransportDelay, every activation straight to the plant) and the same delay parameters, so
//! the shipped description and the envelope's delay runs are one system.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use fmi_master::ssp::{System, Wiring, parse_ssd};
use harness::report::cosim::targets_mm;
use harness::spine::delayed_spine_system;

fn shipped() -> System {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../systems/spine-delayed.ssd");
    let text = std::fs::read_to_string(&path).unwrap();
    parse_ssd(&text, "spine-delayed.ssd", path.parent().unwrap()).unwrap()
}

fn connections(s: &System) -> BTreeSet<(String, String)> {
    let Wiring::Explicit(c) = &s.wiring else {
        panic!("{}: connections must be explicit", s.name)
    };
    c.iter()
        .map(|c| (c.start.qualified(), c.end.qualified()))
        .collect()
}

fn parameters(s: &System) -> Vec<(String, f64)> {
    s.parameters
        .iter()
        .map(|p| (p.target.qualified(), p.value.parse::<f64>().unwrap()))
        .collect()
}

#[test]
fn the_shipped_delayed_system_is_the_one_the_envelope_runs() {
    let ssd = shipped();
    let built = delayed_spine_system(
        &PathBuf::from("resources/SpinePlant.fmu"),
        &PathBuf::from("resources/TransportDelay.fmu"),
        &PathBuf::from("resources/NeuroFuzzyController.fmu"),
        0.01,
        targets_mm(),
        Vec::new(),
    );
    let names = |s: &System| {
        s.components
            .iter()
            .map(|c| c.name.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&ssd), names(&built));
    for (a, b) in ssd.components.iter().zip(&built.components) {
        assert!(
            a.source.ends_with(&b.source),
            "{}: {} vs {}",
            a.name,
            a.source.display(),
            b.source.display()
        );
    }
    assert_eq!(connections(&ssd), connections(&built));
    assert_eq!(connections(&built).len(), 30);
    let mut p_ssd = parameters(&ssd);
    let mut p_built = parameters(&built);
    p_ssd.sort_by(|a, b| a.0.cmp(&b.0));
    p_built.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(p_ssd, p_built);
}

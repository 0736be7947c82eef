//! Each controller's parameter table binds every field of its parameter struct exactly once: setting a
//! parameter through the table changes one scalar of the struct, a different one for each parameter,
//! and every scalar is reached. A table entry bound to the wrong field (a copied line) fails here.

use fmu_controller::{NeuroFuzzyParams, Parameters, PidParams};
use serde::Serialize;
use std::collections::BTreeSet;

/// Every scalar of `value`'s JSON form as (path, value).
fn leaves(value: &serde_json::Value, path: String, out: &mut Vec<(String, serde_json::Value)>) {
    match value {
        serde_json::Value::Object(map) => {
            for (k, v) in map {
                leaves(v, format!("{path}.{k}"), out);
            }
        }
        serde_json::Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                leaves(v, format!("{path}[{i}]"), out);
            }
        }
        leaf => out.push((path, leaf.clone())),
    }
}

fn scalars(p: &impl Serialize) -> Vec<(String, serde_json::Value)> {
    let mut out = Vec::new();
    leaves(&serde_json::to_value(p).unwrap(), String::new(), &mut out);
    out
}

fn each_field_is_exactly_one_parameter<P: Parameters + Default + Serialize>() {
    let base = scalars(&P::default());
    let mut covered = BTreeSet::new();
    for entry in P::table() {
        let mut p = P::default();
        // A different value inside every range of the tables: the upper bound.
        let upper = match entry.field {
            fmu_controller::parameters::Field::Real { max, .. } => max,
            fmu_controller::parameters::Field::Count { max, .. } => max as f64,
        };
        entry.set(&mut p, upper).unwrap();
        assert_eq!(entry.value(&p), upper, "{} reads back", entry.name);
        let changed: Vec<String> = base
            .iter()
            .zip(scalars(&p))
            .filter(|(a, b)| a.1 != b.1)
            .map(|(a, _)| a.0.clone())
            .collect();
        assert_eq!(changed.len(), 1, "{} changes {changed:?}", entry.name);
        assert!(
            covered.insert(changed[0].clone()),
            "{} sets {} again",
            entry.name,
            changed[0]
        );
    }
    let all: BTreeSet<String> = base.into_iter().map(|(path, _)| path).collect();
    let missing: Vec<&String> = all.difference(&covered).collect();
    assert!(
        missing.is_empty(),
        "fields without a parameter: {missing:?}"
    );
    P::default()
        .validate()
        .expect("the defaults lie in the tables' ranges");
}

#[test]
fn neuro_fuzzy_table_binds_every_field_once() {
    each_field_is_exactly_one_parameter::<NeuroFuzzyParams>();
    assert_eq!(NeuroFuzzyParams::table().len(), 30);
}

#[test]
fn pid_table_binds_every_field_once() {
    each_field_is_exactly_one_parameter::<PidParams>();
    assert_eq!(PidParams::table().len(), 30);
}

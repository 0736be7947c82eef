//! Everything the other tests need is there: every FMU the repository ships packaged by
//! `cargo xtask dist`, the Python venv with the independent importers (fmpy, libcosimpy) and
//! exporters (pythonfmu, pythonfmu3), the official FMI 2.0 headers, and the release `spine-cosim`.
//!
//! Under `SPINE_REQUIRE_ALL=1` (as `cargo xtask test` runs it) a missing piece fails this test,
//! naming every one; otherwise the test lists what the other tests will skip.

use std::path::PathBuf;
use std::process::Command;

use test_support::dist::{self, SHIPPED_FMUS};
use test_support::missing;

/// The Python modules the suite imports to load our FMUs in other tools or to build FMUs.
const PYTHON_MODULES: [&str; 4] = ["fmpy", "libcosimpy", "pythonfmu", "pythonfmu3"];

fn problems_with_dist() -> Vec<String> {
    let dir = dist::dist_dir();
    let mut problems: Vec<String> = SHIPPED_FMUS
        .iter()
        .map(|id| dir.join(format!("{id}.fmu")))
        .filter(|path| !path.is_file())
        .map(|path| format!("{} is missing", path.display()))
        .collect();
    let manifest = dir.join("manifest.json");
    if !manifest.is_file() {
        problems.push(format!("{} is missing", manifest.display()));
    } else if let Some(listed) = dist::manifest() {
        for id in SHIPPED_FMUS {
            if !listed.iter().any(|fmu| fmu.id == id) {
                problems.push(format!("{} does not list {id}", manifest.display()));
            }
        }
    }
    problems
}

fn problems_with_python() -> Vec<String> {
    let venv = std::env::var_os("SPINE_VENV")
        .map_or_else(|| test_support::repo_root().join(".venv"), PathBuf::from);
    let interpreter = venv.join("bin/python");
    if !interpreter.is_file() {
        return vec![format!("no Python venv at {}", venv.display())];
    }
    PYTHON_MODULES
        .iter()
        .filter(|module| {
            !Command::new(&interpreter)
                .args(["-c", &format!("import {module}")])
                .output()
                .is_ok_and(|o| o.status.success())
        })
        .map(|module| format!("the venv {} cannot import {module}", venv.display()))
        .collect()
}

fn problems_with_tools() -> Vec<String> {
    let mut problems = Vec::new();
    match std::env::var_os("FMI2_HEADERS_DIR").map(PathBuf::from) {
        Some(dir) if dir.join("fmi2Functions.h").is_file() => {}
        Some(dir) => problems.push(format!(
            "FMI2_HEADERS_DIR={} has no fmi2Functions.h",
            dir.display()
        )),
        None => problems.push("FMI2_HEADERS_DIR (the official FMI 2.0 headers) is not set".into()),
    }
    match std::env::var_os("SPINE_COSIM").map(PathBuf::from) {
        Some(binary) if binary.is_file() => {}
        Some(binary) => problems.push(format!("SPINE_COSIM={} does not exist", binary.display())),
        None => problems.push("SPINE_COSIM (the release spine-cosim) is not set".into()),
    }
    problems
}

#[test]
fn every_fmu_importer_and_tool_the_tests_need_is_there() {
    let problems: Vec<String> = [
        problems_with_dist(),
        problems_with_python(),
        problems_with_tools(),
    ]
    .concat();
    if !problems.is_empty() {
        missing::<()>(&format!(
            "run `cargo xtask test`, which provides them: {}",
            problems.join("; ")
        ));
    }
}

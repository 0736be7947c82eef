//! `spine-cosim envelope`: bad input is one clear line and a non-zero exit; with the real FMUs a
//! short search brackets the exchange step at which the loop stops converging.
//!
//! The FMUs come from `$SPINE_DIST`, else `<repo>/dist`; without them the FMU test prints a skip
//! notice and passes, unless `SPINE_REQUIRE_ALL=1`, where it fails.

use std::process::Command;

use test_support::dist;

fn spine_cosim(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(args)
        .output()
        .expect("spine-cosim runs")
}

fn fails_with(args: &[&str], expected: &str) {
    let out = spine_cosim(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: {stderr}");
    assert!(
        lines[0].starts_with("spine-cosim: error: ") && lines[0].contains(expected),
        "{args:?}: `{}` should contain `{expected}`",
        lines[0]
    );
}

#[test]
fn bad_arguments_are_one_line_errors() {
    let base = [
        "envelope", "--vary", "step", "--from", "1e-4", "--to", "1e-2",
    ];
    let with = |extra: &[&'static str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        a
    };
    fails_with(&with(&["--case", "7"]), "--case 7");
    fails_with(
        &[
            "envelope", "--case", "1", "--vary", "mass", "--from", "1", "--to", "2",
        ],
        "--vary mass",
    );
    fails_with(
        &[
            "envelope", "--case", "1", "--vary", "step", "--from", "0", "--to", "1e-3",
        ],
        "lower > 0",
    );
    fails_with(
        &with(&["--case", "1", "--dist", "/nonexistent"]),
        "SpinePlant.fmu",
    );
}

#[test]
fn a_short_search_brackets_the_step_with_the_real_fmus() {
    let Some(plant) = dist::fmu("SpinePlant") else {
        return;
    };
    let Some(controller) = dist::fmu("NeuroFuzzyController") else {
        return;
    };
    // 2 s of case 3 on the FMUs' defaults: at 0.1 ms the loop is within 0.05 mm and the weaker
    // side below 0.02 (it settles further by 20 s); at 50 ms an exchange is far slower than the
    // column's fall and the plant stops the run at its instability bound.
    let out = spine_cosim(&[
        "envelope",
        "--case",
        "3",
        "--algorithm",
        "jacobi",
        "--vary",
        "step",
        "--from",
        "1e-4",
        "--to",
        "5e-2",
        "--stop",
        "2",
        "--max-runs",
        "4",
        "--error-limit",
        "0.05",
        "--coactivation",
        "0.02",
        "--plant",
        plant.to_str().unwrap(),
        "--controller",
        controller.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let searches = json.as_array().unwrap();
    assert_eq!(searches.len(), 1);
    let s = &searches[0];
    assert_eq!(s["case"], 3);
    assert_eq!(s["algorithm"], "jacobi");
    let e = &s["envelope"];
    let probes = e["probes"].as_array().unwrap();
    assert_eq!(probes.len(), 4, "{e}");
    // The failing end first, then the passing end, then bisection.
    assert_eq!(probes[0]["value"], 5e-2);
    assert_eq!(probes[0]["passed"], false);
    assert!(probes[0]["detail"].as_str().unwrap().contains("unstable"));
    assert_eq!(probes[1]["value"], 1e-4);
    assert_eq!(probes[1]["passed"], true, "{}", probes[1]["detail"]);
    let pass = e["largest_passing"].as_f64().unwrap();
    let fail = e["smallest_failing"].as_f64().unwrap();
    assert!((1e-4..5e-2).contains(&pass) && pass < fail && fail <= 5e-2);
    for p in probes {
        let v = p["value"].as_f64().unwrap();
        assert_eq!(p["passed"].as_bool().unwrap(), v <= pass, "{p}");
    }
}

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
    fails_with(
        &with(&["--case", "1", "--hold", "1,0.5"]),
        "the step cannot be held",
    );
    let held = |hold: &'static str| {
        vec![
            "envelope",
            "--case",
            "1",
            "--vary",
            "plant.load.L1.extra",
            "--from",
            "10",
            "--to",
            "1000",
            "--stop",
            "4",
            "--hold",
            hold,
        ]
    };
    fails_with(&held("3,2"), "must end by the stop time 4 s");
    fails_with(&held("1,0"), "DURATION > 0");
    fails_with(&held("1"), "expected START,DURATION");
}

/// `spine-cosim envelope <args> --at V` for case 1, Jacobi, on the FMUs of dist: its one line.
fn judged_at(extra: &[&str]) -> Option<String> {
    let plant = dist::fmu("SpinePlant")?;
    let controller = dist::fmu("NeuroFuzzyController")?;
    let mut args = vec![
        "envelope",
        "--case",
        "1",
        "--algorithm",
        "jacobi",
        "--plant",
        plant.to_str().unwrap(),
        "--controller",
        controller.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = spine_cosim(&args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn a_held_load_is_judged_on_its_peak_error_and_a_parameter_cannot_be_held() {
    // 100 N at L1 for 0.5 s from 1 s (the paper's Fig. 7 load) keeps case 1 within the 2 mm band;
    // 100 kN (the input's bound) is far beyond what the muscles hold and the run fails.
    let args = |at: &'static str| {
        [
            "--vary",
            "plant.load.L1.extra",
            "--from",
            "10",
            "--to",
            "100000",
            "--stop",
            "2",
            "--hold",
            "1,0.5",
            "--at",
            at,
        ]
    };
    let Some(line) = judged_at(&args("100")) else {
        return;
    };
    assert!(
        line.starts_with("case 1 jacobi: 1.0000e2: pass peak |e|"),
        "{line}"
    );
    let line = judged_at(&args("100000")).unwrap();
    assert!(line.contains(": FAIL "), "{line}");
    let plant = dist::fmu("SpinePlant").unwrap();
    let out = spine_cosim(&[
        "envelope",
        "--case",
        "1",
        "--vary",
        "plant.muscle.f_max",
        "--from",
        "800",
        "--to",
        "100",
        "--stop",
        "1",
        "--hold",
        "0.5,0.1",
        "--at",
        "500",
        "--plant",
        plant.to_str().unwrap(),
        "--controller",
        dist::fmu("NeuroFuzzyController").unwrap().to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("must be an input"),
        "{stderr}"
    );
}

#[test]
fn the_delay_fmu_sits_in_the_loop_and_its_delay_can_be_varied() {
    let Some(delay) = dist::fmu("TransportDelay") else {
        return;
    };
    // Two runs of 1 s: with a 0.1 ms delay the loop is as without it (|e| well inside 1 mm at the
    // end); the delay's parameter is set per run, so 50 ms gives another outcome line.
    let args = |at: &'static str| {
        vec![
            "--vary".to_string(),
            "delay.delay".to_string(),
            "--delay-fmu".to_string(),
            delay.display().to_string(),
            "--from".to_string(),
            "1e-4".to_string(),
            "--to".to_string(),
            "0.1".to_string(),
            "--stop".to_string(),
            "1".to_string(),
            "--error-limit".to_string(),
            "1".to_string(),
            "--coactivation".to_string(),
            "1".to_string(),
            "--at".to_string(),
            at.to_string(),
        ]
    };
    let short = args("1e-4");
    let short: Vec<&str> = short.iter().map(String::as_str).collect();
    let line = judged_at(&short).unwrap();
    assert!(line.starts_with("case 1 jacobi: 1.0000e-4: pass"), "{line}");
    let long = args("0.05");
    let long: Vec<&str> = long.iter().map(String::as_str).collect();
    let line = judged_at(&long).unwrap();
    assert!(line.starts_with("case 1 jacobi: 5.0000e-2: "), "{line}");
    assert_ne!(line, judged_at(&short).unwrap());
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

//! `spine-cosim info` and `spine-cosim run --system` on FMI 3.0 FMUs (the toy of `toy_fmu3.c`),
//! alone and in SSP systems that mix them with FMI 2.0 ones: the description shown in FMI 3.0's
//! terms, a mixed system writing the same CSV as the all-FMI-2.0 one, and an FMI 3.0 early
//! return ending the run with one line and the incomplete results kept.

use std::path::{Path, PathBuf};
use std::process::Command;

use test_support::{ToyUnits, scratch_path, toy_fmu, toy3_fmu};

struct Outcome {
    code: i32,
    stdout: String,
    stderr: String,
}

fn spine_cosim(args: &[&str]) -> Outcome {
    let output = Command::new(env!("CARGO_BIN_EXE_spine-cosim"))
        .args(args)
        .output()
        .expect("spine-cosim runs");
    Outcome {
        code: output.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    }
}

fn path_str(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// An SSD of `source` (y = c·t with k = 0, c = 1, plus `source_extra` parameters) feeding
/// `gain` (y = k·u).
fn ssd(name: &str, source: &Path, gain: &Path, source_extra: &str) -> PathBuf {
    let text = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="{name}">
  <ssd:System name="{name}">
    <ssd:Elements>
      <ssd:Component name="source" type="application/x-fmu-sharedlibrary" source="{source}">
        <ssd:Connectors><ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="k"><ssv:Real value="0"/></ssv:Parameter>
            <ssv:Parameter name="c"><ssv:Real value="1"/></ssv:Parameter>
            {source_extra}
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="gain" type="application/x-fmu-sharedlibrary" source="{gain}">
        <ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="source" startConnector="y" endElement="gain" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"#,
        source = path_str(source),
        gain = path_str(gain),
    );
    let path = scratch_path(&format!("{name}.ssd"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn info_describes_an_fmi3_fmu_in_fmi3_terms() {
    let fmu = toy3_fmu(
        "cli3_info",
        "toy3",
        &ToyUnits {
            u: Some("mm"),
            y: None,
        },
    );
    let outcome = spine_cosim(&["info", path_str(&fmu)]);
    assert_eq!(outcome.code, 0, "{}", outcome.stderr);
    let out = &outcome.stdout;
    for expected in [
        "model        Toy3\n",
        "FMI version  3.0\n",
        "instantiationToken {toy3-token}\n",
        "  canGetAndSetFMUState yes, canSerializeFMUState yes,",
        "  mightReturnEarlyFromDoStep yes, hasEventMode no",
        "variables: 12 (7 parameters, 2 inputs, 2 outputs)",
        "binary: binaries/x86_64-linux/toy3.so loaded, the 23 FMI 3.0 functions this master calls resolved; fmi3GetVersion \"3.0\"",
    ] {
        assert!(out.contains(expected), "`{expected}` not in:\n{out}");
    }
    let u = out
        .lines()
        .find(|l| l.trim_start().starts_with("u "))
        .unwrap();
    assert!(
        u.contains("input") && u.contains("Float64") && u.contains("mm"),
        "{u}"
    );
    let steps = out
        .lines()
        .find(|l| l.trim_start().starts_with("steps "))
        .unwrap();
    assert!(steps.contains("Int32"), "{steps}");
    // --no-load reads the description alone.
    let outcome = spine_cosim(&["info", "--no-load", path_str(&fmu)]);
    assert_eq!(outcome.code, 0, "{}", outcome.stderr);
    assert!(!outcome.stdout.contains("binary:"), "{}", outcome.stdout);
}

fn run_csv(system: &Path, out: &Path) -> String {
    let outcome = spine_cosim(&[
        "run",
        "--system",
        path_str(system),
        "--stop",
        "1",
        "--step",
        "0.1",
        "--algorithm",
        "gauss-seidel",
        "--set",
        "gain.k=3",
        "--out",
        path_str(out),
    ]);
    assert_eq!(outcome.code, 0, "{}", outcome.stderr);
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn ssp_systems_mixing_fmi2_and_fmi3_write_the_fmi2_results() {
    let dir = tempfile::tempdir().unwrap();
    let two = toy_fmu("cli3_two", "toy", &ToyUnits::default());
    let three = toy3_fmu("cli3_three", "toy3", &ToyUnits::default());
    let reference = run_csv(&ssd("s22", &two, &two, ""), &dir.path().join("22.csv"));
    let lines: Vec<&str> = reference.lines().collect();
    assert_eq!(
        lines[0],
        "\"time\",\"source.y\",\"source.steps\",\"gain.y\",\"gain.steps\""
    );
    assert_eq!(*lines.last().unwrap(), "1.0,1.0,10,3.0,10");
    for (source, gain, name) in [
        (&three, &two, "s32"),
        (&two, &three, "s23"),
        (&three, &three, "s33"),
    ] {
        let csv = run_csv(
            &ssd(name, source, gain, ""),
            &dir.path().join(format!("{name}.csv")),
        );
        assert_eq!(csv, reference, "{name}");
    }
}

#[test]
fn an_fmi3_early_return_ends_the_run_with_one_line_and_incomplete_results() {
    let dir = tempfile::tempdir().unwrap();
    let system = ssd(
        "early",
        &toy3_fmu("cli3_early", "toy3", &ToyUnits::default()),
        &toy_fmu("cli3_early_gain", "toy", &ToyUnits::default()),
        r#"<ssv:Parameter name="return_early_at"><ssv:Real value="0.45"/></ssv:Parameter>"#,
    );
    let out = dir.path().join("early.csv");
    let outcome = spine_cosim(&[
        "run",
        "--system",
        path_str(&system),
        "--stop",
        "1",
        "--step",
        "0.1",
        "--out",
        path_str(&out),
    ]);
    assert_eq!(outcome.code, 1, "{}", outcome.stderr);
    let lines: Vec<&str> = outcome.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{}", outcome.stderr);
    assert!(
        lines[0].starts_with(
            "spine-cosim: error: source stopped the run at t = 0.4 s: fmi3DoStep returned fmi3OK early (earlyReturn) at t = 0.45 s: returning early at 0.45 s; results up to t = 0.4 s in"
        ) && lines[0].ends_with("early.incomplete.csv (incomplete)"),
        "{}",
        lines[0]
    );
    assert!(!out.exists());
    let kept = std::fs::read_to_string(dir.path().join("early.incomplete.csv")).unwrap();
    assert_eq!(
        kept.lines().count(),
        6,
        "header and t = 0 ... 0.4 s: {kept}"
    );
}

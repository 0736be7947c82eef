//! The report's sections on the long campaigns, from the campaign files checked in under
//! `results/envelope/` and `results/studies/`: every bound's table row, the figure and the
//! studies' figures linked where they are, and a file that is missing or not a campaign file
//! named in one line while the rest of the section is still written.

use std::path::Path;

use harness::report::campaign::{BOUNDS, CONTROLLERS, Campaigns, ORDERS, bound_file};
use harness::report::campaign_markdown::{ENVELOPE_HEADING, STUDIES_HEADING, bracket_gap};
use harness::report::{Reproduction, write_report};
use test_support::repo_root;

fn report_with(envelope: &Path, studies: &Path, out: &Path) -> String {
    let rep = Reproduction {
        campaigns: Campaigns::read(envelope, studies, out),
        ..Default::default()
    };
    let written = write_report(&rep, out).unwrap();
    std::fs::read_to_string(written.report).unwrap()
}

/// The text of the section whose heading starts with `heading` (`## ...` or `### ...`): from
/// the heading to the next heading of its level.
fn section<'a>(md: &'a str, heading: &str) -> &'a str {
    let start = md
        .find(&format!("\n{heading}"))
        .unwrap_or_else(|| panic!("no section {heading}"));
    let rest = &md[start + 1..];
    let level = heading.split(' ').next().unwrap();
    let end = rest[1..]
        .find(&format!("\n{level} "))
        .map_or(rest.len(), |i| i + 1);
    &rest[..end]
}

/// Every `](target)` link of `md` that is not a URL, resolved from `dir`.
fn local_links(md: &str, dir: &Path) -> Vec<std::path::PathBuf> {
    md.split("](")
        .skip(1)
        .filter_map(|s| s.split(')').next())
        .filter(|t| !t.contains("://") && !t.starts_with('#'))
        .map(|t| dir.join(t))
        .collect()
}

#[test]
fn the_checked_in_campaigns_are_in_the_report_with_every_bound_and_their_figures() {
    let root = repo_root();
    let out = tempfile::tempdir().unwrap();
    let md = report_with(
        &root.join("results/envelope"),
        &root.join("results/studies"),
        out.path(),
    );
    let envelope = section(&md, ENVELOPE_HEADING);
    for b in BOUNDS {
        assert!(envelope.contains(&format!("### {} ({})", b.title, b.unit)));
        for (c, o) in CONTROLLERS.iter().flat_map(|c| ORDERS.map(|o| (c, o))) {
            for case in 1..=5 {
                let row = format!("| {case} | {c} | {o} | ");
                assert!(
                    envelope.lines().any(|l| l.starts_with(&row)),
                    "no row {row} under {}",
                    b.title
                );
            }
        }
    }
    assert!(envelope.contains("--at "), "the bracketing runs' commands");
    assert!(envelope.contains("### Where the campaign ran"));
    let stability = section(envelope, "### Closed-loop stability, linearised");
    assert!(
        !stability.contains("`stability.md` is missing") && stability.lines().count() > 10,
        "the checked-in stability analysis is embedded:\n{stability}"
    );
    let links = local_links(envelope, out.path());
    assert!(
        links.iter().any(|l| l.ends_with("envelope.png")),
        "the figure is linked"
    );
    let studies = section(&md, STUDIES_HEADING);
    assert!(studies.contains("### Table 3 band"), "{studies}");
    let study_links = local_links(studies, out.path());
    assert!(!study_links.is_empty(), "the studies' figures are linked");
    for link in links.iter().chain(&study_links) {
        assert!(link.is_file(), "{} does not lead to a file", link.display());
    }
}

#[test]
fn every_checked_in_bound_is_bracketed_within_five_percent() {
    let root = repo_root();
    let campaigns = Campaigns::read(
        &root.join("results/envelope"),
        &root.join("results/studies"),
        &root.join("results"),
    );
    let envelope = campaigns.envelope.unwrap();
    for b in BOUNDS {
        for (c, o) in CONTROLLERS.iter().flat_map(|c| ORDERS.map(|o| (c, o))) {
            let read = envelope.bound(b.key, c, o).unwrap();
            let run = read
                .contents
                .as_ref()
                .unwrap_or_else(|e| panic!("{}: {e}", read.file));
            assert_eq!(run.cases.len(), 5, "{}", read.file);
            for s in &run.cases {
                let e = &s.envelope;
                let (p, f) = (e.largest_passing.unwrap(), e.smallest_failing.unwrap());
                assert!(
                    bracket_gap(p, f) < 0.05,
                    "{} case {}: {p} .. {f}",
                    read.file,
                    s.case
                );
                let passed = |v: f64| e.probes.iter().find(|x| x.value == v).map(|x| x.passed);
                assert_eq!(passed(p), Some(true), "{} case {}", read.file, s.case);
                assert_eq!(passed(f), Some(false), "{} case {}", read.file, s.case);
            }
        }
    }
}

#[test]
fn a_missing_or_corrupt_campaign_file_is_one_line_and_the_rest_is_written() {
    let root = repo_root();
    let campaign = tempfile::tempdir().unwrap();
    for entry in std::fs::read_dir(root.join("results/envelope")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "json") {
            std::fs::copy(&path, campaign.path().join(path.file_name().unwrap())).unwrap();
        }
    }
    let corrupt = bound_file("load", "PidController", "jacobi");
    std::fs::write(campaign.path().join(&corrupt), "[{\"case\": 1, \"algor").unwrap();
    let missing = bound_file("delay", "NeuroFuzzyController", "jacobi");
    std::fs::remove_file(campaign.path().join(&missing)).unwrap();
    let mislabelled = bound_file("moment", "PidController", "jacobi");
    let text = std::fs::read_to_string(root.join("results/envelope").join(&mislabelled)).unwrap();
    std::fs::write(
        campaign.path().join(&mislabelled),
        text.replacen("\"PidController\"", "\"NeuroFuzzyController\"", 1),
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let md = report_with(campaign.path(), &campaign.path().join("none"), out.path());
    let envelope = section(&md, ENVELOPE_HEADING);
    let line = |file: &str| {
        envelope
            .lines()
            .find(|l| l.starts_with(&format!("- `{file}` ")))
            .unwrap_or_else(|| panic!("no line for {file}:\n{envelope}"))
            .to_string()
    };
    assert!(
        line(&corrupt).contains("is not a campaign file of `cargo xtask envelope`"),
        "{}",
        line(&corrupt)
    );
    assert!(
        line(&missing).contains("is missing (run `cargo xtask envelope`)"),
        "{}",
        line(&missing)
    );
    assert!(
        line(&mislabelled).contains("its name says moment, PidController, jacobi"),
        "{}",
        line(&mislabelled)
    );
    assert!(envelope.contains("`FINDINGS.md` is missing (run `cargo xtask envelope`)"));
    assert!(envelope.contains(
        "`stability.md` is missing (run `cargo run --release -p fmu-controller --example \
         closed_loop_spectrum`)"
    ));
    assert!(envelope.contains("Figure missing"));
    // The files that were read are still tabled, the broken ones are not.
    assert!(envelope.contains("| 3 | NeuroFuzzyController | jacobi | "));
    let load = section(envelope, "### Largest extra L1 load");
    assert!(!load.contains("| PidController | jacobi |"), "{load}");
    let studies = section(&md, STUDIES_HEADING);
    assert!(
        studies.contains("is missing (run `cargo xtask study`)"),
        "{studies}"
    );
}

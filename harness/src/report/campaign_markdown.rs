//! The report's sections on the long campaigns: the robustness envelope (a table of every bound
//! per case × controller × exchange order with its bracketing runs' commands, the figure, the
//! pre-activation sweep, where the campaign ran) and the parameter studies.

use std::fmt::Write;

use super::campaign::{
    BOUNDS, BoundRun, CONTROLLERS, CaseSearch, ENVELOPE_FIGURE, EnvelopeCampaign, FINDINGS_FILE,
    ORDERS, PreactivationSweep, Read, STABILITY_FILE, StudiesSection, rebase_links,
};
use crate::envelope::Finding;

/// Heading of the envelope section.
pub const ENVELOPE_HEADING: &str = "## Robustness envelope";
/// Heading of the parameter studies section.
pub const STUDIES_HEADING: &str = "## Parameter studies";

/// Characters of a failing run's verdict shown in a table cell.
const DETAIL_CHARS: usize = 120;

/// Writes the envelope section; `None` when the campaign directory was not read.
pub fn envelope_section(o: &mut String, campaign: Option<&EnvelopeCampaign>) {
    let _ = writeln!(o, "{ENVELOPE_HEADING}\n");
    let Some(c) = campaign else {
        let _ = writeln!(
            o,
            "Not part of this report: the campaign's directory was not given (`spine-cosim \
             reproduce --envelope DIR`).\n"
        );
        return;
    };
    let _ = writeln!(
        o,
        "How far the controllers hold beyond the paper's one perturbation: every bound found by \
         bisection (`spine-cosim envelope`) for cases 1-5 with the neuro-fuzzy controller and the \
         PID beside it, on the FMUs' default physical parameters and exchange step, with both \
         exchange orders (Gauss-Seidel steps the plant first). Each bound is bracketed by a run \
         that holds and one that does not, their gap below 5 %; the commands below repeat them \
         (`--at`). The campaign is `cargo xtask envelope` (long, not part of `reproduce`); this \
         section reads its files in `{}`.\n",
        c.dir.display()
    );
    findings(o, c);
    if c.figure {
        let _ = writeln!(o, "![Robustness envelope]({}/{ENVELOPE_FIGURE})\n", c.link);
    } else {
        let _ = writeln!(
            o,
            "Figure missing: `{}` is not there (run `cargo xtask envelope`).\n",
            c.dir.join(ENVELOPE_FIGURE).display()
        );
    }
    for b in BOUNDS {
        let _ = writeln!(o, "### {} ({})\n", b.title, b.unit);
        let runs: Vec<&Read<BoundRun>> = CONTROLLERS
            .iter()
            .flat_map(|ctl| {
                ORDERS
                    .iter()
                    .filter_map(move |ord| c.bound(b.key, ctl, ord))
            })
            .collect();
        bound_table(o, &runs);
        problems(o, &runs);
        commands(o, &runs);
    }
    preactivation(o, c);
    stability(o, c);
    provenance(o, c);
}

fn findings(o: &mut String, c: &EnvelopeCampaign) {
    let _ = writeln!(o, "### What holds of the paper's untested claims\n");
    embedded(o, FINDINGS_FILE, c.findings.as_ref(), &c.link);
}

fn stability(o: &mut String, c: &EnvelopeCampaign) {
    let _ = writeln!(o, "### Closed-loop stability, linearised\n");
    embedded(o, STABILITY_FILE, c.stability.as_ref(), &c.link);
}

/// A Markdown file of the campaign as a subsection: its title dropped, its headings two levels
/// down (under the subsection's), its links rebased; or the line saying why it is not there.
fn embedded(o: &mut String, file: &str, text: Option<&Result<String, String>>, link: &str) {
    match text {
        Some(Ok(text)) => {
            let body = match text.split_once('\n') {
                Some((first, rest)) if first.starts_with("# ") => rest,
                _ => text.as_str(),
            };
            let _ = writeln!(o, "{}\n", demoted(&rebase_links(body.trim(), link)));
        }
        Some(Err(why)) => {
            let _ = writeln!(o, "`{file}` {why}.\n");
        }
        None => {
            let _ = writeln!(o, "`{file}` was not read.\n");
        }
    }
}

/// `markdown` with every heading outside code blocks two levels down (`## x` → `#### x`).
fn demoted(markdown: &str) -> String {
    let mut fenced = false;
    let lines: Vec<String> = markdown
        .lines()
        .map(|line| {
            if line.trim_start().starts_with("```") {
                fenced = !fenced;
            }
            if !fenced && line.starts_with('#') {
                format!("##{line}")
            } else {
                line.to_string()
            }
        })
        .collect();
    lines.join("\n")
}

fn escaped(text: &str) -> String {
    text.replace('|', "\\|")
}

fn shortened(text: &str, chars: usize) -> String {
    if text.chars().count() <= chars {
        text.to_string()
    } else {
        let mut s: String = text.chars().take(chars).collect();
        s.push('…');
        s
    }
}

/// A run's verdict line for a table cell: from where the plant says it became unstable, when it
/// did (the importer's and the FMU's wrapping before it say nothing more), shortened to `chars`.
fn verdict_cell(detail: &str, chars: usize) -> String {
    let from = detail.rfind("unstable at t = ").unwrap_or(0);
    escaped(&shortened(&detail[from..], chars))
}

fn finding_label(f: Finding) -> &'static str {
    match f {
        Finding::Bracketed => "bracketed",
        Finding::RunsExhausted => "runs used up before the bracket was narrow",
        Finding::UpperEndPasses => "the whole range holds",
        Finding::LowerEndFails => "nothing in the range holds",
    }
}

/// `v` to `digits` significant digits: positional from 1e-4 to 1e6, else in exponent form.
pub fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs().log10().floor() as i32;
    if (-4..6).contains(&magnitude) {
        let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.prec$e}", prec = digits - 1)
    }
}

/// The relative gap of a bracket, |fails − holds| / max(|holds|, |fails|).
pub fn bracket_gap(holds: f64, fails: f64) -> f64 {
    (fails - holds).abs() / holds.abs().max(fails.abs())
}

fn bound_table(o: &mut String, runs: &[&Read<BoundRun>]) {
    let loaded: Vec<&BoundRun> = runs
        .iter()
        .filter_map(|r| r.contents.as_ref().ok())
        .collect();
    if loaded.is_empty() {
        let _ = writeln!(o, "No campaign file of this bound could be read.\n");
        return;
    }
    let _ = writeln!(
        o,
        "| case | controller | order | holds | fails | gap | runs | the run that fails |\n\
         |---|---|---|---|---|---|---|---|"
    );
    for r in loaded {
        for s in &r.cases {
            let _ = writeln!(o, "{}", bound_row(r, s));
        }
    }
    let _ = writeln!(o);
}

fn bound_row(r: &BoundRun, s: &CaseSearch) -> String {
    let e = &s.envelope;
    let fmt = |v: Option<f64>| v.map_or("—".to_string(), |v| significant(v, 4));
    let gap = match (e.largest_passing, e.smallest_failing) {
        (Some(p), Some(f)) if e.finding == Finding::Bracketed => {
            format!("{:.1} %", 100.0 * bracket_gap(p, f))
        }
        _ => finding_label(e.finding).to_string(),
    };
    let failing = e
        .smallest_failing
        .and_then(|f| e.probes.iter().find(|p| p.value == f))
        .map_or(String::new(), |p| verdict_cell(&p.detail, DETAIL_CHARS));
    format!(
        "| {} | {} | {} | {} | {} | {} | {} | {} |",
        s.case,
        r.controller,
        s.algorithm,
        fmt(e.largest_passing),
        fmt(e.smallest_failing),
        gap,
        e.probes.len(),
        failing
    )
}

fn problems(o: &mut String, runs: &[&Read<BoundRun>]) {
    let mut any = false;
    for r in runs {
        if let Err(why) = &r.contents {
            let _ = writeln!(o, "- `{}` {why}.", r.file);
            any = true;
        }
    }
    if any {
        let _ = writeln!(o);
    }
}

/// The command of one run of a search: the file's command for one case, judging one value.
fn run_command(search_command: &str, case: u8, value: f64) -> String {
    let one = search_command
        .replace("--case 1,2,3,4,5", &format!("--case {case}"))
        .replace(" --json", "");
    format!("{one} --at {value:?}")
}

fn commands(o: &mut String, runs: &[&Read<BoundRun>]) {
    let loaded: Vec<&BoundRun> = runs
        .iter()
        .filter_map(|r| r.contents.as_ref().ok())
        .collect();
    if loaded.is_empty() {
        return;
    }
    let _ = writeln!(
        o,
        "The searches (each repeats the five cases' bisections):\n\n```"
    );
    for r in &loaded {
        let _ = writeln!(o, "{}", r.command);
    }
    let _ = writeln!(
        o,
        "```\n\n<details><summary>The bracketing runs, one command each</summary>\n\n```"
    );
    for r in &loaded {
        for s in &r.cases {
            for (value, verdict) in [
                (s.envelope.largest_passing, "holds"),
                (s.envelope.smallest_failing, "fails"),
            ] {
                if let Some(v) = value {
                    let _ = writeln!(o, "{}   # {verdict}", run_command(&r.command, s.case, v));
                }
            }
        }
    }
    let _ = writeln!(o, "```\n\n</details>\n");
}

fn preactivation(o: &mut String, c: &EnvelopeCampaign) {
    let _ = writeln!(
        o,
        "### Pre-activation: the transient against the initial activation\n\n\
         Every muscle starts at λ × its static-inverse activation (the parameters \
         `<muscle>.initial_activation` of each controller; λ = 0 is the paper's start), 20 s, \
         the default exchange step. Converged: |e| < 0.01 mm at 20 s, no co-activation.\n"
    );
    let sweeps: Vec<(&str, Option<&PreactivationSweep>)> = c
        .preactivation
        .iter()
        .zip(CONTROLLERS)
        .map(|(r, ctl)| (ctl, r.contents.as_ref().ok()))
        .collect();
    let present: Vec<(&str, &PreactivationSweep)> = sweeps
        .iter()
        .filter_map(|&(c, s)| s.map(|s| (c, s)))
        .collect();
    if !present.is_empty() {
        let mut head = String::from("| case | λ |");
        let mut rule = String::from("|---|---|");
        for (ctl, s) in &present {
            let _ = write!(
                head,
                " {ctl} ({}) | peak \\|e\\| (mm) | peak muscle force (N) |",
                s.order
            );
            rule.push_str("---|---|---|");
        }
        let _ = writeln!(o, "{head}\n{rule}");
        let mut keys: Vec<(u8, f64)> = present
            .iter()
            .flat_map(|(_, s)| s.runs.iter().map(|r| (r.case, r.lambda)))
            .collect();
        keys.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        keys.dedup();
        for (case, lambda) in keys {
            let mut row = format!("| {case} | {lambda} |");
            for (_, s) in &present {
                match s.runs.iter().find(|r| r.case == case && r.lambda == lambda) {
                    Some(r) => {
                        let verdict = if r.passed {
                            "converged".to_string()
                        } else {
                            format!("no: {}", verdict_cell(&r.detail, 80))
                        };
                        let n = |v: Option<f64>, p: usize| {
                            v.map_or("—".into(), |v| format!("{v:.p$}"))
                        };
                        let _ = write!(
                            row,
                            " {verdict} | {} | {} |",
                            n(r.peak_error_mm, 4),
                            n(r.peak_force_n, 1)
                        );
                    }
                    None => row.push_str(" — | | |"),
                }
            }
            let _ = writeln!(o, "{row}");
        }
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "<details><summary>The pre-activation runs, one command each</summary>\n\n```"
        );
        for (_, s) in &present {
            for r in &s.runs {
                let _ = writeln!(o, "{}", r.command);
            }
        }
        let _ = writeln!(o, "```\n\n</details>\n");
    }
    for r in &c.preactivation {
        if let Err(why) = &r.contents {
            let _ = writeln!(o, "- `{}` {why}.", r.file);
        }
    }
    if c.preactivation.iter().any(|r| r.contents.is_err()) {
        let _ = writeln!(o);
    }
}

fn provenance(o: &mut String, c: &EnvelopeCampaign) {
    let _ = writeln!(
        o,
        "### Where the campaign ran\n\n\
         | file | commit | tree clean | wall (s) | finished (UTC) | FMUs (SHA-256, first 12) |\n\
         |---|---|---|---|---|---|"
    );
    let mut total = std::collections::BTreeMap::<String, f64>::new();
    let rows = c
        .bounds
        .iter()
        .filter_map(|r| {
            r.contents
                .as_ref()
                .ok()
                .map(|b| (&r.file, &b.order, &b.provenance))
        })
        .chain(c.preactivation.iter().filter_map(|r| {
            r.contents
                .as_ref()
                .ok()
                .map(|s| (&r.file, &s.order, &s.provenance))
        }));
    let mut notes: Vec<(String, Vec<String>)> = Vec::new();
    for (file, order, p) in rows {
        *total.entry(order.clone()).or_default() += p.wall_s;
        let fmus: Vec<String> = p
            .fmus
            .iter()
            .map(|(name, sha)| format!("{name} {}", &sha[..sha.len().min(12)]))
            .collect();
        let _ = writeln!(
            o,
            "| {file} | {} | {} | {:.0} | {} | {} |",
            &p.commit[..p.commit.len().min(10)],
            match p.tree_clean {
                Some(true) => "yes",
                Some(false) => "no",
                None => "not recorded",
            },
            p.wall_s,
            p.finished,
            fmus.join(", ")
        );
        if let Some(n) = &p.note {
            match notes.iter_mut().find(|(text, _)| text == n) {
                Some((_, files)) => files.push(file.clone()),
                None => notes.push((n.clone(), vec![file.clone()])),
            }
        }
    }
    let _ = writeln!(o);
    for (order, s) in &total {
        let _ = writeln!(
            o,
            "- Wall time of the {order} files: {:.0} s ({:.1} min).",
            s,
            s / 60.0
        );
    }
    for (note, files) in notes {
        let files: Vec<String> = files.iter().map(|f| format!("`{f}`")).collect();
        let _ = writeln!(o, "- {}: {note}.", files.join(", "));
    }
    let _ = writeln!(o);
}

/// Writes the parameter studies section; `None` when the studies' directory was not read.
pub fn studies_section(o: &mut String, studies: Option<&StudiesSection>) {
    let _ = writeln!(o, "{STUDIES_HEADING}\n");
    let Some(s) = studies else {
        let _ = writeln!(
            o,
            "Not part of this report: the studies' directory was not given (`spine-cosim \
             reproduce --studies DIR`).\n"
        );
        return;
    };
    match &s.markdown {
        Some(Ok(text)) => {
            let body = match text.split_once('\n') {
                Some((first, rest)) if first.starts_with("## ") => rest,
                _ => text.as_str(),
            };
            let _ = writeln!(
                o,
                "The shipped studies of `cargo xtask study` (long, not part of `reproduce`), \
                 as their own section in `{}` says.\n\n{}\n",
                s.dir.join(super::campaign::STUDIES_SECTION_FILE).display(),
                body.trim()
            );
        }
        Some(Err(why)) => {
            let _ = writeln!(
                o,
                "`{}` {why}.\n",
                s.dir.join(super::campaign::STUDIES_SECTION_FILE).display()
            );
        }
        None => {
            let _ = writeln!(o, "The studies' section was not read.\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_search_command_becomes_one_run() {
        let c = "spine-cosim envelope --controller dist/PidController.fmu --case 1,2,3,4,5 \
                 --algorithm jacobi --json --vary step --from 1e-5 --to 1e-3";
        assert_eq!(
            run_command(c, 3, 2.5e-4),
            "spine-cosim envelope --controller dist/PidController.fmu --case 3 --algorithm \
             jacobi --vary step --from 1e-5 --to 1e-3 --at 0.00025"
        );
    }

    #[test]
    fn bounds_keep_four_significant_digits() {
        assert_eq!(significant(0.0002943, 4), "0.0002943");
        assert_eq!(significant(620.8243607, 4), "620.8");
        assert_eq!(significant(12409.3776, 4), "12409");
        assert_eq!(significant(0.1219, 4), "0.1219");
        assert_eq!(significant(2.0e-6, 4), "2.000e-6");
    }

    #[test]
    fn an_unstable_run_is_told_from_where_the_plant_says_so() {
        let d = "run stopped: plant stopped the run at t = 1.1596 s with fmi2Discard: fmi2DoStep: the \
                 spine became unstable, the simulation must stop: unstable at t = 1.1597 s: node L4";
        assert_eq!(verdict_cell(d, 80), "unstable at t = 1.1597 s: node L4");
        assert_eq!(verdict_cell("peak |e| 2.5 mm", 80), "peak \\|e\\| 2.5 mm");
    }

    #[test]
    fn embedded_headings_go_two_levels_down_outside_code() {
        let md = "## The map\ntext\n```\n# a shell comment\n```\n### Detail";
        assert_eq!(
            demoted(md),
            "#### The map\ntext\n```\n# a shell comment\n```\n##### Detail"
        );
    }

    #[test]
    fn the_gap_is_relative_to_the_larger_end() {
        assert!((bracket_gap(0.1219, 0.1186) - 0.0033 / 0.1219).abs() < 1e-12);
        assert!((bracket_gap(620.0, 640.0) - 20.0 / 640.0).abs() < 1e-12);
    }
}

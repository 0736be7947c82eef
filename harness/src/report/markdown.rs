//! `report.md`: our numbers beside the paper's, the differences, each claim checked, the figures
//! and the modelling decisions.

use std::fmt::Write;

use super::campaign_markdown;
use super::data::{
    CASES, ControllerKind, MUSCLES, NODES, Reproduction, SEGMENTS, SteadyState, Variation,
};
use super::figures::{FIGURES, FigureKind, FigureOutcome};
use super::reference as paper;
use super::stats::rmse;
use super::verdict::{Verdict, level_forces, sweep_fits};

/// Headings of the report's sections, in order; tests check that each is present.
pub const SECTIONS: [&str; 17] = [
    "## Verdicts",
    "## Table 3: segment loads",
    "## Muscle-force differences: RMSE and sums",
    "## Muscle forces per case (Fig. 4)",
    "## Time histories of case 1 (Fig. 3)",
    "## Follower-load angle (Fig. 5)",
    "## Load sweep (Fig. 6)",
    "## Perturbation (Fig. 7)",
    "## Uncontrolled runs",
    "## Physical dynamics: vertebra mass × exchange step",
    "## Stability eigenvalues",
    "## Mesh refinement and passive force (case 3)",
    super::campaign_markdown::ENVELOPE_HEADING,
    super::campaign_markdown::STUDIES_HEADING,
    "## Why ours differ from the paper",
    "## Modelling decisions",
    "## Provenance",
];

/// "—" for a missing number, else the number with `prec` decimals.
fn num(v: Option<f64>, prec: usize) -> String {
    match v {
        Some(x) if x.is_finite() => {
            let s = format!("{x:.prec$}");
            // "-0.0" reads as a sign that is not there.
            if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
                s[1..].to_string()
            } else {
                s
            }
        }
        Some(x) => format!("{x}"),
        None => "—".into(),
    }
}

/// Signed difference a − b with `prec` decimals and an explicit sign, or "—".
fn diff(a: Option<f64>, b: Option<f64>, prec: usize) -> String {
    match (a, b) {
        (Some(a), Some(b)) => format!("{:+.prec$}", a - b),
        _ => "—".into(),
    }
}

fn figure_line(out: &mut String, figures: &[FigureOutcome], kind: FigureKind) {
    let Some(spec) = FIGURES.iter().find(|f| f.kind == kind) else {
        return;
    };
    match figures
        .iter()
        .find(|f| f.spec.kind == kind)
        .map(|f| &f.result)
    {
        Some(Ok(())) => {
            let _ = writeln!(
                out,
                "![{}]({})\n\n*{}*\n",
                spec.caption, spec.file, spec.caption
            );
        }
        Some(Err(e)) => {
            let _ = writeln!(out, "*Figure `{}` not drawn: {e}.*\n", spec.file);
        }
        None => {
            let _ = writeln!(out, "*Figure `{}` not rendered.*\n", spec.file);
        }
    }
}

fn nf(rep: &Reproduction, case: u8) -> Option<&SteadyState> {
    rep.controlled_run(case, ControllerKind::NeuroFuzzy)
        .map(|r| &r.steady)
}
fn pid(rep: &Reproduction, case: u8) -> Option<&SteadyState> {
    rep.controlled_run(case, ControllerKind::Pid)
        .map(|r| &r.steady)
}
fn si(rep: &Reproduction, case: u8) -> Option<&SteadyState> {
    rep.statics_case(case)
        .and_then(|s| s.static_inverse.as_ref().ok())
}
fn fl(rep: &Reproduction, case: u8) -> Option<&SteadyState> {
    rep.statics_case(case)
        .and_then(|s| s.follower_load.as_ref().ok())
}

/// Writes the whole report as Markdown. `figures` says which PNGs were written (they are
/// embedded by relative file name).
pub fn render(rep: &Reproduction, verdicts: &[Verdict], figures: &[FigureOutcome]) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "# Reproduction of Sharifzadeh-Kermani et al. (2020)\n\n\
         Control-based FE model of the lumbar spine in the frontal plane with ten Hill muscles, each \
         driven by a neuro-fuzzy controller, run as FMI 2.0 co-simulation FMUs. Our numbers are set \
         beside the paper's published ones (its Table 3, RMSEs and sums, claims), with the \
         differences. Nothing is tuned to the paper's numbers; where ours differ, the section \
         \"Why ours differ from the paper\" gives the known reasons. Units: mm, N, s, deg.\n"
    );
    verdicts_section(&mut o, verdicts);
    table3_section(&mut o, rep);
    rmse_section(&mut o, rep);
    forces_section(&mut o, rep, figures);
    histories_section(&mut o, rep, figures);
    angle_section(&mut o, rep, figures);
    sweep_section(&mut o, rep, figures);
    perturbation_section(&mut o, rep, figures);
    uncontrolled_section(&mut o, rep, figures);
    dynamics_section(&mut o, rep);
    stability_section(&mut o, rep);
    variations_section(&mut o, rep);
    campaign_markdown::envelope_section(&mut o, rep.campaigns.envelope.as_ref());
    campaign_markdown::studies_section(&mut o, rep.campaigns.studies.as_ref());
    reasons_section(&mut o);
    decisions_section(&mut o, rep);
    provenance_section(&mut o, rep);
    o
}

fn verdicts_section(o: &mut String, verdicts: &[Verdict]) {
    let _ = writeln!(o, "{}\n", SECTIONS[0]);
    let pass = verdicts
        .iter()
        .filter(|v| v.status == super::verdict::Status::Pass)
        .count();
    let _ = writeln!(
        o,
        "{pass} of {} claims of the paper hold in our numbers.\n",
        verdicts.len()
    );
    for v in verdicts {
        let _ = writeln!(
            o,
            "- **{}** — {}: {} *(paper: {})*",
            v.status.as_str(),
            v.statement,
            v.measured,
            v.source
        );
        for d in &v.details {
            let _ = writeln!(o, "  - {d}");
        }
    }
    o.push('\n');
}

fn table3_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[1]);
    let _ = writeln!(
        o,
        "Shear (+ toward the right, +Z; the paper prints negative = toward the left, the same \
         convention) and compression at each segment. *Paper control* and *Patwardhan equilibrium* are \
         the published columns of the paper's Table 3 ({}). *Ours control* is the \
         NeuroFuzzyController at the stop time, *static inverse* the plant's exact static state \
         holding every node at its target (which the controlled steady state must equal), *follower \
         load* our closed-form follower-load equilibrium on the published geometry. Δ columns: ours − \
         paper (Δ control and Δ static inverse against the paper's control column, Δ equilibrium \
         against Patwardhan's).\n",
        paper::TABLE3_SOURCE
    );
    for case in CASES {
        let t3 = paper::table3(case);
        let (c, s, f) = (nf(rep, case), si(rep, case), fl(rep, case));
        let _ = writeln!(o, "### Case {case}\n");
        if t3.is_none() {
            let _ = writeln!(o, "The paper's Table 3 has no case 1; ours only.\n");
        }
        let _ = writeln!(
            o,
            "| load | segment | paper control | ours control | Δ control | ours static inverse | \
             Δ static inverse | Patwardhan equilibrium | ours follower load | Δ equilibrium |\n\
             |---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for (kind, prec) in [("shear", 1), ("compression", 0)] {
            for (i, seg) in SEGMENTS.iter().enumerate() {
                let pick = |x: &SteadyState| {
                    if kind == "shear" {
                        x.shear_n[i]
                    } else {
                        x.compression_n[i]
                    }
                };
                let pc = t3.map(|t| {
                    if kind == "shear" {
                        t.control.shear_n[i]
                    } else {
                        t.control.compression_n[i]
                    }
                });
                let pe = t3.map(|t| {
                    if kind == "shear" {
                        t.equilibrium.shear_n[i]
                    } else {
                        t.equilibrium.compression_n[i]
                    }
                });
                let oc = c.map(pick);
                let of = f.map(pick);
                let _ = writeln!(
                    o,
                    "| {kind} | {seg} | {} | {} | {} | {} | {} | {} | {} | {} |",
                    num(pc, prec),
                    num(oc, 1),
                    diff(oc, pc, 1),
                    num(s.map(pick), 1),
                    diff(s.map(pick), pc, 1),
                    num(pe, prec),
                    num(of, 1),
                    diff(of, pe, 1),
                );
            }
        }
        for (label, ours) in [("our control", c), ("our static inverse", s)] {
            let (Some(t), Some(x)) = (t3, ours) else {
                continue;
            };
            let worst = (0..5)
                .map(|i| (x.compression_n[i] - t.control.compression_n[i], i))
                .max_by(|a, b| a.0.abs().total_cmp(&b.0.abs()));
            if let Some((d, i)) = worst {
                let _ = writeln!(
                    o,
                    "\nLargest compression difference of {label} from the paper's control column: \
                     {d:+.1} N at {} ({:+.1} %).",
                    SEGMENTS[i],
                    100.0 * d / t.control.compression_n[i]
                );
            }
        }
        o.push('\n');
    }
}

fn rmse_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[2]);
    let _ = writeln!(
        o,
        "The paper compares its control-based muscle forces with Patwardhan's equilibrium-based ones. \
         Patwardhan's forces are published only as bars (Fig. 4), so our analogue compares our \
         controlled forces with our own follower-load equilibrium. RMSE over the ten muscles; sums \
         and L5-S1 differences are equilibrium − control (positive: control smaller), as the paper \
         states them. Last column: how far our controlled forces are from the static inverse.\n\n\
         | case | RMSE paper (N) | RMSE ours (N) | Σ forces diff paper (N) | Σ forces diff ours (N) | \
         L5-S1 compression diff paper (N) | L5-S1 compression diff ours (N) | max \\|control − static inverse\\| (N) |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|"
    );
    for case in CASES {
        let k = usize::from(case) - 1;
        let (c, f, s) = (nf(rep, case), fl(rep, case), si(rep, case));
        let r = match (c, f) {
            (Some(c), Some(f)) => rmse(&c.muscle_force_n, &f.muscle_force_n),
            _ => None,
        };
        let sums = match (c, f) {
            (Some(c), Some(f)) => Some(f.force_sum_n() - c.force_sum_n()),
            _ => None,
        };
        let l5 = match (c, f) {
            (Some(c), Some(f)) => Some(f.compression_n[4] - c.compression_n[4]),
            _ => None,
        };
        let cs = match (c, s) {
            (Some(c), Some(s)) => Some(
                c.muscle_force_n
                    .iter()
                    .zip(&s.muscle_force_n)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max),
            ),
            _ => None,
        };
        let _ = writeln!(
            o,
            "| {case} | {:.0} | {} | {:.0} | {} | {:.0} | {} | {} |",
            paper::MUSCLE_FORCE_RMSE_N[k],
            num(r, 1),
            paper::MUSCLE_FORCE_SUM_DIFFERENCE_N[k],
            num(sums, 1),
            paper::L5S1_COMPRESSION_DIFFERENCE_N[k],
            num(l5, 1),
            num(cs, 2),
        );
    }
    let _ = writeln!(
        o,
        "\nSources: {}; {}; {}.\n",
        paper::MUSCLE_FORCE_RMSE_SOURCE,
        paper::MUSCLE_FORCE_SUM_DIFFERENCE_SOURCE,
        paper::L5S1_COMPRESSION_DIFFERENCE_SOURCE
    );
}

fn forces_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[3]);
    let _ = writeln!(
        o,
        "Steady muscle forces (N) and activations. NF = NeuroFuzzyController, PID = PidController, \
         both at the stop time.\n"
    );
    for case in CASES {
        let _ = writeln!(
            o,
            "### Case {case}\n\n| muscle | NF force | NF activation | PID force | static inverse force | \
             static inverse activation | follower-load force |\n|---|---:|---:|---:|---:|---:|---:|"
        );
        let (c, p, s, f) = (nf(rep, case), pid(rep, case), si(rep, case), fl(rep, case));
        for (m, name) in MUSCLES.iter().enumerate() {
            let _ = writeln!(
                o,
                "| {name} | {} | {} | {} | {} | {} | {} |",
                num(c.map(|x| x.muscle_force_n[m]), 1),
                num(c.map(|x| x.activation[m]), 4),
                num(p.map(|x| x.muscle_force_n[m]), 1),
                num(s.map(|x| x.muscle_force_n[m]), 1),
                num(s.map(|x| x.activation[m]), 4),
                num(f.map(|x| x.muscle_force_n[m]), 1),
            );
        }
        let _ = writeln!(
            o,
            "| **sum** | {} | | {} | {} | | {} |\n",
            num(c.map(SteadyState::force_sum_n), 1),
            num(p.map(SteadyState::force_sum_n), 1),
            num(s.map(SteadyState::force_sum_n), 1),
            num(f.map(SteadyState::force_sum_n), 1),
        );
        for kind in [ControllerKind::NeuroFuzzy, ControllerKind::Pid] {
            if let Some(fail) = rep.controlled_failure(case, kind) {
                let _ = writeln!(o, "{} run of case {case} failed {fail}.\n", kind.label());
            }
        }
    }
    figure_line(o, figures, FigureKind::Fig4Forces);
}

fn histories_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[4]);
    figure_line(o, figures, FigureKind::Fig3Transient);
    figure_line(o, figures, FigureKind::Fig3Full);
    let _ = writeln!(
        o,
        "Convergence of every controlled run: |e| is the largest over the five nodes; *converged* is \
         the time after which it stays below the paper's 0.2 mm.\n\n\
         | case | controller | stop (s) | max \\|e\\| at stop (mm) | peak \\|e\\| (mm) | converged (s) |\n\
         |---|---|---:|---:|---:|---:|"
    );
    for case in CASES {
        for kind in [ControllerKind::NeuroFuzzy, ControllerKind::Pid] {
            match rep.controlled_run(case, kind) {
                Some(r) => {
                    let _ = writeln!(
                        o,
                        "| {case} | {} | {:.1} | {:.4} | {:.3} | {} |",
                        kind.label(),
                        r.stop_time_s,
                        r.max_abs_error_mm,
                        r.peak_abs_error_mm,
                        if r.peak_abs_error_mm < paper::STEADY_ERROR_LIMIT_MM {
                            "never above 0.2 mm".to_string()
                        } else {
                            r.time_to_converge_s
                                .map_or("never".into(), |t| format!("{t:.2}"))
                        },
                    );
                }
                None => {
                    let why = rep
                        .controlled_failure(case, kind)
                        .map_or("not run".to_string(), |f| format!("failed {f}"));
                    let _ = writeln!(o, "| {case} | {} | — | — | — | {why} |", kind.label());
                }
            }
        }
    }
    o.push('\n');
}

fn angle_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[5]);
    figure_line(o, figures, FigureKind::Fig5FollowerAngle);
    let _ = writeln!(
        o,
        "Angle (deg) between the segment's resultant and its chord, NeuroFuzzyController steady \
         state (static inverse in brackets).\n"
    );
    let _ = write!(o, "| case |");
    for s in SEGMENTS {
        let _ = write!(o, " {s} |");
    }
    let _ = writeln!(o, "\n|---|---:|---:|---:|---:|---:|");
    for case in CASES {
        let _ = write!(o, "| {case} |");
        for i in 0..5 {
            let _ = write!(
                o,
                " {} ({}) |",
                num(nf(rep, case).map(|s| s.follower_angle_deg[i]), 2),
                num(si(rep, case).map(|s| s.follower_angle_deg[i]), 2)
            );
        }
        o.push('\n');
    }
    o.push('\n');
}

fn sweep_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[6]);
    figure_line(o, figures, FigureKind::Fig6Sweep);
    let Some(sweep) = rep.sweep.as_ref().filter(|s| !s.points.is_empty()) else {
        let _ = writeln!(o, "The load sweep was not run.\n");
        return;
    };
    let ctrl = sweep.controller.map_or("unknown controller", |k| k.label());
    let _ = writeln!(
        o,
        "Case {} with P at L1 varied ({ctrl}). Least-squares line per muscle; muscles whose force never \
         exceeds {} N are listed as inactive.\n\n| muscle | active | slope (N/N) | intercept (N) | R² |\n\
         |---|---|---:|---:|---:|",
        sweep.case,
        super::verdict::SWEEP_ACTIVE_FORCE_N
    );
    for f in sweep_fits(&sweep.points) {
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} |",
            f.muscle,
            if f.active { "yes" } else { "no" },
            num(f.fit.map(|x| x.slope), 4),
            num(f.fit.map(|x| x.intercept), 2),
            if f.active {
                num(f.fit.map(|x| x.r_squared), 5)
            } else {
                "—".into()
            },
        );
    }
    let _ = writeln!(
        o,
        "\n| P at L1 (N) | max \\|e\\| (mm) | sum of forces (N) | L5-S1 compression (N) |\n|---:|---:|---:|---:|"
    );
    for p in &sweep.points {
        match &p.steady {
            Ok(s) => {
                let _ = writeln!(
                    o,
                    "| {:.0} | {} | {:.1} | {:.1} |",
                    p.load_l1_n,
                    num(p.max_abs_error_mm, 4),
                    s.force_sum_n(),
                    s.compression_n[4]
                );
            }
            Err(f) => {
                let _ = writeln!(o, "| {:.0} | failed {f} | — | — |", p.load_l1_n);
            }
        }
    }
    o.push('\n');
}

fn perturbation_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[7]);
    figure_line(o, figures, FigureKind::Fig7Perturbation);
    match &rep.perturbation {
        None => {
            let _ = writeln!(o, "The perturbation was not run.\n");
        }
        Some(Err(f)) => {
            let _ = writeln!(o, "The perturbation run failed {f}.\n");
        }
        Some(Ok(p)) => {
            let peak = |m: usize| {
                let t = &p.history.time_s;
                let f = &p.history.muscle_force_n[m];
                let during =
                    (0..t.len()).filter(|&i| t[i] >= p.start_s && t[i] <= p.start_s + p.duration_s);
                during.map(|i| f[i]).fold(f64::NAN, f64::max)
            };
            let before = |m: usize| {
                let t = &p.history.time_s;
                (0..t.len())
                    .rev()
                    .find(|&i| t[i] < p.start_s)
                    .map(|i| p.history.muscle_force_n[m][i])
            };
            let _ = writeln!(
                o,
                "+{:.0} N at L1 from {:.2} s to {:.2} s. Max |e| from the perturbation on: {:.3} mm (the \
                 paper's bound: 2 mm); |e| at the end: {:.4} mm.\n\n| muscle | force before (N) | peak \
                 during (N) |\n|---|---:|---:|",
                p.extra_load_n,
                p.start_s,
                p.start_s + p.duration_s,
                p.max_abs_error_mm,
                p.final_abs_error_mm
            );
            for (m, name) in MUSCLES.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "| {name} | {} | {} |",
                    num(before(m), 1),
                    num(Some(peak(m)), 1)
                );
            }
            o.push('\n');
        }
    }
}

fn uncontrolled_section(o: &mut String, rep: &Reproduction, figures: &[FigureOutcome]) {
    let _ = writeln!(o, "{}\n", SECTIONS[8]);
    figure_line(o, figures, FigureKind::Uncontrolled);
    let _ = writeln!(
        o,
        "Cases 3, 4 and 5 have the same loads and differ only in the muscle origin distance D, which \
         does nothing without muscle force: their uncontrolled runs coincide.\n"
    );
    let _ = writeln!(
        o,
        "| case | outcome | time (s) | node | deflection (mm) |\n|---|---|---:|---|---:|"
    );
    for case in CASES {
        match rep.uncontrolled_run(case) {
            None => {
                let _ = writeln!(o, "| {case} | not run | — | — | — |");
            }
            Some(u) => match &u.instability {
                Some(i) => {
                    let _ = writeln!(
                        o,
                        "| {case} | unstable | {:.3} | {} | {:.1} |",
                        i.time_s, i.node, i.deflection_mm
                    );
                }
                None => {
                    let _ = writeln!(
                        o,
                        "| {case} | stable to the stop time | {:.2} | — | — |",
                        u.end_time_s
                    );
                }
            },
        }
    }
    o.push('\n');
}

fn dynamics_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[9]);
    let Some(study) = &rep.dynamics else {
        let _ = writeln!(
            o,
            "The vertebra mass × exchange step study is left out of this reproduction \
             (`spine-cosim reproduce` without `--skip-mass-step-study` includes it).\n"
        );
        return;
    };
    let limit = study.criteria.error_limit_mm;
    let _ = writeln!(
        o,
        "Case {} with the NeuroFuzzyController, {} order, at each vertebra (trunk-slice) mass and \
         exchange step: the loop settles for {:.0} s, then +{:.0} N at L1 for {:.1} s (Fig. 7). \
         *Converged*: the run reaches {:.0} s with max |e| < {limit} mm and no level co-activated \
         (weaker-side activation ≤ {}). The carried mass |P|/g (64.7 kg at L1 in case 1) comes on top \
         of the vertebra mass; the other plant parameters are the FMU's defaults unless the \
         configuration names them. Figures from rows 1 ms apart.\n",
        study.case,
        study.algorithm,
        study.settle_s,
        paper::PERTURBATION_LOAD_N,
        paper::PERTURBATION_DURATION_S,
        study.settle_s,
        study.criteria.coactivation_threshold,
    );
    let _ = writeln!(
        o,
        "| vertebra mass | largest converged step of the grid (ms) | first step above it that fails (ms) | \
         set over the defaults |\n|---|---:|---:|---|"
    );
    for c in &study.configurations {
        let best = c.largest_converged_step_s();
        let fail = c
            .cells
            .iter()
            .filter(|x| best.is_none_or(|b| x.step_s > b))
            .find(|x| !x.figures.as_ref().is_ok_and(|f| f.converged))
            .map(|x| x.step_s);
        let overrides: Vec<String> = c
            .configuration
            .plant_overrides
            .iter()
            .map(|(k, v)| format!("`{k}` = {v}"))
            .collect();
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} |",
            c.configuration.label,
            best.map_or_else(
                || format!("none ≥ {}", num(c.cells.first().map(|x| x.step_s * 1e3), 3)),
                |b| num(Some(b * 1e3), 3)
            ),
            num(fail.map(|f| f * 1e3), 3),
            overrides.join(", ")
        );
    }
    let _ = writeln!(
        o,
        "\n| vertebra mass | step (ms) | converged | max \\|e\\| at {:.0} s (mm) | peak \\|e\\| (mm) | \\|e\\| < {limit} mm from (s) | \
         peak muscle force (N) | perturbation peak \\|e\\| (mm) | perturbation held (< {} mm) |\n\
         |---|---:|---|---:|---:|---:|---:|---:|---|",
        study.settle_s,
        paper::PERTURBATION_ERROR_LIMIT_MM
    );
    let mut failed_claims = Vec::new();
    for c in &study.configurations {
        for x in &c.cells {
            let ms = num(Some(x.step_s * 1e3), 3);
            match &x.figures {
                Err(f) => {
                    let _ = writeln!(
                        o,
                        "| {} | {ms} | could not be set up: {f} | — | — | — | — | — | — |",
                        c.configuration.label
                    );
                }
                Ok(f) => {
                    let conv = match (&f.stopped, f.converged) {
                        (_, true) => "yes".to_string(),
                        (Some(st), false) if st.time_s.is_none_or(|t| t < study.settle_s) => {
                            format!("no: unstable at {} s", num(st.time_s, 3))
                        }
                        (_, false) => "no".to_string(),
                    };
                    if f.converged && !f.perturbation_held {
                        failed_claims.push(format!("{} at {ms} ms", c.configuration.label));
                    }
                    let _ = writeln!(
                        o,
                        "| {} | {ms} | {conv} | {} | {} | {} | {} | {} | {} |",
                        c.configuration.label,
                        num(Some(f.final_abs_error_mm), 4),
                        num(Some(f.peak_abs_error_mm), 4),
                        num(f.time_below_limit_s, 2),
                        num(Some(f.peak_muscle_force_n), 1),
                        num(f.perturbation_peak_abs_error_mm, 4),
                        if f.perturbation_held { "yes" } else { "no" }
                    );
                }
            }
        }
    }
    if failed_claims.is_empty() {
        let _ = writeln!(
            o,
            "\nWherever the loop converged, the perturbation was rejected within the paper's bound.\n"
        );
    } else {
        let _ = writeln!(
            o,
            "\nThe paper's perturbation claim fails with the loop converged at: {}.\n",
            failed_claims.join(", ")
        );
    }
}

fn stability_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[10]);
    let _ = writeln!(
        o,
        "Eigenvalues of the symmetric part of the tangent stiffness at the static-inverse state with \
         the activations frozen (mixed units: N/mm for translations, N·mm/rad for rotations). A \
         negative eigenvalue means the posture is not stable without feedback: the model spec \
         expects it to be stable only in closed loop.\n\n\
         | case | negative | three smallest | largest |\n|---|---:|---|---:|"
    );
    let mut full = String::new();
    for case in CASES {
        match rep.statics_case(case).map(|s| &s.stability) {
            Some(Ok(st)) => {
                let small: Vec<String> = st
                    .eigenvalues
                    .iter()
                    .take(3)
                    .map(|v| format!("{v:.4e}"))
                    .collect();
                let _ = writeln!(
                    o,
                    "| {case} | {} | {} | {} |",
                    st.negative_count,
                    small.join(", "),
                    st.eigenvalues
                        .last()
                        .map_or("—".into(), |v| format!("{v:.4e}"))
                );
                let all: Vec<String> = st.eigenvalues.iter().map(|v| format!("{v:.6e}")).collect();
                let _ = writeln!(full, "- case {case}: {}", all.join(", "));
            }
            Some(Err(f)) => {
                let _ = writeln!(o, "| {case} | failed {f} | — | — |");
            }
            None => {
                let _ = writeln!(o, "| {case} | not run | — | — |");
            }
        }
    }
    if !full.is_empty() {
        let _ = writeln!(
            o,
            "\n<details><summary>All eigenvalues</summary>\n\n{full}\n</details>"
        );
    }
    o.push('\n');
}

fn variation_table(o: &mut String, title: &str, rows: &[Variation]) {
    let _ = writeln!(o, "### {title}\n");
    if rows.is_empty() {
        let _ = writeln!(o, "Not run.\n");
        return;
    }
    let base = rows
        .iter()
        .find(|r| r.is_default)
        .and_then(|r| r.steady.as_ref().ok());
    let _ = writeln!(
        o,
        "Per-level force (the larger of each pair; passive force included when on) and L5-S1 \
         compression; Δ against the default.\n\n| {} | source | L1 (N) | L2 (N) | L3 (N) | L4 (N) | L5 (N) | sum (N) | L5-S1 \
         compression (N) | Δ sum (N) | Δ L5-S1 (N) |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        rows[0].parameter
    );
    for r in rows {
        let value = if r.is_default {
            format!("{} (default)", r.value)
        } else {
            r.value.clone()
        };
        match &r.steady {
            Ok(s) => {
                let f = level_forces(s);
                let _ = writeln!(
                    o,
                    "| {value} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} | {} |",
                    r.source.as_str(),
                    f[0],
                    f[1],
                    f[2],
                    f[3],
                    f[4],
                    s.force_sum_n(),
                    s.compression_n[4],
                    diff(Some(s.force_sum_n()), base.map(SteadyState::force_sum_n), 3),
                    diff(
                        Some(s.compression_n[4]),
                        base.map(|b| b.compression_n[4]),
                        3
                    ),
                );
            }
            Err(f) => {
                let _ = writeln!(
                    o,
                    "| {value} | {} | failed {f} | | | | | | | | |",
                    r.source.as_str()
                );
            }
        }
    }
    o.push('\n');
}

fn variations_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[11]);
    variation_table(o, "Elements per segment", &rep.mesh_refinement);
    variation_table(o, "Passive muscle force (Eq. 4)", &rep.passive);
}

fn reasons_section(o: &mut String) {
    let _ = writeln!(
        o,
        "{}\n\n\
         Known reasons, from the model spec (nothing here is fitted to the paper):\n\n\
         - **The steady state is fixed by statics.** With e = ė = 0 at all five nodes and one muscle \
         per level, the five active forces are the plant's static inverse, whatever the controller's \
         tuning. The paper's controller stopped at up to 0.2 mm of error, not at zero, so its forces \
         and shears carry that residual.\n\
         - **Shear is very sensitive to residual position error**, of the order of 1 kN per mm: the \
         paper's 26 N shear at L3-L4 in case 2 is what a fraction of a millimetre of residual error \
         gives. At the exact static inverse, shear is a few newtons at most and the follower-load \
         angle well under 1°.\n\
         - **Patwardhan's geometry must have differed.** The follower-load equilibrium on the \
         published geometry does not reproduce Patwardhan's own Table 3 (L1-L2 compression 158 vs \
         175 N in case 3, 228 vs 423 N in case 4), so his column is reference data, not a target.\n\
         - **The paper's beam and dynamics are not fully specified.** LS-DYNA's Hughes-Liu beam with \
         an unstated density and the paper's quasi-static premise are replaced by a corotational \
         Timoshenko beam with lumped masses, Rayleigh damping and an implicit integrator (values \
         below). These decide the transient (Figs. 3 and 7), not the steady state.\n\
         - **The controller's internals are unpublished.** The fuzzy network (memberships, \
         normalisation, learning rate) is our design; it decides how fast and whether the runs \
         converge, not where they converge to.\n\
         - **Passive force.** With l0 = the initial length, the paper's Eq. 4 puts some 40 N in every \
         muscle at rest (~290 N more compression at L5-S1), which Table 3 does not show; it is off by \
         default, and the section above shows what it changes.\n",
        SECTIONS[14]
    );
}

fn decisions_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[15]);
    if rep.decisions.is_empty() {
        let _ = writeln!(o, "No parameter values were recorded.\n");
        return;
    }
    let _ = writeln!(
        o,
        "Every parameter as it ran (taken from the parameter structs), with what the paper or the \
         model spec says about it.\n\n| group | parameter | value | unit | note |\n|---|---|---|---|---|"
    );
    for d in &rep.decisions {
        let _ = writeln!(
            o,
            "| {} | `{}` | {} | {} | {} |",
            d.group, d.name, d.value, d.unit, d.note
        );
    }
    o.push('\n');
}

fn provenance_section(o: &mut String, rep: &Reproduction) {
    let _ = writeln!(o, "{}\n", SECTIONS[16]);
    let _ = writeln!(
        o,
        "- wall time of the reproduction: {}\n- co-simulation algorithm: {}",
        rep.info
            .wall_time_s
            .map_or("not measured".into(), |t| format!("{t:.1} s")),
        if rep.info.algorithm.is_empty() {
            "—"
        } else {
            &rep.info.algorithm
        }
    );
    for n in &rep.info.notes {
        let _ = writeln!(o, "- {n}");
    }
    let _ = writeln!(
        o,
        "- nodes {}; segments {}; muscles {}",
        NODES.join(", "),
        SEGMENTS.join(", "),
        MUSCLES.join(", ")
    );
}

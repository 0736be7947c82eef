//! `spine-cosim statics`: the plant's static analyses for one load case, as JSON or tables.

use std::io::Write;

use anyhow::{Context, bail};
use clap::{Args, ValueEnum};
use fmu_plant::names::{MUSCLE_NAMES, NODE_NAMES, SEGMENT_NAMES};
use fmu_plant::statics::{self, FollowerLoadSolution, StabilityReport, StaticSolution};
use fmu_plant::{Plant, PlantParams};

use super::statics_overrides::{self, Overrides};
use crate::summary::{
    CaseSummary, MuscleSummary, NodeSummary, SegmentSummary, Source, StabilitySummary,
};

/// Which static analysis to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Active muscle forces (one side per level) that hold every vertebra at its target Z, with X
    /// and rotations free, on the finite-element plant; also reports the stability eigenvalues.
    StaticInverse,
    /// Closed-form follower-load equilibrium (Patwardhan's premise) in the undeformed geometry.
    FollowerLoad,
}

/// Arguments of `spine-cosim statics`.
///
/// JSON output follows the architecture page's schema; for statics `max_abs_error` and `time`
/// are omitted (they belong to runs), and `residual` (N) and `stability` (static inverse only) are
/// added.
#[derive(Args, Debug, Clone)]
pub struct StaticsArgs {
    /// Load case of the paper's Table 1 (1..=5).
    #[arg(long, value_name = "N")]
    pub case: u8,
    /// Print the JSON summary instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Include the passive muscle force (paper Eq. 4) in all ten muscles (default: off).
    #[arg(long)]
    pub passive: bool,
    /// Beam elements per spinal segment (≥ 1; default: the plant's default).
    #[arg(long, value_name = "K")]
    pub elements_per_segment: Option<usize>,
    /// Which analysis.
    #[arg(long, value_enum, default_value_t = Method::StaticInverse)]
    pub method: Method,
    /// Set a variable as `spine-cosim run --set` does, after --case and the options above:
    /// `plant.<variable>=VALUE` (any SpinePlant parameter, e.g. `plant.beam.EI=2.1e6`) or
    /// `controller.target.Lk.z=MM` (the Z the static inverse holds Lk at; default the
    /// controller's, Table 2). Repeatable.
    #[arg(long = "set", value_name = "INSTANCE.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// Add MM to the target Z of level Lk (after every --set), e.g. `L1=-0.2`. Repeatable.
    #[arg(long = "target-offset", value_name = "Lk=MM")]
    pub target_offset: Vec<String>,
}

/// Runs the subcommand, writing JSON or tables to `out`.
pub fn run(args: &StaticsArgs, out: &mut dyn Write) -> anyhow::Result<()> {
    let summary = summarize(args)?;
    if args.json {
        serde_json::to_writer_pretty(&mut *out, &summary).context("writing JSON")?;
        writeln!(out).context("writing JSON")?;
    } else {
        write_tables(&summary, args, out).context("writing tables")?;
    }
    Ok(())
}

/// Builds the plant parameters of the command line (the case, then the options, then every
/// `--set` of a plant variable), validated, and the targets held.
pub fn params_of(args: &StaticsArgs) -> anyhow::Result<(PlantParams, Overrides)> {
    let mut params = PlantParams::case(args.case)?;
    params.passive_force = args.passive;
    if let Some(k) = args.elements_per_segment {
        params.elements_per_segment = k;
    }
    let overrides = statics_overrides::apply(&mut params, &args.set, &args.target_offset)?;
    params.validate()?;
    Ok((params, overrides))
}

/// Runs the chosen analysis and returns its summary.
pub fn summarize(args: &StaticsArgs) -> anyhow::Result<CaseSummary> {
    let (params, overrides) = params_of(args)?;
    match args.method {
        Method::StaticInverse => {
            let plant = Plant::new(params)?;
            let solution = statics::static_inverse_holding(&plant, &overrides.target_z_mm)?;
            let stability = statics::stability(
                &plant,
                &solution.displacement,
                &solution.activation,
                solution.time_s,
            );
            Ok(static_inverse_summary(args.case, &solution, &stability))
        }
        Method::FollowerLoad => {
            if overrides.targets_given {
                bail!(
                    "--method follower-load holds the stress-free shape; targets and target offsets apply to --method static-inverse"
                );
            }
            let solution = statics::follower_load(&params)?;
            Ok(follower_load_summary(args.case, &solution))
        }
    }
}

fn muscles(force_n: &[f64; 10], activation: &[f64; 10]) -> Vec<MuscleSummary> {
    (0..10)
        .map(|m| MuscleSummary {
            name: MUSCLE_NAMES[m].to_string(),
            force: force_n[m],
            activation: activation[m],
        })
        .collect()
}

/// The summary of a static-inverse solution and its stability report.
pub fn static_inverse_summary(
    case: u8,
    solution: &StaticSolution,
    stability: &StabilityReport,
) -> CaseSummary {
    let out = &solution.outputs;
    CaseSummary {
        case,
        source: Source::StaticInverse,
        muscles: muscles(&solution.muscle_force_n, &solution.activation),
        segments: (0..5)
            .map(|s| SegmentSummary {
                name: SEGMENT_NAMES[s].to_string(),
                compression: out.segments[s].compression_n,
                shear: out.segments[s].shear_n,
                follower_angle: out.segments[s].follower_angle_deg,
                moment: Some(out.segments[s].moment_nmm),
            })
            .collect(),
        nodes: (0..5)
            .map(|n| NodeSummary {
                name: NODE_NAMES[n].to_string(),
                x: out.nodes[n].x_mm,
                z: out.nodes[n].z_mm,
            })
            .collect(),
        max_abs_error: None,
        time: None,
        residual: Some(solution.residual_n),
        stability: Some(StabilitySummary {
            eigenvalues: stability.eigenvalues.clone(),
            negative_count: stability.negative_count,
        }),
    }
}

/// The summary of a follower-load solution.
pub fn follower_load_summary(case: u8, solution: &FollowerLoadSolution) -> CaseSummary {
    CaseSummary {
        case,
        source: Source::FollowerLoad,
        muscles: muscles(&solution.muscle_force_n, &solution.activation),
        segments: (0..5)
            .map(|s| {
                let seg = &solution.segments[s];
                SegmentSummary {
                    name: SEGMENT_NAMES[s].to_string(),
                    compression: seg.compression_n,
                    shear: seg.shear_n,
                    follower_angle: seg.follower_angle_deg,
                    moment: Some(seg.moment_nmm),
                }
            })
            .collect(),
        nodes: (0..5)
            .map(|n| NodeSummary {
                name: NODE_NAMES[n].to_string(),
                x: solution.nodes_mm[n][0],
                z: solution.nodes_mm[n][1],
            })
            .collect(),
        max_abs_error: None,
        time: None,
        residual: None,
        stability: None,
    }
}

fn write_tables(s: &CaseSummary, args: &StaticsArgs, out: &mut dyn Write) -> std::io::Result<()> {
    let elements = args
        .elements_per_segment
        .map_or_else(|| "default".to_string(), |k| k.to_string());
    writeln!(
        out,
        "case {} — {} (passive force {}, elements per segment {})",
        s.case,
        s.source.as_str(),
        if args.passive { "on" } else { "off" },
        elements
    )?;
    writeln!(out)?;
    writeln!(
        out,
        "{:<10} {:>10} {:>11}",
        "muscle", "force (N)", "activation"
    )?;
    for m in &s.muscles {
        writeln!(
            out,
            "{:<10} {:>10.3} {:>11.5}",
            m.name, m.force, m.activation
        )?;
    }
    writeln!(out)?;
    writeln!(
        out,
        "{:<8} {:>16} {:>10} {:>15} {:>20}",
        "segment", "compression (N)", "shear (N)", "moment (N·mm)", "follower angle (°)"
    )?;
    for g in &s.segments {
        let moment = g
            .moment
            .map_or_else(|| "-".to_string(), |m| format!("{m:.2}"));
        writeln!(
            out,
            "{:<8} {:>16.3} {:>10.4} {:>15} {:>20.5}",
            g.name, g.compression, g.shear, moment, g.follower_angle
        )?;
    }
    writeln!(out)?;
    writeln!(out, "{:<6} {:>10} {:>10}", "node", "x (mm)", "z (mm)")?;
    for n in &s.nodes {
        writeln!(out, "{:<6} {:>10.4} {:>10.4}", n.name, n.x, n.z)?;
    }
    if let Some(r) = s.residual {
        writeln!(out)?;
        writeln!(
            out,
            "equilibrium residual (max |r_i|): {r:.3e} N (N·mm for rotations)"
        )?;
    }
    if let Some(st) = &s.stability {
        writeln!(
            out,
            "stability, activations frozen: {} negative eigenvalue(s) of {} of the symmetric tangent stiffness",
            st.negative_count,
            st.eigenvalues.len()
        )?;
        let shown: Vec<String> = st
            .eigenvalues
            .iter()
            .take(6)
            .map(|l| format!("{l:.4e}"))
            .collect();
        writeln!(out, "lowest eigenvalues: {}", shown.join(", "))?;
    }
    Ok(())
}

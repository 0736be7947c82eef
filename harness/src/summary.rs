//! The JSON summary of a static analysis or co-simulation run (schema of the architecture page).
//!
//! One [`CaseSummary`] is what `spine-cosim statics --json` and `spine-cosim run --json` print, and
//! what `results/summary.json` holds per case under `"cases"`. Units as in the model spec: forces in
//! N, moments in N·mm, lengths and positions in mm, angles in degrees (`follower_angle`), time in s.
//!
//! Decisions (documented here and in `--help`):
//! - `max_abs_error` and `time` belong to runs. A static analysis has no time and holds the targets
//!   by construction, so both are **omitted** from its JSON (not written as `null`). When reading,
//!   a missing field and `null` both parse to `None`.
//! - Optional extras beyond the architecture page's example (`moment` per segment, `residual`,
//!   `stability`) are likewise omitted when absent, so a reader that knows only the page's fields
//!   keeps working.

use serde::{Deserialize, Serialize};

/// Where the numbers of a summary come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// The plant's static inverse: active forces that hold every vertebra at its target Z.
    StaticInverse,
    /// The closed-form follower-load equilibrium (Patwardhan's premise).
    FollowerLoad,
    /// A co-simulation run of FMUs (steady values at the end of the run).
    Cosimulation,
}

impl Source {
    /// The name as it appears in the JSON (`"static-inverse"`, `"follower-load"`, `"cosimulation"`).
    pub fn as_str(self) -> &'static str {
        match self {
            Source::StaticInverse => "static-inverse",
            Source::FollowerLoad => "follower-load",
            Source::Cosimulation => "cosimulation",
        }
    }
}

/// One muscle's force and activation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MuscleSummary {
    /// Muscle name, e.g. `"L1_left"` (order of `fmu_plant::names::MUSCLE_NAMES`).
    pub name: String,
    /// Total muscle force (active + passive), N, tensile positive.
    pub force: f64,
    /// Activation α ∈ [0, 1] (dimensionless).
    pub activation: f64,
}

/// One segment's internal load (convention of the architecture page).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SegmentSummary {
    /// Segment name, e.g. `"L1-L2"` (top first).
    pub name: String,
    /// Component along the segment chord of the force the part above exerts on the part below, N,
    /// positive when compressive.
    pub compression: f64,
    /// Component perpendicular to the chord, N, positive toward +Z.
    pub shear: f64,
    /// Follower-load angle atan(|shear| / compression), degrees.
    pub follower_angle: f64,
    /// Bending moment at the segment's lower end, N·mm, positive from +X toward +Z (optional extra).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moment: Option<f64>,
}

/// One vertebra node's position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NodeSummary {
    /// Node name, e.g. `"L1"`.
    pub name: String,
    /// Vertical coordinate X, mm.
    pub x: f64,
    /// Lateral coordinate Z, mm (+Z = the subject's right).
    pub z: f64,
}

/// Stability of a static state with activations frozen (optional extra of static summaries).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StabilitySummary {
    /// Eigenvalues, ascending, of the symmetric part of the tangent stiffness −∂r/∂u with
    /// activations frozen, unscaled in the plant's dofs (mixed units: N/mm, N/rad, N·mm/rad).
    pub eigenvalues: Vec<f64>,
    /// How many eigenvalues are negative (< 0); independent of the dof scaling.
    pub negative_count: usize,
}

/// The summary of one load case (the JSON object of the architecture page).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// Load case of the paper's Table 1, 1..=5.
    pub case: u8,
    /// Where the numbers come from.
    pub source: Source,
    /// The ten muscles, `L1_left`, `L1_right`, ..., `L5_right`.
    pub muscles: Vec<MuscleSummary>,
    /// The five segments, `L1-L2` ... `L5-S1`.
    pub segments: Vec<SegmentSummary>,
    /// The five vertebra nodes, `L1` ... `L5`.
    pub nodes: Vec<NodeSummary>,
    /// Runs only: largest |Z_target − Z| over the five nodes at the end, mm. Omitted for statics.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_abs_error: Option<f64>,
    /// Runs only: simulated time at which the values were taken, s. Omitted for statics.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// Statics only: largest absolute component of the equilibrium residual, N (N·mm for rotational
    /// dofs). Omitted when not computed (follower load, runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub residual: Option<f64>,
    /// Statics only: stability eigenvalues at the static state. Omitted when not computed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stability: Option<StabilitySummary>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> CaseSummary {
        CaseSummary {
            case: 3,
            source: Source::StaticInverse,
            muscles: vec![MuscleSummary {
                name: "L1_left".into(),
                force: 51.0,
                activation: 0.058,
            }],
            segments: vec![SegmentSummary {
                name: "L1-L2".into(),
                compression: 159.3,
                shear: 0.5,
                follower_angle: 0.2,
                moment: None,
            }],
            nodes: vec![NodeSummary {
                name: "L1".into(),
                x: 189.9,
                z: 10.0,
            }],
            max_abs_error: None,
            time: None,
            residual: None,
            stability: None,
        }
    }

    #[test]
    fn statics_omit_run_fields_and_round_trip() {
        let s = sample();
        let text = serde_json::to_string(&s).unwrap();
        assert!(text.contains("\"source\":\"static-inverse\""), "{text}");
        assert!(!text.contains("max_abs_error"), "{text}");
        assert!(!text.contains("\"time\""), "{text}");
        assert!(!text.contains("moment"), "{text}");
        let back: CaseSummary = serde_json::from_str(&text).unwrap();
        assert_eq!(back, s);
    }

    #[test]
    fn architecture_page_example_parses_with_null_or_values() {
        let text = r#"{"case": 3, "source": "cosimulation",
            "muscles": [{"name": "L1_left", "force": 51.0, "activation": 0.058}],
            "segments": [{"name": "L1-L2", "compression": 159.3, "shear": 0.5, "follower_angle": 0.2}],
            "nodes": [{"name": "L1", "x": 189.9, "z": 10.0}],
            "max_abs_error": 0.003, "time": null}"#;
        let s: CaseSummary = serde_json::from_str(text).unwrap();
        assert_eq!(s.source, Source::Cosimulation);
        assert_eq!(s.max_abs_error, Some(0.003));
        assert_eq!(s.time, None);
        assert_eq!(s.source.as_str(), "cosimulation");
    }
}

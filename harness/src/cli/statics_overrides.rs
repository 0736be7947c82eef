//! The overrides `spine-cosim statics` takes in `spine-cosim run`'s terms: `--set
//! plant.<variable>=VALUE` (any SpinePlant parameter by its FMU variable name) and `--set
//! controller.target.Lk.z=MM` (the posture held), plus `--target-offset Lk=MM` (added to the
//! target). The static inverse does not depend on any other controller variable, so setting one
//! is an error rather than silently ignored.

use anyhow::{Context, bail};
use fmu_plant::PlantParams;
use fmu_plant::names::NODE_NAMES;
use fmu_plant::paper::TABLE2_Z_MM;

use super::run::parse_set;
use crate::spine::{CONTROLLER, PLANT};

/// What the command line changes: the plant's parameters and the Z (mm) held at L1..L5.
#[derive(Clone, Debug, PartialEq)]
pub struct Overrides {
    /// Target Z of L1..L5 (mm): the controller's default targets (Table 2) unless set.
    pub target_z_mm: [f64; 5],
    /// Whether a target was set or offset (the follower load holds the stress-free shape only).
    pub targets_given: bool,
}

impl Default for Overrides {
    fn default() -> Self {
        Overrides {
            target_z_mm: TABLE2_Z_MM,
            targets_given: false,
        }
    }
}

/// The level index of `L1`..`L5`.
fn level(name: &str) -> Option<usize> {
    NODE_NAMES.iter().position(|n| *n == name)
}

/// Applies every `--set` to `params` (plant variables) and to the targets (controller
/// `target.Lk.z`), in order, then adds every `--target-offset`.
pub fn apply(
    params: &mut PlantParams,
    sets: &[String],
    offsets: &[String],
) -> anyhow::Result<Overrides> {
    let mut overrides = Overrides::default();
    for text in sets {
        let binding = parse_set(text)?;
        let (instance, variable) = (
            binding.target.component.as_str(),
            binding.target.variable.as_str(),
        );
        match instance {
            PLANT => fmu_plant::named::set_parameter(params, variable, &binding.value)
                .with_context(|| format!("--set {text}"))?,
            CONTROLLER => {
                let k = variable
                    .strip_prefix("target.")
                    .and_then(|rest| rest.strip_suffix(".z"))
                    .and_then(level)
                    .with_context(|| {
                        format!(
                            "--set {text}: the static inverse depends on the controller's targets \
                             only (target.L1.z .. target.L5.z), not on `{variable}`"
                        )
                    })?;
                overrides.target_z_mm[k] = finite_mm(&binding.value)
                    .with_context(|| format!("--set {text}: expected a target Z in mm"))?;
                overrides.targets_given = true;
            }
            other => bail!(
                "--set {text}: the spine system's instances are `{PLANT}` and `{CONTROLLER}`, not `{other}`"
            ),
        }
    }
    for text in offsets {
        let (name, value) = text
            .split_once('=')
            .with_context(|| format!("--target-offset {text}: expected Lk=MM, e.g. L1=0.2"))?;
        let k = level(name.trim()).with_context(|| {
            format!("--target-offset {text}: the levels are L1 .. L5, not `{name}`")
        })?;
        overrides.target_z_mm[k] +=
            finite_mm(value).with_context(|| format!("--target-offset {text}: expected mm"))?;
        overrides.targets_given = true;
    }
    Ok(overrides)
}

fn finite_mm(text: &str) -> anyhow::Result<f64> {
    let value: f64 = text
        .trim()
        .parse()
        .with_context(|| format!("`{}` is not a number", text.trim()))?;
    if !value.is_finite() {
        bail!("`{}` is not a finite number", text.trim());
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn strings(texts: &[&str]) -> Vec<String> {
        texts.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn plant_parameters_targets_and_offsets_are_applied_in_order() {
        let mut params = PlantParams::case(3).unwrap();
        let o = apply(
            &mut params,
            &strings(&[
                "plant.beam.EI=2.0e6",
                "plant.muscle.origin_distance = 60",
                "controller.target.L2.z=6.0",
            ]),
            &strings(&["L2=0.1", "L5=-0.2"]),
        )
        .unwrap();
        assert_eq!(params.ei_nmm2, 2.0e6);
        assert_eq!(params.origin_distance_mm, 60.0);
        assert!(o.targets_given);
        let expected = [
            TABLE2_Z_MM[0],
            6.1,
            TABLE2_Z_MM[2],
            TABLE2_Z_MM[3],
            0.4 - 0.2,
        ];
        for (held, wanted) in o.target_z_mm.iter().zip(expected) {
            assert!((held - wanted).abs() < 1e-12, "{o:?}");
        }
        let none = apply(&mut params, &[], &[]).unwrap();
        assert_eq!(none, Overrides::default());
    }

    #[test]
    fn bad_overrides_name_what_is_wrong() {
        for (sets, offsets, message) in [
            (vec!["plant.beam.EJ=1"], vec![], "no parameter `beam.EJ`"),
            (vec!["plant.beam.EI=stiff"], vec![], "expected a number"),
            (vec!["controller.controller.eta=1"], vec![], "targets only"),
            (vec!["controller.target.L1.z=x"], vec![], "target Z in mm"),
            (vec!["pid.kp=1"], vec![], "not `pid`"),
            (vec!["plant.beam.EI"], vec![], "INSTANCE.VARIABLE=VALUE"),
            (vec![], vec!["L6=0.1"], "not `L6`"),
            (vec![], vec!["L1"], "Lk=MM"),
            (vec![], vec!["L1=inf"], "finite"),
        ] {
            let mut params = PlantParams::default();
            let error = apply(&mut params, &strings(&sets), &strings(&offsets)).unwrap_err();
            let text = format!("{error:#}");
            assert!(text.contains(message), "{sets:?} {offsets:?}: {text}");
        }
    }
}

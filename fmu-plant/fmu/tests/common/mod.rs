//! What the plant's FFI tests share: how the kit's batteries drive SpinePlant.

use fmi_testkit::Importer;
use fmi_testkit::battery::{Scenario, Sine};

/// Load case 3 (stable enough for short runs): the loads and the origin distance.
pub fn case_3(fmu: &impl Importer) -> Vec<(u32, f64)> {
    let p = fmu_plant::PlantParams::case(3).expect("case 3");
    let mut parameters: Vec<(u32, f64)> = fmu_plant::names::NODE_NAMES
        .iter()
        .zip(p.loads_n)
        .map(|(node, load)| (fmu.layout().vr(&format!("load.{node}.P")), load))
        .collect();
    parameters.push((
        fmu.layout().vr("muscle.origin_distance"),
        p.origin_distance_mm,
    ));
    parameters
}

/// Case 3, `steps` steps of 10 ms with every activation oscillating in [0, 0.02], so the muscles work
/// and every output changes.
pub fn scenario(fmu: &impl Importer, steps: usize) -> Scenario {
    let activations = fmu_plant::names::MUSCLE_NAMES
        .iter()
        .map(|m| Sine {
            vr: fmu.layout().vr(&format!("muscle.{m}.activation")),
            centre: 0.01,
            amplitude: 0.01,
        })
        .collect();
    Scenario::sinusoidal(0.01, steps, case_3(fmu), activations)
}

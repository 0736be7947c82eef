//! The Jacobian sign j = sign(∂Z/∂α) of Eq. 6 that the weight rule uses (+1 for `_right`, −1 for `_left`)
//! is the real plant's: activating one muscle alone, from rest and without loads, moves its node that way.

use fmu_controller::names::{MUSCLE_NAMES, Side, level_of_muscle};
use fmu_plant::{Plant, PlantInputs, PlantParams};

#[test]
fn each_muscle_moves_its_node_toward_the_sign_the_controller_assumes() {
    for case in [1u8, 4, 5] {
        // cases 1, 4, 5 cover D = 50, 25 and 75 mm
        let plant = Plant::new(PlantParams {
            loads_n: [0.0; 5],
            ..PlantParams::case(case).unwrap()
        })
        .unwrap();
        for (muscle, name) in MUSCLE_NAMES.iter().enumerate() {
            let mut state = plant.initial_state();
            let mut inputs = PlantInputs {
                activation: [0.0; 10],
                extra_load_n: [0.0; 5],
                extra_moment_nmm: [0.0; 5],
            };
            inputs.activation[muscle] = 0.01;
            let level = level_of_muscle(muscle);
            let z0 = plant.outputs(&state, &inputs).nodes[level].z_mm;
            for _ in 0..20 {
                plant.advance(&mut state, &inputs, 1e-3).unwrap();
            }
            let dz = plant.outputs(&state, &inputs).nodes[level].z_mm - z0;
            let j = Side::of_muscle(muscle).jacobian_sign();
            // 8 N for 20 ms moves the node by micrometres at least; the sign is what is checked.
            assert!(
                dz * j > 1e-6,
                "case {case}, {}: dZ = {dz} mm, controller assumes j = {j}",
                name
            );
        }
    }
}

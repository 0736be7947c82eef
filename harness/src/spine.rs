//! The built-in spine system: the plant FMU and one controller FMU, connected by identical
//! variable names, output to input (`node.Li.z` plant → controller, `muscle.*.activation`
//! controller → plant), the JSON summary of a run of it ([`summary`]), and whether a run of it
//! converged ([`convergence`]).

pub mod convergence;
pub mod summary;

use std::path::Path;

use fmi_master::ssp::{Component, Endpoint, ParameterBinding, System, Wiring};
use fmu_plant::names::NODE_NAMES;
use fmu_plant::{PlantError, PlantParams};

pub use summary::spine_summary;

/// Instance name of the plant in the spine system.
pub const PLANT: &str = "plant";
/// Instance name of the controller in the spine system.
pub const CONTROLLER: &str = "controller";

/// The plant's parameters of the paper's load case `case` (Table 1): the loads `load.Li.P` (N)
/// and `muscle.origin_distance` (mm) of the instance [`PLANT`]; an error for a case outside 1..=5.
pub fn case_parameters(case: u8) -> Result<Vec<ParameterBinding>, PlantError> {
    let params = PlantParams::case(case)?;
    let binding = |variable: String, value: f64| ParameterBinding {
        target: Endpoint {
            component: PLANT.into(),
            variable,
        },
        value: value.to_string(),
    };
    let mut parameters: Vec<ParameterBinding> = NODE_NAMES
        .iter()
        .zip(params.loads_n)
        .map(|(node, p)| binding(format!("load.{node}.P"), p))
        .collect();
    parameters.push(binding(
        "muscle.origin_distance".into(),
        params.origin_distance_mm,
    ));
    Ok(parameters)
}

/// The spine system of `plant` and `controller` FMU files with the given parameter values.
pub fn spine_system(plant: &Path, controller: &Path, parameters: Vec<ParameterBinding>) -> System {
    System {
        name: "spine".into(),
        components: vec![
            Component {
                name: PLANT.into(),
                source: plant.to_path_buf(),
            },
            Component {
                name: CONTROLLER.into(),
                source: controller.to_path_buf(),
            },
        ],
        wiring: Wiring::IdenticalNames,
        parameters,
    }
}

/// Instance name of the transport delay in the delayed spine system.
pub const DELAY: &str = "delay";

/// The plant outputs a controller reads, in the delay's channel order (channel k + 1 of
/// `TransportDelay` carries signal k): `node.L1.z` .. `node.L5.z`, then `node.L1.z_dot` ..
/// `node.L5.z_dot`. `systems/spine-delayed.ssd` wires the same channels.
pub fn delayed_signals() -> Vec<String> {
    let mut v: Vec<String> = NODE_NAMES.iter().map(|n| format!("node.{n}.z")).collect();
    v.extend(NODE_NAMES.iter().map(|n| format!("node.{n}.z_dot")));
    v
}

/// The spine system with a `TransportDelay` FMU (instance [`DELAY`]) between the plant's node
/// outputs and the controller's inputs, delaying them by `delay_s` (s); the activations go
/// straight from controller to plant. The delay's initial outputs are the plant's initial outputs
/// (the reference positions of `targets_mm`, mm, at rest), so that the controller sees the column
/// at rest until one delay after the start. `parameters` are applied after the delay's, so they
/// may set `delay.delay` too.
pub fn delayed_spine_system(
    plant: &Path,
    delay: &Path,
    controller: &Path,
    delay_s: f64,
    targets_mm: [f64; 5],
    parameters: Vec<ParameterBinding>,
) -> System {
    use fmi_master::ssp::Connection;
    let at = |component: &str, variable: String| Endpoint {
        component: component.into(),
        variable,
    };
    let mut connections = Vec::new();
    let mut bindings = vec![ParameterBinding {
        target: at(DELAY, "delay".into()),
        value: delay_s.to_string(),
    }];
    for (k, signal) in delayed_signals().into_iter().enumerate() {
        connections.push(Connection {
            start: at(PLANT, signal.clone()),
            end: at(DELAY, format!("u[{}]", k + 1)),
        });
        connections.push(Connection {
            start: at(DELAY, format!("y[{}]", k + 1)),
            end: at(CONTROLLER, signal),
        });
        let start = if k < 5 { targets_mm[k] } else { 0.0 };
        bindings.push(ParameterBinding {
            target: at(DELAY, format!("y_start[{}]", k + 1)),
            value: start.to_string(),
        });
    }
    for muscle in fmu_plant::names::MUSCLE_NAMES {
        let name = format!("muscle.{muscle}.activation");
        connections.push(Connection {
            start: at(CONTROLLER, name.clone()),
            end: at(PLANT, name),
        });
    }
    bindings.extend(parameters);
    let component = |name: &str, source: &Path| Component {
        name: name.into(),
        source: source.to_path_buf(),
    };
    System {
        name: "spine-delayed".into(),
        components: vec![
            component(PLANT, plant),
            component(DELAY, delay),
            component(CONTROLLER, controller),
        ],
        wiring: Wiring::Explicit(connections),
        parameters: bindings,
    }
}

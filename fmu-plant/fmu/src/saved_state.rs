//! The model part of a serialised FMU state: parameters, inputs, start time and the plant state, as
//! JSON with exact float round trip (serde_json `float_roundtrip`), so a restored state continues
//! bit-identically, in this process or another.

use crate::model::SpinePlant;
use fmu_plant::names::{MUSCLE_NAMES, NODE_NAMES, SEGMENT_NAMES};
use fmu_plant::params::limits::MAX_LOAD_N;
use fmu_plant::{Plant, PlantInputs, PlantOutputs, PlantParams, PlantState};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The largest |displacement| (mm on translations, rad on rotations) of a restored state: f64 then
/// still resolves positions to 1e-10 mm and angles to 1e-10 rad, and no computed state comes near (the
/// instability bound stops a run at most 1e4 mm from the reference).
const MAX_DISPLACEMENT: f64 = 1e6;

/// Version of the payload layout.
const PAYLOAD_VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
struct Saved {
    version: u32,
    params: PlantParams,
    inputs: PlantInputs,
    start_time_s: f64,
    state: Option<PlantState>,
}

/// Append the payload of `model` to `out`.
pub fn write(model: &SpinePlant, out: &mut Vec<u8>) {
    let saved = Saved {
        version: PAYLOAD_VERSION,
        params: model.params.clone(),
        inputs: model.inputs,
        start_time_s: model.start_time_s,
        state: model.state.clone(),
    };
    // Serialising plain numbers, vectors and enums into a Vec cannot fail; a non-finite number
    // (never stored: the setters reject NaN, the plant rejects divergent states) would become null
    // and be rejected when read.
    if let Err(e) = serde_json::to_writer(&mut *out, &saved) {
        out.clear();
        out.extend_from_slice(format!("unserialisable: {e}").as_bytes());
    }
}

/// Replace `model`'s parameters, inputs and state by the payload in `bytes`; the plant is rebuilt when
/// the parameters differ from the ones it was built with.
pub fn read(model: &mut SpinePlant, bytes: &[u8]) -> Result<(), String> {
    let saved: Saved =
        serde_json::from_slice(bytes).map_err(|e| format!("SpinePlant state payload: {e}"))?;
    if saved.version != PAYLOAD_VERSION {
        return Err(format!(
            "SpinePlant state payload version {} (this FMU reads {PAYLOAD_VERSION})",
            saved.version
        ));
    }
    saved
        .params
        .validate()
        .map_err(|e| format!("saved parameters are invalid: {e}"))?;
    check_inputs(&saved.inputs)?;
    if !saved.start_time_s.is_finite() {
        return Err(format!(
            "saved start_time_s = {} is not finite",
            saved.start_time_s
        ));
    }
    let plant = match (&model.plant, &saved.state) {
        (_, None) => None,
        (Some(p), Some(_)) if *p.params() == saved.params => Some(p.clone()),
        (_, Some(_)) => Some(Arc::new(
            Plant::new(saved.params.clone())
                .map_err(|e| format!("saved parameters are invalid: {e}"))?,
        )),
    };
    if let (Some(p), Some(s)) = (&plant, &saved.state) {
        let n = p.n_dofs();
        if s.displacement.len() != n || s.velocity.len() != n || s.acceleration.len() != n {
            return Err(format!(
                "saved plant state has {}/{}/{} dofs, the plant has {n}",
                s.displacement.len(),
                s.velocity.len(),
                s.acceleration.len()
            ));
        }
        check_state(p, s)?;
        check_outputs(&p.outputs(s, &saved.inputs))?;
    }
    model.params = saved.params;
    model.inputs = saved.inputs;
    model.start_time_s = saved.start_time_s;
    model.plant = plant;
    model.state = saved.state;
    model.outputs_changed();
    Ok(())
}

/// The inputs as the setters would have accepted them: activations not NaN (values outside [0, 1]
/// are clamped, as when set), extra loads within the declared range.
fn check_inputs(inputs: &PlantInputs) -> Result<(), String> {
    if let Some(k) = inputs.activation.iter().position(|a| a.is_nan()) {
        return Err(format!("saved activation of {} is NaN", MUSCLE_NAMES[k]));
    }
    for (i, p) in inputs.extra_load_n.iter().enumerate() {
        if !(-MAX_LOAD_N..=MAX_LOAD_N).contains(p) {
            return Err(format!(
                "saved extra load at {} = {p:e} N is outside [{:e}, {MAX_LOAD_N:e}] N",
                NODE_NAMES[i], -MAX_LOAD_N
            ));
        }
    }
    Ok(())
}

/// What every state the integrator accepts satisfies: a finite time >= 0, finite displacements,
/// velocities and accelerations, every vertebra node within the lateral deflection bound, and a
/// finite iteration-matrix key with a positive step.
fn check_state(plant: &Plant, state: &PlantState) -> Result<(), String> {
    if !(state.time_s.is_finite() && state.time_s >= 0.0) {
        return Err(format!(
            "saved state.time_s = {} is not a finite time >= 0 s",
            state.time_s
        ));
    }
    for (name, values) in [
        ("displacement", &state.displacement),
        ("velocity", &state.velocity),
        ("acceleration", &state.acceleration),
    ] {
        if let Some(k) = values.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "saved state.{name}[{k}] = {} is not finite",
                values[k]
            ));
        }
    }
    if let Some(k) = state
        .displacement
        .iter()
        .position(|u| u.abs() > MAX_DISPLACEMENT)
    {
        return Err(format!(
            "saved state.displacement[{k}] = {:e} is beyond {MAX_DISPLACEMENT:e} (mm, rad), where no \
             computed state comes",
            state.displacement[k]
        ));
    }
    let bound = plant.params().lateral_deflection_bound_mm;
    for (level, node) in NODE_NAMES.iter().enumerate() {
        let dz = state.displacement[plant.vertebra_dofs(level)[1]];
        if dz.abs() > bound {
            return Err(format!(
                "saved state.displacement puts {node} {dz:e} mm from its reference Z, beyond the \
                 instability bound {bound} mm that no computed state passes"
            ));
        }
    }
    for (what, energy) in [
        ("kinetic", plant.kinetic_energy_nmm(&state.velocity)),
        ("strain", plant.strain_energy_nmm(&state.displacement)),
    ] {
        if !energy.is_finite() {
            return Err(format!(
                "the saved state's {what} energy is {energy} N.mm: it is not a state the plant computes"
            ));
        }
    }
    if let Some(key) = &state.newton_matrix {
        let finite = key
            .displacement
            .iter()
            .chain(&key.velocity)
            .chain(&key.activation)
            .all(|x| x.is_finite());
        if !(finite && key.step_s.is_finite() && key.step_s > 0.0) {
            return Err(
                "saved state.newton_matrix has a non-finite entry or a step that is not > 0 s"
                    .into(),
            );
        }
    }
    Ok(())
}

/// Every output of the restored state finite, the first one that is not named as the FMU names it.
fn check_outputs(outputs: &PlantOutputs) -> Result<(), String> {
    let mut values: Vec<(String, f64)> = Vec::new();
    for (node, o) in NODE_NAMES.iter().zip(&outputs.nodes) {
        for (what, x) in [
            ("x", o.x_mm),
            ("z", o.z_mm),
            ("theta", o.theta_rad),
            ("x_dot", o.x_dot_mm_per_s),
            ("z_dot", o.z_dot_mm_per_s),
            ("theta_dot", o.theta_dot_rad_per_s),
        ] {
            values.push((format!("node.{node}.{what}"), x));
        }
    }
    for (muscle, o) in MUSCLE_NAMES.iter().zip(&outputs.muscles) {
        for (what, x) in [
            ("force", o.force_n),
            ("length", o.length_mm),
            ("velocity", o.velocity_mm_per_s),
        ] {
            values.push((format!("muscle.{muscle}.{what}"), x));
        }
    }
    for (segment, o) in SEGMENT_NAMES.iter().zip(&outputs.segments) {
        let segment = segment.replace('-', "_");
        for (what, x) in [
            ("compression", o.compression_n),
            ("shear", o.shear_n),
            ("moment", o.moment_nmm),
            ("follower_angle", o.follower_angle_deg),
        ] {
            values.push((format!("segment.{segment}.{what}"), x));
        }
    }
    match values.into_iter().find(|(_, x)| !x.is_finite()) {
        Some((name, x)) => Err(format!(
            "the saved state would make output {name} = {x}: it is not a state the plant computes"
        )),
        None => Ok(()),
    }
}

//! The SpinePlant variable table: the single source of the value-reference dispatch and of
//! `modelDescription.xml`. Order: parameters, inputs, outputs (value reference = position).

use crate::model::SpinePlant;
use fmi_export::Variable;
use fmi_export::units::{self, Unit};
use fmu_plant::BeamTheory;
use fmu_plant::names::{MUSCLE_NAMES, NODE_NAMES, SEGMENT_NAMES};
use fmu_plant::params::limits::*;

/// Second moment of area, mm⁴ = 1e-12 m⁴.
pub const MM4: Unit = Unit::mechanical("mm4", 0, 4, 0, 0, 1e-12);

type V = Variable<SpinePlant>;

/// What an output that reads no input directly depends on.
const NO_INPUTS: [&str; 0] = [];

/// A fixed Real parameter bound to one `PlantParams` field.
macro_rules! param {
    ($name:expr, $desc:expr, $unit:expr, $lo:expr, $hi:expr, |$p:ident| $field:expr) => {
        V::real_parameter(
            $name,
            $desc,
            $unit,
            move |m: &SpinePlant| {
                let $p = &m.params;
                $field
            },
            move |m: &mut SpinePlant, v: f64| {
                {
                    let $p = &mut m.params;
                    $field = v;
                }
                m.parameter_changed();
                Ok(())
            },
        )
        .range($lo, $hi)
    };
}

/// A fixed Integer parameter bound to one `usize` field of `PlantParams`.
fn integer_count(
    name: &str,
    description: &str,
    lo: i32,
    hi: i32,
    get: fn(&fmu_plant::PlantParams) -> usize,
    set: fn(&mut fmu_plant::PlantParams, usize),
) -> V {
    V::integer_parameter(
        name,
        description,
        move |m: &SpinePlant| i32::try_from(get(&m.params)).unwrap_or(i32::MAX),
        move |m: &mut SpinePlant, v: i32| {
            let n =
                usize::try_from(v).map_err(|_| format!("{v} is negative; allowed {lo}..={hi}"))?;
            set(&mut m.params, n);
            m.parameter_changed();
            Ok(())
        },
    )
    .int_range(lo, hi)
}

fn parameters() -> Vec<V> {
    let mut v = Vec::new();
    for (i, node) in NODE_NAMES.iter().enumerate() {
        v.push(param!(
            format!("load.{node}.P"),
            format!(
                "Gravitational load P at {node} (N), acting in -X, ramped linearly from 0 over load.ramp_time \
                 then held (Table 1)"
            ),
            units::N,
            Some(-MAX_LOAD_N),
            Some(MAX_LOAD_N),
            |p| p.loads_n[i]
        ));
    }
    v.push(param!(
        "load.ramp_time",
        "Duration of the linear load ramp from 0 to P, starting at the experiment's start time (s); 0 = step \
         load (Table 1: 0.2 s)",
        units::S,
        Some(0.0),
        Some(MAX_RAMP_TIME_S),
        |p| p.ramp_time_s
    ));
    v.push(param!(
        "muscle.origin_distance",
        "Lateral distance D of the muscle origins (mm, > 0): origins at (X = 0, Z = -D) left and (0, +D) right \
         (Table 1)",
        units::MM,
        Some(MIN_ORIGIN_DISTANCE_MM),
        Some(MAX_LENGTH_MM),
        |p| p.origin_distance_mm
    ));
    v.push(param!(
        "muscle.f_max",
        "Maximum muscle force f_max of Eq. 1 (N, paper 800)",
        units::N,
        Some(0.0),
        Some(MAX_F_MAX_N),
        |p| p.f_max_n
    ));
    v.push(V::boolean_parameter(
        "muscle.passive",
        "Include the passive force f_p of Eq. 4 (the model spec decides off: the paper's Table 3 does not show it)",
        |m: &SpinePlant| m.params.passive_force,
        |m: &mut SpinePlant, b| {
            m.params.passive_force = b;
            m.parameter_changed();
            Ok(())
        },
    ));
    v.push(param!(
        "beam.EI",
        "Flexural rigidity EI of the beam-column (N.mm2, > 0; paper 1.9e6)",
        units::N_MM2,
        Some(EI_RANGE_NMM2.0),
        Some(EI_RANGE_NMM2.1),
        |p| p.ei_nmm2
    ));
    v.push(param!(
        "beam.A",
        "Cross-sectional area A (mm2, > 0; paper 1225, a 35 mm square); EA = (EI / I) A",
        units::MM2,
        Some(AREA_RANGE_MM2.0),
        Some(AREA_RANGE_MM2.1),
        |p| p.area_mm2
    ));
    v.push(param!(
        "beam.I",
        "Second moment of area I (mm4, > 0) giving Young's modulus E = EI / I (35^4/12 for the paper's 35 mm square)",
        MM4,
        Some(SECOND_MOMENT_RANGE_MM4.0),
        Some(SECOND_MOMENT_RANGE_MM4.1),
        |p| p.second_moment_mm4
    ));
    v.push(param!(
        "beam.stiffness_factor",
        "Stiffness factor f (1 = the paper's column): E = f EI / I, so EI, EA and kappa GA are all \
         multiplied by f (a reduced Young's modulus, the paper's Fig. 7 perturbation); fixed for a run",
        units::ONE,
        Some(STIFFNESS_FACTOR_RANGE.0),
        Some(STIFFNESS_FACTOR_RANGE.1),
        |p| p.stiffness_factor
    ));
    v.push(param!(
        "beam.poisson_ratio",
        "Poisson ratio nu (> -1, <= 0.5; min is the number next above -1) for the shear modulus G = E / (2 (1 + nu)) (decided 0.3)",
        units::ONE,
        Some(POISSON_RATIO_RANGE.0),
        Some(POISSON_RATIO_RANGE.1),
        |p| p.poisson_ratio
    ));
    v.push(param!(
        "beam.shear_coefficient",
        "Timoshenko shear coefficient kappa (> 0; decided 5/6)",
        units::ONE,
        Some(SHEAR_COEFFICIENT_RANGE.0),
        Some(SHEAR_COEFFICIENT_RANGE.1),
        |p| p.shear_coefficient
    ));
    v.push(
        V::integer_parameter(
            "beam.theory",
            "Local beam law: 0 = Timoshenko (shear-deformable), 1 = Euler-Bernoulli (shear-rigid)",
            |m: &SpinePlant| match m.params.theory {
                BeamTheory::Timoshenko => 0,
                BeamTheory::EulerBernoulli => 1,
            },
            |m: &mut SpinePlant, k| {
                m.params.theory = match k {
                    0 => BeamTheory::Timoshenko,
                    1 => BeamTheory::EulerBernoulli,
                    _ => return Err(format!("{k} is not a beam theory; allowed 0 (Timoshenko) or 1 (Euler-Bernoulli)")),
                };
                m.parameter_changed();
                Ok(())
            },
        )
        .int_range(0, 1),
    );
    v.push(integer_count(
        "beam.elements_per_segment",
        "Beam elements per vertebral segment (paper 1); intermediate nodes lie on the straight chord",
        1,
        MAX_ELEMENTS_PER_SEGMENT as i32,
        |p| p.elements_per_segment,
        |p, n| p.elements_per_segment = n,
    ));
    for (i, node) in NODE_NAMES.iter().enumerate() {
        v.push(param!(
            format!("geometry.{node}.X"),
            format!("Reference (stress-free) vertical position X of {node} (mm, Table 2); S1 is at (0, 0)"),
            units::MM,
            Some(-MAX_LENGTH_MM),
            Some(MAX_LENGTH_MM),
            |p| p.node_x_mm[i]
        ));
        v.push(param!(
            format!("geometry.{node}.Z"),
            format!("Reference (stress-free) lateral position Z of {node} (mm, + right; Table 2)"),
            units::MM,
            Some(-MAX_LENGTH_MM),
            Some(MAX_LENGTH_MM),
            |p| p.node_z_mm[i]
        ));
    }
    v.push(param!(
        "mass.density",
        "Beam density lumped to the nodes (t/mm3 = 1e12 kg/m3; 1.1e-9 t/mm3 = 1100 kg/m3)",
        units::TONNE_PER_MM3,
        Some(0.0),
        Some(MAX_DENSITY_T_PER_MM3),
        |p| p.density_t_per_mm3
    ));
    v.push(param!(
        "mass.vertebra",
        "Mass moving with each vertebra node L1..L5, the lumbar trunk slice (t = 1000 kg; default 1.8e-3 t = 1.8 kg, \
         Pearsall et al. 1996); with the carried mass it sets how fast the unstable open-loop column falls",
        units::TONNE,
        Some(0.0),
        Some(MAX_VERTEBRA_MASS_T),
        |p| p.vertebra_mass_t
    ));
    v.push(V::boolean_parameter(
        "mass.carried_from_loads",
        "Each vertebra node also carries the mass whose weight is its load, P / g (g = 9806.65 mm/s2): the \
         upper-body mass the paper represents by forces only (case 1: 64.7 kg at L1)",
        |m: &SpinePlant| m.params.carried_mass_from_loads,
        |m: &mut SpinePlant, b| {
            m.params.carried_mass_from_loads = b;
            m.parameter_changed();
            Ok(())
        },
    ));
    v.push(param!(
        "mass.vertebra_radius_of_gyration",
        "Radius of gyration about its node of the mass at each vertebra node, frontal plane (mm), rotary inertia m r^2 \
         (default 75 mm, the lumbar trunk slice's)",
        units::MM,
        Some(0.0),
        Some(MAX_LENGTH_MM),
        |p| p.vertebra_radius_of_gyration_mm
    ));
    v.push(param!(
        "damping.rayleigh_alpha",
        "Mass-proportional Rayleigh damping alpha (1/s) in C = alpha M + beta K0, M with the carried mass \
         (the passive tissue around the column, referred to the pelvis)",
        units::PER_S,
        Some(0.0),
        Some(MAX_RAYLEIGH_ALPHA_PER_S),
        |p| p.rayleigh_alpha_per_s
    ));
    v.push(param!(
        "damping.rayleigh_beta",
        "Stiffness-proportional Rayleigh damping beta (s), K0 the reference linear stiffness",
        units::S,
        Some(0.0),
        Some(MAX_RAYLEIGH_BETA_S),
        |p| p.rayleigh_beta_s
    ));
    v.push(param!(
        "integrator.rho_infinity",
        "Spectral radius at infinity of the generalised-alpha integrator, in [0, 1] (1 = no numerical \
         dissipation)",
        units::ONE,
        Some(0.0),
        Some(1.0),
        |p| p.rho_infinity
    ));
    v.push(param!(
        "integrator.max_substep",
        "Largest internal sub-step (s, > 0); a communication step is split evenly",
        units::S,
        Some(MAX_SUBSTEP_RANGE_S.0),
        Some(MAX_SUBSTEP_RANGE_S.1),
        |p| p.max_substep_s
    ));
    v.push(param!(
        "integrator.min_substep",
        "Smallest sub-step of the halving on Newton failure (s, > 0, <= max_substep)",
        units::S,
        Some(MIN_SUBSTEP_RANGE_S.0),
        Some(MIN_SUBSTEP_RANGE_S.1),
        |p| p.min_substep_s
    ));
    v.push(param!(
        "integrator.newton_tolerance",
        "Newton convergence bound on the infinity norm of the dynamic residual (N, N.mm on rotations; \
         > 0)",
        units::N,
        Some(NEWTON_TOLERANCE_RANGE_N.0),
        Some(NEWTON_TOLERANCE_RANGE_N.1),
        |p| p.newton_tolerance_n
    ));
    v.push(param!(
        "integrator.newton_increment_tolerance",
        "Second Newton criterion: a correction with infinity norm below this (mm, rad), from a residual \
         within 100 x newton_tolerance, ends the iteration (> 0)",
        units::MM,
        Some(NEWTON_INCREMENT_TOLERANCE_RANGE_MM.0),
        Some(NEWTON_INCREMENT_TOLERANCE_RANGE_MM.1),
        |p| p.newton_increment_tolerance_mm
    ));
    v.push(integer_count(
        "integrator.max_newton_iterations",
        "Newton iterations per sub-step before it is halved",
        NEWTON_ITERATIONS_RANGE.0 as i32,
        NEWTON_ITERATIONS_RANGE.1 as i32,
        |p| p.max_newton_iterations,
        |p, n| p.max_newton_iterations = n,
    ));
    v.push(param!(
        "stability.lateral_deflection_bound",
        "Instability bound: a vertebra node's |Z - Z_ref| beyond it stops the simulation with fmi2Discard \
         (mm, > 0)",
        units::MM,
        Some(LATERAL_DEFLECTION_BOUND_RANGE_MM.0),
        Some(LATERAL_DEFLECTION_BOUND_RANGE_MM.1),
        |p| p.lateral_deflection_bound_mm
    ));
    v
}

fn inputs() -> Vec<V> {
    let mut v = Vec::new();
    for (k, muscle) in MUSCLE_NAMES.iter().enumerate() {
        v.push(
            V::real_input(
                format!("muscle.{muscle}.activation"),
                format!("Activation of muscle {muscle} (1, in [0, 1]; values outside are clamped with a warning)"),
                units::ONE,
                move |m: &SpinePlant| m.inputs.activation[k],
                move |m: &mut SpinePlant, a| {
                    m.inputs.activation[k] = a;
                    m.input_changed();
                    Ok(())
                },
            )
            .range(Some(0.0), Some(1.0)),
        );
    }
    for (i, node) in NODE_NAMES.iter().enumerate() {
        v.push(V::real_input(
            format!("load.{node}.extra"),
            format!("Extra load at {node} (N, -X direction, added to the ramped gravity load; perturbations)"),
            units::N,
            move |m: &SpinePlant| m.inputs.extra_load_n[i],
            move |m: &mut SpinePlant, p| {
                if !(-MAX_LOAD_N..=MAX_LOAD_N).contains(&p) {
                    return Err(format!(
                        "{p:e} N is outside its range [{:e}, {MAX_LOAD_N:e}] N",
                        -MAX_LOAD_N
                    ));
                }
                m.inputs.extra_load_n[i] = p;
                m.input_changed();
                Ok(())
            },
        )
        .range(Some(-MAX_LOAD_N), Some(MAX_LOAD_N)));
    }
    for (i, node) in NODE_NAMES.iter().enumerate() {
        v.push(V::real_input(
            format!("load.{node}.moment"),
            format!("External moment at {node} (N.mm, + from +X toward +Z, the sense of theta; perturbations)"),
            units::N_MM,
            move |m: &SpinePlant| m.inputs.extra_moment_nmm[i],
            move |m: &mut SpinePlant, moment| {
                if !(-MAX_MOMENT_NMM..=MAX_MOMENT_NMM).contains(&moment) {
                    return Err(format!(
                        "{moment:e} N.mm is outside its range [{:e}, {MAX_MOMENT_NMM:e}] N.mm",
                        -MAX_MOMENT_NMM
                    ));
                }
                m.inputs.extra_moment_nmm[i] = moment;
                m.input_changed();
                Ok(())
            },
        )
        .range(Some(-MAX_MOMENT_NMM), Some(MAX_MOMENT_NMM)));
    }
    v
}

/// The outputs read the state only (positions, rates, element forces), the muscle forces also their
/// activation: the extra loads enter through the step.
fn outputs() -> Vec<V> {
    let mut v = Vec::new();
    for (i, node) in NODE_NAMES.iter().enumerate() {
        v.push(
            V::real_output(
                format!("node.{node}.x"),
                format!("Vertical position X of {node} (mm)"),
                units::MM,
                move |m: &SpinePlant| m.nodes[i].x_mm,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("node.{node}.z"),
                format!("Lateral position Z of {node} (mm, + right)"),
                units::MM,
                move |m: &SpinePlant| m.nodes[i].z_mm,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("node.{node}.theta"),
                format!("Rotation of {node} (rad, + from +X toward +Z)"),
                units::RAD,
                move |m: &SpinePlant| m.nodes[i].theta_rad,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("node.{node}.x_dot"),
                format!("Vertical velocity of {node} (mm/s)"),
                units::MM_PER_S,
                move |m: &SpinePlant| m.nodes[i].x_dot_mm_per_s,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("node.{node}.z_dot"),
                format!("Lateral velocity of {node} (mm/s)"),
                units::MM_PER_S,
                move |m: &SpinePlant| m.nodes[i].z_dot_mm_per_s,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("node.{node}.theta_dot"),
                format!("Angular velocity of {node} (rad/s)"),
                units::RAD_PER_S,
                move |m: &SpinePlant| m.nodes[i].theta_dot_rad_per_s,
            )
            .depends_on(NO_INPUTS),
        );
    }
    for (k, muscle) in MUSCLE_NAMES.iter().enumerate() {
        v.push(
            V::real_output(
                format!("muscle.{muscle}.force"),
                format!("Tension of muscle {muscle} (N, >= 0; Eq. 1)"),
                units::N,
                move |m: &SpinePlant| m.loads().muscles[k].force_n,
            )
            // Eq. 1: the tension is the activation times the force curves at the current state.
            .depends_on([format!("muscle.{muscle}.activation")]),
        );
        v.push(
            V::real_output(
                format!("muscle.{muscle}.length"),
                format!("Length of muscle {muscle} from origin to insertion node (mm)"),
                units::MM,
                move |m: &SpinePlant| m.loads().muscles[k].length_mm,
            )
            .depends_on(NO_INPUTS),
        );
        v.push(
            V::real_output(
                format!("muscle.{muscle}.velocity"),
                format!("Lengthening velocity of muscle {muscle} (mm/s, > 0 lengthening)"),
                units::MM_PER_S,
                move |m: &SpinePlant| m.loads().muscles[k].velocity_mm_per_s,
            )
            .depends_on(NO_INPUTS),
        );
    }
    for (s, segment) in SEGMENT_NAMES.iter().enumerate() {
        let seg = segment.replace('-', "_");
        v.push(V::real_output(
            format!("segment.{seg}.compression"),
            format!("Compression at the lower end of segment {segment}, along its deformed chord (N, + compressive)"),
            units::N,
            move |m: &SpinePlant| m.loads().segments[s].compression_n,
        )
        .depends_on(NO_INPUTS));
        v.push(V::real_output(
            format!("segment.{seg}.shear"),
            format!(
                "Shear at the lower end of segment {segment}, normal to its chord (N, + toward +Z)"
            ),
            units::N,
            move |m: &SpinePlant| m.loads().segments[s].shear_n,
        )
        .depends_on(NO_INPUTS));
        v.push(V::real_output(
            format!("segment.{seg}.moment"),
            format!(
                "Bending moment at the lower end of segment {segment} (N.mm, + from +X toward +Z)"
            ),
            units::N_MM,
            move |m: &SpinePlant| m.loads().segments[s].moment_nmm,
        )
        .depends_on(NO_INPUTS));
        v.push(
            V::real_output(
                format!("segment.{seg}.follower_angle"),
                format!(
                    "Follower-load angle atan(|shear| / compression) of segment {segment} (deg)"
                ),
                units::DEG,
                move |m: &SpinePlant| m.loads().segments[s].follower_angle_deg,
            )
            .depends_on(NO_INPUTS),
        );
    }
    v
}

/// The whole table.
pub fn table() -> Vec<V> {
    let mut v = parameters();
    v.extend(inputs());
    v.extend(outputs());
    v
}

//! The modelling decisions of the report, taken from the actual parameter structs (so the values
//! cannot drift from what ran), with a note from the model spec where we have one.

use serde::Serialize;
use serde_json::Value;

use super::data::ModellingDecision;

/// Unit suffixes of parameter field names (the project's naming convention), longest first.
const UNIT_SUFFIXES: [(&str, &str); 15] = [
    ("_t_per_mm3", "t/mm³"),
    ("_mm_per_s", "mm/s"),
    ("_n_per_mm2", "N/mm²"),
    ("_nmm2", "N·mm²"),
    ("_nmm", "N·mm"),
    ("_mm_s", "mm·s"),
    ("_mm2", "mm²"),
    ("_mm4", "mm⁴"),
    ("_per_s", "1/s"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_mm", "mm"),
    ("_n", "N"),
    ("_s", "s"),
    ("_t", "t"),
];

/// The unit a field name declares by its suffix (`ramp_time_s` → `s`), or `""`.
pub fn unit_of(field: &str) -> &'static str {
    UNIT_SUFFIXES
        .iter()
        .find(|(suffix, _)| field.ends_with(suffix))
        .map(|(_, u)| *u)
        .unwrap_or("")
}

/// What the paper or the model spec says about a parameter, by field name (plant, controller and
/// master parameters). Unknown fields get no note; their values are still reported.
pub fn note_of(field: &str) -> &'static str {
    match field {
        "loads_n" => "Table 1: P at L1..L5, vertical (-X), fixed direction",
        "ramp_time_s" => "paper: loads reach their values in 0.2 s, then held",
        "origin_distance_mm" => "Table 1: D, muscle origins on the pelvis at (0, ±D)",
        "ei_nmm2" => "paper: EI = 1.9 N·m²",
        "area_mm2" => "paper: A = 1225 mm² (35 mm square section)",
        "second_moment_mm4" => "decided: I of the 35 mm square, E = EI/I",
        "poisson_ratio" => "decided: ν = 0.3 (nothing else of the material is given)",
        "shear_coefficient" => {
            "decided: κ = 5/6 (Timoshenko beam; the paper's Hughes-Liu is shear-deformable)"
        }
        "theory" => "decided: Timoshenko by default, Euler-Bernoulli as an option",
        "elements_per_segment" => {
            "paper: five beam elements, mesh sensitivity verified; here a parameter"
        }
        "node_x_mm" | "node_z_mm" => {
            "Table 2 geometry; decided: stress-free in this shape, and the target"
        }
        "f_max_n" => "paper: f_max = 800 N for every muscle",
        "passive_force" => {
            "decided: Eq. 4 passive term off by default (it adds ~290 N at L5-S1 that \
                            Table 3 does not show)"
        }
        "density_t_per_mm3" | "vertebra_mass_t" | "vertebra_radius_of_gyration_mm" => {
            "decided: the paper is quasi-static with unstated beam density; mass only sets the transient"
        }
        "rayleigh_alpha_per_s" | "rayleigh_beta_s" => {
            "decided: damping of the surrounding tissue, not modelled by the paper"
        }
        "rho_infinity"
        | "max_substep_s"
        | "min_substep_s"
        | "newton_tolerance_n"
        | "max_newton_iterations" => {
            "decided: implicit generalised-α integrator with Newton iterations"
        }
        "lateral_deflection_bound_mm" => {
            "decided: the bound beyond which a run is reported unstable"
        }
        "target_z_mm" => "paper: the controller maintains the primary Z of Table 2",
        "h1" | "h2" | "h3" | "critic_gains" => "paper: h1 = h2 = h3 = 2 (critic r_e, Fig. 2)",
        "k_alpha" => "paper: k_α = 0.2 (activation penalty, Eq. 10)",
        "k_e" => "paper: k_e = 15, 7, 2.5, 1, 0.1 for L1..L5",
        "eta_per_s" => "decided: learning rate η of the weight rule (paper unpublished)",
        "error_scale_mm" | "error_rate_scale_mm_per_s" => {
            "decided: input normalisation of the fuzzy network (paper unpublished)"
        }
        "critic_error_limit_mm" => {
            "decided: the critic's error and error rate saturated (e at ±e_c, ė at ±ė_s), so one bad sample cannot throw the learning into another attractor"
        }
        "membership_count" | "membership_width" => {
            "decided: n × n Gaussian memberships, zero-order Takagi-Sugeno (paper unpublished)"
        }
        _ => "",
    }
}

fn format_value(v: &Value) -> String {
    match v {
        Value::Null => "none".into(),
        Value::Bool(b) => if *b { "on" } else { "off" }.into(),
        Value::Number(n) => match n.as_f64() {
            Some(x) if n.is_f64() => format_number(x),
            _ => n.to_string(),
        },
        Value::String(s) => s.clone(),
        Value::Array(a) => {
            let parts: Vec<String> = a.iter().map(format_value).collect();
            format!("[{}]", parts.join(", "))
        }
        Value::Object(_) => v.to_string(),
    }
}

/// A number as the report prints parameters: up to 6 significant digits, no trailing zeros.
pub fn format_number(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if !(1e-3..1e6).contains(&a) {
        return format!("{x:e}");
    }
    let digits = (5 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// One decision per field of `params` (flattened one level into nested structs as `outer.inner`),
/// value as serialised, unit from the field's suffix, note from the model spec.
pub fn from_params<T: Serialize>(group: &str, params: &T) -> Vec<ModellingDecision> {
    let mut out = Vec::new();
    match serde_json::to_value(params) {
        Ok(Value::Object(map)) => {
            for (name, value) in map {
                match &value {
                    Value::Object(inner) => {
                        for (n2, v2) in inner {
                            out.push(decision(group, &format!("{name}.{n2}"), n2, v2));
                        }
                    }
                    _ => out.push(decision(group, &name, &name, &value)),
                }
            }
        }
        Ok(other) => out.push(decision(group, group, group, &other)),
        Err(e) => out.push(ModellingDecision {
            group: group.into(),
            name: "(unserialisable)".into(),
            value: e.to_string(),
            unit: String::new(),
            note: String::new(),
        }),
    }
    out
}

fn decision(group: &str, name: &str, field: &str, value: &Value) -> ModellingDecision {
    ModellingDecision {
        group: group.into(),
        name: name.into(),
        value: format_value(value),
        unit: unit_of(field).into(),
        note: note_of(field).into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Synthetic {
        ramp_time_s: f64,
        loads_n: [f64; 2],
        passive_force: bool,
        density_t_per_mm3: f64,
        elements_per_segment: usize,
    }

    #[test]
    fn flattens_fields_with_units_and_notes() {
        let d = from_params(
            "plant",
            &Synthetic {
                ramp_time_s: 0.2,
                loads_n: [635.0, 0.0],
                passive_force: false,
                density_t_per_mm3: 1.1e-9,
                elements_per_segment: 1,
            },
        );
        let get = |n: &str| d.iter().find(|x| x.name == n).unwrap();
        assert_eq!(get("ramp_time_s").value, "0.2");
        assert_eq!(get("ramp_time_s").unit, "s");
        assert_eq!(get("loads_n").value, "[635, 0]");
        assert_eq!(get("loads_n").unit, "N");
        assert_eq!(get("passive_force").value, "off");
        assert_eq!(get("density_t_per_mm3").unit, "t/mm³");
        assert_eq!(get("density_t_per_mm3").value, "1.1e-9");
        assert_eq!(get("elements_per_segment").value, "1");
        assert!(get("passive_force").note.contains("290 N"));
    }

    #[test]
    fn numbers_print_compactly() {
        assert_eq!(format_number(1_900_000.0), "1.9e6");
        assert_eq!(format_number(0.833333333), "0.833333");
        assert_eq!(format_number(15.19), "15.19");
    }
}

#![allow(clippy::needless_range_loop)]
//! Hill curves, parameter validation, mesh, banded solver and output conventions.

use fmu_plant::banded::BandMatrix;
use fmu_plant::muscle::{Muscle, force_length, force_velocity, passive_force_length};
use fmu_plant::{Plant, PlantError, PlantInputs, PlantParams, PlantState};
use nalgebra::{DMatrix, DVector};

#[test]
fn hill_curves_have_the_published_values() {
    // Eq. 2 at λ = 1: 5.1 - 29 + 56 - 41 + 10 = 1.1 exactly (up to rounding).
    assert!((force_length(1.0).0 - 1.1).abs() < 1e-12);
    // Its maximum is at λ = 1 (derivative zero there).
    assert!(force_length(1.0).1.abs() < 1e-12);
    // Eq. 3 at rest: 0.1433 / (0.1074 + exp(-1.409 sinh 1.6)) = 1.00497 ≈ 1.005.
    assert!((force_velocity(0.0).0 - 1.005).abs() < 1e-3);
    // Eccentric limit 0.1433 / 0.1074 = 1.334; concentric limit 0.
    assert!((force_velocity(5.0).0 - 0.1433 / 0.1074).abs() < 1e-9);
    assert!(force_velocity(-5.0).0 < 1e-12);
    // Eq. 4 at λ = 1: exp(-2.996) = 0.04998 ≈ 0.05.
    assert!((passive_force_length(1.0).0 - 0.05).abs() < 1e-3);
    // f_l is clamped at ≥ 0 where the quartic is negative (λ = 1.6).
    assert_eq!(force_length(1.6), (0.0, 0.0));
    // f_v increases with lengthening velocity.
    assert!(force_velocity(0.1).0 > force_velocity(0.0).0);
    assert!(force_velocity(-0.1).0 < force_velocity(0.0).0);
}

#[test]
fn lengthening_is_positive_velocity_and_raises_the_force() {
    let origin = [0.0, -50.0];
    let node = [190.0, 10.0];
    let m = Muscle::new(origin, node, 800.0, false);
    // l̇_max = l0 / 0.1 s.
    assert!((m.max_velocity_mm_per_s() - 10.0 * m.rest_length_mm).abs() < 1e-9);
    let e = [
        (node[0] - origin[0]) / m.rest_length_mm,
        (node[1] - origin[1]) / m.rest_length_mm,
    ];
    let away = m.response(node, [10.0 * e[0], 10.0 * e[1]], 0.5);
    let still = m.response(node, [0.0, 0.0], 0.5);
    let toward = m.response(node, [-10.0 * e[0], -10.0 * e[1]], 0.5);
    assert!((away.velocity_mm_per_s - 10.0).abs() < 1e-9);
    assert!(away.tension_n > still.tension_n && still.tension_n > toward.tension_n);
    // At rest length and zero velocity: F = f_max α f_l(1) f_v(0).
    let expected = 800.0 * 0.5 * 1.1 * force_velocity(0.0).0;
    assert!((still.tension_n - expected).abs() < 1e-9);
    // The force pulls the node toward the origin.
    assert!(still.force_n[0] < 0.0 && still.force_n[1] < 0.0);
}

fn expect_invalid(p: PlantParams, field: &str) {
    match Plant::new(p) {
        Err(PlantError::InvalidParameter { name, allowed, .. }) => {
            assert!(name.contains(field), "expected {field}, got {name}");
            assert!(!allowed.is_empty());
        }
        other => panic!(
            "{field}: expected InvalidParameter, got {:?}",
            other.map(|_| ())
        ),
    }
}

#[test]
fn bad_parameters_are_rejected_naming_the_field_and_range() {
    let d = PlantParams::default;
    expect_invalid(
        PlantParams {
            ei_nmm2: 0.0,
            ..d()
        },
        "ei_nmm2",
    );
    expect_invalid(
        PlantParams {
            ei_nmm2: -1.0,
            ..d()
        },
        "ei_nmm2",
    );
    expect_invalid(
        PlantParams {
            area_mm2: 0.0,
            ..d()
        },
        "area_mm2",
    );
    expect_invalid(
        PlantParams {
            area_mm2: -5.0,
            ..d()
        },
        "area_mm2",
    );
    expect_invalid(
        PlantParams {
            density_t_per_mm3: -1e-9,
            ..d()
        },
        "density_t_per_mm3",
    );
    expect_invalid(
        PlantParams {
            elements_per_segment: 0,
            ..d()
        },
        "elements_per_segment",
    );
    expect_invalid(
        PlantParams {
            vertebra_mass_t: -1.0,
            ..d()
        },
        "vertebra_mass_t",
    );
    expect_invalid(
        PlantParams {
            rho_infinity: 1.5,
            ..d()
        },
        "rho_infinity",
    );
    expect_invalid(
        PlantParams {
            poisson_ratio: 0.7,
            ..d()
        },
        "poisson_ratio",
    );
    expect_invalid(
        PlantParams {
            min_substep_s: 1.0,
            ..d()
        },
        "min_substep_s",
    );
    let nan = f64::NAN;
    let mut loads = d();
    loads.loads_n[2] = nan;
    expect_invalid(loads, "loads_n[2]");
    let mut geo = d();
    geo.node_z_mm[1] = nan;
    expect_invalid(geo, "node_z_mm[1]");
    for (field, p) in [
        (
            "ramp_time_s",
            PlantParams {
                ramp_time_s: nan,
                ..d()
            },
        ),
        (
            "origin_distance_mm",
            PlantParams {
                origin_distance_mm: nan,
                ..d()
            },
        ),
        (
            "ei_nmm2",
            PlantParams {
                ei_nmm2: nan,
                ..d()
            },
        ),
        (
            "area_mm2",
            PlantParams {
                area_mm2: nan,
                ..d()
            },
        ),
        (
            "second_moment_mm4",
            PlantParams {
                second_moment_mm4: nan,
                ..d()
            },
        ),
        (
            "poisson_ratio",
            PlantParams {
                poisson_ratio: nan,
                ..d()
            },
        ),
        (
            "shear_coefficient",
            PlantParams {
                shear_coefficient: nan,
                ..d()
            },
        ),
        (
            "f_max_n",
            PlantParams {
                f_max_n: nan,
                ..d()
            },
        ),
        (
            "density_t_per_mm3",
            PlantParams {
                density_t_per_mm3: nan,
                ..d()
            },
        ),
        (
            "vertebra_mass_t",
            PlantParams {
                vertebra_mass_t: nan,
                ..d()
            },
        ),
        (
            "vertebra_radius_of_gyration_mm",
            PlantParams {
                vertebra_radius_of_gyration_mm: nan,
                ..d()
            },
        ),
        (
            "rayleigh_alpha_per_s",
            PlantParams {
                rayleigh_alpha_per_s: nan,
                ..d()
            },
        ),
        (
            "rayleigh_beta_s",
            PlantParams {
                rayleigh_beta_s: nan,
                ..d()
            },
        ),
        (
            "rho_infinity",
            PlantParams {
                rho_infinity: nan,
                ..d()
            },
        ),
        (
            "max_substep_s",
            PlantParams {
                max_substep_s: nan,
                ..d()
            },
        ),
        (
            "min_substep_s",
            PlantParams {
                min_substep_s: nan,
                ..d()
            },
        ),
        (
            "newton_tolerance_n",
            PlantParams {
                newton_tolerance_n: nan,
                ..d()
            },
        ),
        (
            "lateral_deflection_bound_mm",
            PlantParams {
                lateral_deflection_bound_mm: nan,
                ..d()
            },
        ),
    ] {
        expect_invalid(p, field);
    }
    assert!(PlantParams::case(0).is_err() && PlantParams::case(6).is_err());
    // The message is one readable line naming the field and the range.
    let msg = Plant::new(PlantParams {
        ei_nmm2: -1.0,
        ..d()
    })
    .unwrap_err()
    .to_string();
    assert!(
        msg.contains("ei_nmm2") && msg.contains("in [1e-16, 1e22]") && !msg.contains('\n'),
        "{msg}"
    );
}

#[test]
fn the_five_cases_have_table_1_values() {
    let c4 = PlantParams::case(4).unwrap();
    assert_eq!(c4.loads_n, [110.0; 5]);
    assert_eq!(c4.origin_distance_mm, 25.0);
    assert_eq!(PlantParams::case(1).unwrap(), PlantParams::default());
    for n in 1..=5 {
        PlantParams::case(n).unwrap().validate().unwrap();
    }
}

#[test]
fn mesh_puts_intermediate_nodes_on_the_chords() {
    for k in [1, 3, 8] {
        let plant = Plant::new(PlantParams {
            elements_per_segment: k,
            ..PlantParams::default()
        })
        .unwrap();
        assert_eq!(plant.n_dofs(), 3 * 5 * k);
        assert_eq!(plant.reference_position_mm(0), [190.0, 10.0]);
        assert_eq!(plant.reference_position_mm(4), [38.0, 0.4]);
        let nodes = &plant.mesh().nodes;
        // Node j of the L3-L4 segment (between L4 = (80, 1.7) and L3 = (105, 3.0)).
        let lo = 2 * k;
        for j in 0..=k {
            let t = j as f64 / k as f64;
            let p = nodes[lo + j];
            assert!((p[0] - (80.0 + 25.0 * t)).abs() < 1e-12);
            assert!((p[1] - (1.7 + 1.3 * t)).abs() < 1e-12);
        }
        // Vertebra dofs are (u_x, u_z, θ) of the vertebra nodes.
        assert_eq!(
            plant.vertebra_dofs(4),
            [3 * (k - 1), 3 * (k - 1) + 1, 3 * (k - 1) + 2]
        );
        assert_eq!(plant.muscle_origin_mm(1), [0.0, 50.0]);
        let l0 = (190.0f64).hypot(60.0);
        assert!((plant.muscle_rest_length_mm(0) - l0).abs() < 1e-12);
    }
}

#[test]
fn banded_lu_with_pivoting_solves_indefinite_systems() {
    let n = 30;
    let mut band = BandMatrix::new(n, 5, 5);
    let mut dense = DMatrix::zeros(n, n);
    // Indefinite, with tiny diagonal entries that need pivoting.
    for i in 0..n {
        for j in i.saturating_sub(5)..(i + 6).min(n) {
            let v = if i == j {
                1e-14 * (i as f64)
            } else {
                ((i * 7 + j * 3) as f64).sin()
            };
            band.add(i, j, v);
            dense[(i, j)] = v;
        }
    }
    let x_true = DVector::from_fn(n, |i, _| (i as f64 * 0.37).cos());
    let b = &dense * &x_true;
    let mut x = b.as_slice().to_vec();
    assert!(band.factor());
    band.solve(&mut x);
    let err = x
        .iter()
        .zip(x_true.iter())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(err < 1e-10, "banded solve error {err}");
}

/// Static equilibrium of a plant by Newton on the public residual.
fn static_equilibrium(plant: &Plant, act: &[f64; 10]) -> Vec<f64> {
    let n = plant.n_dofs();
    let mut u = vec![0.0; n];
    for _ in 0..50 {
        let (r, j) = plant.static_residual_and_tangent(&u, act, 10.0);
        let r = DVector::from_vec(r);
        if r.amax() < 1e-10 {
            return u;
        }
        let du = j.lu().solve(&(-r)).unwrap();
        for i in 0..n {
            u[i] += du[i];
        }
    }
    panic!("no static equilibrium");
}

#[test]
fn segment_loads_follow_the_convention() {
    // 60 N at L1 only (stable without muscles) and one active muscle L1_left.
    let p = 60.0;
    let plant = Plant::new(PlantParams {
        loads_n: [p, 0.0, 0.0, 0.0, 0.0],
        elements_per_segment: 2,
        ..PlantParams::default()
    })
    .unwrap();
    for act_l1_left in [0.0, 0.02] {
        let mut act = [0.0; 10];
        act[0] = act_l1_left;
        let u = static_equilibrium(&plant, &act);
        let state = PlantState {
            time_s: 10.0,
            displacement: u.clone(),
            velocity: vec![0.0; u.len()],
            acceleration: vec![0.0; u.len()],
            clamp_reported: [false; 10],
            newton_matrix: None,
        };
        let inputs = PlantInputs {
            activation: act,
            extra_load_n: [0.0; 5],
            extra_moment_nmm: [0.0; 5],
        };
        let out = plant.outputs(&state, &inputs);
        // Everything above every segment: the load (-P, 0) and the muscle force at L1.
        let l1 = out.nodes[0];
        let o = plant.muscle_origin_mm(0);
        let f_m = out.muscles[0].force_n;
        let lm = out.muscles[0].length_mm;
        let fm = [-f_m * (l1.x_mm - o[0]) / lm, -f_m * (l1.z_mm - o[1]) / lm];
        let f = [-p + fm[0], fm[1]];
        for s in 0..5 {
            let seg = out.segments[s];
            let (upper, lower) = if s == 4 {
                ([out.nodes[4].x_mm, out.nodes[4].z_mm], [0.0, 0.0])
            } else {
                (
                    [out.nodes[s].x_mm, out.nodes[s].z_mm],
                    [out.nodes[s + 1].x_mm, out.nodes[s + 1].z_mm],
                )
            };
            let (dx, dz) = (upper[0] - lower[0], upper[1] - lower[1]);
            let len = dx.hypot(dz);
            let t = [dx / len, dz / len];
            let nrm = [-t[1], t[0]];
            let comp = -(f[0] * t[0] + f[1] * t[1]);
            let shear = f[0] * nrm[0] + f[1] * nrm[1];
            // Moment of the forces above about the lower node, + from +X toward +Z.
            let m_load = (l1.x_mm - lower[0]) * f[1] - (l1.z_mm - lower[1]) * f[0];
            assert!(
                (seg.compression_n - comp).abs() < 1e-6,
                "s{s}: {} vs {comp}",
                seg.compression_n
            );
            assert!(
                (seg.shear_n - shear).abs() < 1e-6,
                "s{s}: {} vs {shear}",
                seg.shear_n
            );
            assert!(
                (seg.moment_nmm - m_load).abs() < 1e-4,
                "s{s}: {} vs {m_load}",
                seg.moment_nmm
            );
            let angle = (seg.shear_n.abs() / seg.compression_n).atan().to_degrees();
            assert!((seg.follower_angle_deg - angle).abs() < 1e-9);
        }
    }
}

#[test]
fn plant_and_state_can_cross_threads() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Plant>();
    assert_send_sync::<PlantState>();
    // Two threads stepping one shared plant get the same result as one thread alone.
    let plant = Plant::new(PlantParams::case(3).unwrap()).unwrap();
    let inputs = PlantInputs::default();
    let run = |p: &Plant| {
        let mut s = p.initial_state();
        for _ in 0..100 {
            p.advance(&mut s, &inputs, 1e-3).unwrap();
        }
        s
    };
    let alone = run(&plant);
    let (a, b) = std::thread::scope(|sc| {
        let ha = sc.spawn(|| run(&plant));
        let hb = sc.spawn(|| run(&plant));
        (ha.join().unwrap(), hb.join().unwrap())
    });
    assert_eq!(a, alone);
    assert_eq!(b, alone);
}

#![allow(clippy::needless_range_loop)]
//! Dynamic verification: natural frequencies (distributed mass, and the tip mass a load
//! carries), the decay rate of mass-proportional damping, energy conservation of the
//! non-dissipative integrator, uncontrolled instability of all five cases, settling under a
//! small load, sub-stepping, inputs checking and state save/restore.

use fmu_plant::banded::BandMatrix;
use fmu_plant::names::NODE_NAMES;
use fmu_plant::{BeamTheory, Plant, PlantError, PlantInputs, PlantParams};
use nalgebra::DVector;

fn straight_column(l: f64, k: usize) -> PlantParams {
    PlantParams {
        loads_n: [0.0; 5],
        node_x_mm: [l, 0.8 * l, 0.6 * l, 0.4 * l, 0.2 * l],
        node_z_mm: [0.0; 5],
        theory: BeamTheory::EulerBernoulli,
        elements_per_segment: k,
        ..PlantParams::default()
    }
}

/// Lowest ω² of K0 φ = ω² M φ (lumped M) by inverse iteration with the banded LU.
fn lowest_omega_squared(plant: &Plant) -> f64 {
    lowest_mode(plant).0
}

/// Lowest ω² (rad²/s²) of K0 φ = ω² M φ (lumped M) and its mode φ (M-normalised), by inverse
/// iteration with the banded LU.
fn lowest_mode(plant: &Plant) -> (f64, Vec<f64>) {
    let n = plant.n_dofs();
    let k = plant.reference_stiffness();
    let mut band = BandMatrix::new(n, 5, 5);
    for i in 0..n {
        for j in i.saturating_sub(5)..(i + 6).min(n) {
            band.add(i, j, k[(i, j)]);
        }
    }
    assert!(band.factor());
    let m = plant.lumped_mass();
    let mut x = vec![1.0; n];
    let mut lambda = 0.0;
    for _ in 0..200 {
        let mut y: Vec<f64> = x.iter().zip(m).map(|(x, m)| x * m).collect();
        band.solve(&mut y);
        let kyy: f64 = {
            let yv = DVector::from_vec(y.clone());
            (yv.transpose() * &k * &yv)[(0, 0)]
        };
        let myy: f64 = y.iter().zip(m).map(|(y, m)| m * y * y).sum();
        let new = kyy / myy;
        let norm = myy.sqrt();
        x = y.iter().map(|v| v / norm).collect();
        if (new - lambda).abs() < 1e-14 * new {
            lambda = new;
            break;
        }
        lambda = new;
    }
    (lambda, x)
}

#[test]
fn first_natural_frequency_of_a_cantilever() {
    // A slender (L/r = 99) Euler-Bernoulli cantilever with distributed (lumped) mass only: the
    // analytic ω1 = (1.8751)² √(EI/(ρA L⁴)) ignores rotary inertia, whose effect here is ~1e-4.
    let l = 1000.0;
    let params = PlantParams {
        vertebra_mass_t: 0.0,
        ..straight_column(l, 8)
    };
    let plant = Plant::new(params.clone()).unwrap();
    let omega = lowest_omega_squared(&plant).sqrt();
    let beta_l: f64 = 1.875_104_068_711_96;
    let rho_a = params.density_t_per_mm3 * params.area_mm2;
    let expected = beta_l.powi(2) * (params.ei_nmm2 / (rho_a * l.powi(4))).sqrt();
    let rel = (omega - expected).abs() / expected;
    eprintln!("ω1 = {omega} rad/s, analytic {expected} rad/s, rel {rel:e}");
    // Achieved 5.2e-4 (lumped mass on 40 elements, and the rotary inertia the formula leaves
    // out). 2e-3 is four times that; the mass or EI off by 1 % moves ω1 by 5e-3.
    assert!(rel < 2e-3, "ω1 {omega} vs {expected} ({rel:e})");
}

#[test]
fn tip_mass_cantilever_frequency_with_the_mass_its_load_carries() {
    // No beam density and no vertebra masses: the only mass is the one a 100 N load at L1
    // carries, P/g. The lateral mode of this massless cantilever has ω² = 1/(M (L³/3EI + L/κGA))
    // (the tip flexibility of either interpolation is exact; the axial mode is far above). K0 is
    // the stiffness of the unloaded reference shape, so the load itself does not enter.
    let l = 190.0;
    let p = 100.0;
    let standard_gravity_mm_per_s2 = 9806.65;
    for theory in [BeamTheory::EulerBernoulli, BeamTheory::Timoshenko] {
        let params = PlantParams {
            loads_n: [p, 0.0, 0.0, 0.0, 0.0],
            density_t_per_mm3: 0.0,
            vertebra_mass_t: 0.0,
            vertebra_radius_of_gyration_mm: 0.0,
            carried_mass_from_loads: true,
            theory,
            ..straight_column(l, 2)
        };
        let plant = Plant::new(params.clone()).unwrap();
        let omega2 = lowest_omega_squared(&plant);
        let mut flexibility_mm_per_n = l.powi(3) / (3.0 * params.ei_nmm2);
        if theory == BeamTheory::Timoshenko {
            flexibility_mm_per_n +=
                l / (params.shear_coefficient * params.shear_modulus_n_per_mm2() * params.area_mm2);
        }
        let expected = standard_gravity_mm_per_s2 / (p * flexibility_mm_per_n);
        let rel = (omega2 - expected).abs() / expected;
        eprintln!("{theory:?}: ω² {omega2} vs {expected} rad²/s², rel {rel:.1e}");
        // Rounding only (achieved: 5.6e-14 Euler-Bernoulli, 6.6e-15 Timoshenko); 3e-13 is five
        // times the larger. Without the carried mass there is no mass at all.
        assert!(
            rel < 3e-13,
            "{theory:?}: ω² {omega2} vs {expected} ({rel:e})"
        );
    }
}

#[test]
fn mass_proportional_damping_decays_the_lowest_mode_at_half_alpha() {
    // With C = αM every mode decays as e^(−αt/2). Started at rest in the lowest mode, the
    // motion is φ e^(−σt) (cos ω_d t + σ/ω_d sin ω_d t), σ = α/2, ω_d = √(ω² − σ²): after each
    // damped period T_d = 2π/ω_d the shape is φ again, scaled by e^(−σ T_d). ρ∞ = 1 adds no
    // numerical damping.
    let alpha_per_s = 0.6;
    let params = PlantParams {
        loads_n: [0.0; 5],
        rayleigh_alpha_per_s: alpha_per_s,
        rayleigh_beta_s: 0.0,
        rho_infinity: 1.0,
        newton_tolerance_n: 1e-12,
        ..PlantParams::default()
    };
    let plant = Plant::new(params).unwrap();
    let (omega2, phi) = lowest_mode(&plant);
    let sigma = 0.5 * alpha_per_s;
    let damped_period_s = 2.0 * std::f64::consts::PI / (omega2 - sigma * sigma).sqrt();
    let tip_z = plant.vertebra_dofs(0)[1];
    let amplitude_mm = 0.05;
    let mut state = plant.initial_state();
    state.displacement = phi.iter().map(|x| x * amplitude_mm / phi[tip_z]).collect();
    // At rest: a0 = −M⁻¹ f_int(u0).
    let (fint, _) = plant.beam_internal_force_and_tangent(&state.displacement);
    state.acceleration = fint
        .iter()
        .zip(plant.lumped_mass())
        .map(|(f, m)| -f / m)
        .collect();
    let u0 = state.displacement.clone();
    let inputs = PlantInputs::default();
    let mut worst = 0.0f64;
    for periods in 1..=3 {
        plant.advance(&mut state, &inputs, damped_period_s).unwrap();
        let decay = (-sigma * damped_period_s * periods as f64).exp();
        // Lateral displacement of every vertebra against the decayed mode.
        let err = (0..5)
            .map(|level| {
                let z = plant.vertebra_dofs(level)[1];
                (state.displacement[z] - decay * u0[z]).abs()
            })
            .fold(0.0f64, f64::max)
            / (decay * amplitude_mm);
        eprintln!(
            "after {periods} damped periods ({damped_period_s} s each): tip {} mm, expected {} mm, shape off by {err:.1e} of the amplitude",
            state.displacement[tip_z],
            decay * amplitude_mm
        );
        worst = worst.max(err);
    }
    // Achieved 1.4e-5 of the amplitude at most (7e-6 to 1.7e-5 with α from 0.5 to 1.2 /s);
    // 6e-5 is four times that. α wrong by 10 % moves the first period's amplitude by 6 %.
    assert!(worst < 6e-5, "decay off by {worst:e} of the amplitude");
}

#[test]
fn undamped_small_vibration_keeps_its_energy_over_1000_periods() {
    let params = PlantParams {
        loads_n: [0.0; 5],
        rayleigh_alpha_per_s: 0.0,
        rayleigh_beta_s: 0.0,
        rho_infinity: 1.0,
        newton_tolerance_n: 1e-12,
        ..PlantParams::default()
    };
    let plant = Plant::new(params).unwrap();
    let n = plant.n_dofs();
    let period = 2.0 * std::f64::consts::PI / lowest_omega_squared(&plant).sqrt();
    // Initial shape: the static deflection under a lateral tip force, scaled to 0.05 mm at L1
    // (geometric non-linearity ~ 3e-4 of the amplitude).
    let k0 = plant.reference_stiffness();
    let mut f = DVector::zeros(n);
    f[plant.vertebra_dofs(0)[1]] = 1.0;
    let u0 = k0.lu().solve(&f).unwrap();
    let scale = 0.05 / u0[plant.vertebra_dofs(0)[1]];
    let mut state = plant.initial_state();
    state.displacement = u0.iter().map(|x| x * scale).collect();
    // Consistent initial acceleration a0 = -M⁻¹ f_int(u0).
    let (fint, _) = plant.beam_internal_force_and_tangent(&state.displacement);
    state.acceleration = fint
        .iter()
        .zip(plant.lumped_mass())
        .map(|(f, m)| -f / m)
        .collect();
    let energy = |s: &fmu_plant::PlantState| {
        plant.strain_energy_nmm(&s.displacement) + plant.kinetic_energy_nmm(&s.velocity)
    };
    let e0 = energy(&state);
    let inputs = PlantInputs::default();
    let h = period / 40.0;
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        plant.advance(&mut state, &inputs, 40.0 * h).unwrap();
        worst = worst.max((energy(&state) - e0).abs() / e0);
    }
    eprintln!("period {period} s, worst relative energy error over 1000 periods {worst:e}");
    // Required: 1e-4 relative over 1000 periods with ρ∞ = 1; achieved 2.6e-6 with the default
    // masses, and of that order wherever measured: 2.1e-6 and 1.2e-10 with EI (and I) 1 % lower
    // and higher, 3.5e-6 with the first defaults' 50 kg and 35/√6 mm, 4.7e-6 with
    // newton_tolerance_n = 1e-7, 5.1e-6 with 1e-300. The drift is the work of the residual the
    // Newton iteration accepts: this vibration's forces are ~1e-5 N, and when the iteration added
    // a round-off bound sized for the largest mass (a rotary inertia, 10 t·mm²) and 1 mm to every
    // dof's tolerance (4e-7 N here) the drift was 3.0e-3 at these masses and jumped between
    // 2.4e-7 and 4.3e-4 with EI ±1 %; solved to round-off it is the figures above.
    assert!(worst < 1e-4, "energy drift {worst:e}");
}

#[test]
fn uncontrolled_cases_fail_with_the_typed_instability_error_within_2_s() {
    for case in 1..=5u8 {
        let plant = Plant::new(PlantParams::case(case).unwrap()).unwrap();
        let mut state = plant.initial_state();
        let inputs = PlantInputs::default();
        let mut outcome = None;
        for _ in 0..2000 {
            match plant.advance(&mut state, &inputs, 1e-3) {
                Ok(_) => {
                    assert!(
                        state.displacement.iter().all(|x| x.is_finite()),
                        "NaN in case {case}"
                    );
                }
                Err(e) => {
                    outcome = Some(e);
                    break;
                }
            }
        }
        match outcome {
            Some(PlantError::Unstable {
                time_s,
                node,
                deflection_mm,
            }) => {
                eprintln!("case {case}: unstable at {time_s} s, node {node}, {deflection_mm} mm");
                assert!(time_s > 0.0 && time_s <= 2.0, "case {case}: time {time_s}");
                assert!(
                    NODE_NAMES.contains(&node.as_str()),
                    "case {case}: node {node}"
                );
                assert!(deflection_mm.abs() > plant.params().lateral_deflection_bound_mm);
                assert!(deflection_mm.is_finite());
            }
            other => panic!("case {case}: expected Unstable within 2 s, got {other:?}"),
        }
    }
}

#[test]
fn a_small_load_settles_at_the_static_equilibrium() {
    // 20 N at L1 (below the ~130 N buckling load): the column must come to rest at the static
    // solution. 10 ms calls exercise the sub-stepping (10 sub-steps of 1 ms each). The default
    // masses: the slowest mode is overdamped and decays at about k / (α m), here ~1.1 /s, so the
    // run lasts 20 s (with the first defaults' 50 kg, 0.55 mm was left after 8 s).
    let params = PlantParams {
        loads_n: [20.0, 0.0, 0.0, 0.0, 0.0],
        ..PlantParams::default()
    };
    let plant = Plant::new(params).unwrap();
    let mut state = plant.initial_state();
    let inputs = PlantInputs::default();
    for _ in 0..2000 {
        let r = plant.advance(&mut state, &inputs, 1e-2).unwrap();
        assert_eq!(r.substeps, 10);
    }
    let n = plant.n_dofs();
    let act = [0.0; 10];
    let mut u = vec![0.0; n];
    for _ in 0..30 {
        let (r, j) = plant.static_residual_and_tangent(&u, &act, 10.0);
        let du = j.lu().solve(&(-DVector::from_vec(r))).unwrap();
        for i in 0..n {
            u[i] += du[i];
        }
    }
    let diff = u
        .iter()
        .zip(&state.displacement)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let vmax = state.velocity.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    eprintln!("after 20 s: |u - u_static| = {diff:e} mm, max |v| = {vmax:e}");
    // Damped decay of the transient: ~2 mm of deflection down to 9.8e-7 mm after 8 s, 1.3e-10 mm
    // after 16 s and 2.0e-10 mm after 20 s (2.3e-10 mm after 24 s: what is left is the Newton
    // tolerance's, no longer the transient), with a largest velocity of 8.1e-8 mm/s at 20 s. The
    // bounds are 2.5 and 12 times that: a wrong static load, stiffness or a damping that does not
    // decay leaves far more (the 8 s state is 2000 times the bound).
    assert!(diff < 5e-10, "not at the static solution: {diff}");
    assert!(vmax < 1e-6, "not at rest: {vmax}");
}

#[test]
fn one_long_call_equals_many_short_calls() {
    let plant = Plant::new(PlantParams::case(3).unwrap()).unwrap();
    let inputs = PlantInputs {
        activation: [0.02, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        extra_load_n: [0.0; 5],
        extra_moment_nmm: [0.0; 5],
    };
    let mut a = plant.initial_state();
    let mut b = plant.initial_state();
    let r = plant.advance(&mut a, &inputs, 0.05).unwrap();
    assert_eq!(r.substeps, 50);
    for _ in 0..50 {
        plant.advance(&mut b, &inputs, 1e-3).unwrap();
    }
    let diff = a
        .displacement
        .iter()
        .zip(&b.displacement)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    let scale = a.displacement.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    eprintln!(
        "one call vs 50 calls: largest difference {diff:e} mm (or rad), largest |u| {scale:e}"
    );
    // Same sub-steps; only the Newton iterates can differ (the modified-Newton matrix is
    // refreshed at other iterates). Achieved 7.4e-13 mm on displacements up to 0.72 mm with the
    // default masses (1.1e-14 on 0.22 mm with the first defaults' 50 kg, which move less in the
    // 50 ms); 3e-12 leaves room for a different iteration count, is far below the Newton
    // increment tolerance (1e-8 mm) and catches any change of the sub-stepping.
    assert!(diff < 3e-12, "difference {diff}");
    assert!((a.time_s - 0.05).abs() < 1e-15 && (b.time_s - 0.05).abs() < 1e-12);
}

#[test]
fn the_iteration_matrix_is_factorised_only_when_an_iteration_needs_it() {
    // Unloaded and inactive, the column at rest stays there: the predictor is the solution, so
    // the step factorises no matrix (the refresh a new step size asks for is deferred).
    let plant = Plant::new(straight_column(100.0, 2)).unwrap();
    let mut state = plant.initial_state();
    let r = plant
        .advance(&mut state, &PlantInputs::default(), 1e-3)
        .unwrap();
    assert_eq!((r.newton_iterations, r.tangent_updates), (0, 0), "{r:?}");
    // An activation moves it: the deferred matrix is built before the first solve.
    let inputs = PlantInputs {
        activation: [0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        extra_load_n: [0.0; 5],
        extra_moment_nmm: [0.0; 5],
    };
    let r = plant.advance(&mut state, &inputs, 1e-3).unwrap();
    assert!(r.newton_iterations > 0 && r.tangent_updates >= 1, "{r:?}");
}

#[test]
fn nan_activation_is_rejected_and_the_state_is_unchanged() {
    let plant = Plant::new(PlantParams::case(1).unwrap()).unwrap();
    let mut state = plant.initial_state();
    plant
        .advance(&mut state, &PlantInputs::default(), 0.01)
        .unwrap();
    let before = state.clone();
    let mut inputs = PlantInputs::default();
    inputs.activation[3] = f64::NAN;
    match plant.advance(&mut state, &inputs, 1e-3) {
        Err(PlantError::InvalidInput { name, .. }) => {
            assert!(
                name.contains("activation[3]") && name.contains("L2_right"),
                "{name}"
            )
        }
        other => panic!("expected InvalidInput, got {other:?}"),
    }
    assert_eq!(state, before);
}

#[test]
fn out_of_range_activations_are_clamped_and_reported_once() {
    let plant = Plant::new(PlantParams::case(1).unwrap()).unwrap();
    let mut state = plant.initial_state();
    let mut inputs = PlantInputs::default();
    inputs.activation[0] = 1.5;
    inputs.activation[9] = -0.2;
    let r1 = plant.advance(&mut state, &inputs, 1e-3).unwrap();
    assert_eq!(r1.warnings.len(), 2, "{:?}", r1.warnings);
    assert!(r1.warnings[0].contains("L1_left") && r1.warnings[1].contains("L5_right"));
    let r2 = plant.advance(&mut state, &inputs, 1e-3).unwrap();
    assert!(r2.warnings.is_empty(), "{:?}", r2.warnings);
    let out = plant.outputs(&state, &inputs);
    assert_eq!(out.muscles[0].activation, 1.0);
    assert_eq!(out.muscles[9].activation, 0.0);
    // Clamped input gives exactly the same step as the in-range value.
    let mut s1 = plant.initial_state();
    let mut s2 = plant.initial_state();
    let mut clamped = inputs;
    clamped.activation[0] = 1.0;
    clamped.activation[9] = 0.0;
    plant.advance(&mut s1, &inputs, 1e-3).unwrap();
    plant.advance(&mut s2, &clamped, 1e-3).unwrap();
    let d = s1
        .displacement
        .iter()
        .zip(&s2.displacement)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    // The plant sees the same clamped numbers, so the step is the same to the bit.
    assert_eq!(d, 0.0, "clamped and in-range inputs differ by {d}");
}

#[test]
fn bad_step_sizes_loads_and_states_are_rejected_without_panic() {
    let plant = Plant::new(PlantParams::case(2).unwrap()).unwrap();
    let inputs = PlantInputs::default();
    let mut state = plant.initial_state();
    for h in [-1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            plant.advance(&mut state, &inputs, h),
            Err(PlantError::InvalidInput { .. })
        ));
    }
    let mut bad = inputs;
    bad.extra_load_n[2] = f64::NAN;
    assert!(matches!(
        plant.advance(&mut state, &bad, 1e-3),
        Err(PlantError::InvalidInput { name, .. }) if name.contains("L3")
    ));
    let mut bad = inputs;
    bad.extra_moment_nmm[0] = f64::INFINITY;
    assert!(matches!(
        plant.advance(&mut state, &bad, 1e-3),
        Err(PlantError::InvalidInput { name, .. }) if name.contains("moment") && name.contains("L1")
    ));
    let mut short = plant.initial_state();
    short.velocity.pop();
    assert!(matches!(
        plant.advance(&mut short, &inputs, 1e-3),
        Err(PlantError::InvalidInput { .. })
    ));
    let mut nan_state = plant.initial_state();
    nan_state.displacement[4] = f64::NAN;
    assert!(matches!(
        plant.advance(&mut nan_state, &inputs, 1e-3),
        Err(PlantError::InvalidInput { .. })
    ));
    // h = 0 is a no-op.
    let before = state.clone();
    plant.advance(&mut state, &inputs, 0.0).unwrap();
    assert_eq!(state, before);
    // Outputs of a malformed state do not panic.
    let _ = plant.outputs(&short, &inputs);
}

#[test]
fn state_round_trips_through_json_and_resumes_bit_identically() {
    let params = PlantParams::case(2).unwrap();
    let plant = Plant::new(params.clone()).unwrap();
    let inputs = PlantInputs {
        activation: [0.05, 0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        extra_load_n: [0.0; 5],
        extra_moment_nmm: [0.0; 5],
    };
    let mut state = plant.initial_state();
    for _ in 0..100 {
        plant.advance(&mut state, &inputs, 1e-3).unwrap();
    }
    let text = serde_json::to_string(&state).unwrap();
    let mut restored: fmu_plant::PlantState = serde_json::from_str(&text).unwrap();
    assert_eq!(restored, state);
    // Continue the original on the same plant, the restored copy on a fresh plant (fresh
    // scratch storage): advance is a pure function of (state, inputs, h).
    let fresh = Plant::new(params).unwrap();
    let mut a = state.clone();
    for k in 0..50 {
        let mut inp = inputs;
        inp.activation[0] += 1e-4 * k as f64;
        plant.advance(&mut a, &inp, 1e-3).unwrap();
        fresh.advance(&mut restored, &inp, 1e-3).unwrap();
    }
    let bits = |s: &fmu_plant::PlantState| -> Vec<u64> {
        s.displacement
            .iter()
            .chain(&s.velocity)
            .chain(&s.acceleration)
            .map(|x| x.to_bits())
            .collect()
    };
    assert_eq!(bits(&a), bits(&restored));
    // A rolled-back step redone on the same plant is bit-identical too.
    let saved = a.clone();
    let mut first = a.clone();
    plant.advance(&mut first, &inputs, 1e-3).unwrap();
    plant.advance(&mut a, &inputs, 2e-3).unwrap(); // different step: other matrix in scratch
    let mut again = saved;
    plant.advance(&mut again, &inputs, 1e-3).unwrap();
    assert_eq!(bits(&first), bits(&again));
}

#[test]
fn newton_failure_halves_the_substep_and_then_fails_typed() {
    // A sudden full activation of L1_left at rest under the full load (no ramp) is a violent
    // transient; with only 2 Newton iterations allowed per sub-step, 1 ms sub-steps fail and are
    // halved.
    let params = PlantParams {
        ramp_time_s: 0.0,
        max_newton_iterations: 2,
        ..PlantParams::case(1).unwrap()
    };
    let plant = Plant::new(params.clone()).unwrap();
    let mut inputs = PlantInputs::default();
    inputs.activation[0] = 1.0;
    let mut state = plant.initial_state();
    let r = plant.advance(&mut state, &inputs, 1e-3).unwrap();
    eprintln!("substeps {} for one 1 ms step", r.substeps);
    assert!(r.substeps > 1, "expected halving, got {r:?}");
    assert!((state.time_s - 1e-3).abs() < 1e-15);
    // Without room to halve (min = max sub-step), the same step is a typed NewtonFailed and the
    // state is unchanged.
    let strict = Plant::new(PlantParams {
        min_substep_s: 1e-3,
        ..params
    })
    .unwrap();
    let mut s = strict.initial_state();
    let before = s.clone();
    match strict.advance(&mut s, &inputs, 1e-3) {
        Err(PlantError::NewtonFailed {
            time_s,
            substep_s,
            residual_n,
        }) => {
            assert_eq!(time_s, 0.0);
            assert_eq!(substep_s, 1e-3);
            assert!(residual_n.is_finite() && residual_n > 0.0);
        }
        other => panic!("expected NewtonFailed, got {other:?}"),
    }
    assert_eq!(s, before);
}

/// 0.2 s of case 3 from rest with a fixed activation pattern and `moment_nmm` at the vertebrae.
fn short_run(params: PlantParams, moment_nmm: [f64; 5]) -> fmu_plant::PlantState {
    let plant = Plant::new(params).unwrap();
    let inputs = PlantInputs {
        activation: [0.02, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        extra_load_n: [0.0; 5],
        extra_moment_nmm: moment_nmm,
    };
    let mut state = plant.initial_state();
    for _ in 0..200 {
        plant.advance(&mut state, &inputs, 1e-3).unwrap();
    }
    state
}

#[test]
fn the_stiffness_factor_scales_e_and_factor_one_changes_nothing() {
    let base = PlantParams::case(3).unwrap();
    let reference = short_run(base.clone(), [0.0; 5]);
    // Factor 1 stated explicitly is the default, bit for bit (1 · x = x in IEEE arithmetic).
    let one = PlantParams {
        stiffness_factor: 1.0,
        ..base.clone()
    };
    assert_eq!(short_run(one, [0.0; 5]), reference);
    // Factor 1/2 is Young's modulus halved: the same as EI halved with I kept (E, EA and κGA all
    // halve), bit for bit, since halving is exact.
    let half_factor = PlantParams {
        stiffness_factor: 0.5,
        ..base.clone()
    };
    let half_ei = PlantParams {
        ei_nmm2: 0.5 * base.ei_nmm2,
        ..base.clone()
    };
    let softer = short_run(half_factor, [0.0; 5]);
    assert_eq!(softer, short_run(half_ei, [0.0; 5]));
    assert_ne!(softer.displacement, reference.displacement);
    for f in [0.0, -1.0, f64::NAN] {
        let bad = PlantParams {
            stiffness_factor: f,
            ..base.clone()
        };
        assert!(
            matches!(Plant::new(bad), Err(PlantError::InvalidParameter { ref name, .. }) if name == "stiffness_factor"),
            "factor {f} accepted"
        );
    }
}

#[test]
fn a_zero_moment_changes_nothing_and_a_moment_turns_its_vertebra_its_way() {
    let base = PlantParams::case(3).unwrap();
    let reference = short_run(base.clone(), [0.0; 5]);
    assert_eq!(short_run(base.clone(), [-0.0; 5]), reference);
    // A couple at L1 of +500 N·mm (+ from +X toward +Z) must turn L1 further that way than the
    // run without it: the moment's work is positive on the rotation it drives.
    let plant = Plant::new(base.clone()).unwrap();
    let theta = plant.vertebra_dofs(0)[2];
    let pushed = short_run(base, [500.0, 0.0, 0.0, 0.0, 0.0]);
    let turned = pushed.displacement[theta] - reference.displacement[theta];
    eprintln!("L1 rotation changed by {turned:e} rad in 0.2 s under 500 N·mm");
    assert!(turned > 0.0, "L1 turned {turned} rad against the moment");
}

//! The linearisation of the closed loop (`examples/linearised_loop`): the method on small systems
//! whose spectrum is known in closed form, and the loop's linearised map against its real step.

#[path = "../examples/linearised_loop/mod.rs"]
mod linearised_loop;

use fmu_controller::NeuroFuzzyState;
use fmu_controller::neuro_fuzzy::MuscleState;
use fmu_plant::{DEFAULT_EXCHANGE_STEP_S, PlantParams};
use linearised_loop::{
    LoopModel, eigenvalues, flatten, jacobian_along, linearise, quotient_bases, unflatten,
};
use nalgebra::{Complex, DMatrix, DVector};

/// A unit-mass oscillator x'' = −ω² x − 2ζω x' + u under proportional control u = −k x, one step
/// of semi-implicit Euler: v' = v + h(−(ω² + k) x − 2ζω v), x' = x + h v'.
fn oscillator_step(omega: f64, zeta: f64, k: f64, h: f64, x: f64, v: f64) -> (f64, f64) {
    let v1 = v + h * (-(omega * omega + k) * x - 2.0 * zeta * omega * v);
    (x + h * v1, v1)
}

fn sorted(mut ev: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    ev.sort_by(|a, b| (a.re, a.im).partial_cmp(&(b.re, b.im)).unwrap());
    ev
}

#[test]
fn the_quotient_of_a_controlled_oscillator_has_its_closed_form_spectrum() {
    // State (x mm, v mm/s, k1, k2 1/s², I mm·s): the gain is k1 + k2, I integrates x and feeds
    // nothing. At x = v = 0 the directions of k1, k2 and I are neutral (x = 0 makes u independent
    // of the gain to first order; I is unobservable): three eigenvalues 1. On the quotient the map
    // is the 2×2 matrix M = [[1 − h²(ω²+k), h(1 − 2ζωh)], [−h(ω²+k), 1 − 2ζωh]], whose
    // eigenvalues are (tr M ± √(tr² − 4 det M)) / 2.
    let (omega, zeta, h) = (2.0 * std::f64::consts::PI * 12.0, 0.05, 1e-3);
    let (k1, k2) = (900.0, 600.0);
    let k = k1 + k2;
    let mut f = |s: &[f64]| -> Result<Vec<f64>, String> {
        let (x, v) = oscillator_step(omega, zeta, s[2] + s[3], h, s[0], s[1]);
        Ok(vec![x, v, s[2], s[3], s[4] + h * s[0]])
    };
    let x0 = [0.0, 0.0, k1, k2, 3.0];
    // Scales far apart, as in the loop (mm against 1/s²): the method works in y = x / δ.
    let scale = [1e-5, 1e-3, 1e-2, 1e-2, 1e-6];
    let complement = DMatrix::from_columns(&[
        DVector::from_column_slice(&[1.0, 0.0, 0.0, 0.0, 0.0]),
        DVector::from_column_slice(&[0.0, 1.0, 0.0, 0.0, 0.0]),
    ]);
    let reduced = jacobian_along(&mut f, &x0, &scale, &complement, 1.0).unwrap();
    let c = 2.0 * zeta * omega * h;
    let (w2, hh) = (omega * omega + k, h * h);
    let tr = (1.0 - hh * w2) + (1.0 - c);
    let det = (1.0 - hh * w2) * (1.0 - c) + h * (1.0 - c) * h * w2;
    let disc = Complex::new(tr * tr - 4.0 * det, 0.0).sqrt();
    let closed = sorted(vec![(tr + disc) / 2.0, (tr - disc) / 2.0]);
    // The matrix in scaled coordinates is D⁻¹ M D (the same eigenvalues).
    let ev = sorted(eigenvalues(&reduced).unwrap());
    for (a, b) in ev.iter().zip(&closed) {
        // The map is linear in (x, v): central differences are exact up to rounding, about
        // 1e-16 / 1 scale unit times the entries (≤ 1e3 in scaled units): 1e-12 is a few times that.
        assert!(
            (a - b).norm() < 1e-12,
            "eigenvalue {a} against the closed form {b}"
        );
    }
    // The full map: the same two and the three neutral ones.
    let full = DMatrix::identity(5, 5);
    let jac = jacobian_along(&mut f, &x0, &scale, &full, 1.0).unwrap();
    let ev = eigenvalues(&jac).unwrap();
    let ones = ev.iter().filter(|l| (**l - 1.0).norm() < 1e-9).count();
    assert_eq!(ones, 3, "{ev:?}");
    assert!(
        closed
            .iter()
            .all(|c| ev.iter().any(|l| (l - c).norm() < 1e-12))
    );
}

#[test]
fn the_quotient_removes_only_the_weight_direction_that_changes_no_output() {
    // A learning loop of the loop's structure: α = φ·w with φ = (¼, ¾), the weights learn along φ
    // from the error (w' = w − h η x φ), the oscillator carries a load g held by α* = g. The
    // direction orthogonal to φ changes no output (eigenvalue 1); the direction along φ is the
    // integral action. The quotient keeps (x, v, w along φ), a 3×3 map whose matrix is known.
    let (omega, zeta, h, eta, g) = (2.0 * std::f64::consts::PI * 5.0, 0.1, 1e-3, 40.0, 0.3);
    let phi = [0.25, 0.75];
    let step = |s: &[f64]| -> Vec<f64> {
        let alpha = phi[0] * s[2] + phi[1] * s[3];
        let v1 = s[1] + h * (-omega * omega * s[0] - 2.0 * zeta * omega * s[1] + alpha - g);
        let x1 = s[0] + h * v1;
        vec![
            x1,
            v1,
            s[2] - h * eta * s[0] * phi[0],
            s[3] - h * eta * s[0] * phi[1],
        ]
    };
    // An equilibrium with α* = g off the uniform weights: w = (0.6, 0.2): ¼·0.6 + ¾·0.2 = 0.3.
    let x0 = [0.0, 0.0, 0.6, 0.2];
    let mut f = |s: &[f64]| -> Result<Vec<f64>, String> { Ok(step(s)) };
    let scale = [1e-5, 1e-3, 1e-6, 1e-6];
    let norm = (phi[0] * phi[0] + phi[1] * phi[1]).sqrt();
    let (p0, p1) = (phi[0] / norm, phi[1] / norm);
    let complement = DMatrix::from_columns(&[
        DVector::from_column_slice(&[1.0, 0.0, 0.0, 0.0]),
        DVector::from_column_slice(&[0.0, 1.0, 0.0, 0.0]),
        DVector::from_column_slice(&[0.0, 0.0, p0, p1]),
    ]);
    let neutral = DVector::from_column_slice(&[0.0, 0.0, -p1, p0]);
    let reduced = jacobian_along(&mut f, &x0, &scale, &complement, 1.0).unwrap();
    // The exact matrix in the coordinates (x/δx, v/δv, s/δw), s the weights' component along φ
    // (so α − g = |φ| s): v' = v + h(−ω² x − 2ζω v + |φ| s), x' = x + h v', s' = s − h η |φ| x.
    let (dx, dv, dw) = (scale[0], scale[1], scale[2]);
    let c = 1.0 - 2.0 * zeta * omega * h;
    let m = DMatrix::from_row_slice(
        3,
        3,
        &[
            1.0 - h * h * omega * omega,
            h * c * dv / dx,
            h * h * norm * dw / dx,
            -h * omega * omega * dx / dv,
            c,
            h * norm * dw / dv,
            -h * eta * norm * dx / dw,
            0.0,
            1.0,
        ],
    );
    let largest = m.amax();

    // Linear map: the differences are exact up to the rounding of x* ± δ (weights 0.6 moved by
    // 1e-6: 1e-16 · 0.6 / 1e-6 ≈ 6e-11 relative); measured 8.5e-12 against entries up to 0.32.
    assert!(
        (&reduced - &m).amax() < 1e-10 * largest,
        "{reduced} against {m}"
    );
    let (a, b) = (
        sorted(eigenvalues(&reduced).unwrap()),
        sorted(eigenvalues(&m).unwrap()),
    );
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).norm() < 1e-10, "{x} against {y}");
    }
    // The neutral direction is an eigenvector with eigenvalue 1 exactly.
    let y0 = DVector::from_iterator(4, (0..4).map(|i| x0[i] / scale[i]));
    let moved: Vec<f64> = (0..4).map(|i| (y0[i] + neutral[i]) * scale[i]).collect();
    let image = step(&moved);
    for i in 0..4 {
        assert!((image[i] / scale[i] - (y0[i] + neutral[i])).abs() < 1e-9);
    }
}

/// The equilibrium of case 4 with a weight shape that gives the network gains (each active
/// muscle's weights spread by ±20 % around its static activation, as learning leaves them), no
/// delay.
fn case4() -> (LoopModel, linearised_loop::Equilibrium) {
    let model = LoopModel::new(PlantParams::case(4).unwrap(), DEFAULT_EXCHANGE_STEP_S, 0).unwrap();
    let uniform = NeuroFuzzyState::initial(4);
    let activation = model.equilibrium(&uniform, 20.0).unwrap().activation;
    let spread = [1.2, 1.1, 0.9, 0.8];
    let shape = NeuroFuzzyState {
        muscles: activation
            .iter()
            .map(|a| MuscleState {
                weights: spread.iter().map(|s| a * s).collect(),
                error_integral_mm_s: 0.0,
            })
            .collect(),
    };
    let eq = model.equilibrium(&shape, 20.0).unwrap();
    (model, eq)
}

#[test]
fn the_linearised_loop_predicts_one_real_step() {
    let (model, eq) = case4();
    assert_eq!(eq.weights_at_bound, 0);
    let mut precise = model.precise().unwrap();
    let lin = linearise(&mut precise, &eq).unwrap();
    // The equilibrium is a fixed point of the map (the static inverse holds to 1e-8 N, and the
    // learning factor is zero there to rounding), in scale units of its coordinates.
    assert!(
        lin.fixed_point_residual < 1e-6,
        "x* − F(x*) = {:e}",
        lin.fixed_point_residual
    );
    // The neutral directions map to themselves: 15 weight directions orthogonal to φ*, 5
    // inactive integrals.
    assert_eq!(lin.neutral_dimension, 20);
    assert!(lin.neutral_defect < 1e-8, "defect {:e}", lin.neutral_defect);
    // One real step from x* + D B y against x* + D B (J y), on the complement, for a perturbation
    // of every reduced coordinate (a fixed pseudo-random mixture, |y|∞ = 1 scale unit).
    let (x0, scale) = flatten(&eq.state);
    let (complement, _) = quotient_bases(&eq);
    let r = complement.ncols();
    let y = DVector::from_iterator(r, (0..r).map(|i| ((i * 7919 % 23) as f64 / 11.0) - 1.0));
    let dx = &complement * &y;
    let moved: Vec<f64> = (0..x0.len()).map(|i| x0[i] + scale[i] * dx[i]).collect();
    let next = precise.step(&unflatten(&eq.state, &moved)).unwrap();
    let xn = flatten(&next).0;
    let actual = complement.transpose()
        * DVector::from_iterator(x0.len(), (0..x0.len()).map(|i| (xn[i] - x0[i]) / scale[i]));
    let predicted = &lin.reduced * &y;
    let error = (&actual - &predicted).amax() / predicted.amax();
    // Measured 3.8e-7 of the largest component (the perturbation's second-order terms and the
    // differences' error). The arithmetic is deterministic, so 1e-6 leaves room for a change of
    // the plant's iteration path, not for noise.
    assert!(
        error < 1e-6,
        "one-step prediction error {error:e} (relative)"
    );
}

#[test]
fn the_loop_map_with_a_delay_reproduces_the_fmu_run() {
    // results/envelope/delay-NeuroFuzzyController.json, case 1: the delayed system with d =
    // 0.302 ms (the master's Jacobi steps, the TransportDelay FMU) stops at t = 1.1796 s, "node L4
    // deflected -5.006129226856157 mm laterally". d rounds up to 4 steps of 0.1 ms.
    let h = DEFAULT_EXCHANGE_STEP_S;
    let k = linearised_loop::delay_steps(0.000_302_321_302_502_071_55, h);
    assert_eq!(k, 4);
    assert_eq!(linearised_loop::delay_steps(3.0 * h, h), 3);
    let mut model = LoopModel::new(PlantParams::case(1).unwrap(), h, k).unwrap();
    let mut x = model.initial_state();
    let mut stopped = None;
    for n in 0..13_000 {
        match model.step(&x) {
            Ok(next) => x = next,
            Err(e) => {
                stopped = Some((n, e));
                break;
            }
        }
    }
    let (n, message) = stopped.expect("the run with 4 steps of delay must stop");
    assert_eq!(n, 11_796, "{message}");
    assert!(
        message.contains("node L4 deflected -5.0061292268"),
        "{message}"
    );
}

#[test]
fn the_plant_first_map_reproduces_the_gauss_seidel_fmu_run() {
    // results/envelope/stiffness-NeuroFuzzyController.gauss-seidel.json, case 1: stiffness factor
    // 0.11863661590503344 under Gauss-Seidel (plant first) stops at t = 7.8924 s, "node L1
    // deflected 5.000027613335092 mm laterally" (Jacobi: the same step, 5.000150267558668 mm).
    let params = PlantParams {
        stiffness_factor: 0.118_636_615_905_033_44,
        ..PlantParams::case(1).unwrap()
    };
    let mut model = LoopModel::new(params, DEFAULT_EXCHANGE_STEP_S, 0).unwrap();
    model.plant_first = true;
    let mut x = model.initial_state();
    let mut stopped = None;
    for n in 0..80_000 {
        match model.step(&x) {
            Ok(next) => x = next,
            Err(e) => {
                stopped = Some((n, e));
                break;
            }
        }
    }
    let (n, message) = stopped.expect("the plant-first run must stop");
    assert_eq!(n, 78_924, "{message}");
    assert!(
        message.contains("node L1 deflected 5.0000276133"),
        "{message}"
    );
}

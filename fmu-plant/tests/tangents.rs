#![allow(clippy::needless_range_loop)]
//! Analytic tangents against central finite differences (beam element, assembled beam, muscle
//! stiffness and damping, full static Jacobian).

use fmu_plant::beam::{BeamElement, Section};
use fmu_plant::muscle::Muscle;
use fmu_plant::{BeamTheory, Plant, PlantParams};

/// Relative agreement required: 1e-6 of the largest entry (issue 2). Central differences with
/// step h have truncation error O(h²·f''') and round-off O(ε·f/h); the steps below keep both
/// well under 1e-7 relative.
const REL_TOL: f64 = 1e-6;

fn max_abs(m: &[Vec<f64>]) -> f64 {
    m.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()))
}

fn check(analytic: &[Vec<f64>], numeric: &[Vec<f64>], what: &str) {
    let scale = max_abs(analytic).max(max_abs(numeric)).max(1e-30);
    for (i, (ra, rn)) in analytic.iter().zip(numeric).enumerate() {
        for (j, (a, n)) in ra.iter().zip(rn).enumerate() {
            let err = (a - n).abs() / scale;
            assert!(
                err <= REL_TOL,
                "{what}: entry ({i},{j}) analytic {a} vs finite difference {n} (rel err {err:e})"
            );
        }
    }
}

fn section(theory: BeamTheory) -> Section {
    let p = PlantParams {
        theory,
        ..PlantParams::default()
    };
    Section::from_params(&p)
}

#[test]
fn beam_element_tangent_matches_finite_differences() {
    for theory in [BeamTheory::Timoshenko, BeamTheory::EulerBernoulli] {
        let el = BeamElement::new([38.0, 0.4], [80.0, 1.7], &section(theory));
        // A large-rotation, stretched configuration.
        let d = [0.3, -1.2, 0.4, -2.5, 9.0, -0.7];
        let (_, k) = el.force_and_tangent(&d);
        let h = 1e-6;
        let mut num = vec![vec![0.0; 6]; 6];
        for j in 0..6 {
            let mut dp = d;
            let mut dm = d;
            dp[j] += h;
            dm[j] -= h;
            let fp = el.force(&dp);
            let fm = el.force(&dm);
            for i in 0..6 {
                num[i][j] = (fp[i] - fm[i]) / (2.0 * h);
            }
        }
        let ana: Vec<Vec<f64>> = k.iter().map(|r| r.to_vec()).collect();
        check(&ana, &num, &format!("{theory:?} element"));
    }
}

#[test]
fn beam_force_is_gradient_of_strain_energy() {
    let el = BeamElement::new([0.0, 0.0], [38.0, 0.4], &section(BeamTheory::Timoshenko));
    let d = [0.1, 0.5, 0.2, -1.0, 4.0, -0.3];
    let f = el.force(&d);
    let h = 1e-6;
    for j in 0..6 {
        let mut dp = d;
        let mut dm = d;
        dp[j] += h;
        dm[j] -= h;
        let g = (el.strain_energy(&dp) - el.strain_energy(&dm)) / (2.0 * h);
        let scale = f.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        assert!(
            (g - f[j]).abs() <= REL_TOL * scale,
            "dof {j}: energy gradient {g} vs force {}",
            f[j]
        );
    }
}

fn fd_muscle(m: &Muscle, x: [f64; 2], v: [f64; 2], alpha: f64) {
    let r = m.response(x, v, alpha);
    let hx = 1e-5;
    let hv = 1e-4;
    let mut kn = vec![vec![0.0; 2]; 2];
    let mut cn = vec![vec![0.0; 2]; 2];
    for j in 0..2 {
        let (mut xp, mut xm) = (x, x);
        xp[j] += hx;
        xm[j] -= hx;
        let fp = m.response(xp, v, alpha).force_n;
        let fm = m.response(xm, v, alpha).force_n;
        let (mut vp, mut vm) = (v, v);
        vp[j] += hv;
        vm[j] -= hv;
        let gp = m.response(x, vp, alpha).force_n;
        let gm = m.response(x, vm, alpha).force_n;
        for i in 0..2 {
            // K = -∂f/∂x, C = -∂f/∂v
            kn[i][j] = -(fp[i] - fm[i]) / (2.0 * hx);
            cn[i][j] = -(gp[i] - gm[i]) / (2.0 * hv);
        }
    }
    let ka: Vec<Vec<f64>> = r.stiffness.iter().map(|r| r.to_vec()).collect();
    let ca: Vec<Vec<f64>> = r.damping.iter().map(|r| r.to_vec()).collect();
    check(&ka, &kn, &format!("muscle stiffness at v = {v:?}"));
    check(&ca, &cn, &format!("muscle damping at v = {v:?}"));
}

#[test]
fn muscle_stiffness_and_damping_match_finite_differences() {
    for passive in [false, true] {
        let m = Muscle::new([0.0, 50.0], [190.0, 10.0], 800.0, passive);
        let x = [185.0, 14.0];
        for v in [[0.0, 0.0], [-30.0, 80.0], [200.0, -500.0]] {
            fd_muscle(&m, x, v, 0.37);
        }
    }
}

#[test]
fn static_jacobian_matches_finite_differences() {
    for k in [1, 2] {
        let params = PlantParams {
            elements_per_segment: k,
            passive_force: true,
            ..PlantParams::case(3).unwrap()
        };
        let plant = Plant::new(params).unwrap();
        let n = plant.n_dofs();
        let u: Vec<f64> = (0..n)
            .map(|i| 0.3 * ((i as f64) * 0.7).sin() * if i % 3 == 2 { 0.05 } else { 1.0 })
            .collect();
        let act = [0.1, 0.5, 0.0, 0.3, 0.8, 0.0, 0.2, 0.2, 0.05, 0.9];
        let t = 0.1;
        let (_, jac) = plant.static_residual_and_tangent(&u, &act, t);
        let h = 1e-6;
        let mut num = vec![vec![0.0; n]; n];
        for j in 0..n {
            let mut up = u.clone();
            let mut um = u.clone();
            up[j] += h;
            um[j] -= h;
            let rp = plant.static_residual_and_tangent(&up, &act, t).0;
            let rm = plant.static_residual_and_tangent(&um, &act, t).0;
            for i in 0..n {
                num[i][j] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let ana: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| jac[(i, j)]).collect())
            .collect();
        check(
            &ana,
            &num,
            &format!("static Jacobian, {k} elements/segment"),
        );
        // The beam part alone is symmetric.
        let (_, kb) = plant.beam_internal_force_and_tangent(&u);
        let asym = (&kb - kb.transpose()).abs().max();
        assert!(
            asym <= 1e-9 * kb.abs().max(),
            "beam tangent asymmetry {asym}"
        );
    }
}

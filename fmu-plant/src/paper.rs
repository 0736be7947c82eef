//! Every constant taken from Sharifzadeh-Kermani et al. (2020), with the table or equation it comes
//! from. Units: mm, N, s.

/// Table 1: the gravitational load P at L1..L5 (N, acting in -X) for load cases 1..5 (index 0 = case 1).
pub const TABLE1_LOADS_N: [[f64; 5]; 5] = [
    [635.0, 0.0, 0.0, 0.0, 0.0],
    [350.0, 50.0, 50.0, 50.0, 50.0],
    [110.0, 110.0, 110.0, 110.0, 110.0],
    [110.0, 110.0, 110.0, 110.0, 110.0],
    [110.0, 110.0, 110.0, 110.0, 110.0],
];

/// Table 1: lateral distance D (mm) of the muscle origins from the mid-line, cases 1..5.
pub const TABLE1_ORIGIN_DISTANCE_MM: [f64; 5] = [50.0, 50.0, 50.0, 25.0, 75.0];

/// Table 1 caption: the gravitational loads rise linearly from 0 to P during 0.2 s (s).
pub const TABLE1_RAMP_TIME_S: f64 = 0.2;

/// Table 2: X (vertical, mm) of L1..L5 (index 0 = L1). S1 is at the origin.
pub const TABLE2_X_MM: [f64; 5] = [190.0, 150.0, 105.0, 80.0, 38.0];

/// Table 2: Z (lateral, mm) of L1..L5 (index 0 = L1). S1 is at the origin.
pub const TABLE2_Z_MM: [f64; 5] = [10.0, 6.2, 3.0, 1.7, 0.4];

/// Methods: flexural rigidity EI = 1.9 N·m² = 1.9e6 N·mm².
pub const EI_NMM2: f64 = 1.9e6;

/// Methods: cross-sectional area of the column, 1225 mm² (a 35 mm square).
pub const AREA_MM2: f64 = 1225.0;

/// Side of the square section implied by the area (mm); gives I = 35⁴/12 mm⁴ (model spec).
pub const SECTION_SIDE_MM: f64 = 35.0;

/// Second moment of area of the 35 mm square section, 35⁴/12 mm⁴ (model spec, from the area).
pub const SECOND_MOMENT_MM4: f64 = 35.0 * 35.0 * 35.0 * 35.0 / 12.0;

/// Methods (Hill muscle): maximum muscle force f_max = 800 N in all muscles.
pub const F_MAX_N: f64 = 800.0;

/// Methods: l̇_max = l0 / 0.1 s; this is the 0.1 s (s).
pub const LDOT_MAX_TIME_S: f64 = 0.1;

/// Eq. 2 coefficients of f_l(λ) = c0 + c1 λ + c2 λ² + c3 λ³ + c4 λ⁴, λ = l/l0.
pub const EQ2_FL_COEFFS: [f64; 5] = [5.1, -29.0, 56.0, -41.0, 10.0];

/// Eq. 3: f_v(ξ) = A / (B + exp(-C sinh(D ξ + E))), ξ = l̇ / l̇_max; this is A.
pub const EQ3_FV_A: f64 = 0.1433;
/// Eq. 3: B of f_v.
pub const EQ3_FV_B: f64 = 0.1074;
/// Eq. 3: C of f_v.
pub const EQ3_FV_C: f64 = 1.409;
/// Eq. 3: D of f_v.
pub const EQ3_FV_D: f64 = 3.2;
/// Eq. 3: E of f_v.
pub const EQ3_FV_E: f64 = 1.6;

/// Eq. 4: f_p(λ) = exp(P0 + P1 λ); this is P0.
pub const EQ4_FP_P0: f64 = -10.671;
/// Eq. 4: P1 of f_p.
pub const EQ4_FP_P1: f64 = 7.675;

/// Eq. 5 / controller section: h1, h2, h3 (error, error-rate and error-integral coefficients).
pub const CONTROLLER_H: [f64; 3] = [2.0, 2.0, 2.0];
/// Controller section: k_α, the activation penalty weight.
pub const CONTROLLER_K_ALPHA: f64 = 0.2;
/// Controller section: k_e for L1..L5 (errors in mm).
pub const CONTROLLER_K_E: [f64; 5] = [15.0, 7.0, 2.5, 1.0, 0.1];

/// Results: simulated time to steady state (s).
pub const SIMULATION_TIME_S: f64 = 20.0;
/// Limitations section / Fig. 7: the perturbation load added at L1 (N) for 0.5 s.
pub const PERTURBATION_N: f64 = 100.0;
/// Fig. 7: duration of the perturbation (s).
pub const PERTURBATION_DURATION_S: f64 = 0.5;
/// Methods: load sweep of case 2, P at L1 from 150 N to 750 N.
pub const LOAD_SWEEP_L1_N: [f64; 2] = [150.0, 750.0];

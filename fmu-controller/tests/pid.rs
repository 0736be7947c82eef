//! The PID core: sign convention, clipping, anti-windup, state round trip, pre-activation.

use fmu_controller::Parameters;
use fmu_controller::names::TABLE2_TARGET_Z_MM;
use fmu_controller::{Controller, Measurement, PidController, PidParams, PidState};

fn unit_gains() -> PidParams {
    PidParams {
        kp_per_mm: [1.0; 5],
        ki_per_mm_s: [1.0; 5],
        kd_s_per_mm: [0.1; 5],
        ..Default::default()
    }
}

#[test]
fn positive_command_drives_the_right_muscle_negative_the_left() {
    let c = PidController::new(unit_gains()).unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    m.z_mm[1] -= 0.3; // node left of target: e = +0.3 mm, u = 0.3
    m.z_mm[4] += 0.2; // right of target: u = −0.2
    m.z_dot_mm_per_s[4] = 1.0; // ė = −1 mm/s: u = −0.2 − 0.1
    let a = c.activations(&m).unwrap();
    assert!((a[3] - 0.3).abs() < 1e-15 && a[2] == 0.0, "{a:?}");
    assert!((a[8] - 0.3).abs() < 1e-15 && a[9] == 0.0, "{a:?}");
    assert_eq!([a[0], a[1], a[4], a[5], a[6], a[7]], [0.0; 6]);
}

#[test]
fn integral_accumulates_the_held_error() {
    let mut c = PidController::new(unit_gains()).unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    m.z_mm[0] -= 0.1;
    for _ in 0..10 {
        c.step(&m, 0.01).unwrap();
    }
    assert!((c.state().error_integral_mm_s[0] - 0.01).abs() < 1e-15);
    // u = Kp e + Ki ∫e = 0.1 + 0.01
    assert!((c.activations(&m).unwrap()[1] - 0.11).abs() < 1e-14);
}

#[test]
fn integral_freezes_while_saturated_and_pushing_outward() {
    let mut c = PidController::new(unit_gains()).unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    m.z_mm[2] -= 5.0; // u = 5 > 1: saturated toward +Z
    for _ in 0..1000 {
        c.step(&m, 0.01).unwrap();
    }
    assert_eq!(
        c.state().error_integral_mm_s[2],
        0.0,
        "no wind-up while saturated"
    );
    assert_eq!(c.activations(&m).unwrap()[5], 1.0);
    // once the error reverses, the integral moves again (unwinding is allowed)
    m.z_mm[2] = TABLE2_TARGET_Z_MM[2] + 0.5;
    c.step(&m, 0.01).unwrap();
    assert!((c.state().error_integral_mm_s[2] + 0.005).abs() < 1e-15);
}

#[test]
fn state_round_trips_and_rejects_non_finite() {
    let mut c = PidController::new(PidParams::default()).unwrap();
    let s = PidState {
        error_integral_mm_s: [0.1, -0.2, 0.3, 1e-300, -7.0],
    };
    c.set_state(s.clone()).unwrap();
    let json = serde_json::to_string(c.state()).unwrap();
    assert_eq!(serde_json::from_str::<PidState>(&json).unwrap(), s);
    assert!(
        c.set_state(PidState {
            error_integral_mm_s: [f64::NAN; 5]
        })
        .is_err()
    );
    c.reset();
    assert_eq!(c.state(), &PidState::default());
}

#[test]
fn parameters_are_named_ranged_and_checked() {
    let mut p = PidParams::default();
    assert_eq!(p.get("pid.L1.kp").unwrap(), 0.5);
    p.set("pid.L4.kd", 0.5).unwrap();
    assert_eq!(p.kd_s_per_mm[3], 0.5);
    p.set("target.L2.z", 7.0).unwrap();
    assert_eq!(p.target_z_mm[1], 7.0);
    let err = p.set("pid.L1.kp", f64::NAN).unwrap_err();
    assert!(err.to_string().contains("pid.L1.kp"), "{err}");
    assert!(p.set("pid.L6.kp", 1.0).is_err());
    assert!(p.set("pid.L1.kx", 1.0).is_err());
}

/// One muscle of each level active at its pre-activation: L1, L3 and L5 right, L2 and L4 left.
const PRE: [f64; 10] = [0.0, 0.32, 0.07, 0.0, 0.0, 0.046, 0.043, 0.0, 0.0, 1.0];

#[test]
fn pre_activation_starts_each_level_at_its_activation_on_target() {
    let params = PidParams {
        initial_activation: PRE,
        ..Default::default()
    };
    let mut c = PidController::new(params.clone()).unwrap();
    let at_target = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    // On target at rest u = Ki (u0 / Ki): u0 to one rounding of the division and one of the
    // product, below 1e-15 for |u0| <= 1.
    let a = c.activations(&at_target).unwrap();
    for k in 0..10 {
        assert!(
            (a[k] - PRE[k]).abs() <= 1e-15,
            "muscle {k}: {} for {}",
            a[k],
            PRE[k]
        );
    }
    // A reset returns to the pre-activated state, not to zero integrals.
    c.step(&at_target, 0.01).unwrap();
    c.set_state(PidState {
        error_integral_mm_s: [0.0; 5],
    })
    .unwrap();
    c.reset();
    assert_eq!(c.state(), &PidState::initial(&params));
}

#[test]
fn the_preload_does_not_depend_on_the_order_ki_and_the_pre_activation_are_set() {
    let pre_then_ki = {
        let mut c = PidController::new(PidParams::default()).unwrap();
        let mut p = c.params().clone();
        p.initial_activation = PRE;
        c.set_params(p.clone()).unwrap();
        p.ki_per_mm_s = [4.0; 5];
        c.set_params(p).unwrap();
        c.state().clone()
    };
    let ki_then_pre = {
        let mut c = PidController::new(PidParams::default()).unwrap();
        let mut p = c.params().clone();
        p.ki_per_mm_s = [4.0; 5];
        c.set_params(p.clone()).unwrap();
        p.initial_activation = PRE;
        c.set_params(p).unwrap();
        c.state().clone()
    };
    assert_eq!(pre_then_ki, ki_then_pre);
    assert_eq!(pre_then_ki.error_integral_mm_s[0], 0.32 / 4.0);
    assert_eq!(pre_then_ki.error_integral_mm_s[1], -0.07 / 4.0);
    // Once the loops have stepped, a new Ki keeps the integrals (the usual PID).
    let mut c = PidController::new(PidParams {
        initial_activation: PRE,
        ..Default::default()
    })
    .unwrap();
    let mut m = Measurement::at_rest(TABLE2_TARGET_Z_MM);
    m.z_mm[2] -= 0.01;
    c.step(&m, 0.01).unwrap();
    let stepped = c.state().clone();
    let mut p = c.params().clone();
    p.ki_per_mm_s[2] = 3.0;
    c.set_params(p).unwrap();
    assert_eq!(c.state(), &stepped);
}

#[test]
fn a_pre_activation_the_pid_cannot_hold_is_refused_by_name() {
    let both = PidParams {
        initial_activation: [0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.0, 0.0, 0.0, 0.0],
        ..Default::default()
    };
    let e = PidController::new(both).unwrap_err().to_string();
    assert!(
        e.contains("controller.L3_right.initial_activation") && e.contains("never both"),
        "{e}"
    );
    let mut no_integral = PidParams {
        initial_activation: PRE,
        ..Default::default()
    };
    no_integral.ki_per_mm_s[3] = 0.0;
    let e = PidController::new(no_integral).unwrap_err().to_string();
    assert!(
        e.contains("pid.L4.ki") && e.contains("L4 starts active"),
        "{e}"
    );
    let mut out_of_range = PidParams::default();
    out_of_range.initial_activation[0] = 1.5;
    let e = PidController::new(out_of_range).unwrap_err().to_string();
    assert!(e.contains("controller.L1_left.initial_activation"), "{e}");
    // Ki = 0 is fine on a level that starts inactive.
    let p = PidParams {
        ki_per_mm_s: [0.0; 5],
        ..Default::default()
    };
    assert!(PidController::new(p).is_ok());
}

#[test]
fn zero_pre_activation_is_the_default_state_bit_for_bit() {
    let stated = PidParams {
        initial_activation: [0.0; 10],
        ..Default::default()
    };
    assert_eq!(stated, PidParams::default());
    assert_eq!(PidState::initial(&stated), PidState::default());
    let c = PidController::new(stated).unwrap();
    assert_eq!(c.state(), &PidState::default());
    assert_eq!(
        PidParams::default()
            .get("controller.L2_right.initial_activation")
            .unwrap(),
        0.0
    );
}

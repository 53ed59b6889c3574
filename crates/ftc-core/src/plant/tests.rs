//! Plant unit tests: RK4 against closed forms, segment splitting at fault onsets, and the
//! rotor-level mode.

#![allow(clippy::unwrap_used, clippy::panic)]
use super::*;
use crate::inertia::GRAVITY;

fn quiet() -> PlantParams {
    PlantParams {
        disturbance: Disturbance { scale: 0.0, ..Default::default() },
        initial_attitude: [0.0; 3],
        ..Default::default()
    }
}

#[test]
fn rk4_matches_constant_moment_closed_form() {
    // Pure roll: J11 ω̇ = M, no coupling with q = r = 0: p(t) = M t / J11, φ = M t²/(2 J11).
    let mut p =
        Plant::new(PlantParams { fault_time: 100.0, com_offset_time: 100.0, ..quiet() }).unwrap();
    for _ in 0..100 {
        p.step(0.001, &Vec3::new(0.082, 0.0, 0.0)).unwrap();
    }
    let o = p.output();
    assert!((o.rates[0] - 0.1).abs() < 1e-12, "{}", o.rates[0]);
    assert!((o.attitude[0] - 0.005).abs() < 1e-12);
}

#[test]
fn step_is_split_at_fault_onset() {
    // Fault at 0.0105 s inside the step [0.01, 0.011]: half the step at effectiveness 1,
    // half at 0.5.
    let params = PlantParams {
        effectiveness: [0.5, 1.0, 1.0],
        fault_time: 0.0105,
        com_offset_time: 100.0,
        ..quiet()
    };
    let mut p = Plant::new(params).unwrap();
    p.set_time(0.01);
    p.step(0.001, &Vec3::new(1.0, 0.0, 0.0)).unwrap();
    let want = (0.0005 * 1.0 + 0.0005 * 0.5) / 0.0820;
    assert!((p.output().rates[0] - want).abs() < 1e-12);
}

#[test]
fn rejects_bad_parameters() {
    let e = Plant::new(PlantParams { effectiveness: [0.8, 1.2, 0.8], ..Default::default() })
        .unwrap_err();
    assert_eq!(e.name, "effectiveness[1]");
    let e =
        Plant::new(PlantParams { inertia: [0.1, -0.1, 0.1], ..Default::default() }).unwrap_err();
    assert_eq!(e.name, "inertia[1]");
    let e = Plant::new(PlantParams { inertia_products: [0.2, 0.0, 0.0], ..Default::default() })
        .unwrap_err();
    assert_eq!(e.name, "inertia");
    assert!(e.to_string().contains("positive definite"));
}

#[test]
fn com_shift_changes_inertia_at_onset() {
    let mut p = Plant::new(PlantParams { com_offset_time: 0.002, ..quiet() }).unwrap();
    p.step(0.001, &Vec3::zeros()).unwrap();
    assert_eq!(p.output().inertia[(1, 1)], 0.0845);
    p.step(0.001, &Vec3::zeros()).unwrap();
    assert!((p.output().inertia[(1, 1)] - (0.0845 + 4.34 * 0.0016)).abs() < 1e-15);
}

/// Rotor-level plant on the `small` airframe, quiet, with easy-to-check rotor data.
fn rotor_plant(rotors: RotorParams) -> Plant {
    let base = crate::airframe::Airframe::Small.plant_params();
    Plant::new(PlantParams { rotors, initial_attitude: [0.0; 3], ..base }).unwrap()
}

fn small_rotors() -> RotorParams {
    crate::airframe::Airframe::Small.rotors()
}

#[test]
fn non_finite_command_is_refused_and_state_kept() {
    for rotor_level in [false, true] {
        let params = PlantParams { rotor_level, ..quiet() };
        let mut p = Plant::new(params).unwrap();
        p.step(0.001, &Vec3::new(0.1, 0.2, 0.3)).unwrap();
        let (t, m, w, out) = (p.time(), p.measurement(), p.rotor_speeds(), *p.output());
        let e = p.step(0.001, &Vec3::new(0.1, f64::NAN, 0.3)).unwrap_err();
        assert!(
            matches!(e, StepError::NonFiniteInput { field: "My", value } if value.is_nan()),
            "{e:?}"
        );
        let msg = e.to_string();
        assert!(msg.contains("`My`") && msg.contains("state kept"), "{msg}");
        let e = p.step(0.001, &Vec3::new(f64::INFINITY, 0.0, 0.0)).unwrap_err();
        assert!(matches!(e, StepError::NonFiniteInput { field: "Mx", .. }));
        let e = p.step(f64::NAN, &Vec3::zeros()).unwrap_err();
        assert!(matches!(e, StepError::InvalidStep { .. }));
        let e = p.set_thrust(Some(f64::NAN)).unwrap_err();
        assert!(e.to_string().contains("`thrust`"), "{e}");
        assert!(matches!(p.set_thrust(Some(-1.0)), Err(StepError::NegativeThrust { .. })));
        assert_eq!(p.thrust_input(), None);
        assert_eq!((p.time(), p.measurement(), p.rotor_speeds()), (t, m, w));
        assert_eq!(*p.output(), out);
    }
}

#[test]
fn rotor_level_without_lag_applies_the_command_exactly() {
    // No lag, no fault, command inside the authority: the rotors give τ back, so pure
    // roll follows p(t) = M t / J11 as in the per-axis closed form.
    let mut p = rotor_plant(RotorParams { time_constant: 0.0, ..small_rotors() });
    let j11 = 2.32e-3;
    let m = 0.05;
    for _ in 0..100 {
        p.step(0.001, &Vec3::new(m, 0.0, 0.0)).unwrap();
    }
    let o = p.output();
    assert!((o.applied - Vec3::new(m, 0.0, 0.0)).norm() < 1e-12, "{}", o.applied);
    assert!((o.rates[0] - m * 0.1 / j11).abs() < 1e-9, "{}", o.rates[0]);
    assert!((o.thrust - 0.5 * GRAVITY).abs() < 1e-12);
    assert_eq!(o.saturated, [false; 3]);
}

#[test]
fn motor_lag_after_one_step() {
    // From hover, a thrust step to 1.2 m g: every rotor goes from ϖ_h towards ϖ_h √1.2,
    // after h: ϖ_c + (ϖ_h − ϖ_c) e^{−h/τ}, τ = 0.05 s, h = 0.01 s.
    let mut p = rotor_plant(small_rotors());
    let r = small_rotors();
    let w_h = (0.25 * 0.5 * GRAVITY / r.thrust_coefficient).sqrt();
    assert!((p.rotor_speeds()[2] - w_h).abs() < 1e-9);
    p.set_thrust(Some(1.2 * 0.5 * GRAVITY)).unwrap();
    p.step(0.01, &Vec3::zeros()).unwrap();
    let w_c = w_h * 1.2f64.sqrt();
    let want = w_c + (w_h - w_c) * (-0.2f64).exp();
    for w in p.output().rotor_speed {
        assert!((w - want).abs() < 1e-9, "{w} vs {want}");
    }
}

#[test]
fn rotor_loss_starts_at_its_onset_and_not_before() {
    // Rotor 3 keeps 70 % from 0.0105 s, inside the step [0.01, 0.011]: its thrust is
    // whole at 0.01 s and 0.7 of it at 0.011 s; the others are unchanged.
    let mut rotors = small_rotors();
    rotors.effectiveness[2] = 0.7;
    rotors.effectiveness_time[2] = 0.0105;
    rotors.time_constant = 0.0;
    let mut p = rotor_plant(rotors);
    for _ in 0..10 {
        p.step(0.001, &Vec3::zeros()).unwrap();
    }
    let before = p.output().rotor_thrust;
    assert!((before[2] - 0.125 * GRAVITY).abs() < 1e-12, "{before:?}");
    p.step(0.001, &Vec3::zeros()).unwrap();
    let after = p.output().rotor_thrust;
    assert!((after[2] - 0.7 * before[2]).abs() < 1e-12, "{after:?}");
    assert_eq!([after[0], after[1], after[3]], [before[0], before[1], before[3]]);
    // Front-left rotor 3 (CW) loses 0.3 T₃: roll left and nose down, Mx = −0.3 ly T₃ and
    // My = −0.3 lx T₃; its drag torque (−z) shrinks, so Mz = +0.3 c T₃.
    let v = p.output().applied;
    let dt3 = 0.3 * before[2];
    let [lx, ly] = rotors.lever_arms();
    let want = Vec3::new(-ly * dt3, -lx * dt3, rotors.torque_ratio() * dt3);
    assert!((v - want).norm() < 1e-12, "{v} vs {want}");
    // Zero moment before the onset, `want` for the last 0.5 ms: p = Mx · 0.0005 / J11.
    let j11 = 2.32e-3;
    let p_rate = p.output().rates[0];
    assert!((p_rate - want[0] * 0.0005 / j11).abs() < 1e-7, "{p_rate}");
}

#[test]
fn stuck_rotor_holds_its_speed() {
    // Rotor 1 sticks at 0.005 s; then a large roll command moves the others, not it.
    let mut p = rotor_plant(RotorParams { stuck_rotor: 1, stuck_time: 0.005, ..small_rotors() });
    for _ in 0..5 {
        p.step(0.001, &Vec3::zeros()).unwrap();
    }
    let held = p.rotor_speeds()[0];
    for _ in 0..50 {
        p.step(0.001, &Vec3::new(0.2, 0.0, 0.0)).unwrap();
    }
    let w = p.rotor_speeds();
    assert_eq!(w[0], held);
    assert!(w[1] > held * 1.05 && w[3] < held * 0.95, "{w:?}");
}

#[test]
fn rotor_speed_limits_clip_and_are_reported() {
    // A roll command far past the authority: rotors 2, 3 at ϖ_max, 1, 4 at ϖ_min.
    let r = RotorParams { time_constant: 0.0, ..small_rotors() };
    let mut p = rotor_plant(r);
    p.step(0.001, &Vec3::new(100.0, 0.0, 0.0)).unwrap();
    let o = p.output();
    assert_eq!(o.rotor_speed, [r.speed_min, r.speed_max, r.speed_max, r.speed_min]);
    assert_eq!(o.rotor_clipped, [true; 4]);
    assert_eq!(o.saturated, [true; 3]);
    let tmax = r.thrust_coefficient * r.speed_max * r.speed_max;
    let tmin = r.thrust_coefficient * r.speed_min * r.speed_min;
    assert!((o.applied[0] - r.lever_arms()[1] * 2.0 * (tmax - tmin)).abs() < 1e-12);
}

/// The allocated moment is the allocator's result, not the rotors' or the faults': per axis
/// sat(τ) of (9) whatever F and ū; rotor-level, the command itself while no rotor clips (also
/// with a 50 % rotor loss and motor lag), and the clipped rotors' 2 l_y (T_max − T_min) when
/// roll asks for far more.
#[test]
fn allocated_moment_is_before_faults_and_lag() {
    let mut p =
        Plant::new(PlantParams { fault_time: 0.0, stuck_moment: [0.3; 3], ..quiet() }).unwrap();
    let o = *p.step(0.001, &Vec3::new(12.0, -3.0, -20.0)).unwrap();
    assert_eq!(o.allocated, Vec3::new(10.0, -3.0, -10.0));
    assert_ne!(o.applied, o.allocated);
    let r =
        RotorParams { effectiveness: [1.0, 0.5, 1.0, 1.0], time_constant: 0.05, ..small_rotors() };
    let mut p = rotor_plant(r);
    let tau = Vec3::new(0.05, -0.03, 0.01);
    let o = *p.step(0.001, &tau).unwrap();
    assert!((o.allocated - tau).norm() < 1e-15, "{}", o.allocated - tau);
    assert!((o.applied - tau).norm() > 1e-3, "the loss and the lag did not show");
    let o = *p.step(0.001, &Vec3::new(100.0, 0.0, 0.0)).unwrap();
    let tmax = r.thrust_coefficient * r.speed_max * r.speed_max;
    let tmin = r.thrust_coefficient * r.speed_min * r.speed_min;
    assert!((o.allocated[0] - r.lever_arms()[1] * 2.0 * (tmax - tmin)).abs() < 1e-12);
}

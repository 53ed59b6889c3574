//! Host tests of the page's shell: stepping in pieces equals the core simulator, live
//! changes go through the core's validation, and the catalogue lists what the core has.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]
use super::*;
use crate::catalogue::*;
use ftc_core::airframe::Airframe;
use ftc_core::sim::simulate;
use serde_json::Value;

#[test]
fn stepping_in_pieces_equals_the_core_simulator() {
    let s = resolve_preset("paper-case1-dx-m4cm").unwrap().remove(0);
    let s = Scenario { duration: 2.0, ..s };
    let whole = simulate(&s).unwrap();
    let mut sess = Session::from_scenario(&s).unwrap();
    let mut total = 0;
    for n in [1, 7, 333, 10_000] {
        total += sess.step(n);
    }
    assert_eq!(total, 2000);
    assert!(sess.finished());
    assert_eq!(sess.step(5), 0);
    for i in 0..CHANNELS.len() {
        assert_eq!(sess.channel(i).unwrap(), whole.data[i].as_slice(), "channel {}", CHANNELS[i]);
    }
}

#[test]
fn bad_input_gives_errors_naming_the_problem() {
    assert!(Session::from_preset("no-such").unwrap_err().contains("unknown preset"));
    assert!(Session::from_preset("paper-case1").unwrap_err().contains("group"));
    assert!(Session::from_json("{").is_err());
    let e = Session::from_json(r#"{"name":"x","step":-1}"#).unwrap_err();
    assert!(e.contains("step"), "{e}");
    let mut s = Session::from_preset("paper-case2-smc-ndo").unwrap();
    assert!(s.inject_effectiveness(3, 0.5).unwrap_err().contains("axis 3"));
    assert!(s.inject_effectiveness(0, 1.5).unwrap_err().contains("effectiveness[0]"));
    assert!(s.inject_stuck(0, f64::NAN).unwrap_err().contains("not a finite"));
    assert!(s.set_controller_params_json(r#"{"k1":[1,1,1]}"#).unwrap_err().contains("k1"));
    assert!(Session::channel_index("nope").unwrap_err().contains("roll"));
    assert!(s.channel(99).is_err());
    assert!(s.set_plant_params_json(r#"{"mass":-1}"#).unwrap_err().contains("mass"));
}

#[test]
fn effectiveness_fault_applies_from_now_and_keeps_other_axes() {
    let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    s.step(6000); // past the scheduled fault at 5 s
    s.inject_effectiveness(1, 0.4).unwrap();
    let p: PlantParams = serde_json::from_str(&s.plant_params_json()).unwrap();
    assert_eq!(p.effectiveness, [0.8, 0.4, 0.8]);
    assert_eq!(p.fault_time, 6.0);
    let sc = Scenario::from_json(&s.scenario_json(), "x").unwrap();
    assert_eq!(sc.plant.effectiveness, [0.8, 0.4, 0.8]);
    // Before the scheduled onset, the other axes are still healthy.
    let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    s.step(1000);
    s.inject_effectiveness(0, 0.4).unwrap();
    let p: PlantParams = serde_json::from_str(&s.plant_params_json()).unwrap();
    assert_eq!(p.effectiveness, [0.4, 1.0, 1.0]);
}

#[test]
fn injected_fault_changes_the_applied_moment_and_trajectory() {
    let mut a = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    let mut b = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    a.step(7000);
    b.step(7000);
    b.inject_effectiveness(0, 0.4).unwrap();
    a.step(10);
    b.step(10);
    let mx = Session::channel_index("Mx").unwrap();
    let cmd = Session::channel_index("Mx_cmd").unwrap();
    let k = 7005;
    // Applied = l·sat(τ): the ratio is 0.4 after injection (no stuck moment here).
    let (ba, bc) = (b.channel(mx).unwrap()[k], b.channel(cmd).unwrap()[k]);
    assert!((ba - 0.4 * bc.clamp(-10.0, 10.0)).abs() < 1e-12, "{ba} {bc}");
    a.step(3000);
    b.step(3000);
    let roll = Session::channel_index("roll").unwrap();
    assert_ne!(a.channel(roll).unwrap()[9000], b.channel(roll).unwrap()[9000]);
}

#[test]
fn stuck_and_com_shift_take_effect_now() {
    let mut s = Session::from_preset("paper-case2-smc-ndo").unwrap();
    s.step(2500);
    s.inject_stuck(2, 1.5).unwrap();
    s.inject_com_shift(0.0, 0.02, 0.0).unwrap();
    let p = *s.closed_loop().plant.params();
    assert_eq!((p.stuck_moment, p.stuck_time), ([0.0, 0.0, 1.5], 2.5));
    assert_eq!((p.com_offset, p.com_offset_time), ([0.0, 0.02, 0.0], 2.5));
    s.step(1);
    // Applied z moment = sat(τz) + ū (no loss-of-effectiveness before 5 s).
    let mz = s.channel(Session::channel_index("Mz").unwrap()).unwrap()[2500];
    let cz = s.channel(Session::channel_index("Mz_cmd").unwrap()).unwrap()[2500];
    assert!((mz - (cz.clamp(-10.0, 10.0) + 1.5)).abs() < 1e-12);
}

#[test]
fn gain_change_takes_effect_and_moves_the_boundary() {
    let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    let mut base = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    s.step(3000);
    base.step(3000);
    let mut p: FtcParams = serde_json::from_str(&s.controller_params_json()).unwrap();
    p.k1 = [3.0; 3];
    p.kb = [0.3; 3];
    s.set_controller_params_json(&serde_json::to_string(&p).unwrap()).unwrap();
    assert_eq!(s.boundary(), constraint_boundary(&p));
    s.step(1);
    base.step(1);
    let c = Session::channel_index("Mx_cmd").unwrap();
    assert_ne!(s.channel(c).unwrap()[3000], base.channel(c).unwrap()[3000]);
    assert_eq!(s.channel(c).unwrap()[2999], base.channel(c).unwrap()[2999]);
    let m: Value = serde_json::from_str(&s.metrics_json().unwrap()).unwrap();
    assert_eq!(m["steps"], 3001);
}

#[test]
fn preset_listing_and_boundary() {
    let v: Value = serde_json::from_str(&presets_json()).unwrap();
    assert!(v.as_array().unwrap().iter().any(|p| p["name"] == "paper-case2-unconstrained"));
    let sc = preset_scenario_json("paper-case1-dx-p3cm").unwrap();
    assert!(Scenario::from_json(&sc, "x").is_ok());
    assert!(preset_scenario_json("paper-case2").is_err());
    let b = boundary_for_json(r#"{"kb":[0.5,0.5,0.5],"c_kappa":[0.25,0.25,0.25]}"#).unwrap();
    assert_eq!(b, [0.25; 3]);
    assert!(boundary_for_json(r#"{"kb":[0,1,1]}"#).is_err());
    let ch: Vec<String> = serde_json::from_str(&channels_json()).unwrap();
    assert_eq!(ch.len(), CHANNELS.len());
}

#[test]
fn law_controller_is_the_cores_and_switches_live() {
    let hardened = resolve_preset("hardened-case1-dx-m4cm").unwrap().remove(0);
    let paper = resolve_preset("paper-case1-dx-m4cm").unwrap().remove(0);
    let plant = serde_json::to_string(&paper.plant).unwrap();
    let c: ControllerParams =
        serde_json::from_str(&law_controller_json("hardened", &plant).unwrap()).unwrap();
    assert_eq!(c, hardened.controller);
    let c: ControllerParams =
        serde_json::from_str(&law_controller_json("paper", &plant).unwrap()).unwrap();
    assert_eq!(c, paper.controller);
    let e = law_controller_json("pd", &plant).unwrap_err();
    assert!(e.contains("unknown law `pd`") && e.contains("hardened"), "{e}");
    let laws: Vec<Value> = serde_json::from_str(&laws_json()).unwrap();
    assert_eq!(
        laws.iter().map(|l| l["id"].as_str().unwrap()).collect::<Vec<_>>(),
        ["paper", "hardened", "pid"]
    );
    let pid = resolve_preset("pid-case1-dx-m4cm").unwrap().remove(0);
    let c: ControllerParams =
        serde_json::from_str(&law_controller_json("pid", &plant).unwrap()).unwrap();
    assert_eq!(c, pid.controller);
    // On an airframe of the family, the law its presets fly: the motor lag and the
    // allocation limit included, and the PID on its J* and authority.
    for a in Airframe::ALL {
        let fam = resolve_preset(&format!("family-{}-nominal", a.id())).unwrap().remove(0);
        let plant = serde_json::to_string(&fam.plant).unwrap();
        let c: ControllerParams =
            serde_json::from_str(&law_controller_json("hardened", &plant).unwrap()).unwrap();
        assert_eq!(c, fam.controller, "{}", a.id());
        let c: ControllerParams =
            serde_json::from_str(&law_controller_json("pid", &plant).unwrap()).unwrap();
        assert_eq!(c.name(), "pid");
        let ControllerParams::Pid { params } = c else { continue };
        assert_eq!((params.inertia, params.moment_limit), (a.inertia(), fam.plant.moment_limit));
    }
    // Switched at sample 3000: the command differs from there on, not before.
    let mut a = Session::from_scenario(&paper).unwrap();
    let mut b = Session::from_scenario(&paper).unwrap();
    a.step(3000);
    b.step(3000);
    b.set_controller_json(&serde_json::to_string(&hardened.controller).unwrap()).unwrap();
    assert_eq!(law_of(&b.closed_loop().scenario.controller), "hardened");
    a.step(2);
    b.step(2);
    let c = Session::channel_index("Mx_cmd").unwrap();
    assert_eq!(a.channel(c).unwrap()[2999], b.channel(c).unwrap()[2999]);
    assert_ne!(a.channel(c).unwrap()[3000], b.channel(c).unwrap()[3000]);
    let e = b.set_controller_json(r#"{"type":"ftc","params":{"k1":[-1,1,1]}}"#).unwrap_err();
    assert!(e.contains("k1"), "{e}");
    assert!(b.set_controller_json(r#"{"type":"lqr"}"#).unwrap_err().contains("controller"));
}

#[test]
fn rotor_faults_act_from_now_on_one_rotor() {
    let mut s = Session::from_preset("family-small-nominal").unwrap();
    s.step(3000);
    let full = s.rotor_thrust_limits();
    assert!(full.iter().all(|t| *t == full[0] && *t > 0.0));
    let before = s.rotor_thrusts();
    assert!(before.iter().all(|t| *t > 0.0 && *t < full[0]), "{before:?}");
    s.inject_rotor_effectiveness(1, 0.3).unwrap();
    let lim = s.rotor_thrust_limits();
    assert_eq!(lim, [full[0], 0.3 * full[1], full[2], full[3]]);
    let p = *s.closed_loop().plant.params();
    assert_eq!(p.rotors.effectiveness_time[1], 3.0);
    s.step(200);
    assert!(s.rotor_thrusts()[1] <= lim[1] * (1.0 + 1e-12));
    assert_eq!(s.stuck_rotor(), 0);
    s.inject_rotor_stuck(3).unwrap();
    assert_eq!(s.stuck_rotor(), 4);
    s.inject_rotor_effectiveness(0, 0.0).unwrap();
    assert_eq!(s.rotor_thrust_limits()[0], 0.0);
    assert!(s.inject_rotor_effectiveness(4, 0.5).unwrap_err().contains("rotor 4"));
    assert!(s.inject_rotor_effectiveness(0, 1.5).unwrap_err().contains("effectiveness[0]"));
    let mut paper = Session::from_preset("paper-case1-dx-m4cm").unwrap();
    assert!(paper.inject_rotor_stuck(0).unwrap_err().contains("rotor-level"));
    let v: Vec<Value> = serde_json::from_str(&presets_json()).unwrap();
    let find = |n: &str| v.iter().find(|p| p["name"] == n).unwrap().clone();
    assert_eq!(find("family-iris-rotor30")["airframe"], "iris");
    assert_eq!(find("family-iris-rotor30")["law"], "hardened");
    assert_eq!(find("paper-case2-smc-ndo")["law"], "smc_ndo");
    assert_eq!(find("tuned-case1-dx-m1cm")["airframe"], "paper");
    let a: Vec<Value> = serde_json::from_str(&airframes_json()).unwrap();
    assert_eq!(a.len(), 4);
    assert_eq!(a[0]["id"], "crazyflie");
    assert!((a[0]["mass"].as_f64().unwrap() - 0.027).abs() < 1e-15);
}

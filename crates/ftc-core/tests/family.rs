//! The vehicle family (`family-*` presets): each airframe's rotor-level plant flown by the
//! hardened law. Only bounds the law guarantees are asserted here; the performance figures
//! (RMS error, settling time) are measured by `examples/family.rs`, not asserted.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::metrics::compute;
use ftc_core::scenario::resolve_preset;
use ftc_core::scenario::Scenario;
use ftc_core::sim::ClosedLoop;
use ftc_core::{Controller, ControllerParams};

/// Whether a command within the limits holds zero body moment after the rotor fault. Zero
/// moment on an X quadrotor needs four equal thrusts; with rotor f at most e·T_max the three
/// healthy rotors must come down by δ = T/4 − e·T_max (T = m g, the hover input), which the
/// allocation does with |Mx|, |My|, |Mz| = 4·l·δ; the limit 4·l·(T_max − T/4) admits that iff
/// (1 + e)·T_max ≥ T/2. Without it no controller inside the limits holds the attitude
/// (the Crazyflie's thrust-to-weight is 1.33, so a 50 % loss misses it by 0.4 %).
fn trim_exists(s: &Scenario) -> bool {
    let r = &s.plant.rotors;
    let t_max = r.thrust_coefficient * r.speed_max * r.speed_max;
    let t_min = r.thrust_coefficient * r.speed_min * r.speed_min;
    let hover = s.plant.mass * 9.80665;
    r.effectiveness.iter().all(|e| (1.0 + e) * t_max >= hover / 2.0 && e * t_max >= t_min)
}

#[test]
fn every_family_preset_is_bounded_within_its_limits_with_no_rejected_update() {
    let family = resolve_preset("family").unwrap();
    // 4 airframes × 5 scenarios: a missing preset would silently shrink the check.
    assert_eq!(family.len(), 20);
    for s in &family {
        let limit = match &s.controller {
            ControllerParams::Ftc { params } => params.moment_limit,
            _ => panic!("{}: not an FTC preset", s.name),
        };
        let mut cl = ClosedLoop::with_log(s, true).unwrap();
        cl.advance(s.steps());
        // Bounded wherever a hover trim exists: the plant never diverged or stopped early.
        let m = compute(&cl.run, s);
        let feasible = trim_exists(s);
        if feasible {
            assert!(m.bounded, "{}: not bounded ({:?})", s.name, cl.run.stopped_early);
            assert!(cl.run.stopped_early.is_none(), "{}: {:?}", s.name, cl.run.stopped_early);
        }
        // Commands within the limit: the hardened law clamps its output to moment_limit,
        // so |M_cmd| ≤ limit holds exactly (no tolerance needed).
        for (i, col) in ["Mx_cmd", "My_cmd", "Mz_cmd"].iter().enumerate() {
            let worst = cl.run.col(col).iter().fold(0.0_f64, |w, v| w.max(v.abs()));
            assert!(
                worst <= limit[i],
                "{}: max |{col}| = {worst:e} > limit {:e}",
                s.name,
                limit[i]
            );
        }
        // No rejected update while the run is bounded: measurements stay finite, so the
        // controller never refuses one (an infeasible run may end on a non-finite state).
        if !feasible {
            continue;
        }
        match &cl.controller {
            Controller::Ftc(c) => {
                assert_eq!(c.status().rejected_updates, 0, "{}", s.name);
            }
            _ => panic!("{}: not an FTC controller", s.name),
        }
    }
}

#[test]
fn only_the_crazyflie_half_rotor_loss_lacks_a_trim_within_the_limits() {
    // Guards the exemption above: it must cover exactly the one physically infeasible case.
    let infeasible: Vec<String> = resolve_preset("family")
        .unwrap()
        .into_iter()
        .filter(|s| !trim_exists(s))
        .map(|s| s.name)
        .collect();
    assert_eq!(infeasible, vec!["family-crazyflie-rotor50".to_string()]);
}

#[test]
fn family_groups_hold_their_airframes_presets() {
    for a in ftc_core::Airframe::ALL {
        let g = resolve_preset(&format!("family-{}", a.id())).unwrap();
        assert_eq!(g.len(), 5, "{}", a.id());
        for s in &g {
            assert!(s.plant.rotor_level, "{}: family presets fly the rotor-level plant", s.name);
            assert_eq!(s.plant.mass, a.mass(), "{}", s.name);
        }
    }
}

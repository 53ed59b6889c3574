//! Closed-loop runs of every preset, each against stated bounds.
//!
//! Why these bounds:
//! - Every adaptive-state update and every input of a valid preset must be accepted: the
//!   controller keeps its last good value when a new one is not finite, so a run could look
//!   bounded with frozen states. `rejected_updates == 0` and `rejected_inputs == 0` rule that out.
//! - The constraint boundary k_b√c_κ = 0.25·√0.23 = 0.1199 rad bounds |γᵢ| itself (z₁ = γ/k_b
//!   and the set z₁ᵢ² ≤ c_κᵢ of (18)), not the tracking error. The tuned presets keep every
//!   |γᵢ| inside it at every sample of the run, the initial transient included (the initial
//!   attitude and the references lie inside). The paper's gains do not (they leave the set
//!   during the first second and again later, see docs/results.md), so no such claim is held
//!   for them.
//! - The paper's gains fight 2.5–5.5 N·m sinusoids on a 0.08 kg·m² body with k₁ = k_a = 1.23;
//!   RMS ≤ 0.03 rad per axis is what we hold the paper's gains to.
//! - The tuned presets are claimed to track "several-fold" tighter: RMS ≤ 0.015 rad.
//! - No control-direction search is needed (effectiveness stays positive), so χ must stay in
//!   (−π, π), where N keeps its initial sign; the projection bound χ_max = 2.5π is far above.
//! - Rates stay below 5 rad/s: the references are steps of < 0.1 rad.
//! - Moments: commanded values finite; applied values within the 10 N·m limits by (9).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::metrics::compute;
use ftc_core::scenario::{presets, resolve_preset, Scenario};
use ftc_core::sim::{simulate, ClosedLoop, Run};

/// A finished run with the controller's cumulative refusal counters.
struct Finished {
    run: Run,
    rejected_updates: u32,
    rejected_inputs: u32,
}

fn run_to_end(s: &Scenario) -> Finished {
    let mut cl = ClosedLoop::new(s).unwrap();
    cl.advance(usize::MAX);
    let (rejected_updates, rejected_inputs) = cl.controller.rejections();
    Finished { run: cl.run, rejected_updates, rejected_inputs }
}

fn preset(name: &str) -> Scenario {
    resolve_preset(name).unwrap().remove(0)
}

#[test]
fn every_preset_meets_its_bounds() {
    // The vehicle family (rotor-level plants, shorter horizons) has its own bounds in
    // tests/family.rs.
    for s in presets().into_iter().filter(|s| !s.name.starts_with("family-")) {
        let f = run_to_end(&s);
        let run = &f.run;
        let m = compute(run, &s);
        let name = &s.name;
        assert!(run.stopped_early.is_none(), "{name}: stopped early: {:?}", run.stopped_early);
        assert!(m.bounded, "{name}: not bounded");
        assert_eq!(m.steps, 30_000, "{name}");
        assert_eq!(f.rejected_updates, 0, "{name}: adaptive-state updates refused");
        assert_eq!(f.rejected_inputs, 0, "{name}: inputs refused");
        let is_ftc = run.controller == "ftc";
        let tuned = name.starts_with("tuned");
        let rms_bound = match (is_ftc, tuned) {
            (true, false) => 0.03,
            (true, true) => 0.015,
            // The baseline with the paper-equivalent gains k = 1.23: bounded, inside the
            // envelope on average but not at every instant.
            (false, false) => 0.12,
            (false, true) => 0.015,
        };
        for i in 0..3 {
            assert!(
                m.rms_error[i] <= rms_bound,
                "{name}: rms[{i}] = {} > {rms_bound}",
                m.rms_error[i]
            );
        }
        if tuned {
            for (i, ch) in ["roll", "pitch", "yaw"].iter().enumerate() {
                let b = run.boundary[i];
                let (k, g) = run.col(ch).iter().enumerate().fold((0, 0.0f64), |a, (k, v)| {
                    if v.abs() > a.1 {
                        (k, v.abs())
                    } else {
                        a
                    }
                });
                assert!(g < b, "{name}: |{ch}| = {g} ≥ boundary {b} at t = {}", run.col("time")[k]);
            }
        }
        for ch in ["p", "q", "r"] {
            let mx = run.col(ch).iter().fold(0.0f64, |a, v| a.max(v.abs()));
            assert!(mx < 5.0, "{name}: |{ch}| reached {mx}");
        }
        for ch in ["Mx", "My", "Mz"] {
            assert!(
                run.col(ch).iter().all(|v| v.abs() <= 10.0 + 1e-12),
                "{name}: applied {ch} beyond the limit"
            );
        }
        for ch in ["Mx_cmd", "My_cmd", "Mz_cmd"] {
            assert!(run.col(ch).iter().all(|v| v.is_finite()), "{name}: {ch} not finite");
        }
        if is_ftc {
            for ch in ["chi_x", "chi_y", "chi_z"] {
                let mx = run.col(ch).iter().fold(0.0f64, |a, v| a.max(v.abs()));
                assert!(mx < std::f64::consts::PI, "{name}: |{ch}| reached {mx}");
            }
        }
    }
}

/// The critic of (18)–(25) starts from Ŵc = 0 and κ̂c = 0 and is driven only by the reward
/// κ(z₁) of (18): Γ̂ and κ̂c stay exactly zero until the first sample with some z₁ᵢ² > c_κᵢ,
/// and move after it.
#[test]
fn critic_is_driven_by_constraint_violations_only() {
    let s = preset("paper-case2-constrained");
    let f = run_to_end(&s);
    let run = &f.run;
    assert_eq!(f.rejected_updates, 0);
    let ftc_core::ControllerParams::Ftc { params } = s.controller else { unreachable!() };
    let att = [run.col("roll"), run.col("pitch"), run.col("yaw")];
    let violated =
        |k: usize| (0..3).any(|i| (att[i][k] / params.kb[i]).powi(2) > params.c_kappa[i]);
    let k0 = (0..run.len()).find(|&k| violated(k)).expect("the state never leaves the set");
    let gh = [run.col("gamma_hat_x"), run.col("gamma_hat_y"), run.col("gamma_hat_z")];
    let kappa = run.col("kappa_hat_sum");
    for k in 0..k0 {
        assert_eq!(kappa[k], 0.0, "κ̂c moved at sample {k}, before the first violation {k0}");
        assert!(gh.iter().all(|g| g[k] == 0.0), "Γ̂ moved at sample {k}, before {k0}");
    }
    assert!(kappa[k0] > 0.0, "κ̂c did not respond to the violation at sample {k0}");
    assert!(
        (k0..run.len()).any(|k| gh.iter().any(|g| g[k] != 0.0)),
        "Γ̂ never left zero after the violation at sample {k0}"
    );
}

/// Case 2's control group: the same plant and gains without the constraint spend time outside
/// the set; with the constraint the time outside is strictly shorter (the paper's claim is
/// that the constraint keeps the state in; docs/results.md says which mechanism does it).
#[test]
fn constraint_shortens_the_time_outside_the_set() {
    let on = preset("paper-case2-constrained");
    let off = preset("paper-case2-unconstrained");
    let fa = run_to_end(&on);
    let fb = run_to_end(&off);
    assert_eq!(fa.rejected_updates + fb.rejected_updates, 0);
    let ma = compute(&fa.run, &on);
    let mb = compute(&fb.run, &off);
    assert!(mb.time_outside_constraint > 0.0, "the unconstrained run never leaves the set");
    assert!(
        ma.time_outside_constraint < mb.time_outside_constraint,
        "constrained {} s outside, unconstrained {} s",
        ma.time_outside_constraint,
        mb.time_outside_constraint
    );
}

/// The wasm demo advances the loop a few steps per frame: stepping piecewise must give the
/// run of one call, bit for bit (no state may be re-initialised between calls).
#[test]
fn piecewise_advance_equals_one_run() {
    let s = preset("paper-case2-constrained");
    let whole = simulate(&s).unwrap();
    let mut cl = ClosedLoop::new(&s).unwrap();
    let mut n = 1;
    while !cl.finished() {
        cl.advance(n);
        n = n % 997 + 13;
    }
    assert_eq!(cl.run.data, whole.data);
}

/// The critic reaches the loop through exactly two paths, the penalty of (28) and Γ̂ in the
/// actor's error term of (42)–(43): with both removed (ℓΓ = 0, `no_gamma_in_actor`) the
/// constrained run is the unconstrained one, sample for sample, in every plant signal and
/// command; with either path kept it is not.
#[test]
fn critic_acts_only_through_the_penalty_and_the_actor() {
    let with_params = |f: &dyn Fn(&mut ftc_core::FtcParams)| {
        let mut s = preset("paper-case2-constrained");
        if let ftc_core::ControllerParams::Ftc { params } = &mut s.controller {
            f(params);
        }
        run_to_end(&s)
    };
    let off = run_to_end(&preset("paper-case2-unconstrained"));
    let both = with_params(&|p| {
        p.ell_gamma = 0.0;
        p.ablation.no_gamma_in_actor = true;
    });
    let penalty_only = with_params(&|p| p.ablation.no_gamma_in_actor = true);
    let actor_only = with_params(&|p| p.ell_gamma = 0.0);
    let signals = ["roll", "pitch", "yaw", "p", "q", "r", "Mx_cmd", "My_cmd", "Mz_cmd"];
    assert_eq!(both.rejected_updates + off.rejected_updates, 0);
    assert!(both.run.col("gamma_hat_x").iter().any(|v| *v != 0.0), "the critic never moved");
    for ch in signals {
        assert_eq!(both.run.col(ch), off.run.col(ch), "{ch} differs with both paths removed");
    }
    for (label, f) in [("penalty kept", &penalty_only), ("actor path kept", &actor_only)] {
        assert!(signals.iter().any(|ch| f.run.col(ch) != off.run.col(ch)), "{label}: no effect");
    }
}

/// A run written with `to_csv` and read back with `from_csv` gives the same metrics to the
/// bit (shortest round-trip floats), so a log made by an FMU co-simulation is judged by the
/// core's definitions; a wrong header or cell is refused by line and column name.
#[test]
fn csv_round_trip_keeps_the_metrics_and_bad_csv_is_named() {
    let mut s = resolve_preset("hardened-case2-constrained").unwrap().remove(0);
    s.duration = 3.0;
    let run = simulate(&s).unwrap();
    let back = Run::from_csv(&s, &run.to_csv(), None).unwrap();
    assert_eq!(compute(&back, &s), compute(&run, &s));
    // Stopping early is part of `bounded`; it travels beside the CSV.
    let stopped = Run::from_csv(&s, &run.to_csv(), Some("test".into())).unwrap();
    assert!(compute(&run, &s).bounded && !compute(&stopped, &s).bounded);

    let csv = run.to_csv();
    let swapped = csv.replacen("roll,pitch", "pitch,roll", 1);
    let e = Run::from_csv(&s, &swapped, None).unwrap_err();
    assert!(e.starts_with("CSV header"), "{e}");
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let mut cells: Vec<&str> = lines[5].split(',').collect();
    cells[2] = "x";
    lines[5] = cells.join(",");
    let e = Run::from_csv(&s, &lines.join("\n"), None).unwrap_err();
    assert!(e.contains("line 6, column `pitch`"), "{e}");
}

//! Closed-loop runs of every preset, each against stated bounds.
//!
//! Why these bounds:
//! - The constraint boundary k_b√c_κ = 0.25·√0.23 = 0.1199 rad is the safety envelope the
//!   paper designs for; tracking errors after the 2 s transient must stay below it
//!   (Q₁, "steady-state behavioural boundedness").
//! - The paper's gains fight 2.5–5.5 N·m sinusoids on a 0.08 kg·m² body with k₁ = k_a = 1.23;
//!   an independent reading saw "oscillating errors of a few hundredths of a radian", so
//!   RMS ≤ 0.03 rad per axis is the claim we hold the paper's gains to.
//! - The tuned presets are claimed to track "several-fold" tighter: RMS ≤ 0.015 rad.
//! - No control-direction search is needed (effectiveness stays positive), so χ must stay in
//!   (−π, π), where N keeps its initial sign; |N| is then at most max N on [0, π] ≈ 170.
//! - Rates stay below 5 rad/s: the references are steps of < 0.1 rad.
//! - Moments: commanded values finite; applied values within the 10 N·m limits by (9).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::metrics::compute;
use ftc_core::scenario::presets;
use ftc_core::sim::simulate;

#[test]
fn every_preset_meets_its_bounds() {
    let boundary = 0.25 * 0.23f64.sqrt();
    for s in presets() {
        let run = simulate(&s).unwrap();
        let m = compute(&run, &s);
        let name = &s.name;
        assert!(m.bounded, "{name}: not bounded");
        assert_eq!(m.steps, 30_000, "{name}");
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
            if is_ftc || tuned {
                assert!(
                    m.max_error[i] < boundary,
                    "{name}: max[{i}] = {} ≥ boundary {boundary}",
                    m.max_error[i]
                );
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

#[test]
fn constraint_switch_changes_the_run() {
    use ftc_core::scenario::resolve_preset;
    let a = simulate(&resolve_preset("paper-case2-constrained").unwrap()[0]).unwrap();
    let b = simulate(&resolve_preset("paper-case2-unconstrained").unwrap()[0]).unwrap();
    assert!(a.col("gamma_hat_x").iter().any(|v| *v != 0.0));
    assert!(b.col("gamma_hat_x").iter().all(|v| *v == 0.0));
    assert_ne!(a.col("roll"), b.col("roll"));
}

#[test]
fn simulation_is_deterministic() {
    let s = &presets()[0];
    let a = simulate(s).unwrap();
    let b = simulate(s).unwrap();
    assert_eq!(a.data, b.data);
}

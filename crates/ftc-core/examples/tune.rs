//! Fair tuning of both controllers by the same grid search.
//!
//! Each controller gets a grid over three of its gains (the same number of candidates per
//! gain), every other parameter at its default. A candidate is scored on the four Case 1
//! scenarios (Δx = −4, −1, 3, 4.5 cm at 10 s, paper's faults and disturbances): the score is
//! the worst, over the four, of the mean RMS tracking error after the transient. Candidates
//! that leave the bounded set or saturate more than 1 % of the time are discarded.
//!
//! Run: `cargo run --release -p ftc-core --example tune`. The winners are the `tuned()`
//! presets of `FtcParams` and `SmcNdoParams`.

use ftc_core::controller::ControllerParams;
use ftc_core::metrics::compute;
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::simulate;
use ftc_core::{FtcParams, SmcNdoParams};

const MAX_SATURATED: f64 = 0.01;

fn score(base: &[Scenario], c: ControllerParams) -> Option<f64> {
    let mut worst = 0.0f64;
    for s in base {
        let sc = Scenario { controller: c, ..s.clone() };
        let run = simulate(&sc).ok()?;
        let m = compute(&run, &sc);
        if !m.bounded || m.saturated_fraction > MAX_SATURATED {
            return None;
        }
        worst = worst.max(m.rms_error.iter().sum::<f64>() / 3.0);
    }
    Some(worst)
}

fn main() {
    let base = match resolve_preset("paper-case1") {
        Ok(b) => b,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let outer = [1.23, 2.0, 4.0, 8.0];
    let inner = [1.23, 3.0, 6.0, 12.0, 24.0];
    let ftc_third = [0.8, 2.0, 5.0]; // k_N
    let smc_third = [50.0, 100.0, 200.0]; // observer gain L

    let mut results: Vec<(String, f64, String)> = Vec::new();
    let mut best_ftc: Option<(f64, FtcParams)> = None;
    for &k1 in &outer {
        for &ka in &inner {
            for &kn in &ftc_third {
                let p = FtcParams { k1: [k1; 3], ka, kn, ..FtcParams::default() };
                let s = score(&base, ControllerParams::Ftc { params: p });
                let label = format!("k1={k1} ka={ka} kN={kn}");
                results.push(("ftc".into(), s.unwrap_or(f64::NAN), label));
                if let Some(v) = s {
                    if best_ftc.is_none() || best_ftc.is_some_and(|(b, _)| v < b) {
                        best_ftc = Some((v, p));
                    }
                }
            }
        }
    }
    let mut best_smc: Option<(f64, SmcNdoParams)> = None;
    for &cs in &outer {
        for &k in &inner {
            for &l in &smc_third {
                let p = SmcNdoParams {
                    surface_slope: [cs; 3],
                    reaching_gain: [k; 3],
                    observer_gain: l,
                    ..SmcNdoParams::default()
                };
                let s = score(&base, ControllerParams::SmcNdo { params: p });
                let label = format!("c_s={cs} K={k} L={l}");
                results.push(("smc_ndo".into(), s.unwrap_or(f64::NAN), label));
                if let Some(v) = s {
                    if best_smc.is_none() || best_smc.is_some_and(|(b, _)| v < b) {
                        best_smc = Some((v, p));
                    }
                }
            }
        }
    }
    println!("controller,worst_mean_rms_rad,gains");
    for (c, s, l) in &results {
        println!("{c},{s:.6},{l}");
    }
    if let Some((v, p)) = best_ftc {
        println!("# best ftc: k1={} ka={} kN={} score={v:.6}", p.k1[0], p.ka, p.kn);
    }
    if let Some((v, p)) = best_smc {
        println!(
            "# best smc_ndo: c_s={} K={} L={} score={v:.6}",
            p.surface_slope[0], p.reaching_gain[0], p.observer_gain
        );
    }
}

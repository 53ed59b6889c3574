//! The hardened law on every family airframe against the motor time constant: for each
//! airframe and τ_m in 5–80 ms (the plant's motors and the controller's
//! `actuator_time_constant` both set to τ_m, as a user describing the vehicle would), the
//! `nominal` preset with and without a 30 % loss of one rotor, and the 0.087 rad roll step.
//! Per run: bounded, RMS error after the transient (largest axis), the fraction of the time
//! any command sits at its limit, the command variation Σ|Δτᵢ|/(limitᵢ·T) (largest axis, per
//! second) and for the roll step the 2 % settling time.
//! `cargo run --release -p ftc-core --example motor_lag [-- --markdown]`.

use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{simulate, Run};
use ftc_core::ControllerParams;

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];
const TIME_CONSTANTS: [f64; 5] = [0.005, 0.0125, 0.025, 0.05, 0.08];

/// The figures of one run.
struct Figures {
    bounded: bool,
    rms: f64,
    rms_axis: usize,
    at_limit: f64,
    variation: f64,
    settling: Option<f64>,
    kick: f64,
}

fn limits(s: &Scenario) -> [f64; 3] {
    match &s.controller {
        ControllerParams::Ftc { params } => params.moment_limit,
        _ => [f64::INFINITY; 3],
    }
}

/// Fraction of the samples after `from` at which any |τᵢ| ≥ 0.999 limitᵢ.
fn at_limit(run: &Run, limit: [f64; 3], from: f64) -> f64 {
    let t = run.col("time");
    let cols = [run.col("Mx_cmd"), run.col("My_cmd"), run.col("Mz_cmd")];
    let (mut n, mut hit) = (0usize, 0usize);
    for k in 0..t.len() {
        if t[k] < from {
            continue;
        }
        n += 1;
        if (0..3).any(|i| cols[i][k].abs() >= 0.999 * limit[i]) {
            hit += 1;
        }
    }
    if n == 0 {
        0.0
    } else {
        hit as f64 / n as f64
    }
}

/// max over axes of Σ|Δτᵢ| / (limitᵢ · T) after `from` (1/s).
fn variation(run: &Run, limit: [f64; 3], from: f64) -> f64 {
    let t = run.col("time");
    let mut worst = 0.0_f64;
    for (i, c) in ["Mx_cmd", "My_cmd", "Mz_cmd"].iter().enumerate() {
        let v = run.col(c);
        let mut sum = 0.0;
        for k in 1..t.len() {
            if t[k - 1] >= from {
                sum += (v[k] - v[k - 1]).abs();
            }
        }
        let span = t.last().copied().unwrap_or(from) - from;
        if span > 0.0 {
            worst = worst.max(sum / (limit[i] * span));
        }
    }
    worst
}

/// Last time |roll − 0.087| is outside ±2 % after the 1 s step, minus 1 s.
fn settling(run: &Run) -> Option<f64> {
    let (target, band, t0) = (0.087, 0.02 * 0.087, 1.0);
    let t = run.col("time");
    let mut last_out = t0;
    for (ti, r) in t.iter().zip(run.col("roll")) {
        if *ti >= t0 && (r - target).abs() > band {
            last_out = *ti;
        }
    }
    let end = t.last().copied().unwrap_or(t0);
    (last_out < end - 0.01).then_some(last_out - t0)
}

fn measure(s: &Scenario, step: bool) -> Figures {
    let limit = limits(s);
    let run = match simulate(s) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{}: {e}", s.name);
            std::process::exit(1);
        }
    };
    let m = ftc_core::metrics::compute(&run, s);
    let from = if step { 0.0 } else { s.transient };
    let kick = if step {
        let t = run.col("time");
        run.col("Mx_cmd")
            .iter()
            .zip(t)
            .filter(|(_, t)| **t >= 1.0)
            .fold(0.0_f64, |w, (v, _)| w.max(v.abs() / limit[0]))
    } else {
        0.0
    };
    Figures {
        bounded: m.bounded && run.stopped_early.is_none(),
        rms: m.rms_error.iter().fold(0.0_f64, |a, b| a.max(*b)),
        rms_axis: (0..3).fold(0, |k, i| if m.rms_error[i] > m.rms_error[k] { i } else { k }),
        at_limit: at_limit(&run, limit, from),
        variation: variation(&run, limit, from),
        settling: if step { settling(&run) } else { None },
        kick,
    }
}

fn with_lag(mut s: Scenario, tau: f64) -> Scenario {
    s.plant.rotors.time_constant = tau;
    if let ControllerParams::Ftc { params } = &mut s.controller {
        params.actuator_time_constant = tau;
    }
    s
}

fn main() {
    println!(
        "| airframe | τ_m (ms) | nominal: bounded, RMS (rad), at limit, variation (1/s) | \
         30 % loss: bounded, RMS, at limit | roll step: 2 % settling (s), max |Mx|/limit |"
    );
    println!("|---|---|---|---|---|");
    for a in ftc_core::Airframe::ALL {
        let id = a.id();
        let get = |n: &str| match resolve_preset(&format!("family-{id}-{n}")) {
            Ok(mut v) => v.remove(0),
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(1);
            }
        };
        let (nominal, loss, step) = (get("nominal"), get("rotor30"), get("roll-step"));
        for tau in TIME_CONSTANTS {
            let n = measure(&with_lag(nominal.clone(), tau), false);
            let f = measure(&with_lag(loss.clone(), tau), false);
            let r = measure(&with_lag(step.clone(), tau), true);
            let settle = r.settling.map_or("not settled".to_string(), |t| format!("{t:.3}"));
            println!(
                "| {id} | {:.1} | {}, {:.2e} ({}), {:.1} %, {:.2} | {}, {:.2e} ({}), {:.1} % \
                 | {settle}, {:.2} |",
                tau * 1e3,
                n.bounded,
                n.rms,
                AXES[n.rms_axis],
                100.0 * n.at_limit,
                n.variation,
                f.bounded,
                f.rms,
                AXES[f.rms_axis],
                100.0 * f.at_limit,
                r.kick,
            );
        }
    }
}

//! The hardened law on Case 2 against the tuned SMC+NDO, and one ablation per repair of its
//! second pass. Per run: mean RMS error after 2 s, time outside the set after 2 s, largest
//! |γᵢ|/bᵢ before 2 s, the share of samples with a command at its limit, and the roll error
//! at the end of a constant 0.11 rad reference (inside the set).
//! `cargo run --release -p ftc-core --example hardened_case2`.

use ftc_core::ftc::constraint_boundary;
use ftc_core::reference::{Signal, StepList};
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{simulate, Run};
use ftc_core::{ControllerParams, FtcParams};

fn preset(name: &str) -> Scenario {
    match resolve_preset(name) {
        Ok(mut v) => v.remove(0),
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}

fn run(s: &Scenario) -> Run {
    match simulate(s) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{}: {e}", s.name);
            std::process::exit(1);
        }
    }
}

fn boundary() -> [f64; 3] {
    match &preset("hardened-case2-constrained").controller {
        ControllerParams::Ftc { params } => constraint_boundary(params),
        _ => [f64::INFINITY; 3],
    }
}

/// (mean RMS after 2 s, s outside after 2 s, largest |γ|/b before 2 s, share at the limit).
fn figures(s: &Scenario) -> (f64, f64, f64, f64) {
    let r = run(s);
    let m = ftc_core::metrics::compute(&r, s);
    let b = boundary();
    let t = r.col("time");
    let dt = t[1] - t[0];
    let cols = [r.col("roll"), r.col("pitch"), r.col("yaw")];
    let cmd = [r.col("Mx_cmd"), r.col("My_cmd"), r.col("Mz_cmd")];
    let limit = s.plant.moment_limit;
    let (mut out, mut peak, mut at, mut n) = (0.0, 0.0_f64, 0usize, 0usize);
    for k in 0..t.len() {
        let x = (0..3).map(|i| cols[i][k].abs() / b[i]).fold(0.0_f64, f64::max);
        if t[k] < 2.0 {
            peak = peak.max(x);
            continue;
        }
        n += 1;
        if x > 1.0 {
            out += dt;
        }
        if (0..3).any(|i| cmd[i][k].abs() >= 0.999 * limit[i]) {
            at += 1;
        }
    }
    (m.rms_error.iter().sum::<f64>() / 3.0, out, peak, at as f64 / n.max(1) as f64)
}

/// A repair's name and the edit that switches it off.
type Ablation = (&'static str, fn(&mut FtcParams));

fn edited(name: &str, edit: impl Fn(&mut FtcParams)) -> Scenario {
    let mut s = preset(name);
    if let ControllerParams::Ftc { params } = &mut s.controller {
        edit(params);
    }
    s
}

fn with_roll(mut s: Scenario, initial: f64, steps: &[(f64, f64)]) -> Scenario {
    if let Some(steps) = StepList::from_slice(steps) {
        s.reference.roll = Signal::Steps { initial, steps };
    }
    s
}

fn main() {
    let case2 = "hardened-case2-constrained";
    println!(
        "| run | mean RMS after 2 s (rad) | outside after 2 s (s) | peak before 2 s (b) \
              | at limit |"
    );
    println!("|---|---|---|---|---|");
    let mut rows: Vec<(String, Scenario)> = vec![
        ("hardened, every repair".into(), preset(case2)),
        ("tuned SMC+NDO".into(), preset("tuned-case2-smc-ndo")),
        ("paper law".into(), preset("paper-case2-constrained")),
    ];
    let ablations: [Ablation; 5] = [
        ("actuator_bandwidth", |p| p.hardened.actuator_bandwidth = false),
        ("gain_return", |p| p.hardened.gain_return = false),
        ("reference_shaping", |p| p.hardened.reference_shaping = false),
        ("reference_governor", |p| p.hardened.reference_governor = false),
        ("disturbance_observer", |p| p.hardened.disturbance_observer = false),
    ];
    for (name, f) in ablations {
        rows.push((format!("hardened, `{name}` off"), edited(case2, f)));
    }
    for (label, s) in &rows {
        let (rms, out, peak, at) = figures(s);
        println!("| {label} | {rms:.2e} | {out:.2} | {peak:.3} | {:.1} % |", 100.0 * at);
    }
    println!();
    println!(
        "| run | 2.5 b roll reference: outside after 2 s (s) | 0.11 rad constant: roll at \
              30 s, error (% of 0.11) |"
    );
    println!("|---|---|---|");
    let b = boundary()[0];
    let mut stress: Vec<(String, Scenario)> =
        vec![("hardened, every repair".into(), preset(case2))];
    for (name, f) in ablations {
        stress.push((format!("hardened, `{name}` off"), edited(case2, f)));
    }
    for (label, s) in &stress {
        let (_, out, _, _) = figures(&with_roll(s.clone(), 0.0, &[(1.0, 2.5 * b)]));
        let r = run(&with_roll(s.clone(), 0.11, &[(0.5, 0.11)]));
        let roll = r.col("roll").last().copied().unwrap_or(f64::NAN);
        println!("| {label} | {out:.2} | {roll:.4}, {:.1} % |", 100.0 * (roll - 0.11).abs() / 0.11);
    }
}

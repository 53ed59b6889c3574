//! Measures the vehicle family (`family-*` presets): per preset the RMS attitude error after
//! the transient, the largest |command|/limit, and for `roll-step` the 2 % settling time.
//! `cargo run --release -p ftc-core --example family`.

use ftc_core::metrics::compute;
use ftc_core::scenario::resolve_preset;
use ftc_core::sim::simulate;
use ftc_core::ControllerParams;

/// Last time |roll − 0.087| leaves the 2 % band (±0.00174 rad), minus the step time 1 s;
/// `None` if roll is still outside the band in the last 10 ms of the run.
fn settling_time(t: &[f64], roll: &[f64]) -> Option<f64> {
    let (target, band, t0) = (0.087, 0.02 * 0.087, 1.0);
    let mut last_out = t0;
    for (ti, r) in t.iter().zip(roll) {
        if *ti >= t0 && (r - target).abs() > band {
            last_out = *ti;
        }
    }
    let end = t.last().copied().unwrap_or(t0);
    (last_out < end - 0.01).then_some(last_out - t0)
}

fn main() {
    let family = match resolve_preset("family") {
        Ok(f) => f,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    println!(
        "| preset | bounded | RMS error roll, pitch, yaw (rad) | max RMS | max |cmd|/limit \
         | plant saturated fraction | 2 % settling (s) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for s in &family {
        let run = match simulate(s) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("{}: {e}", s.name);
                continue;
            }
        };
        let m = compute(&run, s);
        let limit = match &s.controller {
            ControllerParams::Ftc { params } => params.moment_limit,
            _ => [f64::INFINITY; 3],
        };
        let ratio = ["Mx_cmd", "My_cmd", "Mz_cmd"]
            .iter()
            .enumerate()
            .map(|(i, c)| run.col(c).iter().fold(0.0_f64, |w, v| w.max(v.abs())) / limit[i])
            .fold(0.0_f64, f64::max);
        let settle = if s.name.ends_with("roll-step") {
            match settling_time(run.col("time"), run.col("roll")) {
                Some(ts) => format!("{ts:.3}"),
                None => format!("not settled by {:.1} s", s.duration),
            }
        } else {
            "–".into()
        };
        let r = m.rms_error;
        println!(
            "| `{}` | {} | {:.2e}, {:.2e}, {:.2e} | {:.2e} | {:.3} | {:.3} | {} |",
            s.name,
            m.bounded,
            r[0],
            r[1],
            r[2],
            r[0].max(r[1]).max(r[2]),
            ratio,
            m.saturated_fraction,
            settle
        );
    }
}

//! `ftc`: run scenarios natively.
//!
//! ```text
//! ftc presets
//! ftc simulate <preset|file.json> [--out run.csv] [--summary summary.json] [--duration S]
//! ftc show <preset>            # print a preset as a scenario file
//! ftc registry                 # every parameter: name, symbol, unit, range (JSON)
//! ```

use ftc_core::metrics::compute;
use ftc_core::scenario::{load, preset_groups, presets, Scenario};
use ftc_core::sim::simulate;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage:
  ftc presets
  ftc show <preset>
  ftc registry
  ftc simulate <preset|file.json> [--out run.csv] [--summary summary.json] [--duration S]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("ftc: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("presets") => {
            for (g, members) in preset_groups() {
                println!("{g:32} group: {}", members.join(" "));
            }
            for s in presets() {
                println!("{:32} {}", s.name, s.description);
            }
            Ok(())
        }
        Some("show") => {
            let name = args.get(1).ok_or(USAGE)?;
            let s = load(name).map_err(|e| e.to_string())?;
            for sc in s {
                println!("{}", sc.to_json());
            }
            Ok(())
        }
        Some("registry") => {
            println!("{}", ftc_core::registry::to_json());
            Ok(())
        }
        Some("simulate") => simulate_cmd(&args[1..]),
        Some("-h") | Some("--help") | None => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command `{other}`\n{USAGE}")),
    }
}

fn simulate_cmd(args: &[String]) -> Result<(), String> {
    let spec = args.first().ok_or(USAGE)?;
    let mut out = PathBuf::from("run.csv");
    let mut summary: Option<PathBuf> = None;
    let mut duration: Option<f64> = None;
    let mut i = 1;
    while i < args.len() {
        let val = args.get(i + 1).ok_or_else(|| format!("option `{}` needs a value", args[i]))?;
        match args[i].as_str() {
            "--out" => out = PathBuf::from(val),
            "--summary" => summary = Some(PathBuf::from(val)),
            "--duration" => {
                let d: f64 =
                    val.parse().map_err(|_| format!("--duration: `{val}` is not a number"))?;
                duration = Some(d);
            }
            o => return Err(format!("unknown option `{o}`\n{USAGE}")),
        }
        i += 2;
    }
    let mut scenarios = load(spec).map_err(|e| e.to_string())?;
    if let Some(d) = duration {
        for s in scenarios.iter_mut() {
            s.duration = d;
            s.validate().map_err(|e| format!("--duration: {e}"))?;
        }
    }
    let group = scenarios.len() > 1;
    let mut all = Vec::new();
    for s in &scenarios {
        let path = if group { member_path(&out, &s.name) } else { out.clone() };
        let m = run_one(s, &path)?;
        all.push(m);
    }
    let summary_path = summary.unwrap_or_else(|| out.with_extension("summary.json"));
    let json = if group {
        serde_json::to_string_pretty(&all)
    } else {
        serde_json::to_string_pretty(&all[0])
    }
    .map_err(|e| e.to_string())?;
    std::fs::write(&summary_path, json + "\n")
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    eprintln!("summary: {}", summary_path.display());
    Ok(())
}

fn member_path(out: &Path, name: &str) -> PathBuf {
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("run");
    out.with_file_name(format!("{stem}.{name}.csv"))
}

fn run_one(s: &Scenario, path: &Path) -> Result<ftc_core::metrics::Metrics, String> {
    let run = simulate(s).map_err(|e| format!("{}: {e}", s.name))?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, run.to_csv()).map_err(|e| format!("{}: {e}", path.display()))?;
    let m = compute(&run, s);
    eprintln!(
        "{:34} rms after {:.1}s [{:.4} {:.4} {:.4}] rad  max [{:.4} {:.4} {:.4}]  outside {:.2}s  bounded {}  -> {}",
        s.name, s.transient, m.rms_error[0], m.rms_error[1], m.rms_error[2], m.max_error[0], m.max_error[1], m.max_error[2], m.time_outside_constraint, m.bounded, path.display()
    );
    if let Some(why) = &run.stopped_early {
        eprintln!("  stopped early: {why}");
    }
    Ok(m)
}

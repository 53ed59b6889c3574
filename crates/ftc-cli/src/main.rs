//! `ftc`: run scenarios natively.
//!
//! ```text
//! ftc presets
//! ftc simulate <preset|file.json> [--out run.csv] [--summary summary.json] [--duration S]
//! ftc show <preset>            # print a preset as a scenario file
//! ftc registry                 # every parameter: name, symbol, unit, range (JSON)
//! ftc campaign SPEC.json --out DIR [--threads N] [--shard I/N] [--resume] [--progress MODE]
//! ftc campaign SPEC.json --show ID   # print run ID's scenario (replay it with `simulate`)
//! ftc airframe check FILE...   # hover speed, thrust-to-weight, moment limits, bandwidth
//! ftc airframe ssv FILE [--out F.ssv]  # SSP parameter values for the plant and controllers
//! ```
//!
//! `simulate` writes files only when asked (`--out`, `--summary`).

use ftc_core::airframe_file::{AirframeFigures, AirframeSpec};
use ftc_core::metrics::compute;
use ftc_core::scenario::{load, preset_groups, presets, Scenario};
use ftc_core::sim::simulate;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage:
  ftc presets
  ftc show <preset>
  ftc registry
  ftc simulate <preset|file.json> [--out run.csv] [--summary summary.json] [--duration S]
  ftc campaign SPEC.json --out DIR [--threads N] [--shard I/N] [--resume]
               [--progress auto|plain|off]
  ftc campaign SPEC.json --show ID
  ftc airframe check FILE...
  ftc airframe ssv FILE [--out F.ssv]";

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
        Some("campaign") => campaign_cmd(&args[1..]),
        Some("airframe") => airframe_cmd(&args[1..]),
        Some("-h") | Some("--help") | None => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command `{other}`\n{USAGE}")),
    }
}

fn simulate_cmd(args: &[String]) -> Result<(), String> {
    let spec = args.first().ok_or(USAGE)?;
    let mut out: Option<PathBuf> = None;
    let mut summary: Option<PathBuf> = None;
    let mut duration: Option<f64> = None;
    let mut i = 1;
    while i < args.len() {
        let val = args.get(i + 1).ok_or_else(|| format!("option `{}` needs a value", args[i]))?;
        match args[i].as_str() {
            "--out" => out = Some(PathBuf::from(val)),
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
        let path = out.as_ref().map(|o| if group { member_path(o, &s.name) } else { o.clone() });
        let m = run_one(s, path.as_deref())?;
        all.push(m);
    }
    let Some(summary_path) = summary.or_else(|| out.map(|o| o.with_extension("summary.json")))
    else {
        return Ok(());
    };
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

fn load_airframe(path: &str) -> Result<AirframeSpec, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    AirframeSpec::from_json(&text).map_err(|e| format!("{path}: {e}"))
}

fn airframe_cmd(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("check") if args.len() > 1 => {
            // Every file is checked; the exit status says whether any was refused.
            let mut refused = 0;
            for path in &args[1..] {
                match load_airframe(path).and_then(|a| a.figures().map_err(|e| e.to_string())) {
                    Ok(f) => print_figures(path, &f),
                    Err(e) => {
                        eprintln!("ftc: {e}");
                        refused += 1;
                    }
                }
            }
            match refused {
                0 => Ok(()),
                n => Err(format!("airframe check: {n} of {} file(s) refused", args.len() - 1)),
            }
        }
        Some("ssv") if args.len() > 1 => {
            let a = load_airframe(&args[1])?;
            let text = a.ssv().map_err(|e| format!("{}: {e}", args[1]))?;
            match args.get(2).map(String::as_str) {
                None => print!("{text}"),
                Some("--out") => {
                    let out = args.get(3).ok_or("option `--out` needs a value")?;
                    std::fs::write(out, text).map_err(|e| format!("{out}: {e}"))?;
                    eprintln!("ssv: {out}");
                }
                Some(o) => return Err(format!("unknown option `{o}`\n{USAGE}")),
            }
            Ok(())
        }
        _ => Err(format!("airframe: give `check FILE...` or `ssv FILE`\n{USAGE}")),
    }
}

fn print_figures(path: &str, f: &AirframeFigures) {
    let [mx, my, mz] = f.moment_authority;
    let [ax, ay, az] = f.acceleration_authority;
    println!("{path}");
    println!("  mass                      {:.4} kg", f.mass);
    println!(
        "  hover speed               {:.1} rad/s ({:.0} rpm)",
        f.hover_speed,
        f.hover_speed * 30.0 / std::f64::consts::PI
    );
    println!("  thrust-to-weight          {:.3}", f.thrust_to_weight);
    println!("  moment authority at hover Mx {mx:.4e}  My {my:.4e}  Mz {mz:.4e} N.m");
    println!("    (set moment_limit to these)");
    println!("  angular accel. authority  {ax:.1}  {ay:.1}  {az:.1} rad/s2");
    if f.motor_bandwidth.is_finite() {
        println!("  motor bandwidth 1/tau_m   {:.1} rad/s", f.motor_bandwidth);
        println!(
            "  rate-loop bandwidth       {:.1} rad/s (30 deg of motor lag; PID rate_p)",
            f.rate_bandwidth
        );
    } else {
        println!("  motor bandwidth           no motor lag (tau_m = 0): not limited by the motors");
    }
}

fn member_path(out: &Path, name: &str) -> PathBuf {
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("run");
    out.with_file_name(format!("{stem}.{name}.csv"))
}

fn run_one(s: &Scenario, path: Option<&Path>) -> Result<ftc_core::metrics::Metrics, String> {
    let run = simulate(s).map_err(|e| format!("{}: {e}", s.name))?;
    if let Some(path) = path {
        ftc_campaign::csv::write(&run, path)?;
    }
    let m = compute(&run, s);
    let dest =
        path.map_or_else(|| "(no --out: nothing written)".into(), |p| p.display().to_string());
    eprintln!(
        "{:34} rms after {:.1}s [{:.4} {:.4} {:.4}] rad  max [{:.4} {:.4} {:.4}]  \
         outside {:.2}s  bounded {}  -> {}",
        s.name,
        s.transient,
        m.rms_error[0],
        m.rms_error[1],
        m.rms_error[2],
        m.max_error[0],
        m.max_error[1],
        m.max_error[2],
        m.time_outside_constraint,
        m.bounded,
        dest
    );
    if let Some(why) = &run.stopped_early {
        eprintln!("  stopped early: {why}");
    }
    Ok(m)
}

/// Without the `campaign` feature: say how to get the command instead of failing obscurely.
#[cfg(not(feature = "campaign"))]
fn campaign_cmd(_args: &[String]) -> Result<(), String> {
    Err("campaign: this `ftc` was built without the `campaign` feature (a lean build for \
         `show` and `simulate`); build the full CLI with `cargo build --release -p ftc-cli`"
        .into())
}

#[cfg(feature = "campaign")]
fn campaign_cmd(args: &[String]) -> Result<(), String> {
    let spec = args.first().ok_or(USAGE)?;
    let mut out: Option<PathBuf> = None;
    let mut show: Option<u64> = None;
    let mut o = ftc_campaign::Options::default();
    let mut i = 1;
    while i < args.len() {
        let flag = args[i].as_str();
        if flag == "--resume" {
            o.resume = true;
            i += 1;
            continue;
        }
        let val = args.get(i + 1).ok_or_else(|| format!("option `{flag}` needs a value"))?;
        match flag {
            "--out" => out = Some(PathBuf::from(val)),
            "--threads" => {
                let n: usize = val.parse().ok().filter(|n| *n > 0).ok_or_else(|| {
                    format!("--threads: `{val}` is not allowed: give an integer ≥ 1")
                })?;
                o.threads = Some(n);
            }
            "--shard" => o.shard = ftc_campaign::Shard::parse(val).map_err(|e| e.to_string())?,
            "--progress" => {
                o.progress = match val.as_str() {
                    "auto" => ftc_campaign::Progress::Auto,
                    "plain" => ftc_campaign::Progress::Plain,
                    "off" => ftc_campaign::Progress::Off,
                    _ => return Err(format!("--progress: `{val}`; allowed: auto, plain, off")),
                }
            }
            "--show" => {
                let id = val.parse().map_err(|_| format!("--show: `{val}` is not a run id"))?;
                show = Some(id);
            }
            _ => return Err(format!("unknown option `{flag}`\n{USAGE}")),
        }
        i += 2;
    }
    let c = ftc_campaign::load_file(spec).map_err(|e| e.to_string())?;
    if let Some(id) = show {
        println!("{}", c.scenario(id)?.to_json());
        return Ok(());
    }
    let dir = out.ok_or_else(|| format!("campaign: --out DIR is required\n{USAGE}"))?;
    let s = ftc_campaign::run_to_dir(&c, &dir, &o)?;
    let threads = o.threads.unwrap_or_else(rayon_threads);
    eprintln!(
        "campaign {}: {} runs ({} failed) in {:.2} s = {:.1} runs/s on {threads} threads; \
         {} skipped as present; {} parts in {}",
        c.spec.name,
        s.ran,
        s.failed,
        s.seconds,
        s.ran as f64 / s.seconds.max(1e-9),
        s.skipped,
        s.parts,
        dir.display()
    );
    Ok(())
}

#[cfg(feature = "campaign")]
fn rayon_threads() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

//! `fmu-fuzz <fuzz|params|threads|soak> [options]`: the long forms of the FMU robustness
//! checks (see docs/reliability.md for the commands and figures).
use fmu_fuzz::ffi::{find_library, Api, FMUS};
use fmu_fuzz::ffi3::Api3;
use fmu_fuzz::fuzz3::ModelDescription3;
use fmu_fuzz::md::ModelDescription;
use std::process::ExitCode;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> Result<T, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(default),
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| format!("{name} needs a value")),
    }
}

fn models(args: &[String]) -> Vec<String> {
    match args.iter().position(|a| a == "--fmu") {
        Some(i) => args.get(i + 1).map(|m| vec![m.clone()]).unwrap_or_default(),
        None => FMUS.iter().map(|(m, _)| m.to_string()).collect(),
    }
}

/// Which FMI versions `fuzz` drives: `--fmi 2`, `--fmi 3` or `--fmi both` (the default).
fn versions(args: &[String]) -> Result<(bool, bool), String> {
    match arg(args, "--fmi", "both".to_string())?.as_str() {
        "2" => Ok((true, false)),
        "3" => Ok((false, true)),
        "both" => Ok((true, true)),
        v => Err(format!("--fmi {v}: expected 2, 3 or both")),
    }
}

fn print_report(r: &fmu_fuzz::fuzz::Report, secs: f64, statuses: bool) {
    println!("{} ({secs:.1} s)", r.summary());
    if statuses {
        for ((call, st), n) in &r.statuses {
            println!("  {call:36} {st:10} {n}");
        }
    }
    for f in &r.failures {
        println!("  FAILURE {f}");
    }
}

fn fuzz(args: &[String]) -> Result<bool, String> {
    let calls: u64 = arg(args, "--calls", 1_000_000)?;
    let seed: u64 = arg(args, "--seed", 1)?;
    let (v2, v3) = versions(args)?;
    let statuses = args.iter().any(|a| a == "--statuses");
    let mut ok = true;
    for m in models(args) {
        let path = find_library(&m)?;
        let api = Api::load(&path)?;
        let md = ModelDescription::of(&m)?;
        if v2 {
            let t0 = std::time::Instant::now();
            let r = fmu_fuzz::fuzz::run(&api, &md, seed, calls);
            print_report(&r, t0.elapsed().as_secs_f64(), statuses);
            ok &= r.failure_count == 0;
        }
        if v3 {
            let api3 = Api3::load(&path)?;
            let md3 = ModelDescription3::of(&m)?;
            let t0 = std::time::Instant::now();
            let r = fmu_fuzz::fuzz3::run3(&api, &api3, &md, &md3, seed, calls);
            print_report(&r, t0.elapsed().as_secs_f64(), statuses);
            ok &= r.failure_count == 0;
        }
    }
    println!(
        "allocateMemory calls {}, freeMemory calls {}",
        fmu_fuzz::ffi::ALLOCATIONS.load(std::sync::atomic::Ordering::Relaxed),
        fmu_fuzz::ffi::FREES.load(std::sync::atomic::Ordering::Relaxed)
    );
    Ok(ok)
}

fn params(args: &[String]) -> Result<bool, String> {
    let (results, combos, summary) = fmu_fuzz::params::run_all()?;
    if args.iter().any(|a| a == "--markdown") {
        print!("{}", fmu_fuzz::params::markdown(&results, &combos));
    } else {
        for r in results.iter().filter(|r| !r.ok()) {
            println!("  FAILURE {}.{}: {:?}", r.model, r.name, r.probes);
        }
        for c in combos.iter().filter(|c| c.refused_at == "ACCEPTED" || !c.message_ok) {
            println!("  FAILURE {} {}: {} {}", c.model, c.settings, c.refused_at, c.message);
        }
        println!("{summary}");
    }
    Ok(results.iter().all(|r| r.ok())
        && combos.iter().all(|c| c.refused_at != "ACCEPTED" && c.message_ok))
}

fn threads(args: &[String]) -> Result<bool, String> {
    let n: usize = arg(args, "--instances", 16)?;
    let steps: usize = arg(args, "--steps", 30_000)?;
    let mut ok = true;
    for m in models(args) {
        let fmu = fmu_fuzz::ffi::Fmu::load(&m)?;
        let t0 = std::time::Instant::now();
        let (seq, par) = fmu_fuzz::threads::compare(&fmu, n, steps)?;
        let same = seq.iter().zip(&par).filter(|(a, b)| a == b).count();
        let distinct = {
            let mut f: Vec<u64> = seq.iter().map(|r| r.fingerprint.0).collect();
            f.sort();
            f.dedup();
            f.len()
        };
        println!(
            "threads {m}: {n} instances x {steps} steps, parallel = sequential bit for bit in \
            {same}/{n} runs ({distinct} distinct trajectories), {:.1} s",
            t0.elapsed().as_secs_f64()
        );
        ok &= same == n && distinct == n;
    }
    Ok(ok)
}

fn soak(args: &[String]) -> Result<bool, String> {
    let seconds: u64 = arg(args, "--seconds", 3600)?;
    let controllers: Vec<String> = match args.iter().position(|a| a == "--controller") {
        Some(i) => args.get(i + 1).map(|m| vec![m.clone()]).unwrap_or_default(),
        None => vec!["FtcController".into(), "SmcNdoController".into(), "PidController".into()],
    };
    let sine = args.iter().any(|a| a == "--sine");
    let mut ok = true;
    for c in controllers {
        let a = fmu_fuzz::soak::run(&c, seconds, sine)?;
        println!("{}", a.summary());
        let b = fmu_fuzz::soak::run(&c, seconds, sine)?;
        println!("{}", b.summary());
        let same = a.fingerprint == b.fingerprint;
        println!("soak {c}: second run reproduces the first bit for bit: {same}");
        if args.iter().any(|a| a == "--per-minute") {
            // The adaptive states (chi, N, h_hat) and the disturbance estimates.
            let show =
                |n: &str| ["chi_", "N_", "h_hat", "dist_est_"].iter().any(|p| n.starts_with(p));
            for (k, (ang, mom)) in a.per_minute.iter().enumerate() {
                let outs: Vec<String> = a
                    .output_names
                    .iter()
                    .zip(&a.per_minute_outputs[k])
                    .filter(|(n, _)| show(n))
                    .map(|(n, v)| format!("{n} {v:.3e}"))
                    .collect();
                println!(
                    "  minute {k:3}: max |angle| {ang:.4} rad, max |moment| {mom:.4e} N.m; at \
                    the end: {}",
                    outs.join(", ")
                );
            }
        }
        ok &= same && a.nonfinite == 0 && a.out_of_bounds == 0;
    }
    Ok(ok)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("fuzz") => fuzz(&args[1..]),
        Some("params") => params(&args[1..]),
        Some("threads") => threads(&args[1..]),
        Some("soak") => soak(&args[1..]),
        _ => Err("usage: fmu-fuzz <fuzz|params|threads|soak> [--fmu NAME] [options] (fuzz: \
                   --calls N --seed S --fmi 2|3|both --statuses)"
            .into()),
    };
    match r {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(e) => {
            eprintln!("fmu-fuzz: {e}");
            ExitCode::from(2)
        }
    }
}

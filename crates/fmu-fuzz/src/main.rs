//! `fmu-fuzz <fuzz|params|threads|soak> [options]`: the long forms of the FMU robustness
//! checks (see docs/reliability.md for the commands and figures). A check that finds a failure
//! exits 1; a usage error or an FMU that cannot be loaded exits 2.
use clap::{Parser, Subcommand, ValueEnum};
use fmu_fuzz::ffi::{find_library, Api, FMUS};
use fmu_fuzz::ffi3::Api3;
use fmu_fuzz::fuzz3::ModelDescription3;
use fmu_fuzz::md::ModelDescription;
use fmu_fuzz::soak::CONTROLLERS;
use std::process::ExitCode;

/// Robustness checks of the five FMUs through their real C ABI.
#[derive(Parser)]
#[command(name = "fmu-fuzz", version, about)]
struct Cli {
    #[command(subcommand)]
    check: Check,
}

#[derive(Subcommand)]
enum Check {
    /// Random call sequences, every status checked against the FMI state machine.
    Fuzz {
        /// Calls per FMU and FMI version.
        #[arg(long, default_value_t = 1_000_000)]
        calls: u64,
        /// The generator's seed (a run is reproducible from it).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Which FMI version's functions to drive.
        #[arg(long, value_enum, default_value_t = Fmi::Both)]
        fmi: Fmi,
        /// Print the count of every (function, status) pair.
        #[arg(long)]
        statuses: bool,
        /// One FMU (default: all five).
        #[arg(long, value_name = "NAME", value_parser = fmu_names())]
        fmu: Option<String>,
    },
    /// Every parameter outside its range is refused with a message naming it.
    Params {
        /// Print the table of docs/reliability.md instead of the failures and a summary.
        #[arg(long)]
        markdown: bool,
    },
    /// Instances stepped in parallel equal as many sequential runs bit for bit.
    Threads {
        #[arg(long, default_value_t = 16)]
        instances: usize,
        /// Steps per instance.
        #[arg(long, default_value_t = 30_000)]
        steps: usize,
        /// One FMU (default: all five).
        #[arg(long, value_name = "NAME", value_parser = fmu_names())]
        fmu: Option<String>,
    },
    /// A closed loop through the FMUs for a long simulated time, run twice.
    Soak {
        /// Simulated seconds per run.
        #[arg(long, default_value_t = 3600)]
        seconds: u64,
        /// One controller FMU (default: all three).
        #[arg(long, value_name = "NAME", value_parser = CONTROLLERS)]
        controller: Option<String>,
        /// Add a pitch sine (0.05 rad, 0.5 rad/s) to the paper's reference.
        #[arg(long)]
        sine: bool,
        /// Print each minute's peaks and the adaptive states at its end.
        #[arg(long)]
        per_minute: bool,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum Fmi {
    #[value(name = "2")]
    V2,
    #[value(name = "3")]
    V3,
    Both,
}

fn fmu_names() -> clap::builder::PossibleValuesParser {
    FMUS.iter().map(|(m, _)| *m).collect::<Vec<_>>().into()
}

/// The FMU named, or all of them.
fn models(fmu: Option<String>) -> Vec<String> {
    fmu.map_or_else(|| FMUS.iter().map(|(m, _)| m.to_string()).collect(), |m| vec![m])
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

fn fuzz(
    calls: u64,
    seed: u64,
    fmi: Fmi,
    statuses: bool,
    fmu: Option<String>,
) -> Result<bool, String> {
    let (v2, v3) = match fmi {
        Fmi::V2 => (true, false),
        Fmi::V3 => (false, true),
        Fmi::Both => (true, true),
    };
    let mut ok = true;
    for m in models(fmu) {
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

fn params(markdown: bool) -> Result<bool, String> {
    let (results, combos, summary) = fmu_fuzz::params::run_all()?;
    if markdown {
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

fn threads(n: usize, steps: usize, fmu: Option<String>) -> Result<bool, String> {
    let mut ok = true;
    for m in models(fmu) {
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

fn soak(
    seconds: u64,
    controller: Option<String>,
    sine: bool,
    per_minute: bool,
) -> Result<bool, String> {
    let controllers =
        controller.map_or_else(|| CONTROLLERS.iter().map(|c| c.to_string()).collect(), |c| vec![c]);
    let mut ok = true;
    for c in controllers {
        let a = fmu_fuzz::soak::run(&c, seconds, sine)?;
        println!("{}", a.summary());
        let b = fmu_fuzz::soak::run(&c, seconds, sine)?;
        println!("{}", b.summary());
        let same = a.fingerprint == b.fingerprint;
        println!("soak {c}: second run reproduces the first bit for bit: {same}");
        if per_minute {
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
    let r = match Cli::parse().check {
        Check::Fuzz { calls, seed, fmi, statuses, fmu } => fuzz(calls, seed, fmi, statuses, fmu),
        Check::Params { markdown } => params(markdown),
        Check::Threads { instances, steps, fmu } => threads(instances, steps, fmu),
        Check::Soak { seconds, controller, sine, per_minute } => {
            soak(seconds, controller, sine, per_minute)
        }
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

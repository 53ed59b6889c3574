//! `ftc`: run scenarios natively.
//!
//! ```text
//! ftc presets
//! ftc simulate <preset|file.json> [--out run.csv] [--summary summary.json] [--duration S]
//! ftc show <preset>            # print a preset as a scenario file
//! ftc registry                 # every parameter: name, symbol, unit, range (JSON)
//! ftc channels                 # the logged channels, in CSV column order (JSON)
//! ftc metrics run.csv --scenario <preset|file.json>  # the metrics of a run logged anywhere
//! ftc campaign SPEC.json --out DIR [--threads N] [--shard I/N] [--resume] [--progress MODE]
//! ftc campaign SPEC.json --show ID   # print run ID's scenario (replay it with `simulate`)
//! ftc airframe check FILE...   # hover speed, thrust-to-weight, moment limits, bandwidth
//! ftc airframe ssv FILE [--out F.ssv]  # SSP parameter values for the plant and controllers
//! ftc completions bash         # a shell completion script (bash, zsh, fish, elvish, powershell)
//! ```
//!
//! `simulate` writes files only when asked (`--out`, `--summary`). Usage errors exit 2 (clap's
//! convention), and so do refused scenarios and campaign files.

use clap::{CommandFactory, Parser, Subcommand, ValueEnum};
use ftc_core::airframe_file::{AirframeFigures, AirframeSpec};
use ftc_core::metrics::compute;
use ftc_core::scenario::{load, preset_groups, presets, Scenario};
use ftc_core::sim::{simulate, Run};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Run the adaptive fault-tolerant attitude controller's closed loop natively.
#[derive(Parser)]
#[command(name = "ftc", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// List the preset scenarios and preset groups.
    Presets,
    /// Print a preset (or each member of a group) as a scenario file.
    Show {
        /// A preset or group name (`ftc presets`), or a scenario file.
        preset: String,
    },
    /// Every parameter: name, symbol, unit, range (JSON).
    Registry,
    /// The logged channels, in CSV column order (JSON list).
    Channels,
    /// Run a preset, a group or a scenario file; writes files only when asked.
    Simulate(SimulateArgs),
    /// Compute the metrics of a logged run (a CSV with the channels of `simulate --out`, from
    /// any simulator) as JSON, with the core's definitions.
    Metrics {
        /// The run's CSV: header = the channels of `ftc_core::sim::CHANNELS`, in order.
        #[arg(value_name = "run.csv")]
        csv: PathBuf,
        /// The scenario the run flew: a preset name or a scenario file (JSON).
        #[arg(long, value_name = "preset|file.json")]
        scenario: String,
        /// The run stopped before its horizon, for this reason (it is then not bounded).
        #[arg(long, value_name = "REASON")]
        stopped_early: Option<String>,
    },
    /// Run a campaign file in parallel to Parquet parts, or print one run's scenario.
    Campaign(CampaignArgs),
    /// Check airframe files, or write one as SSP parameter values.
    #[command(subcommand)]
    Airframe(AirframeCommand),
    /// Print a shell completion script to standard output.
    Completions {
        /// The shell the script is for.
        shell: clap_complete::Shell,
    },
}

#[derive(Subcommand)]
enum AirframeCommand {
    /// Print hover speed, thrust-to-weight, the moment authority about hover (the moment
    /// limits to set) and the bandwidth the motors allow; refused files name the JSON path.
    Check {
        /// Airframe files (JSON; examples/airframes/).
        #[arg(value_name = "FILE", required = true)]
        files: Vec<String>,
    },
    /// Write an SSP parameter-value file for the plant and the controllers' limits.
    Ssv {
        /// An airframe file (JSON).
        #[arg(value_name = "FILE")]
        file: String,
        /// Where to write it (default: standard output).
        #[arg(long, value_name = "F.ssv")]
        out: Option<PathBuf>,
    },
}

#[derive(clap::Args)]
struct SimulateArgs {
    /// A preset or group name (`ftc presets`), or a scenario file (JSON).
    #[arg(value_name = "preset|file.json")]
    spec: String,
    /// The run's CSV; a group writes one file per member (`run.<member>.csv`).
    #[arg(long, value_name = "run.csv")]
    out: Option<PathBuf>,
    /// The metrics as JSON (default with --out: next to it, `.summary.json`).
    #[arg(long, value_name = "summary.json")]
    summary: Option<PathBuf>,
    /// Override the scenario's duration in seconds.
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
}

#[derive(clap::Args)]
#[cfg_attr(not(feature = "campaign"), allow(dead_code))]
struct CampaignArgs {
    /// The campaign file (JSON; docs/campaigns.md).
    #[arg(value_name = "SPEC.json")]
    spec: String,
    /// The output directory of the Parquet parts (required unless --show).
    #[arg(long, value_name = "DIR", required_unless_present = "show")]
    out: Option<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N", value_parser = parse_threads)]
    threads: Option<usize>,
    /// Run only shard I of N (0 ≤ I < N).
    #[arg(long, value_name = "I/N", value_parser = parse_shard)]
    shard: Option<ftc_campaign::Shard>,
    /// Skip the parts already present in DIR.
    #[arg(long)]
    resume: bool,
    /// How progress is shown on standard error.
    #[arg(long, value_name = "MODE", value_enum, default_value_t = ProgressArg::Auto)]
    progress: ProgressArg,
    /// Print run ID's scenario instead of running (replay it with `ftc simulate`).
    #[arg(long, value_name = "ID")]
    show: Option<u64>,
}

#[derive(Clone, Copy, ValueEnum)]
#[cfg_attr(not(feature = "campaign"), allow(dead_code))]
enum ProgressArg {
    /// A bar with rate and ETA on a terminal, plain lines otherwise.
    Auto,
    /// Plain lines only.
    Plain,
    Off,
}

fn parse_threads(val: &str) -> Result<usize, String> {
    val.parse()
        .ok()
        .filter(|n| *n > 0)
        .ok_or_else(|| format!("`{val}` is not allowed: give an integer ≥ 1"))
}

fn parse_shard(val: &str) -> Result<ftc_campaign::Shard, String> {
    ftc_campaign::Shard::parse(val).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            eprintln!("ftc: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(command: Option<Command>) -> Result<(), String> {
    match command {
        Some(Command::Presets) => {
            for (g, members) in preset_groups() {
                println!("{g:32} group: {}", members.join(" "));
            }
            for s in presets() {
                println!("{:32} {}", s.name, s.description);
            }
            Ok(())
        }
        Some(Command::Show { preset }) => {
            let s = load(&preset).map_err(|e| e.to_string())?;
            for sc in s {
                println!("{}", sc.to_json());
            }
            Ok(())
        }
        Some(Command::Channels) => {
            println!("{}", serde_json::json!(ftc_core::sim::CHANNELS.as_slice()));
            Ok(())
        }
        Some(Command::Registry) => {
            println!("{}", ftc_core::registry::to_json());
            Ok(())
        }
        Some(Command::Simulate(a)) => simulate_cmd(a),
        Some(Command::Metrics { csv, scenario, stopped_early }) => {
            metrics_cmd(&csv, &scenario, stopped_early)
        }
        Some(Command::Campaign(a)) => campaign_cmd(a),
        Some(Command::Airframe(a)) => airframe_cmd(a),
        Some(Command::Completions { shell }) => {
            clap_complete::generate(shell, &mut Cli::command(), "ftc", &mut std::io::stdout());
            Ok(())
        }
        None => Cli::command().print_help().map_err(|e| e.to_string()),
    }
}

fn simulate_cmd(a: SimulateArgs) -> Result<(), String> {
    let SimulateArgs { spec, out, summary, duration } = a;
    let mut scenarios = load(&spec).map_err(|e| e.to_string())?;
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

fn metrics_cmd(csv: &Path, spec: &str, stopped_early: Option<String>) -> Result<(), String> {
    let mut scenarios = load(spec).map_err(|e| e.to_string())?;
    if scenarios.len() != 1 {
        return Err(format!("--scenario {spec}: a group; name one member (`ftc presets`)"));
    }
    let s = scenarios.remove(0);
    let text = std::fs::read_to_string(csv).map_err(|e| format!("{}: {e}", csv.display()))?;
    let run =
        Run::from_csv(&s, &text, stopped_early).map_err(|e| format!("{}: {e}", csv.display()))?;
    let json = serde_json::to_string_pretty(&compute(&run, &s)).map_err(|e| e.to_string())?;
    println!("{json}");
    Ok(())
}

fn load_airframe(path: &str) -> Result<AirframeSpec, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    AirframeSpec::from_json(&text).map_err(|e| format!("{path}: {e}"))
}

fn airframe_cmd(command: AirframeCommand) -> Result<(), String> {
    match command {
        AirframeCommand::Check { files } => {
            // Every file is checked; the exit status says whether any was refused.
            let mut refused = 0;
            for path in &files {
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
                n => Err(format!("airframe check: {n} of {} file(s) refused", files.len())),
            }
        }
        AirframeCommand::Ssv { file, out } => {
            let a = load_airframe(&file)?;
            let text = a.ssv().map_err(|e| format!("{file}: {e}"))?;
            match out {
                None => print!("{text}"),
                Some(out) => {
                    std::fs::write(&out, text).map_err(|e| format!("{}: {e}", out.display()))?;
                    eprintln!("ssv: {}", out.display());
                }
            }
            Ok(())
        }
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
        println!("  rate-loop bandwidth       {:.1} rad/s (30 deg of motor lag)", f.rate_bandwidth);
        println!(
            "  PID rate_p cap            {:.1} rad/s (30 deg of motor lag + input stage + h/2, \
             h = 1 ms; actuator_time_constant)",
            f.pid_rate_cap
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
fn campaign_cmd(_a: CampaignArgs) -> Result<(), String> {
    Err("campaign: this `ftc` was built without the `campaign` feature (a lean build for \
         `show` and `simulate`); build the full CLI with `cargo build --release -p ftc-cli`"
        .into())
}

#[cfg(feature = "campaign")]
fn campaign_cmd(a: CampaignArgs) -> Result<(), String> {
    let o = ftc_campaign::Options {
        threads: a.threads,
        shard: a.shard.unwrap_or(ftc_campaign::Shard::ALL),
        resume: a.resume,
        progress: match a.progress {
            ProgressArg::Auto => ftc_campaign::Progress::Auto,
            ProgressArg::Plain => ftc_campaign::Progress::Plain,
            ProgressArg::Off => ftc_campaign::Progress::Off,
        },
    };
    let c = ftc_campaign::load_file(&a.spec).map_err(|e| e.to_string())?;
    if let Some(id) = a.show {
        println!("{}", c.scenario(id)?.to_json());
        return Ok(());
    }
    let dir = a.out.ok_or("campaign: --out DIR is required")?;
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

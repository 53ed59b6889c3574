//! Criterion benchmarks of the core: updates, plant step and closed loop against their targets.
//!
//! Run: `cargo bench -p ftc-core` (add `-- --quick` for a fast, noisier pass).
//! After criterion's own report, a summary table prints the *median* of every benchmark and
//! the ratio to its target (docs/benchmarks.md): controller update ≤ 1 µs, plant RK4 step of 1 ms
//! ≤ 0.5 µs, 30 s closed loop at 1 kHz ≥ 1000× real time.
//!
//! Inputs are realistic, not synthetic: each controller is fed the measurement/reference
//! sequence recorded from its own closed loop (paper-case1-dx-m4cm and its SMC+NDO twin),
//! from t = 0 in order, so every benchmarked update does exactly the work it does in the
//! real run (the adaptive states evolve as in the run). The plant is fed the recorded
//! commands the same way. At the end of the 30 s record both are reset (reset is O(1)).
//!
//! The headline benchmarks (updates, plant step, closed loop) run twice: with criterion's
//! wall clock, and with the thread's CPU time (groups `*_cpu`, CLOCK_THREAD_CPUTIME_ID), which
//! leaves out the time spent waiting for a core when the machine is shared with other work.

#[path = "cpu_clock.rs"]
mod cpu_clock;
use criterion::measurement::{Measurement as CMeasurement, ValueFormatter, WallTime};
use criterion::{BenchmarkId, Criterion, Throughput};
use ftc_core::inertia::{regressor, regressor_inf_norm};
use ftc_core::kinematics::{euler_rate_matrix, euler_rate_matrix_inverse};
use ftc_core::nussbaum::nussbaum;
use ftc_core::rbf::RbfEval;
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{sample, simulate};
use ftc_core::{
    Controller, ControllerParams, Ftc, FtcParams, Measurement, Pid, PidParams, Plant, Reference,
    SmcNdo, Vec3,
};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

const FTC_PRESET: &str = "paper-case1-dx-m4cm";
const SMC_PRESET: &str = "paper-case1-smc-ndo-dx-m4cm";

fn scenario(name: &str) -> Scenario {
    match resolve_preset(name) {
        Ok(mut v) if !v.is_empty() => v.remove(0),
        _ => unreachable!("built-in preset {name} exists"),
    }
}

/// (measurement, reference, commanded moment) of every step of the scenario's closed loop.
struct Record {
    inputs: Vec<(Measurement, Reference)>,
    commands: Vec<Vec3>,
}

fn record(s: &Scenario) -> Record {
    let run = simulate(s).unwrap_or_else(|e| unreachable!("preset runs: {e}"));
    let (t, a, b, c) = (run.col("time"), run.col("roll"), run.col("pitch"), run.col("yaw"));
    let (p, q, r) = (run.col("p"), run.col("q"), run.col("r"));
    let (mx, my, mz) = (run.col("Mx_cmd"), run.col("My_cmd"), run.col("Mz_cmd"));
    let inputs = (0..run.len())
        .map(|k| {
            (
                Measurement { attitude: [a[k], b[k], c[k]], rates: [p[k], q[k], r[k]] },
                s.reference.at(t[k]),
            )
        })
        .collect();
    let commands = (0..run.len()).map(|k| Vec3::new(mx[k], my[k], mz[k])).collect();
    Record { inputs, commands }
}

/// Criterion measurement: this thread's CPU time in ns (Linux CLOCK_THREAD_CPUTIME_ID).
struct ThreadCpu;

fn thread_cpu_ns() -> f64 {
    cpu_clock::thread_cpu_ns().unwrap_or(f64::NAN)
}

struct NsFormatter;
impl ValueFormatter for NsFormatter {
    fn scale_values(&self, ns: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = if ns < 1e3 {
            (1.0, "ns (CPU)")
        } else if ns < 1e6 {
            (1e-3, "µs (CPU)")
        } else {
            (1e-6, "ms (CPU)")
        };
        values.iter_mut().for_each(|v| *v *= factor);
        unit
    }
    fn scale_throughputs(&self, _typical: f64, t: &Throughput, values: &mut [f64]) -> &'static str {
        let n = match *t {
            Throughput::Elements(n) => n as f64,
            _ => 1.0,
        };
        values.iter_mut().for_each(|v| *v = n * 1e9 / *v);
        "elem/s (CPU)"
    }
    fn scale_for_machines(&self, _values: &mut [f64]) -> &'static str {
        "ns"
    }
}

impl CMeasurement for ThreadCpu {
    type Intermediate = f64;
    type Value = f64;
    fn start(&self) -> f64 {
        thread_cpu_ns()
    }
    fn end(&self, i: f64) -> f64 {
        thread_cpu_ns() - i
    }
    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }
    fn zero(&self) -> f64 {
        0.0
    }
    fn to_f64(&self, v: &f64) -> f64 {
        *v
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &NsFormatter
    }
}

fn bench_controllers<M: CMeasurement>(c: &mut Criterion<M>, suffix: &str) {
    let ftc_s = scenario(FTC_PRESET);
    let smc_s = scenario(SMC_PRESET);
    let ftc_rec = record(&ftc_s);
    let smc_rec = record(&smc_s);
    let h = ftc_s.step;
    let mut g = c.benchmark_group(format!("controller{suffix}"));
    g.throughput(Throughput::Elements(1));

    // The hardened law as a user sets it up on Case 1's vehicle (J*, 10 N·m, no motor lag),
    // with the flight-stack input stage on (its default).
    let plant = &ftc_s.plant;
    let hardened = FtcParams::hardened(plant.inertia, plant.moment_limit, 0.0);
    for (label, params) in [
        ("ftc_update", FtcParams::default()),
        (
            "ftc_update_unconstrained",
            FtcParams { constraint_enabled: false, ..FtcParams::default() },
        ),
        ("ftc_update_hardened_input_stage", hardened),
    ] {
        let mut ctl = Box::new(Ftc::new(params).unwrap_or_else(|e| unreachable!("{e}")));
        let mut k = 0usize;
        g.bench_function(label, |b| {
            b.iter(|| {
                if k == ftc_rec.inputs.len() {
                    k = 0;
                    ctl.reset();
                }
                let (m, r) = &ftc_rec.inputs[k];
                k += 1;
                black_box(ctl.update(black_box(m), black_box(r), h))
            })
        });
    }

    let ControllerParams::SmcNdo { params } = smc_s.controller else { unreachable!("SMC preset") };
    let mut smc = SmcNdo::new(params).unwrap_or_else(|e| unreachable!("{e}"));
    let mut k = 0usize;
    g.bench_function("smc_ndo_update", |b| {
        b.iter(|| {
            if k == smc_rec.inputs.len() {
                k = 0;
                smc.reset();
            }
            let (m, r) = &smc_rec.inputs[k];
            k += 1;
            black_box(smc.update(black_box(m), black_box(r), h))
        })
    });
    // The PID from its defaults (input stage on) on the same inputs as the FTC.
    let mut pid = Pid::new(PidParams::default()).unwrap_or_else(|e| unreachable!("{e}"));
    let mut k = 0usize;
    g.bench_function("pid_update_input_stage", |b| {
        b.iter(|| {
            if k == ftc_rec.inputs.len() {
                k = 0;
                pid.reset();
            }
            let (m, r) = &ftc_rec.inputs[k];
            k += 1;
            black_box(pid.update(black_box(m), black_box(r), h))
        })
    });
    g.finish();

    let mut g = c.benchmark_group(format!("plant{suffix}"));
    g.throughput(Throughput::Elements(1));
    let mut plant = Plant::new(ftc_s.plant).unwrap_or_else(|e| unreachable!("{e}"));
    let mut k = 0usize;
    g.bench_function("rk4_step_1ms", |b| {
        b.iter(|| {
            if k == ftc_rec.commands.len() {
                k = 0;
                plant.reset();
            }
            let tau = &ftc_rec.commands[k];
            plant.set_time(k as f64 * h);
            k += 1;
            black_box(plant.step(h, black_box(tau)).map_or(0.0, |o| o.attitude[0]))
        })
    });
    g.finish();
}

/// The paper's sub-blocks, to show where the time of one FTC update goes.
fn bench_blocks(c: &mut Criterion) {
    let rec = record(&scenario(FTC_PRESET));
    let p = FtcParams::default();
    let critic = RbfEval::new(&p.critic_rbf);
    let actor = RbfEval::new(&p.actor_rbf);
    // Inputs sampled from the run: z₁ = γ/k_b for the critic, ω (as a stand-in of z₃ of the
    // same magnitude) for the actor, ω and a rate-of-ω for the regressor.
    let n = rec.inputs.len();
    let z1: Vec<Vec3> = rec
        .inputs
        .iter()
        .map(|(m, _)| Vec3::from(m.attitude).component_div(&Vec3::from(p.kb)))
        .collect();
    let w: Vec<Vec3> = rec.inputs.iter().map(|(m, _)| Vec3::from(m.rates)).collect();
    let wd: Vec<Vec3> = (0..n).map(|k| (w[(k + 1) % n] - w[k]) * 1000.0).collect();
    let att: Vec<Vec3> = rec.inputs.iter().map(|(m, _)| Vec3::from(m.attitude)).collect();
    let chi: Vec<Vec3> = (0..n).map(|k| Vec3::repeat(-2.0 + 4.0 * k as f64 / n as f64)).collect();

    let mut g = c.benchmark_group("blocks");
    let mut k = 0usize;
    let mut next = move || {
        k = if k + 1 == n { 0 } else { k + 1 };
        k
    };
    g.bench_function("critic_features_Hc", |b| {
        b.iter(|| black_box(critic.features(black_box(&z1[next()]))))
    });
    g.bench_function("actor_features_phi_a", |b| {
        b.iter(|| black_box(actor.features(black_box(&w[next()]))))
    });
    g.bench_function("nussbaum_x3", |b| {
        b.iter(|| {
            let x = black_box(&chi[next()]);
            black_box([nussbaum(x[0]), nussbaum(x[1]), nussbaum(x[2])])
        })
    });
    g.bench_function("regressor_S_psi_inf", |b| {
        b.iter(|| {
            let i = next();
            let s = regressor(black_box(&w[i]), black_box(&wd[i]));
            black_box((s.norm(), regressor_inf_norm(&s)))
        })
    });
    g.bench_function("euler_R_and_Rinv", |b| {
        b.iter(|| {
            let a = black_box(&att[next()]);
            black_box((euler_rate_matrix(a), euler_rate_matrix_inverse(a)))
        })
    });
    g.finish();
}

/// The whole 30 s closed loop at 1 kHz: `sim::simulate` (what the CLI runs: full 38-channel
/// log) and a bare loop (plant + controller + reference, no log: what a Monte Carlo or HIL
/// user runs).
fn bench_closed_loop<M: CMeasurement>(c: &mut Criterion<M>, suffix: &str) {
    let s = scenario(FTC_PRESET);
    let mut g = c.benchmark_group(format!("closed_loop_30s{suffix}"));
    g.sample_size(10).measurement_time(Duration::from_secs(8)).warm_up_time(Duration::from_secs(2));
    g.bench_function(BenchmarkId::new("simulate_logged", FTC_PRESET), |b| {
        b.iter(|| black_box(simulate(black_box(&s)).map(|r| r.len())))
    });
    g.bench_function(BenchmarkId::new("bare_loop", FTC_PRESET), |b| {
        b.iter(|| black_box(bare_loop(black_box(&s))))
    });
    g.finish();
}

/// plant output → reference(t_k) → controller.update(h) → plant.step(h, τ), as `sim` does.
fn bare_loop(s: &Scenario) -> f64 {
    let mut ctl = Box::new(Controller::new(&s.controller).unwrap_or_else(|e| unreachable!("{e}")));
    let mut plant = Plant::new(s.plant).unwrap_or_else(|e| unreachable!("{e}"));
    let h = s.step;
    for k in 0..s.steps() {
        // A refused sample leaves the states as they were; the presets never refuse one.
        let _ = sample(&mut plant, &mut ctl, &s.reference, k as f64 * h, h);
    }
    plant.output().attitude[0]
}

fn config<M: CMeasurement>(m: M) -> Criterion<M> {
    Criterion::default()
        .with_measurement(m)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args()
}

fn criterion_dir() -> PathBuf {
    std::env::var_os("CRITERION_HOME").map(PathBuf::from).unwrap_or_else(|| {
        std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target"))
            .join("criterion")
    })
}

/// Median (ns per iteration) of a finished benchmark, from criterion's estimates.json.
fn median_ns(id: &str) -> Option<f64> {
    let text = std::fs::read_to_string(criterion_dir().join(id).join("new/estimates.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["median"]["point_estimate"].as_f64()
}

fn summary() {
    let closed = format!("closed_loop_30s/simulate_logged/{FTC_PRESET}");
    let bare = format!("closed_loop_30s/bare_loop/{FTC_PRESET}");
    // (criterion id, label, target in ns, or for the loops the real-time factor target)
    let rows: [(&str, &str, Option<f64>); 13] = [
        ("controller/ftc_update", "FTC update (paper gains, constraint on)", Some(1000.0)),
        ("controller/ftc_update_unconstrained", "FTC update (constraint off)", Some(1000.0)),
        (
            "controller/ftc_update_hardened_input_stage",
            "FTC update (hardened law, input stage on)",
            Some(1000.0),
        ),
        ("controller/smc_ndo_update", "SMC+NDO update", Some(1000.0)),
        ("controller/pid_update_input_stage", "PID update (input stage on)", Some(1000.0)),
        ("plant/rk4_step_1ms", "plant RK4 step, h = 1 ms", Some(500.0)),
        ("blocks/critic_features_Hc", "  block: critic features H_c (7 exp)", None),
        ("blocks/actor_features_phi_a", "  block: actor features phi_a (7 exp)", None),
        ("blocks/nussbaum_x3", "  block: Nussbaum N(chi) x3", None),
        ("blocks/regressor_S_psi_inf", "  block: regressor S + ||S||_F + ||S||_inf", None),
        ("blocks/euler_R_and_Rinv", "  block: R(gamma) and R(gamma)^-1", None),
        (&closed, "30 s loop at 1 kHz, sim::simulate (logged)", None),
        (&bare, "30 s loop at 1 kHz, bare (no log)", None),
    ];
    println!();
    println!("== ftc-core benchmark summary (criterion medians) ==");
    println!(
        "{:<46} {:>14} {:>12} {:>8} {:>16} {:>8}",
        "benchmark", "wall median", "target", "met", "CPU-time median", "met"
    );
    let yes = |ok: bool| if ok { "yes" } else { "NO" };
    for (id, label, target) in rows {
        let Some(ns) = median_ns(id) else {
            println!("{label:<46} {:>14}", "(not run)");
            continue;
        };
        let (group, rest) = id.split_once('/').unwrap_or((id, ""));
        let cpu = median_ns(&format!("{group}_cpu/{rest}"));
        if id.starts_with("closed_loop") {
            let rt = 30.0e9 / ns;
            let cpu_txt = cpu.map(|c| format!("{:.2} ms", c / 1e6)).unwrap_or_default();
            let cpu_ok = cpu.map(|c| yes(30.0e9 / c >= 1000.0)).unwrap_or("");
            println!(
                "{label:<46} {:>11.2} ms {:>12} {:>8} {cpu_txt:>16} {cpu_ok:>8}   \
                 ({rt:.0}x real time wall{})",
                ns / 1e6,
                ">=1000x RT",
                yes(rt >= 1000.0),
                cpu.map(|c| format!(", {:.0}x CPU", 30.0e9 / c)).unwrap_or_default()
            );
        } else {
            let cpu_txt = cpu.map(|c| format!("{c:.1} ns")).unwrap_or_default();
            match target {
                Some(t) => println!(
                    "{label:<46} {:>11.1} ns {:>9.0} ns {:>8} {cpu_txt:>16} {:>8}",
                    ns,
                    t,
                    yes(ns <= t),
                    cpu.map(|c| yes(c <= t)).unwrap_or("")
                ),
                None => println!("{label:<46} {:>11.1} ns", ns),
            }
        }
    }
    if let Ok(l) = std::fs::read_to_string("/proc/loadavg") {
        println!("load average at the end: {}", l.trim());
    }
    if let (Some(u), Some(s)) =
        (median_ns("controller/ftc_update"), median_ns("controller/smc_ndo_update"))
    {
        println!("ratio FTC / SMC+NDO update (same run): {:.2}", u / s);
    }
    if let (Some(l), Some(u), Some(p)) =
        (median_ns(&bare), median_ns("controller/ftc_update"), median_ns("plant/rk4_step_1ms"))
    {
        println!(
            "bare loop per step: {:.1} ns = {:.2} x (update + plant step)",
            l / 30000.0,
            l / 30000.0 / (u + p)
        );
    }
}

fn main() {
    let mut c = config(WallTime);
    bench_controllers(&mut c, "");
    bench_blocks(&mut c);
    bench_closed_loop(&mut c, "");
    c.final_summary();
    let mut c = config(ThreadCpu);
    bench_controllers(&mut c, "_cpu");
    bench_closed_loop(&mut c, "_cpu");
    c.final_summary();
    // `cargo test --benches` runs this binary in test mode: no estimates, nothing to print.
    if !std::env::args().any(|a| a == "--test" || a == "--list") {
        summary();
    }
}

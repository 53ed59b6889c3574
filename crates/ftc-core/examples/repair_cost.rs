//! Update-time cost of the hardened law and of each of its repairs: the median over 21
//! batches of the thread-CPU time per `Ftc::update`, replaying the measurements and
//! references of the `hardened-case2-constrained` closed loop (30 000 updates per batch),
//! the controller told of 50 ms motors so that the motor lead acts.
//! Run: `cargo run --release -p ftc-core --example repair_cost [rounds]` (default 1 round).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../benches/cpu_clock.rs"]
mod cpu_clock;
use ftc_core::scenario::resolve_preset;
use ftc_core::sim::simulate;
use ftc_core::{ControllerParams, Ftc, FtcParams, Law, Measurement, Reference};
use std::hint::black_box;

fn ns_per_update(p: FtcParams, inputs: &[(Measurement, Reference)]) -> f64 {
    let mut batches: Vec<f64> = (0..21)
        .map(|_| {
            let mut c = Ftc::new(p).unwrap();
            let t0 = cpu_clock::thread_cpu_ns().unwrap();
            for (m, r) in inputs {
                black_box(c.update(black_box(m), black_box(r), 0.001).unwrap());
            }
            (cpu_clock::thread_cpu_ns().unwrap() - t0) / inputs.len() as f64
        })
        .collect();
    batches.sort_by(|a, b| a.total_cmp(b));
    batches[batches.len() / 2]
}

fn main() {
    let s = resolve_preset("hardened-case2-constrained").unwrap().remove(0);
    let ControllerParams::Ftc { params: hard } = s.controller else { panic!("not ftc") };
    let hard = FtcParams { actuator_time_constant: 0.05, ..hard };
    let run = simulate(&s).unwrap();
    let col = |n: &str| run.col(n).to_vec();
    let (r, p, y) = (col("roll"), col("pitch"), col("yaw"));
    let (wp, wq, wr) = (col("p"), col("q"), col("r"));
    let (rr, rp, ry) = (col("roll_ref"), col("pitch_ref"), col("yaw_ref"));
    let inputs: Vec<(Measurement, Reference)> = (0..run.len())
        .map(|k| {
            (
                Measurement { attitude: [r[k], p[k], y[k]], rates: [wp[k], wq[k], wr[k]] },
                Reference { attitude: [rr[k], rp[k], ry[k]], rate: [0.0; 3] },
            )
        })
        .collect();
    type Off = (&'static str, fn(&mut FtcParams));
    let offs: [Off; 14] = [
        ("anti_windup", |p| p.hardened.anti_windup = false),
        ("nussbaum_start", |p| p.hardened.nussbaum_start = false),
        ("nussbaum_lobe", |p| p.hardened.nussbaum_lobe = false),
        ("chi_dead_zone", |p| p.hardened.chi_dead_zone = false),
        ("critic_projection", |p| p.hardened.critic_projection = false),
        ("critic_scaling", |p| p.hardened.critic_scaling = false),
        ("gain_scaling", |p| p.hardened.gain_scaling = false),
        ("actuator_bandwidth", |p| p.hardened.actuator_bandwidth = false),
        ("gain_return", |p| p.hardened.gain_return = false),
        ("reference_shaping", |p| p.hardened.reference_shaping = false),
        ("reference_governor", |p| p.hardened.reference_governor = false),
        ("disturbance_observer", |p| p.hardened.disturbance_observer = false),
        ("motor_lead", |p| p.hardened.motor_lead = false),
        ("reward_past_reference", |p| p.hardened.reward_past_reference = false),
    ];
    let mut configs = vec![
        ("paper law".to_string(), FtcParams { law: Law::Paper, ..hard }),
        ("hardened, every repair".to_string(), hard),
    ];
    for (name, off) in offs {
        let mut q = hard;
        off(&mut q);
        configs.push((format!("hardened without {name}"), q));
    }
    // A shared or throttled machine changes the speed of whole stretches of time: measure every
    // configuration once per round, and compare within a round (the ratio to the paper law and
    // the repair's cost against "every repair" of the same round).
    let rounds: usize = std::env::args().nth(1).map_or(1, |a| a.parse().expect("rounds: a count"));
    let mut t = vec![Vec::new(); configs.len()];
    for _ in 0..rounds {
        for (ts, (_, p)) in t.iter_mut().zip(&configs) {
            ts.push(ns_per_update(*p, &inputs));
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(|a, b| a.total_cmp(b));
        v[v.len() / 2]
    };
    let per_round = |i: usize, f: &dyn Fn(f64, f64, f64) -> f64| {
        median((0..rounds).map(|k| f(t[i][k], t[0][k], t[1][k])).collect())
    };
    println!("{rounds} round(s); medians over the rounds");
    println!("{:<42} {:>9} {:>7} {:>9}", "configuration", "ns/update", "/paper", "repair ns");
    for (i, (name, _)) in configs.iter().enumerate() {
        let cost =
            if i > 1 { format!("{:+.1}", per_round(i, &|x, _, all| all - x)) } else { "".into() };
        println!(
            "{name:<42} {:>9.1} {:>7.3} {cost:>9}",
            median(t[i].clone()),
            per_round(i, &|x, paper, _| x / paper)
        );
    }
}

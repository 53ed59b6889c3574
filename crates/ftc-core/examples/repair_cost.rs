//! Update-time cost of the hardened law and of each of its repairs: the median over 21
//! batches of the thread-CPU time per `Ftc::update`, replaying the measurements and
//! references of the `hardened-case2-constrained` closed loop (30 000 updates per batch),
//! the controller told of 50 ms motors so that the motor lead acts.
//! Run: `cargo run --release -p ftc-core --example repair_cost`.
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
    let paper = FtcParams { law: Law::Paper, ..hard };
    let base = ns_per_update(hard, &inputs);
    println!("{:<28} {:>9}", "configuration", "ns/update");
    println!("{:<28} {:>9.1}", "paper law", ns_per_update(paper, &inputs));
    println!("{:<28} {:>9.1}", "hardened, every repair", base);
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
    for (name, off) in offs {
        let mut q = hard;
        off(&mut q);
        let t = ns_per_update(q, &inputs);
        println!(
            "{:<28} {:>9.1}   (repair costs {:+.1} ns)",
            format!("hardened without {name}"),
            t,
            base - t
        );
    }
}

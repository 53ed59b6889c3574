//! The floor of one FTC update (how far the update is from the hardware): count its
//! floating-point operations and transcendental calls, measure this machine's throughput for
//! each kind, derive a lower bound in ns, and report the measured median update as a multiple
//! of it. One run, one process, so the ratio is measured under the same conditions.
//!
//! cargo run --release -p ftc-core --example floor            (prints a table and JSON)
//!
//! The counts are per update of `Ftc::update` with the paper's defaults (constraint on,
//! penalty as printed), written out by block below from the code in src/ftc.rs, rbf.rs,
//! inertia.rs, nussbaum.rs and kinematics.rs (nalgebra's products are counted in full,
//! zeros included, since that is what runs). The transcendental calls are the ones a
//! profile of the loop shows in libm (exp, sin, cos, tanh→expm1).
//!
//! Timing uses the thread's CPU time (CLOCK_THREAD_CPUTIME_ID on Linux, wall clock elsewhere),
//! so waiting for a core on a shared machine is left out, and the kernels and the update are
//! timed in alternating rounds so that both see the same conditions. The time of one
//! operation is the *minimum* over rounds (the best the machine does: a bound must not be
//! inflated by noise); the update's time is the *median* of its batches.
//!
//! Throughputs are measured on the *arguments the controller really sees*: the paper-case1
//! closed loop is run once and the arguments of every exp/sin/cos/tanh of each update are
//! rebuilt from its status (z₁, z₃, χ, ϑ, attitude). Each kind is timed on independent
//! calls (throughput, not latency), so the bound assumes perfect overlap: a true lower bound
//! for this code on this libm.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../benches/cpu_clock.rs"]
mod cpu_clock;
use ftc_core::scenario::resolve_preset;
use ftc_core::sim::simulate;
use ftc_core::{math, Ftc, FtcParams, Measurement, Reference};
use std::hint::black_box;
use std::time::Instant;

/// Floating-point operations of one update, by block (add/sub/mul count 1; negation 0;
/// divisions and square roots counted apart because their throughput is much lower).
/// (block, add/sub/mul, div, sqrt, exp, sin, cos, tanh)
type Block = (&'static str, u32, u32, u32, u32, u32, u32, u32);
const BLOCKS: [Block; 12] = [
    ("coordinates z1 = g/kb, z2 = g - gc, reward z1^2", 6, 3, 0, 0, 0, 0, 0),
    ("R(g), R(g)^-1 (shared sin/cos), eq. (2)", 6, 2, 0, 0, 1 + 1, 1 + 1, 0),
    ("critic features H_c, 7 nodes, eq. (21)", 63, 0, 0, 7, 0, 0, 0),
    ("interval cost c(t), eq. (19)-(20), + resum amortised", 21 + 9, 0, 0, 0, 0, 0, 0),
    (
        "critic: dH, Gamma_hat, TD e, W_c law, eq. (22)-(25)",
        14 + 39 + 42 + 85 + 42,
        0,
        0,
        0,
        0,
        0,
        0,
    ),
    ("kappa_hat law, penalty, eq. (25), (28)", 6 + 11 + 6 + 3 + 3, 0, 0, 0, 0, 0, 0),
    ("virtual control w_c, command filter, eq. (28)", 24 + 3 + 9, 3, 0, 0, 0, 0, 0),
    ("regressor S, ||S||_F, ||S||_inf, theta, eq. (36)-(37)", 3 + 108 + 35 + 19, 1, 1, 0, 0, 0, 0),
    ("robust term tanh(z3/theta), eq. (41)", 0, 3, 0, 0, 0, 0, 3),
    ("actor features phi_a and f_hat, eq. (38)-(39)", 63 + 39, 0, 0, 7, 0, 0, 0),
    ("w_a, Nussbaum N(chi) x3, tau, eq. (15), (41)", 31 + 15 + 3, 0, 0, 3, 3, 0, 0),
    (
        "adaptive laws chi, h_hat, W_a, eq. (41), (43); |z1|^2",
        6 + 6 + 12 + 3 + 127 + 5,
        0,
        0,
        0,
        0,
        0,
        0,
    ),
];

fn totals() -> [u32; 7] {
    let mut t = [0u32; 7];
    for b in BLOCKS {
        for (i, v) in [b.1, b.2, b.3, b.4, b.5, b.6, b.7].into_iter().enumerate() {
            t[i] += v;
        }
    }
    t
}

/// Thread CPU time in ns (Linux), else wall-clock ns since the first call.
fn now_ns() -> f64 {
    cpu_clock::thread_cpu_ns().unwrap_or_else(|| {
        static START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
        START.get_or_init(Instant::now).elapsed().as_nanos() as f64
    })
}

/// Time per element of `f` applied to every element of `xs`, one batch.
fn per_call_ns(xs: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let t0 = now_ns();
    let mut acc = 0.0;
    for &x in xs {
        acc += f(black_box(x));
    }
    black_box(acc);
    (now_ns() - t0) / xs.len() as f64
}

fn min(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// Throughput of plain f64 add+mul: 8 independent chains x = x*m + a (2 flops each), one batch.
fn flop_ns() -> f64 {
    let n = 1 << 16;
    let mut x = [1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7];
    let (m, a) = (black_box(0.999_999_9), black_box(1e-9));
    let t0 = now_ns();
    for _ in 0..n {
        for xi in x.iter_mut() {
            *xi = *xi * m + a;
        }
    }
    black_box(x);
    (now_ns() - t0) / (n as f64 * 16.0)
}

/// Throughput of f64 division and of sqrt: 8 independent chains each, one batch.
fn div_sqrt_ns() -> (f64, f64) {
    let n = 1 << 15;
    let mut x = [1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7];
    let d = black_box(1.000_000_1);
    let t0 = now_ns();
    for _ in 0..n {
        for xi in x.iter_mut() {
            *xi /= d;
        }
    }
    black_box(x);
    let td = (now_ns() - t0) / (n as f64 * 8.0);
    let mut y = [1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7];
    let t0 = now_ns();
    for _ in 0..n {
        for yi in y.iter_mut() {
            *yi = math::sqrt(*yi) + 0.5;
        }
    }
    black_box(y);
    (td, (now_ns() - t0) / (n as f64 * 8.0))
}

fn main() {
    let s = resolve_preset("paper-case1-dx-m4cm").unwrap().remove(0);
    let run = simulate(&s).unwrap();
    let p = FtcParams::default();
    let n = run.len();
    let inputs: Vec<(Measurement, Reference)> = (0..n)
        .map(|k| {
            let c = |name: &str| run.col(name)[k];
            (
                Measurement {
                    attitude: [c("roll"), c("pitch"), c("yaw")],
                    rates: [c("p"), c("q"), c("r")],
                },
                s.reference.at(c("time")),
            )
        })
        .collect();

    // Replay the controller on the recorded inputs (bit-identical to the run) and rebuild the
    // arguments of its transcendental calls from its status.
    let mut ctl = Box::new(Ftc::new(p).unwrap());
    let (mut a_exp, mut a_sin, mut a_cos, mut a_tanh) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let inv_w2: Vec<f64> = p.critic_rbf.widths.iter().map(|b| 1.0 / (b * b)).collect();
    let inv_w2a: Vec<f64> = p.actor_rbf.widths.iter().map(|b| 1.0 / (b * b)).collect();
    for (m, r) in &inputs {
        let chi_before = ctl.status().nussbaum_state;
        ctl.update(m, r, s.step).unwrap();
        let st = *ctl.status();
        let z1: Vec<f64> = (0..3).map(|i| m.attitude[i] / p.kb[i]).collect();
        for j in 0..7 {
            let c = p.critic_rbf.centres[j];
            let d: f64 = z1.iter().map(|z| (z - c) * (z - c)).sum();
            a_exp.push(-d * inv_w2[j]);
            let c = p.actor_rbf.centres[j];
            let d: f64 = st.z3.iter().map(|z| (z - c) * (z - c)).sum();
            a_exp.push(-d * inv_w2a[j]);
        }
        for &chi in &chi_before {
            a_exp.push(0.5 * chi * chi);
            a_sin.push(chi);
        }
        for i in 0..2 {
            a_sin.push(m.attitude[i]);
            a_cos.push(m.attitude[i]);
        }
        for z in st.z3 {
            a_tanh.push(z / st.vartheta);
        }
    }

    // Alternating rounds: every kernel once, then one replay of the whole run in batches of
    // 1000 updates, in order from reset.
    let rounds = 21;
    let mut k: [Vec<f64>; 8] = Default::default();
    let mut v = Vec::new();
    for _ in 0..rounds {
        k[0].push(per_call_ns(&a_exp, math::exp));
        k[1].push(per_call_ns(&a_sin, math::sin));
        k[2].push(per_call_ns(&a_cos, math::cos));
        k[3].push(per_call_ns(&a_tanh, math::tanh));
        k[4].push(per_call_ns(&a_exp, |x| x));
        k[5].push(flop_ns());
        let (d, q) = div_sqrt_ns();
        k[6].push(d);
        k[7].push(q);
        ctl.reset();
        for chunk in inputs.chunks(1000) {
            let t0 = now_ns();
            for (m, r) in chunk {
                black_box(ctl.update(black_box(m), black_box(r), s.step).unwrap());
            }
            v.push((now_ns() - t0) / chunk.len() as f64);
        }
    }
    let [t_exp, t_sin, t_cos, t_tanh, t_loop, t_flop, t_div, t_sqrt] =
        [0, 1, 2, 3, 4, 5, 6, 7].map(|i| min(&k[i]));
    let update = median(&mut v);

    let [flops, divs, sqrts, exps, sins, coss, tanhs] = totals();
    let parts = [
        ("add/sub/mul", flops, t_flop),
        ("div", divs, t_div),
        ("sqrt", sqrts, t_sqrt),
        ("exp (libm)", exps, t_exp),
        ("sin (libm)", sins, t_sin),
        ("cos (libm)", coss, t_cos),
        ("tanh (libm)", tanhs, t_tanh),
    ];
    let bound: f64 = parts.iter().map(|(_, c, t)| *c as f64 * t).sum();
    let transc: f64 = parts[3..].iter().map(|(_, c, t)| *c as f64 * t).sum();

    println!("== floor of one FTC update (paper defaults, constraint on) ==");
    println!(
        "{:<58} {:>7} {:>4} {:>4} {:>4} {:>4} {:>4} {:>4}",
        "block", "+-*", "div", "sqrt", "exp", "sin", "cos", "tanh"
    );
    for b in BLOCKS {
        println!(
            "{:<58} {:>7} {:>4} {:>4} {:>4} {:>4} {:>4} {:>4}",
            b.0, b.1, b.2, b.3, b.4, b.5, b.6, b.7
        );
    }
    println!(
        "{:<58} {:>7} {:>4} {:>4} {:>4} {:>4} {:>4} {:>4}",
        "total", flops, divs, sqrts, exps, sins, coss, tanhs
    );
    println!();
    println!("{:<14} {:>6} {:>14} {:>12}", "kind", "count", "ns per op", "ns");
    for (name, c, t) in parts {
        println!("{:<14} {:>6} {:>14.3} {:>12.1}", name, c, t, c as f64 * t);
    }
    println!(
        "(loop overhead of the call-timing harness, included above: {t_loop:.3} ns per element)"
    );
    println!();
    println!("lower bound: {bound:.1} ns (of which transcendentals {transc:.1} ns)");
    println!(
        "measured FTC update median (same run, thread CPU time): {update:.1} ns = {:.2} x the \
         bound",
        update / bound
    );
    if let Ok(l) = std::fs::read_to_string("/proc/loadavg") {
        println!("load average: {}", l.trim());
    }
    println!(
        "{{\"bound_ns\": {bound:.2}, \"transcendental_ns\": {transc:.2}, \"update_median_ns\": \
         {update:.2}, \"ratio\": {:.3}, \"counts\": {{\"flops\": {flops}, \"div\": {divs}, \
         \"sqrt\": {sqrts}, \"exp\": {exps}, \"sin\": {sins}, \"cos\": {coss}, \"tanh\": \
         {tanhs}}}, \"ns_per_op\": {{\"flop\": {t_flop:.4}, \"div\": {t_div:.4}, \"sqrt\": \
         {t_sqrt:.4}, \"exp\": {t_exp:.4}, \"sin\": {t_sin:.4}, \"cos\": {t_cos:.4}, \"tanh\": \
         {t_tanh:.4}}}}}",
        update / bound
    );
}

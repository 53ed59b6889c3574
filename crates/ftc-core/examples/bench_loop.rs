//! Native closed-loop timing for the peer comparison and the horizon plot
//! (benches/peer_comparison.py, benches/horizon.py). Prints one JSON object on stdout.
//!
//! cargo run --release -p ftc-core --example bench_loop -- loop [--preset P] [--repeats N]
//!     [--duration S]
//! cargo run --release -p ftc-core --example bench_loop -- horizon [--horizons 1,2,5] [--repeats N]
//!
//! Two loops, both in the core's order (plant output → reference(t_k) → update → plant step):
//! - `simulate`: `ftc_core::sim::simulate`, what the CLI runs, with its 38-channel log;
//! - `bare`: plant + controller + reference and nothing else (Monte Carlo / HIL use).
//!
//! Each loop is timed twice: wall clock, and the thread's CPU time (CLOCK_THREAD_CPUTIME_ID),
//! which leaves out the time the thread waited for a core on a shared machine.
//!
//! A counting global allocator reports heap use: allocations made while the bare loop steps
//! (after construction), and the peak live heap of each loop above what was live before it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../benches/cpu_clock.rs"]
mod cpu_clock;
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{sample, simulate};
use ftc_core::{Controller, Plant};
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering::Relaxed};
use std::time::Instant;

struct Counting;
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static ALLOCS: AtomicU64 = AtomicU64::new(0);

fn grow(n: usize) {
    let live = LIVE.fetch_add(n, Relaxed) + n;
    PEAK.fetch_max(live, Relaxed);
    ALLOCS.fetch_add(1, Relaxed);
}

// SAFETY: every method forwards to the System allocator with the same arguments (after
// counting), so System's guarantees hold unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        grow(l.size());
        System.alloc(l)
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        grow(l.size());
        System.alloc_zeroed(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size(), Relaxed);
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        LIVE.fetch_sub(l.size(), Relaxed);
        grow(n);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static A: Counting = Counting;

/// Resets the peak to what is live now and returns that baseline.
fn start_peak() -> usize {
    let live = LIVE.load(Relaxed);
    PEAK.store(live, Relaxed);
    live
}

/// This thread's CPU time (s); NaN where unavailable.
fn thread_cpu() -> f64 {
    cpu_clock::thread_cpu_ns().map_or(f64::NAN, |ns| ns * 1e-9)
}

struct BareResult {
    seconds: f64,
    cpu_seconds: f64,
    allocs_while_stepping: u64,
    peak_growth_bytes: usize,
    final_roll: f64,
}

fn bare(s: &Scenario) -> BareResult {
    let mut ctl = Box::new(Controller::new(&s.controller).unwrap());
    let mut plant = Plant::new(s.plant).unwrap();
    let h = s.step;
    let n = s.steps();
    let base = start_peak();
    let a0 = ALLOCS.load(Relaxed);
    let c0 = thread_cpu();
    let t0 = Instant::now();
    for k in 0..n {
        // A refused sample leaves the states as they were; the presets never refuse one.
        let _ = sample(&mut plant, &mut ctl, &s.reference, k as f64 * h, h);
    }
    let seconds = t0.elapsed().as_secs_f64();
    let cpu_seconds = thread_cpu() - c0;
    BareResult {
        seconds,
        cpu_seconds,
        allocs_while_stepping: ALLOCS.load(Relaxed) - a0,
        peak_growth_bytes: PEAK.load(Relaxed) - base,
        final_roll: black_box(plant.output().attitude[0]),
    }
}

/// (seconds, peak live heap growth in bytes, rows logged, CPU seconds)
fn logged(s: &Scenario) -> (f64, usize, usize, f64) {
    let base = start_peak();
    let c0 = thread_cpu();
    let t0 = Instant::now();
    let run = simulate(black_box(s)).unwrap();
    let seconds = t0.elapsed().as_secs_f64();
    let cpu_seconds = thread_cpu() - c0;
    let peak = PEAK.load(Relaxed) - base;
    let rows = black_box(run.len());
    drop(run);
    (seconds, peak, rows, cpu_seconds)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn arg(args: &[String], name: &str) -> Option<String> {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1).cloned())
}

fn scenario(preset: &str, duration: Option<f64>) -> Scenario {
    let mut s = resolve_preset(preset).unwrap_or_else(|e| fail(&e.to_string())).remove(0);
    if let Some(d) = duration {
        s.duration = d;
    }
    s
}

fn fmt_list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.6e}")).collect();
    format!("[{}]", items.join(", "))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode = args.first().map(String::as_str).unwrap_or("loop");
    let preset = arg(&args, "--preset").unwrap_or_else(|| "paper-case1-dx-m4cm".into());
    let repeats: usize = arg(&args, "--repeats").map(|v| number(&v, "--repeats")).unwrap_or(11);
    match mode {
        "loop" => {
            let s = scenario(&preset, arg(&args, "--duration").map(|v| number(&v, "--duration")));
            // One warm-up of each, untimed.
            bare(&s);
            logged(&s);
            let (mut tb, mut tl, mut cb, mut cl) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let mut allocs = 0;
            for _ in 0..repeats {
                let b = bare(&s);
                allocs = allocs.max(b.allocs_while_stepping);
                tb.push(b.seconds);
                cb.push(b.cpu_seconds);
                let l = logged(&s);
                tl.push(l.0);
                cl.push(l.3);
            }
            let (mb, ml) = (median(&mut tb.clone()), median(&mut tl.clone()));
            let (mcb, mcl) = (median(&mut cb), median(&mut cl));
            println!(
                "{{\"preset\": \"{preset}\", \"duration_s\": {}, \"steps\": {}, \"repeats\": \
                 {repeats}, \"bare_s\": {}, \"simulate_s\": {}, \"bare_median_s\": {mb:.6e}, \
                 \"simulate_median_s\": {ml:.6e}, \"bare_cpu_median_s\": {mcb:.6e}, \
                 \"simulate_cpu_median_s\": {mcl:.6e}, \"bare_realtime_factor\": {:.1}, \
                 \"simulate_realtime_factor\": {:.1}, \"bare_allocs_while_stepping\": {allocs}}}",
                s.duration,
                s.steps(),
                fmt_list(&tb),
                fmt_list(&tl),
                s.duration / mb,
                s.duration / ml
            );
        }
        "horizon" => {
            let hs: Vec<f64> = arg(&args, "--horizons")
                .unwrap_or_else(|| "1,2,5,10,20,30,60,120".into())
                .split(',')
                .map(|v| number(v, "--horizons"))
                .collect();
            let mut rows = Vec::new();
            for &d in &hs {
                let s = scenario(&preset, Some(d));
                bare(&s);
                let (mut tb, mut tl, mut cb, mut cl) =
                    (Vec::new(), Vec::new(), Vec::new(), Vec::new());
                let (mut pb, mut pl, mut allocs) = (0usize, 0usize, 0u64);
                for _ in 0..repeats {
                    let b = bare(&s);
                    tb.push(b.seconds);
                    cb.push(b.cpu_seconds);
                    pb = pb.max(b.peak_growth_bytes);
                    allocs = allocs.max(b.allocs_while_stepping);
                    assert!(b.final_roll.is_finite());
                    let (t, p, _, c) = logged(&s);
                    tl.push(t);
                    cl.push(c);
                    pl = pl.max(p);
                }
                rows.push(format!(
                    "{{\"horizon_s\": {d}, \"steps\": {}, \"bare_median_s\": {:.6e}, \
                     \"simulate_median_s\": {:.6e}, \"bare_cpu_median_s\": {:.6e}, \
                     \"simulate_cpu_median_s\": {:.6e}, \"bare_peak_heap_growth_bytes\": {pb}, \
                     \"bare_allocs_while_stepping\": {allocs}, \
                     \"simulate_peak_heap_growth_bytes\": {pl}}}",
                    s.steps(),
                    median(&mut tb),
                    median(&mut tl),
                    median(&mut cb),
                    median(&mut cl)
                ));
            }
            println!(
                "{{\"preset\": \"{preset}\", \"repeats\": {repeats}, \"rows\": [\n  {}\n]}}",
                rows.join(",\n  ")
            );
        }
        other => {
            eprintln!("bench_loop: unknown mode `{other}`: use `loop` or `horizon`");
            std::process::exit(2);
        }
    }
}

/// Exit with a message naming the bad input (no panic for a user's typo).
fn fail(msg: &str) -> ! {
    eprintln!("bench_loop: {msg}");
    std::process::exit(2);
}

/// Parse a command-line number, or exit naming the option and the value.
fn number<T: std::str::FromStr>(v: &str, option: &str) -> T {
    v.parse().unwrap_or_else(|_| fail(&format!("{option}: `{v}` is not a valid number")))
}

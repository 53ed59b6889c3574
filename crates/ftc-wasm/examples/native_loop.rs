//! The native side of the wasm benchmark (`node web/bench/bench.mjs` runs it): the same
//! shell code the wasm module runs (`Session`, stepped 1000 samples at a time), timed
//! natively. Prints one JSON line: `{"preset", "steps", "runs", "median_ms", "min_ms",
//! "cpu_min_ms"}`; the CPU time (Linux `/proc/thread-self/schedstat`, null elsewhere) is what
//! the thread itself ran, so it holds up on a loaded machine better than wall time.
//!
//! `cargo run --release -p ftc-wasm --example native_loop -- [preset] [runs]`

use ftc_wasm::session::Session;
use std::process::ExitCode;
use std::time::Instant;

/// Nanoseconds this thread has run on a CPU, if the kernel says.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map(String::as_str).unwrap_or("paper-case1-dx-m4cm");
    let runs: usize = match args.get(1).map(|s| s.parse()) {
        None => 7,
        Some(Ok(n)) if n > 0 => n,
        Some(_) => {
            eprintln!("native_loop: runs must be a positive integer");
            return ExitCode::from(2);
        }
    };
    let mut times = Vec::with_capacity(runs);
    let mut cpu: Vec<f64> = Vec::with_capacity(runs);
    let mut steps = 0;
    for _ in 0..runs {
        let c0 = thread_cpu_ns();
        let t0 = Instant::now();
        let mut s = match Session::from_preset(preset) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("native_loop: {e}");
                return ExitCode::from(2);
            }
        };
        while !s.finished() {
            s.step(1000);
        }
        times.push(t0.elapsed().as_secs_f64() * 1e3);
        if let (Some(a), Some(b)) = (c0, thread_cpu_ns()) {
            cpu.push((b - a) as f64 / 1e6);
        }
        steps = s.len();
        std::hint::black_box(&s);
    }
    times.sort_by(f64::total_cmp);
    let cpu_min =
        cpu.iter().copied().min_by(f64::total_cmp).map_or("null".to_string(), |v| v.to_string());
    println!(
        "{{\"preset\":\"{preset}\",\"steps\":{steps},\"runs\":{runs},\"median_ms\":{},\
         \"min_ms\":{},\"cpu_min_ms\":{cpu_min}}}",
        times[runs / 2],
        times[0]
    );
    ExitCode::SUCCESS
}

//! Benchmark (not a test): the cost of `fmi2DoStep` of FtcController through the C ABI
//! (the release `.so` loaded with libloading, as an importer would) beside the core's bare
//! `Ftc::update`, with the same inputs.
//!
//!     cargo run --release -p fmu-ftc-controller --example bench_ffi
//!
//! (scripts/bench_fmu.sh runs it together with the fmpy wall time and the .fmu sizes.)
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmu_glue::sys::*;
use ftc_core::{Ftc, FtcParams, Measurement, Reference};
use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 30_000; // one 30 s run at 1 ms
const REPEATS: usize = 7;

fn inputs(k: usize) -> [f64; 12] {
    let t = k as f64 * 1e-3;
    [0.02 * (3.0 * t).sin(), 0.01 * (2.0 * t).cos(), 0.017, 0.1 * (3.0 * t).cos(), -0.05, 0.0, 0.087, 0.0, 0.035, 0.0, 0.0, 0.0]
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let target = std::env::var_os("CARGO_TARGET_DIR").map(std::path::PathBuf::from).unwrap_or_else(|| root.join("target"));
    let so = target.join("release/libfmu_ftc_controller.so");

    // ---- bare core, timed per call exactly like fmi2DoStep below
    let mut bare = Vec::new();
    for _ in 0..REPEATS {
        let mut c = Box::new(Ftc::new(FtcParams::default()).unwrap());
        let mut spent = 0.0;
        for k in 0..N {
            let u = black_box(inputs(k));
            let m = Measurement { attitude: [u[0], u[1], u[2]], rates: [u[3], u[4], u[5]] };
            let r = Reference { attitude: [u[6], u[7], u[8]], rate: [u[9], u[10], u[11]] };
            let t0 = Instant::now();
            black_box(c.update(black_box(&m), black_box(&r), 1e-3).unwrap());
            spent += t0.elapsed().as_secs_f64();
        }
        bare.push(spent / N as f64);
    }

    // ---- through the C ABI
    let lib = unsafe { Fmi2Binding::new(&so) }.unwrap_or_else(|e| panic!("{}: {e}; build it with `cargo xtask fmu`", so.display()));
    let instantiate = *lib.fmi2Instantiate.as_ref().unwrap();
    let setup = *lib.fmi2SetupExperiment.as_ref().unwrap();
    let enter = *lib.fmi2EnterInitializationMode.as_ref().unwrap();
    let exit = *lib.fmi2ExitInitializationMode.as_ref().unwrap();
    let set_real = *lib.fmi2SetReal.as_ref().unwrap();
    let get_real = *lib.fmi2GetReal.as_ref().unwrap();
    let do_step = *lib.fmi2DoStep.as_ref().unwrap();
    let free = *lib.fmi2FreeInstance.as_ref().unwrap();
    let guid = CString::new(fmu_glue::xml::guid::<fmu_ftc_controller::FtcController>().unwrap()).unwrap();
    let name = CString::new("bench").unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let in_vr: Vec<u32> = (0..12).collect(); // roll..yaw_ref_rate are value references 0..11
    let out_vr: [u32; 3] = [12, 13, 14]; // Mx My Mz
    let mut step_only = Vec::new();
    let mut cycle = Vec::new();
    for _ in 0..REPEATS {
        unsafe {
            let c = instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
            assert!(!c.is_null());
            assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(enter(c), 0);
            assert_eq!(exit(c), 0);
            // (a) doStep alone, inputs written outside the timed region in blocks.
            let mut spent = 0.0;
            for k in 0..N {
                let u = inputs(k);
                set_real(c, in_vr.as_ptr(), 12, u.as_ptr());
                let t0 = Instant::now();
                let s = do_step(c, k as f64 * 1e-3, 1e-3, 1);
                spent += t0.elapsed().as_secs_f64();
                black_box(s);
            }
            step_only.push(spent / N as f64);
            free(c);
            // (b) the full cycle a master pays: set 12 inputs, doStep, get 3 outputs.
            let c = instantiate(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
            setup(c, 0, 0.0, 0.0, 0, 0.0);
            enter(c);
            exit(c);
            let mut out = [0.0f64; 3];
            let t0 = Instant::now();
            for k in 0..N {
                let u = inputs(k);
                set_real(c, in_vr.as_ptr(), 12, u.as_ptr());
                do_step(c, k as f64 * 1e-3, 1e-3, 1);
                get_real(c, out_vr.as_ptr(), 3, out.as_mut_ptr());
                black_box(out);
            }
            cycle.push(t0.elapsed().as_secs_f64() / N as f64);
            free(c);
        }
    }
    let b = median(bare) * 1e6;
    let s = median(step_only) * 1e6;
    let c = median(cycle) * 1e6;
    println!("FtcController, {N} steps x {REPEATS} repeats, medians:");
    println!("  bare Ftc::update                    {b:8.3} us/call");
    println!("  fmi2DoStep through the C ABI        {s:8.3} us/call  (overhead {:+.3} us)", s - b);
    println!("  fmi2SetReal(12)+DoStep+GetReal(3)   {c:8.3} us/cycle (overhead {:+.3} us)", c - b);
}

// The FMI logger is variadic; fmi-sys provides a C implementation that formats and drops
// the message into the `log` crate (no logger installed here).
unsafe extern "C" {
    #[link_name = "callback_logger_handler"]
    fn fmi_logger_c(env: fmi2ComponentEnvironment, name: fmi2String, status: fmi2Status, category: fmi2String, message: fmi2String, ...);
}
use fmi_logger_c as fmi_logger;

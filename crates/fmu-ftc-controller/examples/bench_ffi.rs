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
const REPEATS: usize = 11;

fn inputs(k: usize) -> [f64; 12] {
    let t = k as f64 * 1e-3;
    [
        0.02 * (3.0 * t).sin(),
        0.01 * (2.0 * t).cos(),
        0.017,
        0.1 * (3.0 * t).cos(),
        -0.05,
        0.0,
        0.087,
        0.0,
        0.035,
        0.0,
        0.0,
        0.0,
    ]
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let so = target.join("release/libfmu_ftc_controller.so");

    // SAFETY: the library is this crate's own FMU binary, built from this workspace; loading
    // it runs no initialisers beyond Rust's.
    let lib = unsafe { Fmi2Binding::new(&so) }
        .unwrap_or_else(|e| panic!("{}: {e}; build it with `cargo xtask fmu`", so.display()));
    let instantiate = *lib.fmi2Instantiate.as_ref().unwrap();
    let setup = *lib.fmi2SetupExperiment.as_ref().unwrap();
    let enter = *lib.fmi2EnterInitializationMode.as_ref().unwrap();
    let exit = *lib.fmi2ExitInitializationMode.as_ref().unwrap();
    let set_real = *lib.fmi2SetReal.as_ref().unwrap();
    let get_real = *lib.fmi2GetReal.as_ref().unwrap();
    let do_step = *lib.fmi2DoStep.as_ref().unwrap();
    let free = *lib.fmi2FreeInstance.as_ref().unwrap();
    let guid =
        CString::new(fmu_glue::xml::guid::<fmu_ftc_controller::FtcController>().unwrap()).unwrap();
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

    // SAFETY: the strings and callbacks outlive the instance; the GUID is this FMU's own.
    let new_instance = || unsafe {
        let c = instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(enter(c), 0);
        assert_eq!(exit(c), 0);
        c
    };
    let fixed = inputs(1234);
    let meas = |u: &[f64; 12]| {
        (
            Measurement { attitude: [u[0], u[1], u[2]], rates: [u[3], u[4], u[5]] },
            Reference { attitude: [u[6], u[7], u[8]], rate: [u[9], u[10], u[11]] },
        )
    };
    // Four loops of N calls each, repeated alternately; the minimum over repeats is kept
    // (least disturbed by other processes on the machine).
    let (mut bare_c, mut shell_c, mut step_c, mut bare_v, mut cycle_v) =
        (f64::MAX, f64::MAX, f64::MAX, f64::MAX, f64::MAX);
    for _ in 0..REPEATS {
        // (1) bare update, constant inputs
        let mut c = Box::new(Ftc::new(FtcParams::default()).unwrap());
        let (m, r) = meas(&fixed);
        let t0 = Instant::now();
        for _ in 0..N {
            black_box(c.update(black_box(&m), black_box(&r), 1e-3).unwrap());
        }
        bare_c = bare_c.min(t0.elapsed().as_secs_f64() / N as f64);
        // (1b) the shell's Model::do_step called directly (no C ABI, no glue)
        {
            use fmu_glue::Model;
            let mut m = fmu_ftc_controller::FtcController::new().unwrap();
            m.initialize(0.0).unwrap();
            m.meas.copy_from_slice(&fixed[..6]);
            m.reference.copy_from_slice(&fixed[6..]);
            let t0 = Instant::now();
            for k in 0..N {
                m.do_step(black_box(k as f64 * 1e-3), black_box(1e-3)).unwrap();
                black_box(m.out);
            }
            shell_c = shell_c.min(t0.elapsed().as_secs_f64() / N as f64);
        }
        // (2) fmi2DoStep alone, the same constant inputs set once
        let inst = new_instance();
        // SAFETY: `inst` is live; both arrays hold 12 elements.
        unsafe { set_real(inst, in_vr.as_ptr(), 12, fixed.as_ptr()) };
        let t0 = Instant::now();
        for k in 0..N {
            // SAFETY: `inst` is a live, initialised instance.
            black_box(unsafe { do_step(inst, k as f64 * 1e-3, 1e-3, 1) });
        }
        step_c = step_c.min(t0.elapsed().as_secs_f64() / N as f64);
        // SAFETY: `inst` is live and not used after this call.
        unsafe { free(inst) };
        // (3) bare update, inputs changing every call
        let mut c = Box::new(Ftc::new(FtcParams::default()).unwrap());
        let t0 = Instant::now();
        for k in 0..N {
            let (m, r) = meas(&black_box(inputs(k)));
            black_box(c.update(black_box(&m), black_box(&r), 1e-3).unwrap());
        }
        bare_v = bare_v.min(t0.elapsed().as_secs_f64() / N as f64);
        // (4) what a master pays per step: fmi2SetReal(12 inputs) + fmi2DoStep + fmi2GetReal(3)
        let inst = new_instance();
        let mut out = [0.0f64; 3];
        let t0 = Instant::now();
        for k in 0..N {
            let u = black_box(inputs(k));
            // SAFETY: `inst` is live; `u` holds 12 inputs and `out` 3 outputs, as the VR arrays.
            unsafe {
                set_real(inst, in_vr.as_ptr(), 12, u.as_ptr());
                do_step(inst, k as f64 * 1e-3, 1e-3, 1);
                get_real(inst, out_vr.as_ptr(), 3, out.as_mut_ptr());
            }
            black_box(out);
        }
        cycle_v = cycle_v.min(t0.elapsed().as_secs_f64() / N as f64);
        // SAFETY: `inst` is live and not used after this call.
        unsafe { free(inst) };
    }
    let us = 1e6;
    println!("FtcController, {N} calls per loop, min over {REPEATS} alternating repeats:");
    println!("  bare Ftc::update (constant inputs)         {:7.3} us/call", bare_c * us);
    println!("  shell Model::do_step, no C ABI (same)      {:7.3} us/call", shell_c * us);
    println!(
        "  fmi2DoStep via the C ABI (same inputs)     {:7.3} us/call   FFI overhead {:+.3} us",
        step_c * us,
        (step_c - bare_c) * us
    );
    println!("  bare Ftc::update (inputs change each call) {:7.3} us/call", bare_v * us);
    println!(
        "  fmi2SetReal(12) + fmi2DoStep + fmi2GetReal(3) {:7.3} us/step  overhead {:+.3} us",
        cycle_v * us,
        (cycle_v - bare_v) * us
    );
}

// The FMI logger is variadic; fmi-sys provides a C implementation that formats and drops
// the message into the `log` crate (no logger installed here).
unsafe extern "C" {
    #[link_name = "callback_logger_handler"]
    fn fmi_logger_c(
        env: fmi2ComponentEnvironment,
        name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}
use fmi_logger_c as fmi_logger;

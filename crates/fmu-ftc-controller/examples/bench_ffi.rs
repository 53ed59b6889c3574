//! Benchmark (not a test): the cost of `fmi2DoStep` of FtcController through the C ABI
//! (the release `.so` loaded with libloading, as an importer would) beside the core's bare
//! `Ftc::update`, with the same inputs; and the FMI 3.0 calls that run the same update,
//! `fmi3DoStep` (Co-Simulation) and `fmi3ActivateModelPartition` (Scheduled Execution).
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

    // Loaded the way every importer of this repo loads an FMU (fmu-support), then bound by
    // fmi-sys.
    let open = || {
        fmu_support::loader::open(&so)
            .unwrap_or_else(|e| panic!("{e}; build it with `cargo xtask fmu`"))
    };
    // SAFETY: the library is this crate's own FMU binary, with the header's signatures.
    let lib = unsafe { Fmi2Binding::from_library(open()) }.unwrap();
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
    // The callbacks every importer of this repo gives (fmu-support's), as fmi-sys's type.
    let sink = fmu_support::log::LogSink::new(16);
    let c = fmu_support::callbacks::callbacks2(&sink);
    let callbacks = fmi2CallbackFunctions {
        logger: c.logger,
        allocateMemory: c.allocate_memory,
        freeMemory: c.free_memory,
        stepFinished: c.step_finished,
        componentEnvironment: c.component_environment,
    };
    let in_vr: Vec<u32> = (0..12).collect(); // roll..yaw_ref_rate are value references 0..11
    let out_vr: [u32; 3] = [12, 13, 14]; // Mx My Mz

    // SAFETY: the strings, callbacks and sink outlive the instance; the GUID is this FMU's own.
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
    // SAFETY: the same library; fmi-sys's FMI 3.0 binding looks the fmi3* symbols up.
    let lib3 = unsafe { fmu_glue::sys3::Fmi3Binding::from_library(open()) }.unwrap();
    let token = CString::new(fmu_glue::xml3::token::<fmu_ftc_controller::FtcController>().unwrap())
        .unwrap();
    let new_instance3 = |scheduled: bool| {
        let (n, t) = (name.as_ptr(), token.as_ptr());
        let null = std::ptr::null_mut();
        // SAFETY: the strings outlive the instance; the token is this FMU's own; the
        // callbacks may be NULL in FMI 3.0.
        unsafe {
            let c = if scheduled {
                let f = *lib3.fmi3InstantiateScheduledExecution.as_ref().unwrap();
                f(n, t, std::ptr::null(), false, false, null, None, None, None, None)
            } else {
                let f = *lib3.fmi3InstantiateCoSimulation.as_ref().unwrap();
                f(
                    n,
                    t,
                    std::ptr::null(),
                    false,
                    false,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    null,
                    None,
                    None,
                )
            };
            assert!(!c.is_null());
            let enter = *lib3.fmi3EnterInitializationMode.as_ref().unwrap();
            assert_eq!(enter(c, false, 0.0, 0.0, false, 0.0), 0);
            assert_eq!((*lib3.fmi3ExitInitializationMode.as_ref().unwrap())(c), 0);
            let set = *lib3.fmi3SetFloat64.as_ref().unwrap();
            assert_eq!(set(c, in_vr.as_ptr(), 12, fixed.as_ptr(), 12), 0);
            c
        }
    };
    let (mut bare_c, mut shell_c, mut step_c, mut bare_v, mut cycle_v) =
        (f64::MAX, f64::MAX, f64::MAX, f64::MAX, f64::MAX);
    let (mut step3_c, mut activate_c) = (f64::MAX, f64::MAX);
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
        // (5) fmi3DoStep (Co-Simulation, the clock ticked inside), same inputs
        let free3 = *lib3.fmi3FreeInstance.as_ref().unwrap();
        let step3 = *lib3.fmi3DoStep.as_ref().unwrap();
        let inst = new_instance3(false);
        let (mut a, mut b, mut c3, mut last) = (false, false, false, 0.0);
        let t0 = Instant::now();
        for k in 0..N {
            // SAFETY: `inst` is a live, initialised instance; the flag pointers are locals.
            black_box(unsafe {
                step3(inst, k as f64 * 1e-3, 1e-3, true, &mut a, &mut b, &mut c3, &mut last)
            });
        }
        step3_c = step3_c.min(t0.elapsed().as_secs_f64() / N as f64);
        // SAFETY: `inst` is live and not used after this call.
        unsafe { free3(inst) };
        // (6) fmi3ActivateModelPartition (Scheduled Execution), same inputs
        let activate = *lib3.fmi3ActivateModelPartition.as_ref().unwrap();
        let inst = new_instance3(true);
        let t0 = Instant::now();
        for k in 0..N {
            // SAFETY: `inst` is a live, initialised instance; 1000001 is its clock.
            black_box(unsafe { activate(inst, fmu_glue::CLOCK_VR, k as f64 * 1e-3) });
        }
        activate_c = activate_c.min(t0.elapsed().as_secs_f64() / N as f64);
        // SAFETY: `inst` is live and not used after this call.
        unsafe { free3(inst) };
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
    println!(
        "  fmi3DoStep via the C ABI (same inputs)     {:7.3} us/call   FFI overhead {:+.3} us",
        step3_c * us,
        (step3_c - bare_c) * us
    );
    println!(
        "  fmi3ActivateModelPartition (same inputs)   {:7.3} us/call   FFI overhead {:+.3} us",
        activate_c * us,
        (activate_c - bare_c) * us
    );
}

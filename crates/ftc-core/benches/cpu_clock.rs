//! This thread's CPU time, shared by the criterion bench and the timing examples
//! (`#[path]`-included). Linux `CLOCK_THREAD_CPUTIME_ID`; `None` elsewhere.

#[repr(C)]
struct Timespec {
    sec: i64,
    nsec: i64,
}

#[cfg(target_os = "linux")]
extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

#[cfg(not(target_os = "linux"))]
unsafe fn clock_gettime(_clock: i32, _ts: *mut Timespec) -> i32 {
    -1
}

/// This thread's CPU time in ns, or `None` where the clock is unavailable.
pub fn thread_cpu_ns() -> Option<f64> {
    const CLOCK_THREAD_CPUTIME_ID: i32 = 3;
    let mut ts = Timespec { sec: 0, nsec: 0 };
    // SAFETY: clock_gettime writes one timespec (two longs on 64-bit Linux).
    if unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) } == 0 {
        Some(ts.sec as f64 * 1e9 + ts.nsec as f64)
    } else {
        None
    }
}

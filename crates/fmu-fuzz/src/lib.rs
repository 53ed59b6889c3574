//! # fmu-fuzz
//!
//! Robustness checks of the five FMUs through their real C ABI. The shared libraries are
//! loaded by fmu-support's loader (libloading) and given fmu-support's callbacks (logger,
//! allocateMemory, freeMemory, componentEnvironment), as an importer does; the fuzzers bind
//! them with fmi-sys, the well-behaved checks instantiate them through fmu-harness's
//! importer ([`ffi::Fmu`]):
//!
//! - [`fuzz`]: random call sequences (wrong states, NULLs, unknown value references,
//!   NaN/Inf/huge values, bad steps and communication points, corrupt serialized states,
//!   double frees the standard allows), every status checked against the state machine;
//! - [`fuzz3`]: the same for the FMI 3.0 functions of the same libraries (three interfaces,
//!   event mode, the input clock, FMI 2.0 handles and states given to FMI 3.0 and back);
//!   both are one [`mirror::Fuzz`] over a [`shared::Version`], with the FMU-state flows of
//!   [`states`] and the call wrapper and report of [`shared`];
//! - [`params`]: every parameter outside its range is refused with a message naming it;
//! - [`threads`]: 16 instances stepped in parallel equal 16 sequential runs bit for bit;
//! - [`soak`]: a closed loop through the FMUs for a long simulated time.
//!
//! The `fmu-fuzz` binary runs the long forms; `tests/robustness.rs` the short ones.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

/// The `k`-th of the calls `f(args)` of `api` (`k` below their count): its name and a closure
/// making it (capturing by value: what it writes is not read), its arguments NULL or valid.
macro_rules! nth_call {
    ($k:expr, $api:ident; $($f:ident($($a:expr),* $(,)?)),+ $(,)?) => {{
        let k: usize = $k;
        // SAFETY: the caller's: every argument is NULL or valid for the call it is given to.
        let f = move || unsafe { nth_call!(@go k, 0usize, $api; $($f($($a),*)),+) };
        ([$(stringify!($f)),+][k], f)
    }};
    (@go $k:ident, $i:expr, $api:ident; $f:ident($($a:expr),*)) => { $api.$f($($a),*) };
    (@go $k:ident, $i:expr, $api:ident; $f:ident($($a:expr),*), $($rest:tt)+) => {
        if $k == $i { $api.$f($($a),*) } else { nth_call!(@go $k, $i + 1, $api; $($rest)+) }
    };
}

pub mod blobs;
pub mod calls;
pub mod ffi;
pub mod ffi3;
pub mod shared;
/// The FMI 2.0 model-description reader shared with fmu-harness.
pub use fmu_support::md;
pub mod fuzz;
pub mod fuzz3;
pub mod mirror;
pub mod params;
pub mod soak;
pub mod states;
pub mod threads;

/// splitmix64: a small, reproducible generator (the seed is the whole state).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    pub fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// Resident set size of this process in bytes (Linux `/proc/self/statm`).
pub fn rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = s.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}

/// FNV-1a 64 over f64 bit patterns: a fingerprint of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fingerprint(pub u64);

impl Default for Fingerprint {
    fn default() -> Self {
        Fingerprint(0xcbf2_9ce4_8422_2325)
    }
}

impl Fingerprint {
    pub fn add(&mut self, x: f64) {
        for b in x.to_bits().to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

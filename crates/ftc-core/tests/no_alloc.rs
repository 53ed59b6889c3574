//! Zero heap allocations per controller update and per plant step: the core must run on a
//! flight computer without an allocator in the loop.
//!
//! A counting global allocator wraps the system allocator. Every controller and the plant
//! are built first (construction may allocate nothing either, but that is not the claim);
//! then the closed loop of each preset runs for its full horizon while the counter is read
//! around every `update` and every `step` only. Any allocation, reallocation or
//! deallocation inside them fails the test with the time and the call.
//!
//! The counter is per thread, so the test harness's other threads cannot disturb it.

#![allow(clippy::expect_used)]

use ftc_core::scenario::{presets, Scenario};
use ftc_core::sim::sample;
use ftc_core::{Controller, Plant, Vec3};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static EVENTS: Cell<u64> = const { Cell::new(0) };
}

fn bump() {
    // `try_with`: the allocator can be called while thread-locals are being torn down.
    let _ = EVENTS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every method forwards to the System allocator with the same arguments (after
// counting), so System's guarantees hold unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        bump();
        System.alloc(l)
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        bump();
        System.alloc_zeroed(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        bump();
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        bump();
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static A: Counting = Counting;

fn events() -> u64 {
    EVENTS.with(|c| c.get())
}

/// Runs the scenario's closed loop through `sim::sample` and returns the number of steps.
fn check_scenario(s: &Scenario) -> usize {
    let mut ctl = Box::new(Controller::new(&s.controller).expect("valid preset"));
    let mut plant = Plant::new(s.plant).expect("valid preset");
    let h = s.step;
    let n = s.steps();
    for k in 0..n {
        let t = k as f64 * h;
        let before = events();
        let out = sample(&mut plant, &mut ctl, &s.reference, t, h).expect("finite closed loop");
        let during = events() - before;
        assert_eq!(
            during, 0,
            "{}: the closed-loop sample at t = {t} (controller update and plant step) touched \
             the heap {during} times",
            s.name
        );
        assert!(out.after.attitude[0].is_finite());
    }
    n
}

#[test]
fn counter_sees_allocations() {
    // The instrument works: a Vec allocation is counted on this thread.
    let before = events();
    let v: Vec<u8> = Vec::with_capacity(16);
    drop(std::hint::black_box(v));
    assert!(events() - before >= 2);
}

#[test]
fn zero_heap_per_update_and_per_plant_step_on_every_preset() {
    let all = presets();
    assert!(!all.is_empty());
    let mut steps = 0;
    for s in &all {
        steps += check_scenario(s);
    }
    // Every preset runs its whole horizon (30 s at 1 kHz each).
    assert_eq!(steps, all.iter().map(Scenario::steps).sum::<usize>());
}

#[test]
fn zero_heap_with_substeps_and_a_split_step() {
    // Substeps > 1 and an onset inside a step (the step is split there) take other paths.
    let mut s = presets().remove(0);
    s.plant.substeps = 4;
    s.plant.fault_time = 0.0105;
    s.plant.com_offset_time = 0.0205;
    s.duration = 0.5;
    check_scenario(&s);
    let mut p = Plant::new(s.plant).expect("valid");
    let before = events();
    p.step(0.001, &Vec3::new(1.0, 2.0, 3.0)).expect("finite command");
    p.set_params(s.plant).expect("valid");
    assert_eq!(events() - before, 0, "set_params or a step allocated");
}

//! Figures of merit of a run: tracking error statistics, per-fault peaks, control effort,
//! constraint violations and saturation.

use crate::scenario::Scenario;
use crate::sim::Run;
use serde::Serialize;

/// Bound used for "the run stayed bounded": |γ − γc| < 1 rad and |ω| < 50 rad/s throughout.
pub const BOUNDED_ANGLE: f64 = 1.0;
pub const BOUNDED_RATE: f64 = 50.0;
/// Window after each fault in which the peak error is taken (s).
pub const FAULT_WINDOW: f64 = 3.0;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FaultPeak {
    pub event: String,
    pub time: f64,
    /// max |γᵢ − γcᵢ| over [time, time + 3 s] (rad).
    pub max_error: [f64; 3],
}

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Metrics {
    pub name: String,
    pub controller: String,
    /// After the transient (t ≥ transient), per axis (rad).
    pub rms_error: [f64; 3],
    pub iae: [f64; 3],
    pub max_error: [f64; 3],
    /// Over the whole run (rad).
    pub max_error_overall: [f64; 3],
    pub rms_error_overall: [f64; 3],
    pub iae_overall: [f64; 3],
    pub fault_peaks: Vec<FaultPeak>,
    /// ∫τᵢ² dt of the commanded moment (N²·m²·s).
    pub control_effort: [f64; 3],
    /// Time with some |γᵢ| above its boundary (s).
    pub time_outside_constraint: f64,
    /// Largest max_i(|γᵢ| − boundaryᵢ) (rad), 0 if never outside.
    pub largest_excursion: f64,
    /// Fraction of steps with some axis saturated.
    pub saturated_fraction: f64,
    pub bounded: bool,
    pub duration: f64,
    pub steps: usize,
}

pub fn compute(run: &Run, scenario: &Scenario) -> Metrics {
    let h = scenario.step;
    let t = run.col("time");
    let ang = [run.col("roll"), run.col("pitch"), run.col("yaw")];
    let rf = [run.col("roll_ref"), run.col("pitch_ref"), run.col("yaw_ref")];
    let rates = [run.col("p"), run.col("q"), run.col("r")];
    let cmd = [run.col("Mx_cmd"), run.col("My_cmd"), run.col("Mz_cmd")];
    let sat = [run.col("sat_x"), run.col("sat_y"), run.col("sat_z")];
    let n = run.len();
    let mut m = Metrics {
        name: run.name.clone(),
        controller: run.controller.clone(),
        rms_error: [0.0; 3],
        iae: [0.0; 3],
        max_error: [0.0; 3],
        max_error_overall: [0.0; 3],
        rms_error_overall: [0.0; 3],
        iae_overall: [0.0; 3],
        fault_peaks: Vec::new(),
        control_effort: [0.0; 3],
        time_outside_constraint: 0.0,
        largest_excursion: 0.0,
        saturated_fraction: 0.0,
        bounded: run.stopped_early.is_none() && n == scenario.steps(),
        duration: n as f64 * h,
        steps: n,
    };
    let p = &scenario.plant;
    let mut events: Vec<(String, f64)> =
        vec![("effectiveness".into(), p.fault_time), ("com_offset".into(), p.com_offset_time)];
    if p.stuck_moment.iter().any(|v| *v != 0.0) {
        events.push(("stuck".into(), p.stuck_time));
    }
    for (ev, ft) in &events {
        m.fault_peaks.push(FaultPeak { event: ev.clone(), time: *ft, max_error: [0.0; 3] });
    }
    let mut after = 0usize;
    let mut sq = [0.0; 3];
    let mut sq_all = [0.0; 3];
    let mut saturated = 0usize;
    for k in 0..n {
        let mut outside = 0.0f64;
        for i in 0..3 {
            let e = (ang[i][k] - rf[i][k]).abs();
            // A NaN counts as unbounded.
            let rate = rates[i][k].abs();
            if e.is_nan() || e >= BOUNDED_ANGLE || rate.is_nan() || rate >= BOUNDED_RATE {
                m.bounded = false;
            }
            m.max_error_overall[i] = m.max_error_overall[i].max(e);
            sq_all[i] += e * e;
            m.iae_overall[i] += e * h;
            if t[k] >= scenario.transient {
                m.max_error[i] = m.max_error[i].max(e);
                sq[i] += e * e;
                m.iae[i] += e * h;
            }
            for fp in m.fault_peaks.iter_mut() {
                if t[k] >= fp.time && t[k] <= fp.time + FAULT_WINDOW {
                    fp.max_error[i] = fp.max_error[i].max(e);
                }
            }
            m.control_effort[i] += cmd[i][k] * cmd[i][k] * h;
            outside = outside.max(ang[i][k].abs() - run.boundary[i]);
        }
        if t[k] >= scenario.transient {
            after += 1;
        }
        if outside > 0.0 {
            m.time_outside_constraint += h;
            m.largest_excursion = m.largest_excursion.max(outside);
        }
        if sat.iter().any(|s| s[k] > 0.5) {
            saturated += 1;
        }
    }
    for i in 0..3 {
        m.rms_error[i] = if after > 0 { (sq[i] / after as f64).sqrt() } else { 0.0 };
        m.rms_error_overall[i] = if n > 0 { (sq_all[i] / n as f64).sqrt() } else { 0.0 };
    }
    m.saturated_fraction = if n > 0 { saturated as f64 / n as f64 } else { 0.0 };
    m
}

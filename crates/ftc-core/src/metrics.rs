//! Figures of merit of a run: tracking error statistics, per-fault peaks, control effort,
//! constraint violations and saturation.

use crate::scenario::Scenario;
use crate::sim::{channel, Run, CHANNELS};
use serde::Serialize;

/// Bound used for "the run stayed bounded": |γ − γc| < 1 rad and |ω| < 50 rad/s throughout.
pub const BOUNDED_ANGLE: f64 = 1.0;
pub const BOUNDED_RATE: f64 = 50.0;
/// Window after each fault in which the peak error is taken (s).
pub const FAULT_WINDOW: f64 = 3.0;
/// Settling band as a fraction of the reference step (2 %).
pub const SETTLING_BAND: f64 = 0.02;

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
    /// Time at the limit: fraction of steps with axis i saturated.
    pub time_at_limit: [f64; 3],
    /// Normalised command variation Σₖ|τᵢ(k) − τᵢ(k−1)| / (limitᵢ · T), T the run's length
    /// and limitᵢ the plant's moment limit (1/s: full-range swings per second).
    pub command_variation: [f64; 3],
    /// 2 % settling after the last reference step of axis i: last time |γᵢ − γcᵢ| exceeds
    /// 2 % of the step, minus the step time (s); the rest of the run if it never settles
    /// (outside at the last sample); 0 without a step.
    pub settling_time: [f64; 3],
    pub bounded: bool,
    pub duration: f64,
    pub steps: usize,
}

/// The figures of a logged run.
pub fn compute(run: &Run, scenario: &Scenario) -> Metrics {
    let mut acc = Accumulator::new(&run.name, &run.controller, run.boundary, scenario);
    let mut row = [0.0; CHANNELS.len()];
    for k in 0..run.len() {
        for (v, col) in row.iter_mut().zip(run.data.iter()) {
            *v = col[k];
        }
        acc.push(&row);
    }
    acc.finish(run.stopped_early.is_some())
}

/// [`compute`] one row at a time (rows in `CHANNELS` order), so a loop that keeps no log
/// gets the same figures, bit for bit.
#[derive(Debug, Clone)]
pub struct Accumulator {
    m: Metrics,
    h: f64,
    transient: f64,
    steps: usize,
    boundary: [f64; 3],
    idx: [usize; 6],
    n: usize,
    after: usize,
    sq: [f64; 3],
    sq_all: [f64; 3],
    saturated: usize,
    limit: [f64; 3],
    axis_saturated: [usize; 3],
    /// Previous row's reference and command (None before the first row).
    last: Option<([f64; 3], [f64; 3])>,
    /// Per axis: time and size of the last reference step, last time outside its 2 % band.
    step: [Option<(f64, f64, f64)>; 3],
    outside_band_at_end: [bool; 3],
}

impl Accumulator {
    pub fn new(name: &str, controller: &str, boundary: [f64; 3], scenario: &Scenario) -> Self {
        let c = |n: &str| channel(n).unwrap_or(0);
        let p = &scenario.plant;
        let mut events: Vec<(String, f64)> =
            vec![("effectiveness".into(), p.fault_time), ("com_offset".into(), p.com_offset_time)];
        if p.stuck_moment.iter().any(|v| *v != 0.0) {
            events.push(("stuck".into(), p.stuck_time));
        }
        let fault_peaks = events
            .into_iter()
            .map(|(event, time)| FaultPeak { event, time, max_error: [0.0; 3] })
            .collect();
        Accumulator {
            m: Metrics {
                name: name.to_string(),
                controller: controller.to_string(),
                rms_error: [0.0; 3],
                iae: [0.0; 3],
                max_error: [0.0; 3],
                max_error_overall: [0.0; 3],
                rms_error_overall: [0.0; 3],
                iae_overall: [0.0; 3],
                fault_peaks,
                control_effort: [0.0; 3],
                time_outside_constraint: 0.0,
                largest_excursion: 0.0,
                saturated_fraction: 0.0,
                time_at_limit: [0.0; 3],
                command_variation: [0.0; 3],
                settling_time: [0.0; 3],
                bounded: true,
                duration: 0.0,
                steps: 0,
            },
            h: scenario.step,
            transient: scenario.transient,
            steps: scenario.steps(),
            boundary,
            idx: [c("time"), c("roll"), c("roll_ref"), c("p"), c("Mx_cmd"), c("sat_x")],
            n: 0,
            after: 0,
            sq: [0.0; 3],
            sq_all: [0.0; 3],
            saturated: 0,
            limit: scenario.plant.moment_limit,
            axis_saturated: [0; 3],
            last: None,
            step: [None; 3],
            outside_band_at_end: [false; 3],
        }
    }

    /// Add the row of one step.
    pub fn push(&mut self, row: &[f64]) {
        let [it, ia, ir, iw, ic, is] = self.idx;
        let (h, m) = (self.h, &mut self.m);
        let t = row[it];
        let mut outside = 0.0f64;
        for i in 0..3 {
            let e = (row[ia + i] - row[ir + i]).abs();
            // A NaN counts as unbounded.
            let rate = row[iw + i].abs();
            if e.is_nan() || e >= BOUNDED_ANGLE || rate.is_nan() || rate >= BOUNDED_RATE {
                m.bounded = false;
            }
            m.max_error_overall[i] = m.max_error_overall[i].max(e);
            self.sq_all[i] += e * e;
            m.iae_overall[i] += e * h;
            if t >= self.transient {
                m.max_error[i] = m.max_error[i].max(e);
                self.sq[i] += e * e;
                m.iae[i] += e * h;
            }
            for fp in m.fault_peaks.iter_mut() {
                if t >= fp.time && t <= fp.time + FAULT_WINDOW {
                    fp.max_error[i] = fp.max_error[i].max(e);
                }
            }
            let cmd = row[ic + i];
            m.control_effort[i] += cmd * cmd * h;
            outside = outside.max(row[ia + i].abs() - self.boundary[i]);
        }
        if t >= self.transient {
            self.after += 1;
        }
        if outside > 0.0 {
            m.time_outside_constraint += h;
            m.largest_excursion = m.largest_excursion.max(outside);
        }
        if (0..3).any(|i| row[is + i] > 0.5) {
            self.saturated += 1;
        }
        let reference = [row[ir], row[ir + 1], row[ir + 2]];
        let command = [row[ic], row[ic + 1], row[ic + 2]];
        for i in 0..3 {
            if row[is + i] > 0.5 {
                self.axis_saturated[i] += 1;
            }
            if let Some((r0, c0)) = self.last {
                m.command_variation[i] += (command[i] - c0[i]).abs();
                let jump = (reference[i] - r0[i]).abs();
                if jump > 0.0 {
                    self.step[i] = Some((t, jump, t));
                }
            }
            let e = (row[ia + i] - row[ir + i]).abs();
            let out = match &mut self.step[i] {
                // A NaN error counts as outside.
                Some((_, jump, last_out)) if e.is_nan() || e > SETTLING_BAND * *jump => {
                    *last_out = t;
                    true
                }
                _ => false,
            };
            self.outside_band_at_end[i] = out;
        }
        self.last = Some((reference, command));
        self.n += 1;
    }

    /// The figures; `stopped_early` if the loop ended before its horizon.
    pub fn finish(self, stopped_early: bool) -> Metrics {
        let (n, after) = (self.n, self.after);
        let mut m = self.m;
        m.bounded = m.bounded && !stopped_early && n == self.steps;
        m.duration = n as f64 * self.h;
        m.steps = n;
        for i in 0..3 {
            m.rms_error[i] = if after > 0 { (self.sq[i] / after as f64).sqrt() } else { 0.0 };
            m.rms_error_overall[i] = if n > 0 { (self.sq_all[i] / n as f64).sqrt() } else { 0.0 };
        }
        m.saturated_fraction = if n > 0 { self.saturated as f64 / n as f64 } else { 0.0 };
        let horizon = self.steps as f64 * self.h;
        for i in 0..3 {
            let span = self.limit[i] * m.duration;
            m.command_variation[i] = if span > 0.0 { m.command_variation[i] / span } else { 0.0 };
            m.time_at_limit[i] = if n > 0 { self.axis_saturated[i] as f64 / n as f64 } else { 0.0 };
            m.settling_time[i] = match self.step[i] {
                None => 0.0,
                Some((t0, _, _)) if self.outside_band_at_end[i] || !m.bounded => horizon - t0,
                Some((t0, _, last_out)) => last_out - t0,
            };
        }
        m
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Five samples, h = 0.1 s: a roll step of 0.5 rad at 0.2 s, roll error 0.5, 0.25, 0.005.
    fn run_and_scenario() -> (Run, Scenario) {
        let mut s = Scenario::from_json(r#"{"name":"m"}"#, "m").unwrap();
        s.step = 0.1;
        s.duration = 0.5;
        s.transient = 0.0;
        s.plant.moment_limit = [2.0, 4.0, 1.0];
        let mut data = vec![vec![0.0; 5]; CHANNELS.len()];
        let col = |n: &str| channel(n).unwrap();
        data[col("time")] = vec![0.0, 0.1, 0.2, 0.3, 0.4];
        data[col("roll_ref")] = vec![0.0, 0.0, 0.5, 0.5, 0.5];
        data[col("roll")] = vec![0.0, 0.0, 0.0, 0.25, 0.495];
        data[col("Mx_cmd")] = vec![0.0, 1.0, -1.0, 0.0, 0.0];
        data[col("My_cmd")] = vec![0.5; 5];
        data[col("sat_x")] = vec![0.0, 0.0, 1.0, 1.0, 0.0];
        let run = Run {
            name: "m".into(),
            controller: "ftc".into(),
            boundary: [10.0; 3],
            data,
            stopped_early: None,
        };
        (run, s)
    }

    #[test]
    fn time_at_limit_command_variation_and_settling_by_hand() {
        let (run, s) = run_and_scenario();
        let m = compute(&run, &s);
        // sat_x is set on 2 of 5 samples.
        assert_eq!(m.time_at_limit, [0.4, 0.0, 0.0]);
        // Σ|Δτx| = 1 + 2 + 1 + 0 = 4 over limit 2 N·m × T = 0.5 s; τy is constant.
        assert!((m.command_variation[0] - 4.0).abs() < 1e-12, "{:?}", m.command_variation);
        assert_eq!(m.command_variation[1], 0.0);
        // Outside the 2 % band (0.01 rad) at 0.2 and 0.3 s, inside at 0.4 s: 0.3 − 0.2.
        assert!((m.settling_time[0] - 0.1).abs() < 1e-12, "{:?}", m.settling_time);
        assert_eq!(m.settling_time[1], 0.0, "no pitch step");
    }

    #[test]
    fn settling_never_reached_is_the_rest_of_the_horizon() {
        let (mut run, s) = run_and_scenario();
        run.data[channel("roll").unwrap()][4] = 0.45;
        let m = compute(&run, &s);
        // Still outside at the last sample: horizon 0.5 s − step time 0.2 s.
        assert!((m.settling_time[0] - 0.3).abs() < 1e-12, "{:?}", m.settling_time);
        run.data[channel("roll").unwrap()][4] = f64::NAN;
        assert!((compute(&run, &s).settling_time[0] - 0.3).abs() < 1e-12);
    }
}

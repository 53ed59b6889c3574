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
    /// Per axis, fraction of steps with |τᵢ| ≥ u_max,ᵢ, the actuator limit of eq. (9)
    /// (the plant's `moment_limit`; at rotor level, the hover authority).
    pub at_limit_fraction: [f64; 3],
    /// Total variation Σₖ |τᵢ(tₖ) − τᵢ(tₖ₋₁)| of the commanded moment (N·m): large when the
    /// command chatters between its limits.
    pub command_variation: [f64; 3],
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
    at_limit: [usize; 3],
    last_cmd: Option<[f64; 3]>,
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
                at_limit_fraction: [0.0; 3],
                command_variation: [0.0; 3],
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
            limit: p.moment_limit,
            at_limit: [0; 3],
            last_cmd: None,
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
            if cmd.abs() >= self.limit[i] {
                self.at_limit[i] += 1;
            }
            if let Some(last) = self.last_cmd {
                m.command_variation[i] += (cmd - last[i]).abs();
            }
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
        self.last_cmd = Some([row[ic], row[ic + 1], row[ic + 2]]);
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
        for i in 0..3 {
            m.at_limit_fraction[i] = if n > 0 { self.at_limit[i] as f64 / n as f64 } else { 0.0 };
        }
        m
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A 4-sample run with a hand-written command; every other channel 0.
    fn run_with(commands: [[f64; 3]; 4]) -> Run {
        let mut data = vec![vec![0.0; 4]; CHANNELS.len()];
        let (t, c) = (channel("time").unwrap(), channel("Mx_cmd").unwrap());
        for (k, cmd) in commands.iter().enumerate() {
            data[t][k] = k as f64 * 0.001;
            for i in 0..3 {
                data[c + i][k] = cmd[i];
            }
        }
        Run {
            name: "hand".into(),
            controller: "ftc".into(),
            boundary: [1.0; 3],
            data,
            stopped_early: None,
        }
    }

    #[test]
    fn time_at_limit_and_total_variation_hand_computed() {
        let mut s = Scenario::from_json(r#"{"name":"hand"}"#, "hand").unwrap();
        s.plant.moment_limit = [10.0, 2.0, 5.0];
        // x: 10 and −10 reach |τ| ≥ 10 (2 of 4); TV = 10 + 20 + 10 = 40.
        // y: 1, 2, 3, 1 → 2 of 4 at |τ| ≥ 2; TV = 1 + 1 + 2 = 4.
        // z: constant 0 → 0 of 4; TV 0.
        let run = run_with([[0.0, 1.0, 0.0], [10.0, 2.0, 0.0], [-10.0, 3.0, 0.0], [0.0, 1.0, 0.0]]);
        let m = compute(&run, &s);
        assert_eq!(m.at_limit_fraction, [0.5, 0.5, 0.0]);
        assert_eq!(m.command_variation, [40.0, 4.0, 0.0]);
    }
}

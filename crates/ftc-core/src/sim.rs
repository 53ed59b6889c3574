//! The closed loop: controller sampled every `step`, plant integrated over the step with the
//! command held. Order per step k (t_k = k·h): read plant output and γc(t_k), update the
//! controller (first its saturation feedback: the plant's allocated moment of the last
//! command), log, integrate the plant over [t_k, t_k + h]. An FMU master that steps the
//! controller before the plant (Gauss–Seidel) reproduces this exactly.

use crate::controller::Controller;
use crate::error::{ParamError, UpdateError};
use crate::ftc::{constraint_boundary, FtcParams};
use crate::plant::{Plant, PlantOutput, StepError};
use crate::reference::ReferenceProfile;
use crate::scenario::Scenario;
use crate::types::{Measurement, Moments, Reference, Vec3};
use crate::ControllerParams;
use serde::Serialize;

/// What one closed-loop sample read and did.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// The plant's true attitude and rates at t.
    pub truth: Measurement,
    /// What its sensors reported at t, which the controller read ([`crate::sensor`]; the
    /// truth bit for bit with the sensors off).
    pub measurement: Measurement,
    /// γc(t) and its derivative.
    pub reference: Reference,
    /// The controller's command, held over [t, t + h].
    pub command: Moments,
    /// The plant's output at t + h (attitude, rates, applied moments, saturation).
    pub after: PlantOutput,
}

/// Why a closed-loop sample stopped; the failing part's state is untouched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SampleError {
    Controller(UpdateError),
    Plant(StepError),
}

/// One sample of the closed loop at t, in the order of the module doc: the plant's output
/// and γc(t) go to the controller, whose command drives the plant over [t, t + h]. Every
/// runner (the simulator, the benchmarks, the allocation test) steps through this.
#[inline]
pub fn sample(
    plant: &mut Plant,
    controller: &mut Controller,
    reference: &ReferenceProfile,
    t: f64,
    h: f64,
) -> Result<Sample, SampleError> {
    plant.set_time(t);
    let out = *plant.output();
    let truth = Measurement { attitude: out.attitude.into(), rates: out.rates.into() };
    let measurement = plant.measured();
    let reference = reference.at(t);
    // The saturation feedback is always wired, as a master connecting by name wires the FMUs;
    // the FTC reads it only with `hardened.saturation_feedback`.
    controller.set_allocated(Some(out.allocated.into())).map_err(SampleError::Controller)?;
    let command =
        controller.update(&measurement, &reference, h).map_err(SampleError::Controller)?;
    let after = *plant.step(h, &command.to_vec()).map_err(SampleError::Plant)?;
    Ok(Sample { truth, measurement, reference, command, after })
}

/// Logged channels, in CSV column order.
pub const CHANNELS: [&str; 47] = [
    "time",
    "roll",
    "pitch",
    "yaw",
    "roll_ref",
    "pitch_ref",
    "yaw_ref",
    "p",
    "q",
    "r", //
    "Mx_cmd",
    "My_cmd",
    "Mz_cmd",
    "Mx",
    "My",
    "Mz", //
    "chi_x",
    "chi_y",
    "chi_z",
    "N_x",
    "N_y",
    "N_z",
    "h_hat",
    "gamma_hat_x",
    "gamma_hat_y",
    "gamma_hat_z", //
    "constraint_measure",
    "dist_est_x",
    "dist_est_y",
    "dist_est_z",
    "sliding_x",
    "sliding_y",
    "sliding_z", //
    "sat_x",
    "sat_y",
    "sat_z",
    "kappa_hat_sum",
    "penalty_norm",
    // What the sensors reported (roll..r above are the truth the metrics judge).
    "roll_measured",
    "pitch_measured",
    "yaw_measured",
    "p_measured",
    "q_measured",
    "r_measured",
    // 1 where the hardened law's governor changed the reference at this sample.
    "reference_limited_x",
    "reference_limited_y",
    "reference_limited_z",
];

/// Index of a channel by name.
pub fn channel(name: &str) -> Option<usize> {
    CHANNELS.iter().position(|c| *c == name)
}

/// A logged run: one `Vec<f64>` per channel (struct of arrays, so the wasm shell can hand
/// out typed-array views without copying).
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    pub name: String,
    pub controller: String,
    /// The constraint boundary k_b √c_κ per axis used for the metrics (rad).
    pub boundary: [f64; 3],
    pub data: Vec<Vec<f64>>,
    /// Set when the loop stopped early (non-finite state or controller error).
    pub stopped_early: Option<String>,
}

impl Run {
    pub fn len(&self) -> usize {
        self.data[0].len()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    pub fn col(&self, name: &str) -> &[f64] {
        match channel(name) {
            Some(i) => &self.data[i],
            None => &[],
        }
    }

    /// A run of `scenario` read back from the CSV text [`Run::to_csv`] writes (or any CSV
    /// whose header is [`CHANNELS`] in order): so a log made elsewhere (an FMU co-simulation)
    /// is judged by the same [`crate::metrics::compute`]. Errors name the line and column.
    pub fn from_csv(
        scenario: &Scenario,
        text: &str,
        stopped_early: Option<String>,
    ) -> Result<Run, String> {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').map(str::trim).collect();
        if header != CHANNELS {
            return Err(format!(
                "CSV header: expected the {} channels of ftc_core::sim::CHANNELS in order \
                 ({}, …), got {} columns starting {:?}",
                CHANNELS.len(),
                CHANNELS[..3].join(","),
                header.len(),
                &header[..header.len().min(3)]
            ));
        }
        let mut data: Vec<Vec<f64>> = CHANNELS.iter().map(|_| Vec::new()).collect();
        for (k, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != CHANNELS.len() {
                let n = cells.len();
                return Err(format!("CSV line {}: {n} columns, expected {}", k + 2, data.len()));
            }
            for ((col, cell), name) in data.iter_mut().zip(cells).zip(CHANNELS) {
                let v = cell.trim().parse::<f64>().map_err(|e| {
                    format!("CSV line {}, column `{name}`: {cell:?} is not a number ({e})", k + 2)
                })?;
                col.push(v);
            }
        }
        Ok(Run::of(scenario, data, stopped_early))
    }

    /// A run of `scenario` holding `data` (one column per channel of [`CHANNELS`]): its name,
    /// controller and constraint boundary are the scenario's.
    pub fn of(scenario: &Scenario, data: Vec<Vec<f64>>, stopped_early: Option<String>) -> Run {
        Run {
            name: scenario.name.clone(),
            controller: scenario.controller.name().to_string(),
            boundary: boundary_for(&scenario.controller),
            data,
            stopped_early,
        }
    }

    /// CSV text with a header row; floats in shortest round-trip form.
    pub fn to_csv(&self) -> String {
        let mut s = String::with_capacity(self.len() * CHANNELS.len() * 12);
        s.push_str(&CHANNELS.join(","));
        s.push('\n');
        for k in 0..self.len() {
            for (i, col) in self.data.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                s.push_str(&format!("{}", col[k]));
            }
            s.push('\n');
        }
        s
    }
}

/// The boundary used for "time outside the constraint set": the FTC's own k_b√c_κ, or the
/// default FTC boundary for the baselines (so all are judged against the same set).
pub fn boundary_for(c: &ControllerParams) -> [f64; 3] {
    match c {
        ControllerParams::Ftc { params } => constraint_boundary(params),
        ControllerParams::SmcNdo { .. } | ControllerParams::Pid { .. } => {
            constraint_boundary(&FtcParams::default())
        }
    }
}

/// A stepping closed loop, for callers that advance it piecewise (the wasm demo).
pub struct ClosedLoop {
    pub scenario: Scenario,
    pub plant: Plant,
    pub controller: Controller,
    pub k: usize,
    pub run: Run,
    /// Append each step's row to `run.data` (false: `step` only returns it).
    pub log: bool,
}

impl ClosedLoop {
    pub fn new(scenario: &Scenario) -> Result<Self, ParamError> {
        Self::with_log(scenario, true)
    }

    /// A loop that logs (`new`) or only hands each row to the caller of `step` (campaigns,
    /// which keep streaming metrics and not the 38-channel log).
    pub fn with_log(scenario: &Scenario, log: bool) -> Result<Self, ParamError> {
        scenario.validate()?;
        let plant = Plant::new(scenario.plant)?;
        let controller = Controller::new(&scenario.controller)?;
        let n = if log { scenario.steps() } else { 0 };
        let data = (0..CHANNELS.len()).map(|_| Vec::with_capacity(n)).collect();
        Ok(ClosedLoop {
            log,
            plant,
            controller,
            k: 0,
            run: Run::of(scenario, data, None),
            scenario: scenario.clone(),
        })
    }

    pub fn finished(&self) -> bool {
        self.k >= self.scenario.steps() || self.run.stopped_early.is_some()
    }

    /// Take one step and return its row (CHANNELS order); on error the loop is stopped.
    pub fn step(&mut self) -> Option<[f64; CHANNELS.len()]> {
        if self.finished() {
            return None;
        }
        match self.one_step() {
            Ok(row) => Some(row),
            Err(msg) => {
                self.run.stopped_early = Some(msg);
                None
            }
        }
    }

    /// Advance up to `n` steps; returns how many were taken.
    pub fn advance(&mut self, n: usize) -> usize {
        let mut taken = 0;
        while taken < n && !self.finished() {
            if let Err(msg) = self.one_step() {
                self.run.stopped_early = Some(msg);
                break;
            }
            taken += 1;
        }
        taken
    }

    fn one_step(&mut self) -> Result<[f64; CHANNELS.len()], String> {
        let h = self.scenario.step;
        let t = self.k as f64 * h;
        let Sample { truth: meas, measurement, reference, command: tau, after } =
            sample(&mut self.plant, &mut self.controller, &self.scenario.reference, t, h).map_err(
                |e| match e {
                    SampleError::Controller(e) => format!("t = {t}: controller: {e}"),
                    SampleError::Plant(e) => format!("t = {t}: plant: {e}"),
                },
            )?;
        let mut row = [0.0f64; CHANNELS.len()];
        row[0] = t;
        row[1..4].copy_from_slice(&meas.attitude);
        row[4..7].copy_from_slice(&reference.attitude);
        row[7..10].copy_from_slice(&meas.rates);
        row[10..13].copy_from_slice(&tau.to_array());
        row[13..16].copy_from_slice(after.applied.as_slice());
        match &self.controller {
            Controller::Ftc(c) => {
                let s = c.status();
                row[16..19].copy_from_slice(&s.nussbaum_state);
                row[19..22].copy_from_slice(&s.nussbaum_gain);
                row[22] = s.bound_estimate;
                row[23..26].copy_from_slice(&s.gamma_hat);
                row[26] = s.constraint_measure;
                row[36] = s.kappa_hat.iter().sum();
                row[37] = Vec3::from(s.penalty).norm();
                for i in 0..3 {
                    row[44 + i] = f64::from(u8::from(s.reference_limited[i]));
                }
            }
            Controller::SmcNdo(c) => {
                let s = c.status();
                row[27..30].copy_from_slice(&s.disturbance_estimate);
                row[30..33].copy_from_slice(&s.sliding_variable);
            }
            Controller::Pid(c) => {
                // The moment the integrator holds against the disturbance, and ω − ω_sp:
                // the PID's counterparts of the observer estimate and the sliding variable.
                let s = c.status();
                for i in 0..3 {
                    row[27 + i] = -s.integrator[i];
                    row[30 + i] = -s.rate_error[i];
                }
            }
        }
        if let Controller::SmcNdo(_) | Controller::Pid(_) = self.controller {
            let kb = FtcParams::default().kb;
            row[26] = (0..3).map(|i| (meas.attitude[i] / kb[i]).powi(2)).sum();
        }
        for i in 0..3 {
            row[33 + i] = if after.saturated[i] { 1.0 } else { 0.0 };
        }
        row[38..41].copy_from_slice(&measurement.attitude);
        row[41..44].copy_from_slice(&measurement.rates);
        if self.log {
            for (col, v) in self.run.data.iter_mut().zip(row.iter()) {
                col.push(*v);
            }
        }
        self.k += 1;
        if !(after.attitude.iter().chain(after.rates.iter()).all(|v| v.is_finite())) {
            return Err(format!("t = {}: plant state is not finite", t + h));
        }
        Ok(row)
    }
}

/// Run a scenario to the end.
pub fn simulate(scenario: &Scenario) -> Result<Run, ParamError> {
    let mut cl = ClosedLoop::new(scenario)?;
    cl.advance(usize::MAX);
    Ok(cl.run)
}

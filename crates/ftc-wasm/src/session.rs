//! The shell proper, in plain Rust so it is tested on the host: a [`ClosedLoop`] plus the
//! translation of JSON and "now" into the core's parameter structs. No formula lives here;
//! every change goes through the core's `set_params`, which validates it.

use ftc_core::controller::{Controller, ControllerParams};
use ftc_core::ftc::{constraint_boundary, FtcParams};
use ftc_core::metrics::compute;
use ftc_core::pid::PidParams;
use ftc_core::plant::PlantParams;
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{boundary_for, channel, ClosedLoop, CHANNELS};
use ftc_core::smc_ndo::SmcNdoParams;

/// A scenario being run step by step, with live parameter and fault changes.
pub struct Session {
    cl: ClosedLoop,
}

/// Which axis a fault button names: 0 = roll/x, 1 = pitch/y, 2 = yaw/z.
fn axis_index(axis: u32) -> Result<usize, String> {
    match axis {
        0..=2 => Ok(axis as usize),
        _ => Err(format!("axis {axis} is not allowed: use 0 (roll), 1 (pitch) or 2 (yaw)")),
    }
}

/// Which rotor a fault names: 0–3 for rotors 1–4 (PX4 quad-X order, `ftc_core::rotor`).
fn rotor_index(rotor: u32) -> Result<usize, String> {
    match rotor {
        0..=3 => Ok(rotor as usize),
        _ => Err(format!("rotor {rotor} is not allowed: use 0, 1, 2 or 3 (rotors 1 to 4)")),
    }
}

fn finite(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} = {v} is not a finite number"))
    }
}

impl std::fmt::Debug for Session {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Session")
            .field("scenario", &self.cl.scenario.name)
            .field("k", &self.cl.k)
            .finish()
    }
}

impl Session {
    /// From a scenario file's text (same format as the CLI's).
    pub fn from_json(text: &str) -> Result<Self, String> {
        let s = Scenario::from_json(text, "scenario").map_err(|e| e.to_string())?;
        Self::from_scenario(&s)
    }

    /// From a single preset name (not a group).
    pub fn from_preset(name: &str) -> Result<Self, String> {
        let mut v = resolve_preset(name).map_err(|e| e.to_string())?;
        if v.len() != 1 {
            return Err(format!(
                "`{name}` is a group of {} presets; pick one of its members",
                v.len()
            ));
        }
        let s = v.remove(0);
        Self::from_scenario(&s)
    }

    pub fn from_scenario(s: &Scenario) -> Result<Self, String> {
        ClosedLoop::new(s).map(|cl| Session { cl }).map_err(|e| format!("{}: {e}", s.name))
    }

    pub fn closed_loop(&self) -> &ClosedLoop {
        &self.cl
    }

    /// Advance up to `n` controller samples; returns how many were taken.
    pub fn step(&mut self, n: usize) -> usize {
        self.cl.advance(n)
    }

    pub fn finished(&self) -> bool {
        self.cl.finished()
    }
    /// Logged samples so far.
    pub fn len(&self) -> usize {
        self.cl.run.len()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Samples in the whole horizon.
    pub fn total_steps(&self) -> usize {
        self.cl.scenario.steps()
    }
    /// The time of the next sample t_k = k·h (s): where an injected fault begins.
    pub fn now(&self) -> f64 {
        self.cl.k as f64 * self.cl.scenario.step
    }
    pub fn stopped_early(&self) -> Option<String> {
        self.cl.run.stopped_early.clone()
    }
    pub fn controller_kind(&self) -> &'static str {
        self.cl.scenario.controller.name()
    }
    /// The constraint boundary used by the metrics, per axis (rad).
    pub fn boundary(&self) -> [f64; 3] {
        self.cl.run.boundary
    }

    /// Index of a channel in [`CHANNELS`], or an error naming the known ones.
    pub fn channel_index(name: &str) -> Result<usize, String> {
        channel(name)
            .ok_or_else(|| format!("unknown channel `{name}`; channels: {}", CHANNELS.join(", ")))
    }

    /// The logged samples of one channel (borrowed: the wasm shell hands out a view).
    pub fn channel(&self, index: usize) -> Result<&[f64], String> {
        self.cl
            .run
            .data
            .get(index)
            .map(Vec::as_slice)
            .ok_or_else(|| format!("channel index {index} is out of range 0..{}", CHANNELS.len()))
    }

    /// The scenario as it now stands (live changes included), as a scenario file.
    pub fn scenario_json(&self) -> String {
        self.cl.scenario.to_json()
    }

    /// Figures of merit of the run so far (`ftc_core::metrics`), as JSON.
    pub fn metrics_json(&self) -> Result<String, String> {
        serde_json::to_string(&compute(&self.cl.run, &self.cl.scenario)).map_err(|e| e.to_string())
    }

    /// The run so far as CSV (the CLI's format).
    pub fn csv(&self) -> String {
        self.cl.run.to_csv()
    }

    pub fn plant_params_json(&self) -> String {
        serde_json::to_string(self.cl.plant.params()).unwrap_or_default()
    }

    /// Replace the plant parameters live (state and clock kept).
    pub fn set_plant_params_json(&mut self, text: &str) -> Result<(), String> {
        let p: PlantParams =
            serde_json::from_str(text).map_err(|e| format!("plant parameters: {e}"))?;
        self.set_plant_params(p)
    }

    pub fn set_plant_params(&mut self, p: PlantParams) -> Result<(), String> {
        self.cl.plant.set_params(p).map_err(|e| e.to_string())?;
        self.cl.scenario.plant = p;
        Ok(())
    }

    /// The running controller's parameters (FtcParams, SmcNdoParams or PidParams) as JSON.
    pub fn controller_params_json(&self) -> String {
        let r = match &self.cl.controller {
            Controller::Ftc(c) => serde_json::to_string(c.params()),
            Controller::SmcNdo(c) => serde_json::to_string(c.params()),
            Controller::Pid(c) => serde_json::to_string(c.params()),
        };
        r.unwrap_or_default()
    }

    /// Replace the running controller's parameters live (adaptive states kept).
    pub fn set_controller_params_json(&mut self, text: &str) -> Result<(), String> {
        match &mut self.cl.controller {
            Controller::Ftc(c) => {
                let p: FtcParams =
                    serde_json::from_str(text).map_err(|e| format!("FTC parameters: {e}"))?;
                c.set_params(p).map_err(|e| e.to_string())?;
                self.cl.scenario.controller = ControllerParams::Ftc { params: p };
                // The set the metrics judge against follows k_b and c_κ.
                self.cl.run.boundary = constraint_boundary(&p);
            }
            Controller::SmcNdo(c) => {
                let p: SmcNdoParams =
                    serde_json::from_str(text).map_err(|e| format!("SMC+NDO parameters: {e}"))?;
                c.set_params(p).map_err(|e| e.to_string())?;
                self.cl.scenario.controller = ControllerParams::SmcNdo { params: p };
            }
            Controller::Pid(c) => {
                let p: PidParams =
                    serde_json::from_str(text).map_err(|e| format!("PID parameters: {e}"))?;
                c.set_params(p).map_err(|e| e.to_string())?;
                self.cl.scenario.controller = ControllerParams::Pid { params: p };
            }
        }
        Ok(())
    }

    /// Replace the running controller now by a new one of `json` (a scenario file's
    /// `controller`: `{"type": "ftc", "params": {...}}` or `{"type": "smc_ndo", ...}`). The new
    /// controller starts from its own initial states at the current time; the plant, the
    /// clock and the log are kept.
    pub fn set_controller_json(&mut self, text: &str) -> Result<(), String> {
        let c: ControllerParams =
            serde_json::from_str(text).map_err(|e| format!("controller: {e}"))?;
        let mut s = self.cl.scenario.clone();
        s.controller = c;
        s.validate_at().map_err(|(path, e)| format!("controller: `{path}`: {e}"))?;
        self.cl.controller = Controller::new(&c).map_err(|e| format!("controller: {e}"))?;
        self.cl.scenario.controller = c;
        self.cl.run.controller = c.name().to_string();
        self.cl.run.boundary = boundary_for(&c);
        Ok(())
    }

    /// The running controller as a scenario file's `controller` (JSON).
    pub fn controller_json(&self) -> String {
        serde_json::to_string(&self.cl.scenario.controller).unwrap_or_default()
    }

    /// Rotor-level plant: each rotor's thrust eᵢ k_f ϖᵢ² after the last step (N).
    pub fn rotor_thrusts(&self) -> [f64; 4] {
        self.cl.plant.output().rotor_thrust
    }

    /// Rotor-level plant: each rotor's speed ϖᵢ after the last step (rad/s).
    pub fn rotor_speeds(&self) -> [f64; 4] {
        self.cl.plant.rotor_speeds()
    }

    /// Rotor-level plant: each rotor's largest thrust now, eᵢ k_f ϖ²_max (N), with the loss
    /// of effectiveness eᵢ in force at the current time (1 before its onset).
    pub fn rotor_thrust_limits(&self) -> [f64; 4] {
        let r = &self.cl.plant.params().rotors;
        let now = self.now();
        let full = r.thrust_coefficient * r.speed_max * r.speed_max;
        core::array::from_fn(|i| {
            if now >= r.effectiveness_time[i] {
                r.effectiveness[i] * full
            } else {
                full
            }
        })
    }

    /// The rotor that is stuck now: 1–4, or 0 for none.
    pub fn stuck_rotor(&self) -> u32 {
        let r = &self.cl.plant.params().rotors;
        if r.stuck_rotor > 0 && self.now() >= r.stuck_time {
            r.stuck_rotor
        } else {
            0
        }
    }

    fn rotor_level(&self) -> Result<(), String> {
        if self.cl.plant.params().rotor_level {
            Ok(())
        } else {
            Err("rotor faults need a rotor-level plant (an airframe of the vehicle family); \
                 the paper's plant takes per-axis faults"
                .into())
        }
    }

    /// Rotor `rotor` (0–3) keeps `remaining` ∈ [0, 1] of its thrust and torque from now on
    /// (0: the rotor is lost). The other rotors keep their own faults and onsets.
    pub fn inject_rotor_effectiveness(&mut self, rotor: u32, remaining: f64) -> Result<(), String> {
        self.rotor_level()?;
        let i = rotor_index(rotor)?;
        let remaining = finite("remaining rotor effectiveness", remaining)?;
        let mut p = *self.cl.plant.params();
        p.rotors.effectiveness[i] = remaining;
        p.rotors.effectiveness_time[i] = self.now();
        self.set_plant_params(p)
    }

    /// Rotor `rotor` (0–3) sticks at its present speed from now on. One rotor can be stuck at
    /// a time (the plant's model): a rotor stuck before is released.
    pub fn inject_rotor_stuck(&mut self, rotor: u32) -> Result<(), String> {
        self.rotor_level()?;
        let i = rotor_index(rotor)?;
        let mut p = *self.cl.plant.params();
        p.rotors.stuck_rotor = i as u32 + 1;
        p.rotors.stuck_time = self.now();
        self.set_plant_params(p)
    }

    /// Loss of effectiveness on one axis from now on: lᵢ = `remaining` ∈ [0, 1]. The other
    /// axes keep the effectiveness in force now (a scheduled fault that has not begun yet is
    /// replaced, since the plant has one onset time).
    pub fn inject_effectiveness(&mut self, axis: u32, remaining: f64) -> Result<(), String> {
        let i = axis_index(axis)?;
        let remaining = finite("remaining effectiveness", remaining)?;
        let now = self.now();
        let mut p = *self.cl.plant.params();
        let mut eff = if now >= p.fault_time { p.effectiveness } else { [1.0; 3] };
        eff[i] = remaining;
        p.effectiveness = eff;
        p.fault_time = now;
        self.set_plant_params(p)
    }

    /// A stuck (bias) moment ūᵢ (N·m) on one axis from now on; the other axes keep what is in
    /// force.
    pub fn inject_stuck(&mut self, axis: u32, moment: f64) -> Result<(), String> {
        let i = axis_index(axis)?;
        let moment = finite("stuck moment", moment)?;
        let now = self.now();
        let mut p = *self.cl.plant.params();
        let mut m = if now >= p.stuck_time { p.stuck_moment } else { [0.0; 3] };
        m[i] = moment;
        p.stuck_moment = m;
        p.stuck_time = now;
        self.set_plant_params(p)
    }

    /// The centre of mass moves to ρ̄ = [dx, dy, dz] (m) now.
    pub fn inject_com_shift(&mut self, dx: f64, dy: f64, dz: f64) -> Result<(), String> {
        let off = [finite("dx", dx)?, finite("dy", dy)?, finite("dz", dz)?];
        let mut p = *self.cl.plant.params();
        p.com_offset = off;
        p.com_offset_time = self.now();
        self.set_plant_params(p)
    }
}

#[cfg(test)]
#[path = "session_tests.rs"]
mod tests;

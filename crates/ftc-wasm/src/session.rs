//! The shell proper, in plain Rust so it is tested on the host: a [`ClosedLoop`] plus the
//! translation of JSON and "now" into the core's parameter structs. No formula lives here;
//! every change goes through the core's `set_params`, which validates it.

use ftc_core::controller::{Controller, ControllerParams};
use ftc_core::ftc::{constraint_boundary, FtcParams};
use ftc_core::metrics::compute;
use ftc_core::pid::PidParams;
use ftc_core::plant::PlantParams;
use ftc_core::scenario::{presets, resolve_preset, Scenario};
use ftc_core::sim::{channel, ClosedLoop, CHANNELS};
use ftc_core::smc_ndo::SmcNdoParams;
use serde_json::{json, Value};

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

/// Every single-run preset: name, description, controller kind, as a JSON array.
pub fn presets_json() -> String {
    let v: Vec<Value> = presets()
        .iter()
        .map(|s| {
            json!({
                "name": s.name,
                "description": s.description,
                "controller": s.controller.name(),
            })
        })
        .collect();
    Value::Array(v).to_string()
}

/// One preset as a scenario file.
pub fn preset_scenario_json(name: &str) -> Result<String, String> {
    let mut v = resolve_preset(name).map_err(|e| e.to_string())?;
    if v.len() != 1 {
        return Err(format!("`{name}` is a group of {} presets; pick one of its members", v.len()));
    }
    Ok(v.remove(0).to_json())
}

/// The channel names in storage order, as a JSON array.
pub fn channels_json() -> String {
    Value::from(CHANNELS.to_vec()).to_string()
}

/// k_b √c_κ for a set of FTC parameters given as JSON.
pub fn boundary_for_json(text: &str) -> Result<[f64; 3], String> {
    let p: FtcParams = serde_json::from_str(text).map_err(|e| format!("FTC parameters: {e}"))?;
    p.validate().map_err(|e| e.to_string())?;
    Ok(constraint_boundary(&p))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]
mod tests {
    use super::*;
    use ftc_core::sim::simulate;

    #[test]
    fn stepping_in_pieces_equals_the_core_simulator() {
        let s = resolve_preset("paper-case1-dx-m4cm").unwrap().remove(0);
        let s = Scenario { duration: 2.0, ..s };
        let whole = simulate(&s).unwrap();
        let mut sess = Session::from_scenario(&s).unwrap();
        let mut total = 0;
        for n in [1, 7, 333, 10_000] {
            total += sess.step(n);
        }
        assert_eq!(total, 2000);
        assert!(sess.finished());
        assert_eq!(sess.step(5), 0);
        for i in 0..CHANNELS.len() {
            assert_eq!(
                sess.channel(i).unwrap(),
                whole.data[i].as_slice(),
                "channel {}",
                CHANNELS[i]
            );
        }
    }

    #[test]
    fn bad_input_gives_errors_naming_the_problem() {
        assert!(Session::from_preset("no-such").unwrap_err().contains("unknown preset"));
        assert!(Session::from_preset("paper-case1").unwrap_err().contains("group"));
        assert!(Session::from_json("{").is_err());
        let e = Session::from_json(r#"{"name":"x","step":-1}"#).unwrap_err();
        assert!(e.contains("step"), "{e}");
        let mut s = Session::from_preset("paper-case2-smc-ndo").unwrap();
        assert!(s.inject_effectiveness(3, 0.5).unwrap_err().contains("axis 3"));
        assert!(s.inject_effectiveness(0, 1.5).unwrap_err().contains("effectiveness[0]"));
        assert!(s.inject_stuck(0, f64::NAN).unwrap_err().contains("not a finite"));
        assert!(s.set_controller_params_json(r#"{"k1":[1,1,1]}"#).unwrap_err().contains("k1"));
        assert!(Session::channel_index("nope").unwrap_err().contains("roll"));
        assert!(s.channel(99).is_err());
        assert!(s.set_plant_params_json(r#"{"mass":-1}"#).unwrap_err().contains("mass"));
    }

    #[test]
    fn effectiveness_fault_applies_from_now_and_keeps_other_axes() {
        let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        s.step(6000); // past the scheduled fault at 5 s
        s.inject_effectiveness(1, 0.4).unwrap();
        let p: PlantParams = serde_json::from_str(&s.plant_params_json()).unwrap();
        assert_eq!(p.effectiveness, [0.8, 0.4, 0.8]);
        assert_eq!(p.fault_time, 6.0);
        let sc = Scenario::from_json(&s.scenario_json(), "x").unwrap();
        assert_eq!(sc.plant.effectiveness, [0.8, 0.4, 0.8]);
        // Before the scheduled onset, the other axes are still healthy.
        let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        s.step(1000);
        s.inject_effectiveness(0, 0.4).unwrap();
        let p: PlantParams = serde_json::from_str(&s.plant_params_json()).unwrap();
        assert_eq!(p.effectiveness, [0.4, 1.0, 1.0]);
    }

    #[test]
    fn injected_fault_changes_the_applied_moment_and_trajectory() {
        let mut a = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        let mut b = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        a.step(7000);
        b.step(7000);
        b.inject_effectiveness(0, 0.4).unwrap();
        a.step(10);
        b.step(10);
        let mx = Session::channel_index("Mx").unwrap();
        let cmd = Session::channel_index("Mx_cmd").unwrap();
        let k = 7005;
        // Applied = l·sat(τ): the ratio is 0.4 after injection (no stuck moment here).
        let (ba, bc) = (b.channel(mx).unwrap()[k], b.channel(cmd).unwrap()[k]);
        assert!((ba - 0.4 * bc.clamp(-10.0, 10.0)).abs() < 1e-12, "{ba} {bc}");
        a.step(3000);
        b.step(3000);
        let roll = Session::channel_index("roll").unwrap();
        assert_ne!(a.channel(roll).unwrap()[9000], b.channel(roll).unwrap()[9000]);
    }

    #[test]
    fn stuck_and_com_shift_take_effect_now() {
        let mut s = Session::from_preset("paper-case2-smc-ndo").unwrap();
        s.step(2500);
        s.inject_stuck(2, 1.5).unwrap();
        s.inject_com_shift(0.0, 0.02, 0.0).unwrap();
        let p = *s.closed_loop().plant.params();
        assert_eq!((p.stuck_moment, p.stuck_time), ([0.0, 0.0, 1.5], 2.5));
        assert_eq!((p.com_offset, p.com_offset_time), ([0.0, 0.02, 0.0], 2.5));
        s.step(1);
        // Applied z moment = sat(τz) + ū (no loss-of-effectiveness before 5 s).
        let mz = s.channel(Session::channel_index("Mz").unwrap()).unwrap()[2500];
        let cz = s.channel(Session::channel_index("Mz_cmd").unwrap()).unwrap()[2500];
        assert!((mz - (cz.clamp(-10.0, 10.0) + 1.5)).abs() < 1e-12);
    }

    #[test]
    fn gain_change_takes_effect_and_moves_the_boundary() {
        let mut s = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        let mut base = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        s.step(3000);
        base.step(3000);
        let mut p: FtcParams = serde_json::from_str(&s.controller_params_json()).unwrap();
        p.k1 = [3.0; 3];
        p.kb = [0.3; 3];
        s.set_controller_params_json(&serde_json::to_string(&p).unwrap()).unwrap();
        assert_eq!(s.boundary(), constraint_boundary(&p));
        s.step(1);
        base.step(1);
        let c = Session::channel_index("Mx_cmd").unwrap();
        assert_ne!(s.channel(c).unwrap()[3000], base.channel(c).unwrap()[3000]);
        assert_eq!(s.channel(c).unwrap()[2999], base.channel(c).unwrap()[2999]);
        let m: Value = serde_json::from_str(&s.metrics_json().unwrap()).unwrap();
        assert_eq!(m["steps"], 3001);
    }

    #[test]
    fn preset_listing_and_boundary() {
        let v: Value = serde_json::from_str(&presets_json()).unwrap();
        assert!(v.as_array().unwrap().iter().any(|p| p["name"] == "paper-case2-unconstrained"));
        let sc = preset_scenario_json("paper-case1-dx-p3cm").unwrap();
        assert!(Scenario::from_json(&sc, "x").is_ok());
        assert!(preset_scenario_json("paper-case2").is_err());
        let b = boundary_for_json(r#"{"kb":[0.5,0.5,0.5],"c_kappa":[0.25,0.25,0.25]}"#).unwrap();
        assert_eq!(b, [0.25; 3]);
        assert!(boundary_for_json(r#"{"kb":[0,1,1]}"#).is_err());
        let ch: Vec<String> = serde_json::from_str(&channels_json()).unwrap();
        assert_eq!(ch.len(), CHANNELS.len());
    }
}

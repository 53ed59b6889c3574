//! The shell proper, in plain Rust so it is tested on the host: a [`ClosedLoop`] plus the
//! translation of JSON and "now" into the core's parameter structs. No formula lives here;
//! every change goes through the core's `set_params`, which validates it.

use ftc_core::airframe::Airframe;
use ftc_core::controller::{Controller, ControllerParams};
use ftc_core::ftc::{constraint_boundary, FtcParams, Law};
use ftc_core::metrics::compute;
use ftc_core::pid::PidParams;
use ftc_core::plant::PlantParams;
use ftc_core::registry::{Access, FTC};
use ftc_core::scenario::{hardened_for, pid_for, presets, resolve_preset, Scenario};
use ftc_core::sim::{boundary_for, channel, ClosedLoop, CHANNELS};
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

/// The law a controller runs: `paper` or `hardened` for the FTC, else the controller kind.
pub fn law_of(c: &ControllerParams) -> &'static str {
    match c {
        ControllerParams::Ftc { params } => match params.law {
            Law::Paper => "paper",
            Law::Hardened => "hardened",
        },
        other => other.name(),
    }
}

/// The airframe a preset flies: `family-<id>-…` names one; the others fly the paper's plant.
pub fn airframe_of(s: &Scenario) -> &'static str {
    Airframe::ALL
        .into_iter()
        .find(|a| s.plant.rotor_level && s.name.starts_with(&format!("family-{}-", a.id())))
        .map_or("paper", |a| a.id())
}

/// Every single-run preset: name, description, controller kind, law and airframe, as JSON.
pub fn presets_json() -> String {
    let v: Vec<Value> = presets()
        .iter()
        .map(|s| {
            json!({
                "name": s.name,
                "description": s.description,
                "controller": s.controller.name(),
                "law": law_of(&s.controller),
                "airframe": airframe_of(s),
            })
        })
        .collect();
    Value::Array(v).to_string()
}

/// The PID baseline's entry in the law selector.
const PID_LAW: &str = "PX4-style cascaded PID baseline, eqs. (P1)–(P5): attitude P, rate PID \
                       with anti-windup, default gains on the airframe's J* and moment limit";

/// The laws a user can pick for the main run: the FTC's `law` choices of the registry, each
/// with its description, then the core's PID baseline, as a JSON array
/// `[{id, description, controller}]`.
pub fn laws_json() -> String {
    let mut v = Vec::new();
    for e in FTC.iter() {
        if let (Access::Choice { ty, .. }, "law") = (&e.access, e.spec.name) {
            for (id, description) in ty.items {
                v.push(json!({"id": id, "description": description, "controller": "ftc"}));
            }
        }
    }
    v.push(json!({"id": "pid", "description": PID_LAW, "controller": "pid"}));
    Value::Array(v).to_string()
}

/// The controller of `law` for a plant (JSON of `PlantParams`), as a scenario file's
/// `controller`: `paper` is the paper's law with its gains; `hardened` and `pid` are the
/// core's laws for that plant (`scenario::hardened_for`, `scenario::pid_for`: J*, moment
/// limit and, on a rotor-level plant, what its motors and allocation give).
pub fn law_controller_json(law: &str, plant_json: &str) -> Result<String, String> {
    let p: PlantParams =
        serde_json::from_str(plant_json).map_err(|e| format!("plant parameters: {e}"))?;
    let c = match law {
        "paper" => ControllerParams::Ftc { params: FtcParams::default() },
        "hardened" => ControllerParams::Ftc { params: hardened_for(&p) },
        "pid" => ControllerParams::Pid { params: pid_for(&p) },
        other => {
            let v: Vec<Value> = serde_json::from_str(&laws_json()).unwrap_or_default();
            let ids: Vec<String> = v.iter().map(|l| l["id"].to_string()).collect();
            return Err(format!("unknown law `{other}`; allowed: {}", ids.join(", ")));
        }
    };
    serde_json::to_string(&c).map_err(|e| e.to_string())
}

/// The four airframes of the vehicle family with their published parameters, the values
/// derived from them (hover thrust, rotor thrust limit, moment authority) and a source
/// line, as a JSON array.
pub fn airframes_json() -> String {
    let v: Vec<Value> = Airframe::ALL
        .iter()
        .map(|a| {
            let r = a.rotors();
            let auth = a.moment_authority();
            json!({
                "id": a.id(),
                "source": a.source(),
                "mass": a.mass(),
                "inertia": a.inertia(),
                "rotors": r,
                "hover_thrust": a.hover_thrust(),
                "rotor_thrust_max": r.thrust_coefficient * r.speed_max * r.speed_max,
                "moment_authority": [auth[0], auth[1], auth[2]],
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

    #[test]
    fn law_controller_is_the_cores_and_switches_live() {
        let hardened = resolve_preset("hardened-case1-dx-m4cm").unwrap().remove(0);
        let paper = resolve_preset("paper-case1-dx-m4cm").unwrap().remove(0);
        let plant = serde_json::to_string(&paper.plant).unwrap();
        let c: ControllerParams =
            serde_json::from_str(&law_controller_json("hardened", &plant).unwrap()).unwrap();
        assert_eq!(c, hardened.controller);
        let c: ControllerParams =
            serde_json::from_str(&law_controller_json("paper", &plant).unwrap()).unwrap();
        assert_eq!(c, paper.controller);
        let e = law_controller_json("pd", &plant).unwrap_err();
        assert!(e.contains("unknown law `pd`") && e.contains("hardened"), "{e}");
        let laws: Vec<Value> = serde_json::from_str(&laws_json()).unwrap();
        assert_eq!(
            laws.iter().map(|l| l["id"].as_str().unwrap()).collect::<Vec<_>>(),
            ["paper", "hardened", "pid"]
        );
        let pid = resolve_preset("pid-case1-dx-m4cm").unwrap().remove(0);
        let c: ControllerParams =
            serde_json::from_str(&law_controller_json("pid", &plant).unwrap()).unwrap();
        assert_eq!(c, pid.controller);
        // On an airframe of the family, the law its presets fly: the motor lag and the
        // allocation limit included, and the PID on its J* and authority.
        for a in Airframe::ALL {
            let fam = resolve_preset(&format!("family-{}-nominal", a.id())).unwrap().remove(0);
            let plant = serde_json::to_string(&fam.plant).unwrap();
            let c: ControllerParams =
                serde_json::from_str(&law_controller_json("hardened", &plant).unwrap()).unwrap();
            assert_eq!(c, fam.controller, "{}", a.id());
            let c: ControllerParams =
                serde_json::from_str(&law_controller_json("pid", &plant).unwrap()).unwrap();
            assert_eq!(c.name(), "pid");
            let ControllerParams::Pid { params } = c else { continue };
            assert_eq!(
                (params.inertia, params.moment_limit),
                (a.inertia(), fam.plant.moment_limit)
            );
        }
        // Switched at sample 3000: the command differs from there on, not before.
        let mut a = Session::from_scenario(&paper).unwrap();
        let mut b = Session::from_scenario(&paper).unwrap();
        a.step(3000);
        b.step(3000);
        b.set_controller_json(&serde_json::to_string(&hardened.controller).unwrap()).unwrap();
        assert_eq!(law_of(&b.closed_loop().scenario.controller), "hardened");
        a.step(2);
        b.step(2);
        let c = Session::channel_index("Mx_cmd").unwrap();
        assert_eq!(a.channel(c).unwrap()[2999], b.channel(c).unwrap()[2999]);
        assert_ne!(a.channel(c).unwrap()[3000], b.channel(c).unwrap()[3000]);
        let e = b.set_controller_json(r#"{"type":"ftc","params":{"k1":[-1,1,1]}}"#).unwrap_err();
        assert!(e.contains("k1"), "{e}");
        assert!(b.set_controller_json(r#"{"type":"lqr"}"#).unwrap_err().contains("controller"));
    }

    #[test]
    fn rotor_faults_act_from_now_on_one_rotor() {
        let mut s = Session::from_preset("family-small-nominal").unwrap();
        s.step(3000);
        let full = s.rotor_thrust_limits();
        assert!(full.iter().all(|t| *t == full[0] && *t > 0.0));
        let before = s.rotor_thrusts();
        assert!(before.iter().all(|t| *t > 0.0 && *t < full[0]), "{before:?}");
        s.inject_rotor_effectiveness(1, 0.3).unwrap();
        let lim = s.rotor_thrust_limits();
        assert_eq!(lim, [full[0], 0.3 * full[1], full[2], full[3]]);
        let p = *s.closed_loop().plant.params();
        assert_eq!(p.rotors.effectiveness_time[1], 3.0);
        s.step(200);
        assert!(s.rotor_thrusts()[1] <= lim[1] * (1.0 + 1e-12));
        assert_eq!(s.stuck_rotor(), 0);
        s.inject_rotor_stuck(3).unwrap();
        assert_eq!(s.stuck_rotor(), 4);
        s.inject_rotor_effectiveness(0, 0.0).unwrap();
        assert_eq!(s.rotor_thrust_limits()[0], 0.0);
        assert!(s.inject_rotor_effectiveness(4, 0.5).unwrap_err().contains("rotor 4"));
        assert!(s.inject_rotor_effectiveness(0, 1.5).unwrap_err().contains("effectiveness[0]"));
        let mut paper = Session::from_preset("paper-case1-dx-m4cm").unwrap();
        assert!(paper.inject_rotor_stuck(0).unwrap_err().contains("rotor-level"));
        let v: Vec<Value> = serde_json::from_str(&presets_json()).unwrap();
        let find = |n: &str| v.iter().find(|p| p["name"] == n).unwrap().clone();
        assert_eq!(find("family-iris-rotor30")["airframe"], "iris");
        assert_eq!(find("family-iris-rotor30")["law"], "hardened");
        assert_eq!(find("paper-case2-smc-ndo")["law"], "smc_ndo");
        assert_eq!(find("tuned-case1-dx-m1cm")["airframe"], "paper");
        let a: Vec<Value> = serde_json::from_str(&airframes_json()).unwrap();
        assert_eq!(a.len(), 4);
        assert_eq!(a[0]["id"], "crazyflie");
        assert!((a[0]["mass"].as_f64().unwrap() - 0.027).abs() < 1e-15);
    }
}

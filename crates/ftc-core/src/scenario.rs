//! Scenario files (serde_json) and the built-in presets.

use crate::airframe::Airframe;
use crate::airframe_file::{AirframeError, AirframeSpec};
use crate::controller::ControllerParams;
use crate::error::{ParamError, Range};
use crate::ftc::FtcParams;
use crate::pid::PidParams;
use crate::plant::PlantParams;
use crate::reference::{ReferenceProfile, Signal, StepList};
use crate::smc_ndo::SmcNdoParams;
use serde::{Deserialize, Serialize};
use std::fmt;

/// One closed-loop experiment: plant, controller, reference, horizon and step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Horizon (s).
    #[serde(default = "default_duration")]
    pub duration: f64,
    /// Controller sample time = communication step (s).
    #[serde(default = "default_step")]
    pub step: f64,
    /// Metrics ignore t < transient (s).
    #[serde(default = "default_transient")]
    pub transient: f64,
    #[serde(default)]
    pub plant: PlantParams,
    #[serde(default)]
    pub controller: ControllerParams,
    #[serde(default)]
    pub reference: ReferenceProfile,
}

fn default_duration() -> f64 {
    30.0
}
fn default_step() -> f64 {
    0.001
}
fn default_transient() -> f64 {
    2.0
}

/// Why a scenario could not be loaded.
#[derive(Debug)]
pub enum ScenarioError {
    /// Malformed JSON or unknown/mistyped field; `path` is the JSON path of the field.
    Parse {
        source: String,
        path: String,
        message: String,
    },
    /// A value outside its registry range; `path` is its JSON path
    /// (`controller.params.kb[1]`).
    Param {
        source: String,
        path: String,
        error: ParamError,
    },
    /// No such preset.
    UnknownPreset {
        name: String,
    },
    Io {
        source: String,
        message: String,
    },
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioError::Parse { source, path, message } => {
                write!(f, "{source}: field `{path}`: {message}")
            }
            ScenarioError::Param { source, path, error } => {
                write!(f, "{source}: field `{path}`: {error}")
            }
            ScenarioError::UnknownPreset { name } => {
                write!(f, "unknown preset `{name}`; known presets: {}", preset_names().join(", "))
            }
            ScenarioError::Io { source, message } => write!(f, "{source}: {message}"),
        }
    }
}

impl std::error::Error for ScenarioError {}

impl Scenario {
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_at().map_err(|(_, e)| e)
    }

    /// [`Scenario::validate`], with the JSON path of the parameter the error names.
    pub fn validate_at(&self) -> Result<(), (String, ParamError)> {
        let at = |prefix: &'static str| move |e: ParamError| (format!("{prefix}{}", e.name), e);
        self.validate_top().map_err(at(""))?;
        self.plant.validate().map_err(at("plant."))?;
        self.controller.validate().map_err(at("controller.params."))?;
        // Reference errors already name `reference.<axis>`.
        self.reference.validate().map_err(at(""))
    }

    fn validate_top(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::SCENARIO, self)?;
        if self.step > self.duration {
            return Err(ParamError {
                name: "step",
                value: self.step,
                allowed: Range::left_open(0.0, self.duration),
                reason: "step must not exceed duration",
            });
        }
        if let ControllerParams::Ftc { params } = &self.controller {
            // The critic's delay line and the metrics assume one update per step.
            if params.sample_time != self.step {
                return Err(ParamError {
                    name: "controller.params.sample_time",
                    value: params.sample_time,
                    allowed: Range::closed(self.step, self.step),
                    reason: "the controller's `sample_time` must equal the scenario's `step`",
                });
            }
        }
        Ok(())
    }

    /// Parse and validate a scenario; `source` names the file in messages. A top-level
    /// `"airframe": "file.json"` (relative to the scenario file) sets the plant from that
    /// airframe file ([`AirframeSpec::plant_params`]) and the controller's nominal inertia
    /// and moment limits from it; the file's own `plant` and `controller.params` fields
    /// override those.
    pub fn from_json(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let parse_error = |e: serde_path_to_error::Error<serde_json::Error>| ScenarioError::Parse {
            source: source.to_string(),
            path: e.path().to_string(),
            message: e.inner().to_string(),
        };
        let s: Scenario = match with_airframe(text, source)? {
            Some(value) => serde_path_to_error::deserialize(value).map_err(parse_error)?,
            None => {
                let de = &mut serde_json::Deserializer::from_str(text);
                serde_path_to_error::deserialize(de).map_err(parse_error)?
            }
        };
        s.validate_at().map_err(|(path, error)| ScenarioError::Param {
            source: source.to_string(),
            path,
            error,
        })?;
        Ok(s)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Number of controller samples in the horizon.
    pub fn steps(&self) -> usize {
        crate::math::round(self.duration / self.step) as usize
    }
}

/// The scenario text as a JSON value with its `airframe` applied (None: no airframe named).
fn with_airframe(text: &str, source: &str) -> Result<Option<serde_json::Value>, ScenarioError> {
    use serde_json::{json, Value};
    let parse = |path: &str, message: String| ScenarioError::Parse {
        source: source.to_string(),
        path: path.to_string(),
        message,
    };
    // Only an object with an `airframe` key takes this path; anything else is left to the
    // typed parse, which names the error.
    let Ok(Value::Object(mut top)) = serde_json::from_str::<Value>(text) else { return Ok(None) };
    let Some(name) = top.remove("airframe") else { return Ok(None) };
    let Value::String(name) = name else {
        return Err(parse("airframe", "expected the path of an airframe file".into()));
    };
    let dir =
        std::path::Path::new(source).parent().filter(|_| std::path::Path::new(source).is_file());
    let path = match dir {
        Some(d) if std::path::Path::new(&name).is_relative() => d.join(&name),
        _ => std::path::PathBuf::from(&name),
    };
    let file_text = std::fs::read_to_string(&path)
        .map_err(|e| parse("airframe", format!("{}: {e}", path.display())))?;
    let spec = AirframeSpec::from_json(&file_text)
        .and_then(|a| a.plant_params().map(|p| (a, p)))
        .map_err(|e| parse("airframe", format!("{}: {e}", path.display())));
    let (_, plant) = spec?;
    let mut base_plant = serde_json::to_value(plant).unwrap_or(Value::Null);
    if let Some(user) = top.remove("plant") {
        merge(&mut base_plant, user);
    }
    top.insert("plant".into(), base_plant);
    let controller = top.remove("controller").unwrap_or_else(|| json!({"type": "ftc"}));
    // What describes the vehicle, from the same functions the presets use; the user's
    // `params` go on top (for the FTC the law too: the paper's unless they pick another).
    let limits = match controller.get("type").and_then(Value::as_str) {
        Some("ftc") => serde_json::to_value(FtcParams {
            law: FtcParams::default().law,
            ..hardened_for(&plant)
        })
        .unwrap_or(Value::Null),
        Some("smc_ndo") => {
            json!({"inertia": plant.inertia, "inertia_products": plant.inertia_products})
        }
        Some("pid") => serde_json::to_value(pid_for(&plant)).unwrap_or(Value::Null),
        _ => Value::Null,
    };
    let mut controller = controller;
    if let (Value::Object(c), Value::Object(_)) = (&mut controller, &limits) {
        let mut params = limits;
        if let Some(user) = c.remove("params") {
            merge(&mut params, user);
        }
        c.insert("params".into(), params);
    }
    top.insert("controller".into(), controller);
    Ok(Some(Value::Object(top)))
}

/// `over` written onto `base`, objects merged key by key.
fn merge(base: &mut serde_json::Value, over: serde_json::Value) {
    use serde_json::Value;
    match (base, over) {
        (Value::Object(b), Value::Object(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(slot) => merge(slot, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (b, o) => *b = o,
    }
}

/// The four Case 1 CoM offsets along x (m) and their preset suffixes.
pub const CASE1_OFFSETS: [(f64, &str); 4] =
    [(-0.04, "dx-m4cm"), (-0.01, "dx-m1cm"), (0.03, "dx-p3cm"), (0.045, "dx-p4.5cm")];

/// Case 2's CoM offset (m): the largest of Case 1 (the paper only says "similar conditions").
pub const CASE2_OFFSET: f64 = 0.045;

fn base(name: String, description: String, dx: f64, controller: ControllerParams) -> Scenario {
    Scenario {
        name,
        description,
        duration: 30.0,
        step: 0.001,
        transient: 2.0,
        plant: PlantParams { com_offset: [dx, 0.0, 0.0], ..PlantParams::default() },
        controller,
        reference: ReferenceProfile::paper(),
    }
}

fn ftc(p: FtcParams) -> ControllerParams {
    ControllerParams::Ftc { params: p }
}
fn smc(p: SmcNdoParams) -> ControllerParams {
    ControllerParams::SmcNdo { params: p }
}

/// Every single-run preset, in a stable order.
pub fn presets() -> Vec<Scenario> {
    let mut v = Vec::new();
    for (gains, tag) in [("paper", "paper's gains"), ("tuned", "our tuned gains")] {
        let (f, s) = if gains == "paper" {
            (FtcParams::default(), SmcNdoParams::default())
        } else {
            (FtcParams::tuned(), SmcNdoParams::tuned())
        };
        for (dx, suffix) in CASE1_OFFSETS {
            v.push(base(
                format!("{gains}-case1-{suffix}"),
                format!("Case 1, FTC ({tag}), CoM offset Δx = {} cm at 10 s", dx * 100.0),
                dx,
                ftc(f),
            ));
        }
        for (dx, suffix) in CASE1_OFFSETS {
            v.push(base(
                format!("{gains}-case1-smc-ndo-{suffix}"),
                format!("Case 1, SMC+NDO ({tag}), CoM offset Δx = {} cm at 10 s", dx * 100.0),
                dx,
                smc(s),
            ));
        }
        v.push(base(
            format!("{gains}-case2-constrained"),
            format!("Case 2, FTC with the state constraint ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            ftc(f),
        ));
        v.push(base(
            format!("{gains}-case2-unconstrained"),
            format!("Case 2, FTC without the state constraint ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            ftc(FtcParams { constraint_enabled: false, ..f }),
        ));
        v.push(base(
            format!("{gains}-case2-smc-ndo"),
            format!("Case 2, SMC+NDO baseline ({tag}), Δx = 4.5 cm"),
            CASE2_OFFSET,
            smc(s),
        ));
    }
    let plant = PlantParams::default();
    let h = hardened_for(&plant);
    for (dx, suffix) in CASE1_OFFSETS {
        v.push(base(
            format!("hardened-case1-{suffix}"),
            format!("Case 1, hardened FTC, CoM offset Δx = {} cm at 10 s", dx * 100.0),
            dx,
            ftc(h),
        ));
    }
    v.push(base(
        "hardened-case2-constrained".into(),
        "Case 2, hardened FTC with the state constraint, Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        ftc(h),
    ));
    v.push(base(
        "hardened-case2-unconstrained".into(),
        "Case 2, hardened FTC without the state constraint, Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        ftc(FtcParams { constraint_enabled: false, ..h }),
    ));
    let pid = ControllerParams::Pid { params: pid_for(&plant) };
    for (dx, suffix) in CASE1_OFFSETS {
        v.push(base(
            format!("pid-case1-{suffix}"),
            format!(
                "Case 1, PX4-style PID (default gains), CoM offset Δx = {} cm at 10 s",
                dx * 100.0
            ),
            dx,
            pid,
        ));
    }
    v.push(base(
        "pid-case2".into(),
        "Case 2, PX4-style PID (default gains), Δx = 4.5 cm".into(),
        CASE2_OFFSET,
        pid,
    ));
    v.extend(family_presets());
    v
}

/// Scenario suffixes of the vehicle-family presets `family-<airframe>-<scenario>`.
pub const FAMILY_SCENARIOS: [&str; 5] = ["nominal", "rotor30", "rotor50", "com-shift", "roll-step"];

/// Disturbance amplitude as a fraction of the hover moment authority, on every airframe.
/// The paper's 2.5–5.5 N·m do not fit even `lee` at rotor level: its yaw authority at hover
/// is 4 c_τf (m g/4) ≈ 0.035 N·m, so d₃ = 5.5 N·m would be 160 times what the rotors can hold.
pub const FAMILY_DISTURBANCE_FRACTION: f64 = 0.1;

/// Horizon of the family presets (s): the paper's profile up to its second switch and 2 s
/// after it.
pub const FAMILY_DURATION: f64 = 10.0;

/// One fixed seed per airframe for the rotor-fault time and rotor.
fn family_seed(a: Airframe) -> u64 {
    match a {
        Airframe::Crazyflie => 0x0c4a_f11e,
        Airframe::Small => 0x5a11_0001,
        Airframe::Iris => 0x1415_0002,
        Airframe::Lee => 0x1ee0_0003,
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): one pseudo-random draw from a seed.
fn splitmix64(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The pseudo-random rotor fault of an airframe: rotor index 0–3 and onset time in
/// [3, 7) s (after the 2 s transient, before the 8 s reference switch ends the window).
pub fn family_rotor_fault(a: Airframe) -> (usize, f64) {
    rotor_fault_from(family_seed(a))
}

/// The rotor fault drawn from `seed`: rotor 0–3, onset in [3, 7) s (ms resolution).
fn rotor_fault_from(seed: u64) -> (usize, f64) {
    let r = splitmix64(seed);
    let rotor = (r & 3) as usize;
    let u = (r >> 11) as f64 / (1u64 << 53) as f64;
    (rotor, 3.0 + crate::math::round(4000.0 * u) / 1000.0)
}

/// The disturbance of an airframe's family presets: the paper's frequencies and phases,
/// amplitudes [`FAMILY_DISTURBANCE_FRACTION`] of the hover moment authority per axis.
pub fn family_disturbance(a: Airframe) -> crate::disturbance::Disturbance {
    let m = a.moment_authority();
    family_disturbance_for([m[0], m[1], m[2]])
}

/// [`family_disturbance`] for a hover moment authority `m` (N·m).
pub fn family_disturbance_for(m: [f64; 3]) -> crate::disturbance::Disturbance {
    use crate::disturbance::Disturbance;
    let f = FAMILY_DISTURBANCE_FRACTION;
    Disturbance { amplitude: [f * m[0], f * m[1], f * m[2]], scale: 1.0, ..Disturbance::default() }
}

/// CoM shift of an airframe (m, along x): the paper's Case 2 offset scaled by arm length.
pub fn family_com_shift(a: Airframe) -> f64 {
    CASE2_OFFSET * a.rotors().arm_length / Airframe::Lee.rotors().arm_length
}

fn roll_step_reference() -> ReferenceProfile {
    // One point always fits in a StepList (MAX_STEPS ≥ 1).
    let roll = match StepList::from_slice(&[(1.0, 0.087)]) {
        Some(steps) => Signal::Steps { initial: 0.0, steps },
        None => Signal::Constant { value: 0.0 },
    };
    ReferenceProfile {
        roll,
        pitch: Signal::Constant { value: 0.0 },
        yaw: Signal::Constant { value: 0.0 },
    }
}

/// The checked-in file of a family airframe (`examples/airframes/<id>.json`).
pub fn family_airframe_json(a: Airframe) -> &'static str {
    match a {
        Airframe::Crazyflie => include_str!("../../../examples/airframes/crazyflie.json"),
        Airframe::Small => include_str!("../../../examples/airframes/small.json"),
        Airframe::Iris => include_str!("../../../examples/airframes/iris.json"),
        Airframe::Lee => include_str!("../../../examples/airframes/lee.json"),
    }
}

/// A family airframe's plant, from its file.
fn family_airframe(a: Airframe) -> Result<PlantParams, AirframeError> {
    AirframeSpec::from_json(family_airframe_json(a))?.plant_params()
}

/// The hardened law for a plant: gains from its nominal inertia J*, its moment limit, and on
/// a rotor-level plant the motor time constant and the allocation-shaped limit (the law the
/// family presets fly; on the paper's plant, the `hardened-*` presets' law).
pub fn hardened_for(plant: &PlantParams) -> FtcParams {
    let mut p = FtcParams::hardened(plant.inertia, plant.moment_limit);
    if plant.rotor_level {
        // The rate loop's bandwidth is capped by the motor lag; the rotors' authority is
        // shared between the axes, so the limit is the allocation's (roll/pitch first).
        p.actuator_time_constant = plant.rotors.time_constant;
        p.hardened.allocation_limit = true;
    }
    p
}

/// The PID baseline for a plant: the default gains ([`PidParams::default`]) with its J* and
/// moment limit, as a scenario naming an airframe file gets it.
pub fn pid_for(plant: &PlantParams) -> PidParams {
    PidParams {
        inertia: plant.inertia,
        inertia_products: plant.inertia_products,
        moment_limit: plant.moment_limit,
        ..PidParams::default()
    }
}

/// The vehicle family: each airframe's rotor-level plant (from its file under
/// `examples/airframes/`) flown by the hardened law with the airframe's inertia and hover
/// moment authority as its nominal values and limits.
fn family_presets() -> Vec<Scenario> {
    let mut v = Vec::new();
    for a in Airframe::ALL {
        // A checked-in file that does not load leaves its presets out (tests/family.rs
        // counts them).
        let Ok(airframe_plant) = family_airframe(a) else { continue };
        v.extend(presets_for(a.id(), airframe_plant, family_rotor_fault(a), family_com_shift(a)));
    }
    v
}

/// The five family scenarios ([`FAMILY_SCENARIOS`], named `family-<name>-<scenario>`) for
/// any airframe file: the family recipe applied to the file's plant. The rotor fault is a
/// seeded draw from the name (rotor 0–3, onset in [3, 7) s), the CoM shift Case 2's offset
/// scaled by the file's arm length over `lee`'s.
pub fn airframe_presets(spec: &AirframeSpec) -> Result<Vec<Scenario>, AirframeError> {
    let plant = spec.plant_params()?;
    let dx = CASE2_OFFSET * plant.rotors.arm_length / Airframe::Lee.rotors().arm_length;
    // FNV-1a of the name: a fixed, platform-independent seed for the fault draw.
    let seed = spec.name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    Ok(presets_for(&spec.name, plant, rotor_fault_from(seed), dx))
}

/// The family recipe: the hardened law for the airframe's plant ([`hardened_for`]: its
/// inertia, hover authority and motor time constant); disturbance
/// [`FAMILY_DISTURBANCE_FRACTION`] of the hover authority.
fn presets_for(
    id: &str,
    airframe_plant: PlantParams,
    (rotor, t): (usize, f64),
    dx: f64,
) -> Vec<Scenario> {
    let mut v = Vec::new();
    let c = ftc(hardened_for(&airframe_plant));
    let d = family_disturbance_for(airframe_plant.moment_limit);
    let plant = PlantParams { disturbance: d, ..airframe_plant };
    let dist = format!(
        "disturbance {:.3e}, {:.3e}, {:.3e} N·m",
        d.amplitude[0] * d.scale,
        d.amplitude[1] * d.scale,
        d.amplitude[2] * d.scale
    );
    let mk = |scenario: &str, description: String, plant: PlantParams| Scenario {
        name: format!("family-{id}-{scenario}"),
        description,
        duration: FAMILY_DURATION,
        step: 0.001,
        transient: 2.0,
        plant,
        controller: c,
        reference: ReferenceProfile::paper(),
    };
    v.push(mk("nominal", format!("{id}, hardened FTC, rotor-level, no fault, {dist}"), plant));
    for loss in [30u32, 50] {
        let mut p = plant;
        p.rotors.effectiveness[rotor] = 1.0 - f64::from(loss) / 100.0;
        p.rotors.effectiveness_time[rotor] = t;
        v.push(mk(
            &format!("rotor{loss}"),
            format!(
                "{id}, hardened FTC, rotor {} loses {loss} % of its thrust at {t} s \
                 (seeded draw), {dist}",
                rotor + 1
            ),
            p,
        ));
    }
    v.push(mk(
        "com-shift",
        format!(
            "{id}, hardened FTC, CoM shift Δx = {:.2} mm at 5 s (Case 2's 4.5 cm × arm / \
             lee's arm), {dist}",
            dx * 1000.0
        ),
        PlantParams { com_offset: [dx, 0.0, 0.0], com_offset_time: 5.0, ..plant },
    ));
    let mut s = mk(
        "roll-step",
        format!("{id}, hardened FTC, 0.087 rad roll step at 1 s, no fault, no disturbance"),
        PlantParams { initial_attitude: [0.0; 3], ..airframe_plant },
    );
    s.duration = 4.0;
    s.reference = roll_step_reference();
    v.push(s);
    v
}

/// Named groups of presets (`paper-case1` is the four offsets).
pub fn preset_groups() -> Vec<(&'static str, Vec<String>)> {
    let mut g = Vec::new();
    for gains in ["paper", "tuned"] {
        let case1: Vec<String> =
            CASE1_OFFSETS.iter().map(|(_, s)| format!("{gains}-case1-{s}")).collect();
        let case1s: Vec<String> =
            CASE1_OFFSETS.iter().map(|(_, s)| format!("{gains}-case1-smc-ndo-{s}")).collect();
        let case2 = vec![
            format!("{gains}-case2-constrained"),
            format!("{gains}-case2-unconstrained"),
            format!("{gains}-case2-smc-ndo"),
        ];
        let (n1, n1s, n2): (&'static str, &'static str, &'static str) = if gains == "paper" {
            ("paper-case1", "paper-case1-smc-ndo", "paper-case2")
        } else {
            ("tuned-case1", "tuned-case1-smc-ndo", "tuned-case2")
        };
        g.push((n1, case1));
        g.push((n1s, case1s));
        g.push((n2, case2));
    }
    g.push((
        "hardened-case1",
        CASE1_OFFSETS.iter().map(|(_, s)| format!("hardened-case1-{s}")).collect(),
    ));
    g.push((
        "hardened-case2",
        vec!["hardened-case2-constrained".into(), "hardened-case2-unconstrained".into()],
    ));
    g.push(("pid-case1", CASE1_OFFSETS.iter().map(|(_, s)| format!("pid-case1-{s}")).collect()));
    let mut all = Vec::new();
    for a in Airframe::ALL {
        let names: Vec<String> =
            FAMILY_SCENARIOS.iter().map(|s| format!("family-{}-{s}", a.id())).collect();
        all.extend(names.iter().cloned());
        let group: &'static str = match a {
            Airframe::Crazyflie => "family-crazyflie",
            Airframe::Small => "family-small",
            Airframe::Iris => "family-iris",
            Airframe::Lee => "family-lee",
        };
        g.push((group, names));
    }
    g.push(("family", all));
    g
}

/// Names of all presets and groups.
pub fn preset_names() -> Vec<String> {
    let mut n: Vec<String> = preset_groups().into_iter().map(|(g, _)| g.to_string()).collect();
    n.extend(presets().into_iter().map(|s| s.name));
    n
}

/// Resolve a preset or group name to its scenarios.
pub fn resolve_preset(name: &str) -> Result<Vec<Scenario>, ScenarioError> {
    let all = presets();
    if let Some((_, members)) = preset_groups().into_iter().find(|(g, _)| *g == name) {
        return Ok(members
            .iter()
            .filter_map(|m| all.iter().find(|s| &s.name == m).cloned())
            .collect());
    }
    all.into_iter()
        .find(|s| s.name == name)
        .map(|s| vec![s])
        .ok_or_else(|| ScenarioError::UnknownPreset { name: name.to_string() })
}

/// A preset name, or a path to a JSON scenario file.
pub fn load(spec: &str) -> Result<Vec<Scenario>, ScenarioError> {
    let path = std::path::Path::new(spec);
    if spec.ends_with(".json") || path.exists() {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ScenarioError::Io { source: spec.to_string(), message: e.to_string() })?;
        return Scenario::from_json(&text, spec).map(|s| vec![s]);
    }
    resolve_preset(spec)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn presets_validate_and_round_trip() {
        for s in presets() {
            s.validate().unwrap();
            let back = Scenario::from_json(&s.to_json(), "mem").unwrap();
            assert_eq!(back, s);
        }
        assert_eq!(resolve_preset("paper-case1").unwrap().len(), 4);
        assert_eq!(resolve_preset("paper-case2").unwrap().len(), 3);
    }

    #[test]
    fn unknown_field_is_named_with_its_path() {
        let e = Scenario::from_json(r#"{"name":"x","plant":{"mass":1.0,"masss":2.0}}"#, "bad.json")
            .unwrap_err();
        let m = e.to_string();
        assert!(m.contains("bad.json") && m.contains("plant") && m.contains("masss"), "{m}");
    }

    #[test]
    fn out_of_range_value_is_named() {
        let e = Scenario::from_json(
            r#"{"name":"x","controller":{"type":"ftc","params":{"discount":1.5}}}"#,
            "f.json",
        )
        .unwrap_err();
        let m = e.to_string();
        assert!(m.contains("discount") && m.contains("1.5") && m.contains("(0, 1)"), "{m}");
    }

    #[test]
    fn out_of_range_error_names_the_json_path_and_the_registry_range() {
        let e = Scenario::from_json(
            r#"{"name":"x","plant":{"disturbance":{"amplitude":[1,-2,1]}}}"#,
            "d.json",
        )
        .unwrap_err();
        let want = crate::registry::find(&crate::registry::PLANT, "disturbance.amplitude")
            .unwrap()
            .spec
            .range;
        let m = e.to_string();
        assert!(m.starts_with("d.json: field `plant.disturbance.amplitude[1]`: "), "{m}");
        assert!(m.contains(&format!("= -2 is not allowed: allowed range {want}")), "{m}");
        let e = Scenario::from_json(
            r#"{"name":"x","controller":{"type":"smc_ndo","params":{"surface_slope":[1,1,0]}}}"#,
            "s.json",
        )
        .unwrap_err();
        assert!(e.to_string().contains("field `controller.params.surface_slope[2]`"), "{e}");
        let e = Scenario::from_json(r#"{"name":"x","transient":-1}"#, "t.json").unwrap_err();
        assert!(e.to_string().contains("field `transient`"), "{e}");
    }

    #[test]
    fn sample_time_different_from_step_is_refused_naming_both() {
        let text = r#"{"name":"x","step":0.002,"controller":{"type":"ftc","params":{}}}"#;
        let m = Scenario::from_json(text, "st.json").unwrap_err().to_string();
        assert!(m.contains("sample_time") && m.contains("`step`") && m.contains("0.002"), "{m}");
        let text = r#"{"name":"x","step":0.002,"controller":{"type":"ftc",
            "params":{"sample_time":0.002}}}"#;
        assert!(Scenario::from_json(text, "st.json").is_ok());
        // The baseline has no sample time of its own.
        let text = r#"{"name":"x","step":0.002,"controller":{"type":"smc_ndo"}}"#;
        assert!(Scenario::from_json(text, "st.json").is_ok());
    }

    #[test]
    fn ablation_switches_parse_from_json() {
        let text = r#"{"name":"x","controller":{"type":"ftc","params":{"ablation":
            {"no_actor":true,"fixed_gain":2.5}}}}"#;
        let s = Scenario::from_json(text, "a.json").unwrap();
        let ControllerParams::Ftc { params } = s.controller else { panic!("not ftc") };
        assert!(params.ablation.no_actor && !params.ablation.no_gamma_in_actor);
        assert_eq!(params.ablation.fixed_gain, 2.5);
        let text = r#"{"name":"x","controller":{"type":"ftc","params":{"ablation":
            {"no_actorr":true}}}}"#;
        let m = Scenario::from_json(text, "a.json").unwrap_err().to_string();
        assert!(m.contains("no_actorr") && m.contains("no_gamma_in_actor"), "{m}");
    }

    #[test]
    fn the_law_for_a_plant_is_the_presets_law() {
        let paper = PlantParams::default();
        assert_eq!(pid_for(&paper), PidParams::default());
        assert_eq!(hardened_for(&paper), FtcParams::hardened(paper.inertia, paper.moment_limit));
        let iris = Airframe::Iris.plant_params();
        let h = hardened_for(&iris);
        assert_eq!(h.actuator_time_constant, iris.rotors.time_constant);
        assert!(h.actuator_time_constant > 0.0 && h.hardened.allocation_limit);
        assert_eq!((h.nominal_inertia, h.moment_limit), (iris.inertia, iris.moment_limit));
        let p = pid_for(&iris);
        assert_eq!((p.inertia, p.moment_limit), (iris.inertia, iris.moment_limit));
        assert_eq!(p.rate_p, PidParams::default().rate_p);
    }

    #[test]
    fn pid_controller_parses_with_defaults_and_names_bad_fields() {
        let s =
            Scenario::from_json(r#"{"name":"p","controller":{"type":"pid"}}"#, "p.json").unwrap();
        assert_eq!(s.controller, ControllerParams::Pid { params: crate::PidParams::default() });
        assert_eq!(s.controller.name(), "pid");
        let text = r#"{"name":"p","controller":{"type":"pid","params":{"rate_p":[40,-1,40]}}}"#;
        let m = Scenario::from_json(text, "p.json").unwrap_err().to_string();
        assert!(
            m.contains("field `controller.params.rate_p[1]`") && m.contains("(0, 100000]"),
            "{m}"
        );
        let text = r#"{"name":"p","controller":{"type":"pid","params":{"rate_pp":1}}}"#;
        let m = Scenario::from_json(text, "p.json").unwrap_err().to_string();
        assert!(m.contains("rate_pp") && m.contains("controller"), "{m}");
    }

    #[test]
    fn minimal_file_gets_paper_defaults() {
        let s = Scenario::from_json(r#"{"name":"min"}"#, "m.json").unwrap();
        assert_eq!(s.plant, PlantParams::default());
        assert_eq!(s.duration, 30.0);
    }
}

//! The catalogue the page lists: presets, laws, airframes and channels as JSON, and the
//! controller a law gets on a given plant (the core's own per-plant defaults).

use ftc_core::airframe::Airframe;
use ftc_core::controller::ControllerParams;
use ftc_core::ftc::{constraint_boundary, FtcParams, Law};
use ftc_core::plant::PlantParams;
use ftc_core::registry::{Access, FTC};
use ftc_core::scenario::{hardened_for, pid_for, presets, resolve_preset, Scenario};
use ftc_core::sim::CHANNELS;
use serde_json::{json, Value};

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

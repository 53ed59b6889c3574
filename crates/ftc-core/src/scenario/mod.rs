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

mod family;
mod presets;

pub use family::{
    airframe_presets, family_airframe_json, family_com_shift, family_disturbance,
    family_disturbance_for, family_rotor_fault, hardened_for, pid_for, FAMILY_DISTURBANCE_FRACTION,
    FAMILY_DURATION, FAMILY_SCENARIOS,
};
pub use presets::{
    preset_groups, preset_names, presets, resolve_preset, CASE1_OFFSETS, CASE2_OFFSET,
};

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
mod tests;

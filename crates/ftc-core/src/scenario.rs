//! Scenario files (serde_json) and the built-in presets.

use crate::controller::ControllerParams;
use crate::error::{ParamError, Range};
use crate::ftc::FtcParams;
use crate::plant::PlantParams;
use crate::reference::ReferenceProfile;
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

    /// Parse and validate a scenario; `source` names the file in messages.
    pub fn from_json(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let s: Scenario =
            serde_path_to_error::deserialize(de).map_err(|e| ScenarioError::Parse {
                source: source.to_string(),
                path: e.path().to_string(),
                message: e.inner().to_string(),
            })?;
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
    let h = FtcParams::hardened(plant.inertia, plant.moment_limit);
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
    fn minimal_file_gets_paper_defaults() {
        let s = Scenario::from_json(r#"{"name":"min"}"#, "m.json").unwrap();
        assert_eq!(s.plant, PlantParams::default());
        assert_eq!(s.duration, 30.0);
    }
}

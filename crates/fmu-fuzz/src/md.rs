//! A reader for the checked-in `modelDescription/<Model>.xml` (generated from the same
//! variable tables as the binaries; `cargo xtask fmu` and the shells' drift tests keep them
//! equal). Only what the checks need: GUID, and per variable its name, value reference,
//! causality, variability, type, start and min/max (enumerations: item count).

use std::collections::HashMap;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub description: String,
    pub causality: String,
    pub variability: String,
    pub ty: Ty,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Enumeration: number of items (values 1..=n).
    pub items: usize,
    pub declared_type: Option<String>,
}

impl Variable {
    pub fn is_parameter(&self) -> bool {
        self.causality == "parameter"
    }
    pub fn is_input(&self) -> bool {
        self.causality == "input"
    }
    pub fn settable(&self) -> bool {
        self.is_parameter() || self.is_input()
    }
    pub fn start_f64(&self) -> Option<f64> {
        match self.start.as_deref()? {
            "true" => Some(1.0),
            "false" => Some(0.0),
            s => s.parse().ok(),
        }
    }
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub model: String,
    pub guid: String,
    pub vars: Vec<Variable>,
}

impl ModelDescription {
    pub fn of(model: &str) -> Result<ModelDescription, String> {
        let xml = match model {
            "FtcController" => include_str!("../../../modelDescription/FtcController.xml"),
            "SmcNdoController" => include_str!("../../../modelDescription/SmcNdoController.xml"),
            "QuadrotorPlant" => include_str!("../../../modelDescription/QuadrotorPlant.xml"),
            "AttitudeReference" => include_str!("../../../modelDescription/AttitudeReference.xml"),
            m => return Err(format!("unknown FMU `{m}`")),
        };
        parse(model, xml)
    }
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.by_name(name)
            .map(|v| v.vr)
            .ok_or_else(|| format!("{}: no variable `{name}`", self.model))
    }
    pub fn of_type(&self, ty: Ty) -> Vec<&Variable> {
        self.vars
            .iter()
            .filter(|v| v.ty == ty || (ty == Ty::Integer && v.ty == Ty::Enumeration))
            .collect()
    }
}

/// Attributes of the first tag starting at `s` (`<Name a="b" …>`).
fn attrs(tag: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut rest = tag;
    while let Some(eq) = rest.find("=\"") {
        let key = rest[..eq].rsplit(|c: char| c.is_whitespace()).next().unwrap_or("").to_string();
        let after = &rest[eq + 2..];
        let Some(end) = after.find('"') else { break };
        out.insert(key, unescape(&after[..end]));
        rest = &after[end + 1..];
    }
    out
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// Tag texts (`<…>`) in document order, comments dropped.
fn tags(xml: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(start) = rest.find('<') {
        if rest[start..].starts_with("<!--") {
            match rest[start..].find("-->") {
                Some(e) => rest = &rest[start + e + 3..],
                None => break,
            }
            continue;
        }
        match rest[start..].find('>') {
            Some(e) => {
                out.push(&rest[start + 1..start + e]);
                rest = &rest[start + e + 1..];
            }
            None => break,
        }
    }
    out
}

fn name_of(tag: &str) -> &str {
    tag.split(|c: char| c.is_whitespace() || c == '/').next().unwrap_or("")
}

pub fn parse(model: &str, xml: &str) -> Result<ModelDescription, String> {
    let tags = tags(xml);
    let mut guid = None;
    let mut enum_items: HashMap<String, usize> = HashMap::new();
    let mut current_type: Option<String> = None;
    let mut vars = Vec::new();
    let mut pending: Option<HashMap<String, String>> = None;
    for t in tags {
        let n = name_of(t);
        match n {
            "fmiModelDescription" => guid = attrs(t).get("guid").cloned(),
            "SimpleType" => current_type = attrs(t).get("name").cloned(),
            "Item" => {
                if let Some(ty) = &current_type {
                    *enum_items.entry(ty.clone()).or_insert(0) += 1;
                }
            }
            "ScalarVariable" => pending = Some(attrs(t)),
            "Real" | "Integer" | "Boolean" | "Enumeration" | "String" if pending.is_some() => {
                let Some(sv) = pending.take() else { continue };
                let a = attrs(t);
                let ty = match n {
                    "Real" => Ty::Real,
                    "Integer" => Ty::Integer,
                    "Boolean" => Ty::Boolean,
                    "Enumeration" => Ty::Enumeration,
                    _ => return Err(format!("{model}: String variables are not expected")),
                };
                let get = |k: &str| sv.get(k).cloned().unwrap_or_default();
                let vr: u32 = get("valueReference")
                    .parse()
                    .map_err(|_| format!("{model}: bad valueReference of `{}`", get("name")))?;
                let declared_type = a.get("declaredType").cloned();
                let items = if ty == Ty::Enumeration {
                    declared_type.as_ref().and_then(|d| enum_items.get(d)).copied().unwrap_or(0)
                } else {
                    0
                };
                vars.push(Variable {
                    name: get("name"),
                    vr,
                    description: get("description"),
                    causality: sv.get("causality").cloned().unwrap_or_else(|| "local".into()),
                    variability: sv
                        .get("variability")
                        .cloned()
                        .unwrap_or_else(|| "continuous".into()),
                    ty,
                    start: a.get("start").cloned(),
                    min: a.get("min").and_then(|s| s.parse().ok()),
                    max: a.get("max").and_then(|s| s.parse().ok()),
                    items,
                    declared_type,
                });
            }
            _ => {}
        }
    }
    let guid = guid.ok_or_else(|| format!("{model}: no guid"))?;
    Ok(ModelDescription { model: model.to_string(), guid, vars })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_checked_in_description() {
        for (m, _) in crate::ffi::FMUS {
            let md = ModelDescription::of(m).unwrap();
            assert!(md.guid.starts_with('{'), "{m}");
            assert!(md.vars.len() > 5, "{m}");
            for (i, v) in md.vars.iter().enumerate() {
                assert_eq!(v.vr as usize, i, "{m}: value references are table positions");
                if v.ty == Ty::Enumeration {
                    assert!(v.items >= 2, "{m}.{}", v.name);
                }
            }
        }
        let p = ModelDescription::of("QuadrotorPlant").unwrap();
        let m = p.by_name("mass").unwrap();
        assert_eq!((m.min, m.max, m.ty), (Some(0.0), Some(10000.0), Ty::Real));
    }
}

//! One reader for FMI 2.0 `modelDescription.xml`, for the test importers: GUID, model name,
//! Co-Simulation model identifier and, per ScalarVariable, its name, value reference,
//! description, causality, variability, type, start, min/max and (enumerations) item count.
//!
//! A start-tag tokenizer (quoted values may hold `>`; comments, declarations and end tags
//! are skipped), not a general XML parser: it reads what the FMUs of this repo and the
//! standard's examples write.

use std::collections::HashMap;

/// The type element of a ScalarVariable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl Ty {
    fn from_element(name: &str) -> Option<Ty> {
        Some(match name {
            "Real" => Ty::Real,
            "Integer" => Ty::Integer,
            "Boolean" => Ty::Boolean,
            "String" => Ty::String,
            "Enumeration" => Ty::Enumeration,
            _ => return None,
        })
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub description: String,
    /// The attribute's text; the standard's default `local` when absent.
    pub causality: String,
    /// The attribute's text; the standard's default `continuous` when absent.
    pub variability: String,
    pub ty: Ty,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Enumeration: number of items of its declared type (values 1..=n); 0 otherwise.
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
    pub fn is_output(&self) -> bool {
        self.causality == "output"
    }
    pub fn settable(&self) -> bool {
        self.is_parameter() || self.is_input()
    }
    /// The start value as a number (`true`/`false` as 1/0).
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
    /// `modelName`.
    pub model: String,
    pub guid: String,
    /// `CoSimulation/@modelIdentifier`: the shared library's file stem.
    pub model_identifier: String,
    pub vars: Vec<Variable>,
}

/// `ModelDescription::of` of one FMI version: `fmi3` picks the reader's XML, `suffix` ends
/// the model's name in an error.
macro_rules! of_checked_in {
    ($fmi3:literal, $suffix:literal) => {
        impl ModelDescription {
            /// The checked-in `modelDescription/[fmi3/]<model>.xml` of one of this repo's five
            /// FMUs (generated from the binaries' tables; `cargo xtask fmu` keeps them equal).
            pub fn of(model: &str) -> Result<ModelDescription, String> {
                let xml = $crate::md::checked_in(model, $fmi3)?;
                parse(xml).map_err(|e| format!("{model}{}: {e}", $suffix))
            }
        }
    };
}
pub(crate) use of_checked_in;
of_checked_in!(false, "");

impl ModelDescription {
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.by_name(name)
            .map(|v| v.vr)
            .ok_or_else(|| format!("{}: no variable `{name}`", self.model))
    }
    /// The variables an `fmi2Get<ty>`/`fmi2Set<ty>` call reaches (Integer includes
    /// Enumeration, FMI 2.0 2.1.7).
    pub fn of_type(&self, ty: Ty) -> Vec<&Variable> {
        self.vars
            .iter()
            .filter(|v| v.ty == ty || (ty == Ty::Integer && v.ty == Ty::Enumeration))
            .collect()
    }
}

/// The checked-in descriptions of the five FMUs: (model, FMI 2.0 XML, FMI 3.0 XML).
macro_rules! checked_in {
    ($($m:literal)*) => {
        [$((
            $m,
            include_str!(concat!("../../../modelDescription/", $m, ".xml")),
            include_str!(concat!("../../../modelDescription/fmi3/", $m, ".xml")),
        )),*]
    };
}
const CHECKED_IN: [(&str, &str, &str); 5] = checked_in!(
    "FtcController" "SmcNdoController" "PidController" "QuadrotorPlant" "AttitudeReference"
);

/// The checked-in `modelDescription/[fmi3/]<model>.xml` (generated from the same tables as
/// the binaries; `cargo xtask fmu` keeps them equal).
pub(crate) fn checked_in(model: &str, fmi3: bool) -> Result<&'static str, String> {
    let (_, x2, x3) = CHECKED_IN
        .iter()
        .find(|(m, _, _)| *m == model)
        .ok_or_else(|| format!("unknown FMU `{model}`"))?;
    Ok(if fmi3 { x3 } else { x2 })
}

/// An element's attributes (name, unescaped value) in document order.
pub type Attributes = Vec<(String, String)>;

/// Attributes of the element whose name ended just before `s`, and the rest after `>`.
fn attributes(s: &str) -> Result<(Attributes, &str), String> {
    let mut attrs = Vec::new();
    let mut rest = s;
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("/>").or_else(|| rest.strip_prefix('>')) {
            return Ok((attrs, r));
        }
        let eq = rest.find('=').ok_or("attribute without `=`")?;
        let key = rest[..eq].trim().to_string();
        let after = rest[eq + 1..].trim_start();
        let quote = after
            .chars()
            .next()
            .filter(|c| *c == '"' || *c == '\'')
            .ok_or("unquoted attribute value")?;
        let body = &after[1..];
        let end = body.find(quote).ok_or("unterminated attribute value")?;
        attrs.push((key, unescape(&body[..end])));
        rest = &body[end + 1..];
    }
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// The value of attribute `k`, if the element has it.
pub fn attr<'a>(a: &'a [(String, String)], k: &str) -> Option<&'a str> {
    a.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str())
}

/// The attributes of the root `<fmiModelDescription>`.
pub(crate) fn root(tags: &[(String, Attributes)]) -> Result<&Attributes, String> {
    let root = tags.iter().find(|(n, _)| n == "fmiModelDescription");
    root.map(|(_, a)| a).ok_or_else(|| "no <fmiModelDescription> element".into())
}

/// The attributes of `<CoSimulation>` and its modelIdentifier.
pub(crate) fn co_simulation(
    tags: &[(String, Attributes)],
) -> Result<(&Attributes, String), String> {
    let (_, cs) = tags
        .iter()
        .find(|(n, _)| n == "CoSimulation")
        .ok_or("not a Co-Simulation FMU (no <CoSimulation>)")?;
    Ok((cs, attr(cs, "modelIdentifier").ok_or("no modelIdentifier")?.to_string()))
}

/// A variable's name and value reference (`what`: the element, for the error).
pub(crate) fn name_vr(a: &Attributes, what: &str) -> Result<(String, u32), String> {
    let name = attr(a, "name").ok_or_else(|| format!("{what} without name"))?.to_string();
    let vr = attr(a, "valueReference").ok_or_else(|| format!("`{name}` has no valueReference"))?;
    let vr = vr.parse().map_err(|e| format!("valueReference `{vr}` of `{name}`: {e}"))?;
    Ok((name, vr))
}

/// Start tags in document order: element name and attributes (also read by the FMI 3.0
/// readers, [`crate::md3`] and fmu-fuzz's, which needs ranges and enumeration items).
pub fn start_tags(xml: &str) -> Result<Vec<(String, Attributes)>, String> {
    let mut out = Vec::new();
    let mut rest = xml;
    while let Some(i) = rest.find('<') {
        rest = &rest[i + 1..];
        if let Some(r) = rest.strip_prefix("!--") {
            let e = r.find("-->").ok_or("unterminated comment")?;
            rest = &r[e + 3..];
            continue;
        }
        if rest.starts_with(['?', '!', '/']) {
            let e = rest.find('>').ok_or("unterminated tag")?;
            rest = &rest[e + 1..];
            continue;
        }
        let n = rest
            .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
            .ok_or("unterminated tag")?;
        let name = rest[..n].to_string();
        let (attrs, after) = attributes(&rest[n..]).map_err(|e| format!("<{name}>: {e}"))?;
        out.push((name, attrs));
        rest = after;
    }
    Ok(out)
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let tags = start_tags(xml)?;
    let root = root(&tags)?;
    if attr(root, "fmiVersion") != Some("2.0") {
        return Err("not an FMI 2.0 model description".into());
    }
    let guid = attr(root, "guid").ok_or("no guid")?.to_string();
    let model = attr(root, "modelName").unwrap_or_default().to_string();
    let (_, model_identifier) = co_simulation(&tags)?;

    let mut enum_items: HashMap<String, usize> = HashMap::new();
    let mut current_type: Option<&str> = None;
    let mut pending: Option<&Attributes> = None;
    let mut vars = Vec::new();
    for (n, a) in &tags {
        match n.as_str() {
            "SimpleType" => current_type = attr(a, "name"),
            "Item" => {
                if let Some(t) = current_type {
                    *enum_items.entry(t.to_string()).or_insert(0) += 1;
                }
            }
            "ScalarVariable" => pending = Some(a),
            _ => {
                let (Some(ty), Some(sv)) = (Ty::from_element(n), pending) else { continue };
                pending = None;
                let (name, vr) = name_vr(sv, "ScalarVariable")?;
                let declared_type = attr(a, "declaredType").map(str::to_string);
                let items = match (&declared_type, ty) {
                    (Some(d), Ty::Enumeration) => enum_items.get(d).copied().unwrap_or(0),
                    _ => 0,
                };
                let text = |k: &str, default: &str| attr(sv, k).unwrap_or(default).to_string();
                vars.push(Variable {
                    description: text("description", ""),
                    causality: text("causality", "local"),
                    variability: text("variability", "continuous"),
                    name,
                    vr,
                    ty,
                    start: attr(a, "start").map(str::to_string),
                    min: attr(a, "min").and_then(|s| s.parse().ok()),
                    max: attr(a, "max").and_then(|s| s.parse().ok()),
                    items,
                    declared_type,
                });
            }
        }
    }
    if vars.is_empty() {
        return Err("no ScalarVariable".into());
    }
    Ok(ModelDescription { model, guid, model_identifier, vars })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<!-- a comment with <ScalarVariable name="ghost"> inside -->
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g-1}">
  <CoSimulation modelIdentifier="M_id"/>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/>
    <Item name="c" value="3"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="3" description="a > b &amp; c" causality="output">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name='k' valueReference="7" causality="parameter" variability="fixed">
      <Integer start="2" min="-1" max="9"/></ScalarVariable>
    <ScalarVariable name="l" valueReference="9"><Boolean/></ScalarVariable>
    <ScalarVariable name="m" valueReference="10" causality="parameter">
      <Enumeration declaredType="Mode" start="2"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn reads_guid_identifier_and_variables() {
        let md = parse(XML).unwrap();
        assert_eq!((md.guid.as_str(), md.model.as_str()), ("{g-1}", "M"));
        assert_eq!(md.model_identifier, "M_id");
        assert_eq!(md.vars.len(), 4, "the commented-out variable is not read");
        let x = &md.vars[0];
        assert_eq!((x.name.as_str(), x.vr, x.ty), ("x", 3, Ty::Real));
        assert_eq!((x.description.as_str(), x.causality.as_str()), ("a > b & c", "output"));
        assert_eq!(x.variability, "continuous");
        let k = &md.vars[1];
        assert_eq!((k.vr, k.ty, k.causality.as_str()), (7, Ty::Integer, "parameter"));
        assert_eq!((k.min, k.max, k.start_f64()), (Some(-1.0), Some(9.0), Some(2.0)));
        assert_eq!((md.vars[2].causality.as_str(), md.vars[2].ty), ("local", Ty::Boolean));
        let m = &md.vars[3];
        assert_eq!((m.ty, m.items, m.declared_type.as_deref()), (Ty::Enumeration, 3, Some("Mode")));
        assert_eq!(md.of_type(Ty::Integer).len(), 2, "Integer calls reach enumerations");
    }

    #[test]
    fn rejects_fmi3_model_exchange_only_and_bad_references() {
        assert!(parse(&XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")).is_err());
        assert!(parse(&XML.replace("CoSimulation", "ModelExchange")).is_err());
        let e = parse(&XML.replace("valueReference=\"7\"", "valueReference=\"x7\"")).unwrap_err();
        assert!(e.contains("valueReference `x7` of `k`"), "{e}");
    }

    #[test]
    fn reads_every_checked_in_description() {
        for m in [
            "FtcController",
            "SmcNdoController",
            "PidController",
            "QuadrotorPlant",
            "AttitudeReference",
        ] {
            let md = ModelDescription::of(m).unwrap();
            assert_eq!((md.model.as_str(), md.model_identifier.as_str()), (m, m));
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

//! The FMI 3.0 side of [`crate::md`]: instantiation token, Co-Simulation model identifier
//! and, per variable element of `<ModelVariables>`, its name, value reference, causality,
//! variability, type element and start. Same start-tag tokenizer as the 2.0 reader.

use crate::md::{attr, start_tags};

/// The variable element names of FMI 3.0 (fmi3Variable.xsd).
const TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    /// The element name: `Float64`, `Int32`, `Boolean`, `Enumeration`, ...
    pub ty: String,
    /// The attribute's text; the standard's default `local` when absent.
    pub causality: String,
    /// The attribute's text; when absent the standard's default, `continuous` for the
    /// floating-point types and `discrete` for the others.
    pub variability: String,
    pub start: Option<String>,
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// `fmiVersion`, e.g. `3.0`.
    pub fmi_version: String,
    pub model: String,
    pub instantiation_token: String,
    /// `CoSimulation/@modelIdentifier`: the shared library's file stem.
    pub model_identifier: String,
    pub vars: Vec<Variable>,
}

/// The `fmiVersion` attribute of a model description (2.0 or 3.x), without parsing the rest.
pub fn fmi_version(xml: &str) -> Result<String, String> {
    let tags = start_tags(xml)?;
    let (_, root) = tags
        .iter()
        .find(|(n, _)| n == "fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?;
    Ok(attr(root, "fmiVersion").ok_or("no fmiVersion attribute")?.to_string())
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let tags = start_tags(xml)?;
    let (_, root) = tags
        .iter()
        .find(|(n, _)| n == "fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?;
    let fmi_version = attr(root, "fmiVersion").unwrap_or_default().to_string();
    if !fmi_version.starts_with("3.") {
        return Err(format!("not an FMI 3 model description (fmiVersion `{fmi_version}`)"));
    }
    let token = attr(root, "instantiationToken").ok_or("no instantiationToken")?.to_string();
    let model = attr(root, "modelName").unwrap_or_default().to_string();
    let (_, cs) = tags
        .iter()
        .find(|(n, _)| n == "CoSimulation")
        .ok_or("not a Co-Simulation FMU (no <CoSimulation>)")?;
    let model_identifier = attr(cs, "modelIdentifier").ok_or("no modelIdentifier")?.to_string();
    // Variables are the typed elements between <ModelVariables> and <ModelStructure>
    // (type definitions are `Float64Type` etc., so they never match).
    let begin = tags
        .iter()
        .position(|(n, _)| n == "ModelVariables")
        .ok_or("no <ModelVariables> element")?;
    let end = tags.iter().position(|(n, _)| n == "ModelStructure").unwrap_or(tags.len());
    let mut vars = Vec::new();
    for (n, a) in tags.get(begin + 1..end).unwrap_or_default() {
        if !TYPES.contains(&n.as_str()) {
            continue;
        }
        let name = attr(a, "name").ok_or_else(|| format!("<{n}> without name"))?.to_string();
        let vr =
            attr(a, "valueReference").ok_or_else(|| format!("`{name}` has no valueReference"))?;
        let vr: u32 = vr.parse().map_err(|e| format!("valueReference `{vr}` of `{name}`: {e}"))?;
        let float = n == "Float32" || n == "Float64";
        let default_variability = if float { "continuous" } else { "discrete" };
        vars.push(Variable {
            name,
            vr,
            ty: n.clone(),
            causality: attr(a, "causality").unwrap_or("local").to_string(),
            variability: attr(a, "variability").unwrap_or(default_variability).to_string(),
            start: attr(a, "start").map(str::to_string),
        });
    }
    if vars.is_empty() {
        return Err("no variable in <ModelVariables>".into());
    }
    Ok(ModelDescription { fmi_version, model, instantiation_token: token, model_identifier, vars })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t-1}">
  <CoSimulation modelIdentifier="M_id" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions><Float64Type name="Angle" unit="rad"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <!-- <Float64 name="ghost" valueReference="99"/> -->
    <Float64 name="x" valueReference="3" causality="input" declaredType="Angle" start="0.5"/>
    <Int32 name="n" valueReference="4" causality="parameter" variability="fixed" start="2"/>
    <Boolean name="b" valueReference="5" causality="output"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="5"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_token_identifier_and_variables() {
        assert_eq!(fmi_version(XML).unwrap(), "3.0");
        let md = parse(XML).unwrap();
        assert_eq!((md.instantiation_token.as_str(), md.model.as_str()), ("{t-1}", "M"));
        assert_eq!(md.model_identifier, "M_id");
        let names: Vec<&str> = md.vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["time", "x", "n", "b"], "comments and ModelStructure are skipped");
        let x = &md.vars[1];
        assert_eq!((x.vr, x.ty.as_str(), x.causality.as_str()), (3, "Float64", "input"));
        assert_eq!((x.variability.as_str(), x.start.as_deref()), ("continuous", Some("0.5")));
        assert_eq!(md.vars[3].variability, "discrete", "non-float default");
        assert_eq!(md.vars[3].causality, "output");
    }

    #[test]
    fn rejects_fmi2_and_model_exchange_only() {
        let e = parse(&XML.replace("fmiVersion=\"3.0\"", "fmiVersion=\"2.0\"")).unwrap_err();
        assert!(e.contains("not an FMI 3"), "{e}");
        assert!(parse(&XML.replace("CoSimulation", "ModelExchange")).is_err());
        let e = parse(&XML.replace("valueReference=\"4\"", "valueReference=\"x\"")).unwrap_err();
        assert!(e.contains("valueReference `x` of `n`"), "{e}");
    }
}

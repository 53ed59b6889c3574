//! The FMI 3.0 side of [`crate::md`]: instantiation token, Co-Simulation model identifier,
//! whether the FMU has the event mode and Scheduled Execution and, per variable element of
//! `<ModelVariables>`, its name, value reference, description, causality, variability, type
//! element, start, min/max and (enumerations) item count. Same start-tag tokenizer as the
//! 2.0 reader.

use crate::md::{attr, co_simulation, name_vr, root, start_tags};
use std::collections::HashMap;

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
    pub description: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub declared_type: Option<String>,
    /// Enumeration: number of items of its declared type (values 1..=n); 0 otherwise.
    pub items: usize,
}

impl Variable {
    pub fn is_input(&self) -> bool {
        self.causality == "input"
    }
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// `fmiVersion`, e.g. `3.0`.
    pub fmi_version: String,
    pub model: String,
    pub instantiation_token: String,
    /// `CoSimulation/@modelIdentifier`: the shared library's file stem.
    pub model_identifier: String,
    /// `CoSimulation/@hasEventMode`.
    pub has_event_mode: bool,
    /// A `<ScheduledExecution>` element is present.
    pub scheduled_execution: bool,
    pub vars: Vec<Variable>,
}

crate::md::of_checked_in!(true, " (FMI 3.0)");

/// The `fmiVersion` attribute of a model description (2.0 or 3.x), without parsing the rest.
pub fn fmi_version(xml: &str) -> Result<String, String> {
    let tags = start_tags(xml)?;
    let root = root(&tags)?;
    Ok(attr(root, "fmiVersion").ok_or("no fmiVersion attribute")?.to_string())
}

pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    let tags = start_tags(xml)?;
    let root = root(&tags)?;
    let fmi_version = attr(root, "fmiVersion").unwrap_or_default().to_string();
    if !fmi_version.starts_with("3.") {
        return Err(format!("not an FMI 3 model description (fmiVersion `{fmi_version}`)"));
    }
    let token = attr(root, "instantiationToken").ok_or("no instantiationToken")?.to_string();
    let model = attr(root, "modelName").unwrap_or_default().to_string();
    let (cs, model_identifier) = co_simulation(&tags)?;
    let has_event_mode = attr(cs, "hasEventMode") == Some("true");
    let scheduled_execution = tags.iter().any(|(n, _)| n == "ScheduledExecution");
    // Enumeration types (`<EnumerationType>` then its `<Item>`s) by name: their item counts.
    let mut enum_items: HashMap<&str, usize> = HashMap::new();
    let mut current_enum: Option<&str> = None;
    for (n, a) in &tags {
        match n.as_str() {
            "EnumerationType" => current_enum = attr(a, "name"),
            "Item" => {
                if let Some(t) = current_enum {
                    *enum_items.entry(t).or_insert(0) += 1;
                }
            }
            _ => {}
        }
    }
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
        let (name, vr) = name_vr(a, &format!("<{n}>"))?;
        let float = n == "Float32" || n == "Float64";
        let default_variability = if float { "continuous" } else { "discrete" };
        let declared_type = attr(a, "declaredType").map(str::to_string);
        let items = match declared_type.as_deref() {
            Some(d) if n == "Enumeration" => enum_items.get(d).copied().unwrap_or(0),
            _ => 0,
        };
        vars.push(Variable {
            name,
            vr,
            ty: n.clone(),
            causality: attr(a, "causality").unwrap_or("local").to_string(),
            variability: attr(a, "variability").unwrap_or(default_variability).to_string(),
            start: attr(a, "start").map(str::to_string),
            description: attr(a, "description").unwrap_or_default().to_string(),
            min: attr(a, "min").and_then(|s| s.parse().ok()),
            max: attr(a, "max").and_then(|s| s.parse().ok()),
            declared_type,
            items,
        });
    }
    if vars.is_empty() {
        return Err("no variable in <ModelVariables>".into());
    }
    Ok(ModelDescription {
        fmi_version,
        model,
        instantiation_token: token,
        model_identifier,
        has_event_mode,
        scheduled_execution,
        vars,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t-1}">
  <CoSimulation modelIdentifier="M_id" canHandleVariableCommunicationStepSize="true"
    hasEventMode="true"/>
  <ScheduledExecution modelIdentifier="M_id"/>
  <TypeDefinitions><Float64Type name="Angle" unit="rad"/>
    <EnumerationType name="Mode"><Item name="a" value="1"/><Item name="b" value="2"/>
    <Item name="c" value="3"/></EnumerationType></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <!-- <Float64 name="ghost" valueReference="99"/> -->
    <Float64 name="x" valueReference="3" causality="input" declaredType="Angle" start="0.5"/>
    <Int32 name="n" valueReference="4" causality="parameter" variability="fixed" start="2"/>
    <Boolean name="b" valueReference="5" causality="output"/>
    <Float64 name="k" valueReference="6" causality="parameter" min="-1.5" max="2e3"/>
    <Enumeration name="mode" valueReference="7" causality="parameter" declaredType="Mode"/>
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
        assert_eq!(
            names,
            ["time", "x", "n", "b", "k", "mode"],
            "comments and ModelStructure are skipped"
        );
        assert!(md.has_event_mode && md.scheduled_execution);
        assert_eq!((md.vars[4].min, md.vars[4].max), (Some(-1.5), Some(2e3)));
        assert_eq!((md.vars[1].min, md.vars[1].items), (None, 0));
        assert_eq!((md.vars[5].items, md.vars[5].declared_type.as_deref()), (3, Some("Mode")));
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

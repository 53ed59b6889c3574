//! The checked-in FMI 3.0 `modelDescription/fmi3/<Model>.xml`, read with the start-tag
//! tokenizer of `fmu-support`. The table variables land in the FMI 2.0 [`ModelDescription`]
//! shape (Float64 as Real, Int32 as Integer; value reference = position, as in FMI 2.0), so
//! the value generators of both fuzzers read the same fields; what FMI 3.0 adds (the
//! independent variable `time`, the input clock, the interfaces) is kept beside them.

use crate::md::{ModelDescription, Ty, Variable};
use fmu_support::md::{attr, start_tags};
use std::collections::HashMap;

#[derive(Debug, Clone)]
pub struct ModelDescription3 {
    /// `guid` holds the `instantiationToken`; `vars` the table variables only.
    pub md: ModelDescription,
    /// Value reference of the independent variable (`causality="independent"`).
    pub time_vr: u32,
    /// Value reference of the input clock, for a model that has one.
    pub clock_vr: Option<u32>,
    /// `CoSimulation/@hasEventMode`.
    pub has_event_mode: bool,
    /// A `<ScheduledExecution>` element is present.
    pub scheduled_execution: bool,
}

impl ModelDescription3 {
    /// The checked-in FMI 3.0 description of one of this repo's five FMUs.
    pub fn of(model: &str) -> Result<ModelDescription3, String> {
        let xml = match model {
            "FtcController" => include_str!("../../../modelDescription/fmi3/FtcController.xml"),
            "SmcNdoController" => {
                include_str!("../../../modelDescription/fmi3/SmcNdoController.xml")
            }
            "PidController" => include_str!("../../../modelDescription/fmi3/PidController.xml"),
            "QuadrotorPlant" => include_str!("../../../modelDescription/fmi3/QuadrotorPlant.xml"),
            "AttitudeReference" => {
                include_str!("../../../modelDescription/fmi3/AttitudeReference.xml")
            }
            m => return Err(format!("unknown FMU `{m}`")),
        };
        parse3(xml).map_err(|e| format!("{model} (FMI 3.0): {e}"))
    }
}

/// Read an FMI 3.0 description of scalar Float64, Int32, Boolean, Enumeration and Clock
/// variables; any other variable type is an error (the fuzzer's calls for the types the
/// FMUs lack rely on there being none).
pub fn parse3(xml: &str) -> Result<ModelDescription3, String> {
    let tags = start_tags(xml)?;
    let (_, root) = tags
        .iter()
        .find(|(n, _)| n == "fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?;
    if attr(root, "fmiVersion") != Some("3.0") {
        return Err("not an FMI 3.0 model description".into());
    }
    let token = attr(root, "instantiationToken").ok_or("no instantiationToken")?.to_string();
    let model = attr(root, "modelName").unwrap_or_default().to_string();
    let (_, cs) = tags
        .iter()
        .find(|(n, _)| n == "CoSimulation")
        .ok_or("not a Co-Simulation FMU (no <CoSimulation>)")?;
    let model_identifier = attr(cs, "modelIdentifier").ok_or("no modelIdentifier")?.to_string();
    let has_event_mode = attr(cs, "hasEventMode") == Some("true");
    let scheduled_execution = tags.iter().any(|(n, _)| n == "ScheduledExecution");

    let mut enum_items: HashMap<String, usize> = HashMap::new();
    let mut current_enum: Option<&str> = None;
    let mut vars = Vec::new();
    let mut time_vr = None;
    let mut clock_vr = None;
    for (n, a) in &tags {
        let ty = match n.as_str() {
            "EnumerationType" => {
                current_enum = attr(a, "name");
                continue;
            }
            "Item" => {
                if let Some(t) = current_enum {
                    *enum_items.entry(t.to_string()).or_insert(0) += 1;
                }
                continue;
            }
            "Float64" => Ty::Real,
            "Int32" => Ty::Integer,
            "Boolean" => Ty::Boolean,
            "Enumeration" => Ty::Enumeration,
            "Clock" | "Float32" | "Int8" | "UInt8" | "Int16" | "UInt16" | "UInt32" | "Int64"
            | "UInt64" | "String" | "Binary" => Ty::String,
            _ => continue,
        };
        let name = attr(a, "name").ok_or_else(|| format!("<{n}> without name"))?.to_string();
        let vr =
            attr(a, "valueReference").ok_or_else(|| format!("`{name}` has no valueReference"))?;
        let vr: u32 = vr.parse().map_err(|e| format!("valueReference `{vr}` of `{name}`: {e}"))?;
        let causality = attr(a, "causality").unwrap_or("local").to_string();
        if n == "Clock" {
            clock_vr = Some(vr);
            continue;
        }
        if ty == Ty::String {
            return Err(format!("`{name}` is of type {n}, which the fuzzer assumes absent"));
        }
        if causality == "independent" {
            time_vr = Some(vr);
            continue;
        }
        let declared_type = attr(a, "declaredType").map(str::to_string);
        let items = match (&declared_type, ty) {
            (Some(d), Ty::Enumeration) => enum_items.get(d).copied().unwrap_or(0),
            _ => 0,
        };
        vars.push(Variable {
            description: attr(a, "description").unwrap_or_default().to_string(),
            variability: attr(a, "variability").unwrap_or("continuous").to_string(),
            causality,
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
    if vars.iter().enumerate().any(|(i, v)| v.vr as usize != i) {
        return Err("table value references are not the positions 0..n".into());
    }
    Ok(ModelDescription3 {
        md: ModelDescription { model, guid: token, model_identifier, vars },
        time_vr: time_vr.ok_or("no independent variable")?,
        clock_vr,
        has_event_mode,
        scheduled_execution,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_checked_in_fmi3_description_like_its_fmi2_twin() {
        for m in [
            "FtcController",
            "SmcNdoController",
            "PidController",
            "QuadrotorPlant",
            "AttitudeReference",
        ] {
            let d3 = ModelDescription3::of(m).unwrap();
            let d2 = ModelDescription::of(m).unwrap();
            assert_eq!(d3.md.model, m);
            assert_ne!(d3.md.guid, d2.guid, "{m}: the token differs from the FMI 2.0 GUID");
            assert_eq!(d3.md.vars.len(), d2.vars.len(), "{m}");
            for (a, b) in d3.md.vars.iter().zip(&d2.vars) {
                assert_eq!(
                    (&a.name, a.vr, a.ty, &a.causality),
                    (&b.name, b.vr, b.ty, &b.causality)
                );
                assert_eq!((a.min, a.max, a.items), (b.min, b.max, b.items), "{m}.{}", a.name);
            }
            assert_eq!(d3.time_vr, 1_000_000);
            let clocked = m.ends_with("Controller");
            assert_eq!(d3.clock_vr, clocked.then_some(1_000_001), "{m}");
            assert_eq!((d3.has_event_mode, d3.scheduled_execution), (clocked, clocked), "{m}");
        }
    }
}

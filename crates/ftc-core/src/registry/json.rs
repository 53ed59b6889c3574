//! The registry as JSON (feature `std`): what the browser page (through `ftc-wasm`) and
//! `ftc registry` read, so the page keeps no copy of any range.

use super::ports::{Causality, Kind, INTERFACES};
use super::{signal, Access, Param, Spec, FTC, PID, PLANT, SCENARIO, SMC_NDO};
use crate::error::Range;
use serde_json::{json, Value};

fn bound(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

fn range(r: &Range) -> Value {
    json!({
        "min": bound(r.min), "min_inclusive": r.min_inclusive,
        "max": bound(r.max), "max_inclusive": r.max_inclusive,
        "text": r.to_string(),
    })
}

fn spec(s: &Spec, kind: &str) -> Value {
    json!({
        "name": s.name,
        "elements": s.elements,
        "flat": s.flat,
        "symbol": s.symbol,
        "equation": s.equation,
        "unit": s.unit,
        "description": s.description,
        "kind": kind,
        "range": range(&s.range),
        "tuning": s.tuning.map(|t| json!({
            "key": t.key, "label": t.label, "min": t.min, "max": t.max, "step": t.step,
        })),
        "source": s.origin.source.as_str(),
        "cite": s.origin.cite,
    })
}

fn table<P>(t: &[Param<P>]) -> Value {
    Value::Array(
        t.iter()
            .map(|e| {
                let kind = match e.access {
                    Access::Real { .. } => "real",
                    Access::Count { .. } => "count",
                    Access::Flag { .. } => "flag",
                    Access::Choice { .. } => "choice",
                };
                let mut v = spec(&e.spec, kind);
                if let Access::Choice { ty, .. } = e.access {
                    v["items"] = ty.items.iter().map(|(n, _)| *n).collect();
                }
                v
            })
            .collect(),
    )
}

/// `{model: [port]}`: every FMU's ports in FMU order, descriptions filled per element.
fn interfaces() -> Value {
    let mut m = serde_json::Map::new();
    for i in INTERFACES {
        let ports = i.ports.iter().map(|p| {
            json!({
                "name": p.name,
                "elements": p.elements,
                "causality": match p.causality {
                    Causality::Input => "input",
                    Causality::Output => "output",
                },
                "kind": match p.kind {
                    Kind::Real => "real",
                    Kind::Boolean => "boolean",
                    Kind::Integer => "integer",
                },
                "unit": p.unit,
                "descriptions": (0..p.elements.len()).map(|k| p.describe(k)).collect::<Vec<_>>(),
                "diagnostic": p.diagnostic,
                "source": p.origin.source.as_str(),
                "cite": p.origin.cite,
            })
        });
        m.insert(i.model.into(), ports.collect());
    }
    Value::Object(m)
}

/// `{ftc, smc_ndo, pid, plant, scenario, signal, smc_sample_time, interfaces}`: every entry
/// with name, element names, symbol, equation, unit, description, kind, range (`null` for an
/// infinite end), slider, source (`paper` or `ours`) and citation; the FMUs' ports.
pub fn to_json() -> String {
    json!({
        "ftc": table(&FTC),
        "smc_ndo": table(&SMC_NDO),
        "pid": table(&PID),
        "plant": table(&PLANT),
        "scenario": table(&SCENARIO),
        "signal": signal::ALL.iter().map(|s| spec(s, "real")).collect::<Vec<_>>(),
        "smc_sample_time": spec(&super::SMC_SAMPLE_TIME, "real"),
        "interfaces": interfaces(),
    })
    .to_string()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn export_carries_every_entry_with_its_range() {
        let v: Value = serde_json::from_str(&to_json()).unwrap();
        assert_eq!(v["ftc"].as_array().unwrap().len(), FTC.len());
        let kb = v["ftc"].as_array().unwrap().iter().find(|e| e["name"] == "kb").unwrap();
        assert_eq!(kb["range"]["text"], "(0, 1000]");
        assert_eq!(kb["range"]["min_inclusive"], false);
        assert_eq!(kb["elements"][1], "kb[1]");
        assert_eq!(kb["tuning"]["key"], "kb");
        let ds = v["plant"].as_array().unwrap().iter().find(|e| e["tuning"]["key"] == "ds");
        assert_eq!(ds.unwrap()["name"], "disturbance.scale");
        let sliders: usize = ["ftc", "plant"]
            .iter()
            .map(|t| v[t].as_array().unwrap().iter().filter(|e| !e["tuning"].is_null()).count())
            .sum();
        // k1, ka, kN, lG, cK, kb, the disturbance scale and the two sensor noises.
        assert_eq!(sliders, 9);
    }
}

//! A campaign of `ftc-campaign` run id by id for the page's Web Workers: the campaign file is
//! checked, designed and run by the crate's own code (the same as `ftc campaign`), and each
//! row leaves as JSON. Nothing about designs, seeds or the envelope is decided here.

use ftc_campaign::campaign::FactorValue;
use ftc_campaign::{Campaign, RunRow};
use serde_json::{json, Value};

/// A checked campaign.
#[derive(Debug)]
pub struct CampaignSession {
    c: Campaign,
}

/// A metric value as JSON: a number, or null for NaN (JSON has no NaN).
fn number(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// One row as JSON: `{id, seed, factors, failed, failure_time, metrics}`. The seed is a
/// decimal string (a u64 does not fit a JavaScript number).
pub fn row_json(r: &RunRow) -> Value {
    let factors: Vec<Value> = r
        .factors
        .iter()
        .map(|f| match f {
            FactorValue::Number(x) => number(*x),
            FactorValue::Label(s) => json!(s),
        })
        .collect();
    json!({
        "id": r.id,
        "seed": r.seed.to_string(),
        "factors": factors,
        "failed": r.failed,
        "failure_time": r.failure_time.map_or(Value::Null, number),
        "metrics": r.metrics.iter().map(|m| number(*m)).collect::<Vec<_>>(),
    })
}

impl CampaignSession {
    /// From a campaign file's text (`ftc campaign`'s format); errors name the JSON path.
    pub fn from_json(text: &str) -> Result<Self, String> {
        ftc_campaign::load_str(text).map(|c| CampaignSession { c }).map_err(|e| e.to_string())
    }

    pub fn total(&self) -> u64 {
        self.c.total()
    }

    /// Column names: `{factors: [..], metrics: [..]}` (the Parquet columns besides id, seed,
    /// failed and failure_time).
    pub fn columns_json(&self) -> String {
        let f: Vec<&str> = self.c.factors.iter().map(|f| f.name.as_str()).collect();
        let m: Vec<&str> = self.c.metrics.iter().map(|m| m.column.as_str()).collect();
        json!({"factors": f, "metrics": m}).to_string()
    }

    /// Run one id (no log kept) and return its row as JSON.
    pub fn run_json(&self, id: u64) -> Result<String, String> {
        let (row, _) = self.c.run(id, false)?;
        Ok(row_json(&row).to_string())
    }

    /// The scenario of run `id` (what `ftc campaign --show ID` prints), to replay it.
    pub fn scenario_json(&self, id: u64) -> Result<String, String> {
        self.c.scenario(id).map(|s| s.to_json())
    }

    /// The campaign file as checked (defaults filled in), pretty-printed.
    pub fn spec_json(&self) -> String {
        serde_json::to_string_pretty(&self.c.spec).unwrap_or_default()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;

    const SPEC: &str = r#"{
        "name": "page",
        "base": "family-small-nominal",
        "set": {"duration": 1.0, "transient": 0.5},
        "factors": [
            {"path": "plant.rotors.effectiveness[0]", "name": "rotor1", "range": [0.0, 1.0]},
            {"path": "plant.rotors.effectiveness_time[0]", "name": "t1", "range": [0.1, 0.9]}
        ],
        "design": {"type": "sobol", "runs": 8},
        "seed": 7
    }"#;

    #[test]
    fn rows_are_the_crates_rows() {
        let s = CampaignSession::from_json(SPEC).unwrap();
        let c = ftc_campaign::load_str(SPEC).unwrap();
        assert_eq!(s.total(), 8);
        for id in 0..8 {
            let v: Value = serde_json::from_str(&s.run_json(id).unwrap()).unwrap();
            let (r, _) = c.run(id, false).unwrap();
            assert_eq!(v["id"], id);
            assert_eq!(v["seed"], r.seed.to_string());
            assert_eq!(v["failed"], r.failed);
            for (j, m) in r.metrics.iter().enumerate() {
                assert_eq!(v["metrics"][j].as_f64().unwrap().to_bits(), m.to_bits());
            }
        }
        let cols: Value = serde_json::from_str(&s.columns_json()).unwrap();
        assert_eq!(cols["factors"], json!(["rotor1", "t1"]));
        assert_eq!(cols["metrics"][0], "rms_error_x");
        assert!(s.scenario_json(3).unwrap().contains("page-3"));
    }

    #[test]
    fn bad_specs_and_ids_are_named() {
        let e =
            CampaignSession::from_json(&SPEC.replace("\"runs\": 8", "\"runs\": 0")).unwrap_err();
        assert!(e.contains("design.runs"), "{e}");
        let e = CampaignSession::from_json("{").unwrap_err();
        assert!(!e.is_empty());
        let s = CampaignSession::from_json(SPEC).unwrap();
        assert!(s.run_json(8).unwrap_err().contains("does not exist"));
    }
}

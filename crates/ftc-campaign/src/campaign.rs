//! A checked campaign: the base scenario resolved, every factor checked against it, the
//! design placed; then run id → seed → factor values → scenario → closed loop → metrics.

use crate::design::{linspace, run_seed, Inner};
use crate::jsonpath;
use crate::spec::{DesignSpec, Envelope, Spec, SpecError};
use ftc_core::metrics::{compute, Accumulator, Metrics};
use ftc_core::scenario::{load, Scenario};
use ftc_core::sim::{ClosedLoop, Run, CHANNELS};
use serde_json::Value;

/// A factor as the runner uses it.
#[derive(Debug, Clone)]
pub struct Factor {
    pub name: String,
    pub path: String,
    /// Further paths that receive the same value.
    pub also: Vec<String>,
    pub kind: FactorKind,
    /// The scenario field is an integer: values are rounded before they are set.
    pub integer: bool,
}

#[derive(Debug, Clone)]
pub enum FactorKind {
    Range { lo: f64, hi: f64, levels: Option<u64> },
    List { values: Vec<Value>, labels: Option<Vec<String>> },
}

impl Factor {
    /// Numeric factors give a Float64 column, others a string column of labels.
    pub fn numeric(&self) -> bool {
        match &self.kind {
            FactorKind::Range { .. } => true,
            FactorKind::List { values, labels } => {
                labels.is_none() && values.iter().all(|v| v.as_f64().is_some())
            }
        }
    }

    /// Grid levels of an outer factor.
    fn levels(&self) -> u64 {
        match &self.kind {
            FactorKind::Range { levels, .. } => levels.unwrap_or(1),
            FactorKind::List { values, .. } => values.len() as u64,
        }
    }

    /// Level `j` of an outer factor, as the JSON value set and the value recorded.
    fn level(&self, j: u64) -> (Value, FactorValue) {
        match &self.kind {
            FactorKind::Range { lo, hi, levels } => {
                self.number(linspace(*lo, *hi, levels.unwrap_or(1), j))
            }
            FactorKind::List { values, labels } => {
                let v = values[j as usize].clone();
                let rec = match (labels, v.as_f64()) {
                    (Some(l), _) => FactorValue::Label(l[j as usize].clone()),
                    (None, Some(x)) if self.numeric() => FactorValue::Number(x),
                    (None, _) => FactorValue::Label(v.to_string()),
                };
                (v, rec)
            }
        }
    }

    /// The point `u` ∈ [0, 1) of a range factor mapped onto [lo, hi).
    fn at_unit(&self, u: f64) -> (Value, FactorValue) {
        match &self.kind {
            FactorKind::Range { lo, hi, .. } => self.number(lo + (hi - lo) * u),
            FactorKind::List { .. } => unreachable_list(),
        }
    }

    /// Set this factor's value at its path and every `also` path.
    pub fn set(&self, scenario: &mut Value, v: Value) -> Result<(), SpecError> {
        for p in &self.also {
            jsonpath::set(scenario, p, v.clone())?;
        }
        jsonpath::set(scenario, &self.path, v)
    }

    fn number(&self, x: f64) -> (Value, FactorValue) {
        if self.integer {
            let r = x.round();
            (Value::from(r as i64), FactorValue::Number(r))
        } else {
            (Value::from(x), FactorValue::Number(x))
        }
    }
}

fn unreachable_list() -> (Value, FactorValue) {
    // List factors are always outer; the design never asks them for a unit point.
    (Value::Null, FactorValue::Label(String::new()))
}

/// A recorded factor value.
#[derive(Debug, Clone, PartialEq)]
pub enum FactorValue {
    Number(f64),
    Label(String),
}

/// A metric column: a scalar field of `Metrics`, or one axis of an array field.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricColumn {
    pub column: String,
    pub field: String,
    pub axis: Option<usize>,
}

/// One run's row.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRow {
    pub id: u64,
    pub seed: u64,
    pub factors: Vec<FactorValue>,
    pub failed: bool,
    /// Time of the first sample outside the envelope (s), or when the loop stopped.
    pub failure_time: Option<f64>,
    pub metrics: Vec<f64>,
}

/// A checked campaign.
#[derive(Debug, Clone)]
pub struct Campaign {
    pub spec: Spec,
    /// The base scenario with `set` applied, as JSON.
    pub base: Value,
    pub factors: Vec<Factor>,
    /// Indices into `factors`: outer grid axes (spec order) and inner (design) dimensions.
    outer: Vec<usize>,
    inner_dims: Vec<usize>,
    inner: Inner,
    pub metrics: Vec<MetricColumn>,
    total: u64,
}

/// Names of the numeric fields of `Metrics` and whether each is a 3-vector.
fn metric_fields() -> Vec<(String, bool)> {
    let s = Scenario::from_json(r#"{"name":"probe"}"#, "probe");
    let Ok(s) = s else { return Vec::new() };
    let run = Run {
        name: String::new(),
        controller: String::new(),
        boundary: [0.0; 3],
        data: vec![Vec::new(); CHANNELS.len()],
        stopped_early: None,
    };
    let v = serde_json::to_value(compute(&run, &s)).unwrap_or(Value::Null);
    let Some(obj) = v.as_object() else { return Vec::new() };
    obj.iter()
        .filter_map(|(k, v)| match v {
            Value::Number(_) => Some((k.clone(), false)),
            Value::Array(a) if a.len() == 3 && a.iter().all(Value::is_number) => {
                Some((k.clone(), true))
            }
            _ => None,
        })
        .collect()
}

fn scenario_from(value: &Value, what: &str) -> Result<Scenario, String> {
    let text = value.to_string();
    Scenario::from_json(&text, what).map_err(|e| e.to_string())
}

impl Campaign {
    pub fn new(spec: Spec) -> Result<Campaign, SpecError> {
        let mut base = match &spec.base {
            Value::String(name) => {
                let mut s = load(name).map_err(|e| SpecError::new("base", e.to_string()))?;
                if s.len() != 1 {
                    return Err(SpecError::new(
                        "base",
                        format!("`{name}` is a group of {} presets; name one of them", s.len()),
                    ));
                }
                serde_json::to_value(s.remove(0))
                    .map_err(|e| SpecError::new("base", e.to_string()))?
            }
            Value::Object(_) => {
                let s = scenario_from(&spec.base, "base").map_err(|e| SpecError::new("base", e))?;
                serde_json::to_value(s).map_err(|e| SpecError::new("base", e.to_string()))?
            }
            _ => {
                return Err(SpecError::new(
                    "base",
                    "allowed: a preset name, a scenario file path, or a scenario object",
                ))
            }
        };
        for (path, v) in &spec.set {
            jsonpath::set(&mut base, path, v.clone())
                .map_err(|e| SpecError::new(format!("set.{path}"), e.message))?;
        }
        scenario_from(&base, "base with `set`").map_err(|e| SpecError::new("set", e))?;
        let grid = matches!(spec.design, DesignSpec::Grid);
        let mut factors = Vec::new();
        for (i, f) in spec.factors.iter().enumerate() {
            let at = |field: &str| format!("factors[{i}].{field}");
            let target = jsonpath::get(&base, &f.path)
                .map_err(|e| SpecError::new(at("path"), format!("`{}`: {}", f.path, e.message)))?;
            let integer = target.is_u64() || target.is_i64();
            let kind = match (&f.range, &f.values) {
                (Some([lo, hi]), None) => {
                    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                        return Err(SpecError::new(
                            at("range"),
                            format!("[{lo}, {hi}] is empty: allowed [min, max], finite, min < max"),
                        ));
                    }
                    if !target.is_number() {
                        return Err(SpecError::new(
                            at("range"),
                            format!("`{}` holds {target}, not a number: use `values`", f.path),
                        ));
                    }
                    match (grid, f.levels) {
                        (true, Some(l)) if l >= 2 => {}
                        (true, l) => {
                            return Err(SpecError::new(
                                at("levels"),
                                format!("{l:?}: a grid range needs `levels` ≥ 2"),
                            ))
                        }
                        (false, Some(_)) => {
                            return Err(SpecError::new(
                                at("levels"),
                                format!(
                                    "`levels` is for the grid design only (design is {})",
                                    spec.design.name()
                                ),
                            ))
                        }
                        (false, None) => {}
                    }
                    FactorKind::Range { lo: *lo, hi: *hi, levels: f.levels }
                }
                (None, Some(values)) => {
                    if values.is_empty() {
                        return Err(SpecError::new(at("values"), "empty list: give ≥ 1 value"));
                    }
                    if let Some(l) = &f.labels {
                        if l.len() != values.len() {
                            return Err(SpecError::new(
                                at("labels"),
                                format!("{} labels for {} values", l.len(), values.len()),
                            ));
                        }
                    }
                    FactorKind::List { values: values.clone(), labels: f.labels.clone() }
                }
                _ => {
                    return Err(SpecError::new(
                        format!("factors[{i}]"),
                        "give exactly one of `range` [min, max] or `values` [..]",
                    ))
                }
            };
            if f.labels.is_some() && f.values.is_none() {
                return Err(SpecError::new(at("labels"), "`labels` go with `values`"));
            }
            for (j, p) in f.also.iter().enumerate() {
                let t = jsonpath::get(&base, p).map_err(|e| {
                    SpecError::new(
                        format!("factors[{i}].also[{j}]"),
                        format!("`{p}`: {}", e.message),
                    )
                })?;
                if (t.is_u64() || t.is_i64()) != integer || t.is_number() != target.is_number() {
                    return Err(SpecError::new(
                        format!("factors[{i}].also[{j}]"),
                        format!("`{p}` holds {t}, of another type than `{}` ({target})", f.path),
                    ));
                }
            }
            let name = f.name.clone().unwrap_or_else(|| f.path.clone());
            let reserved = ["id", "seed", "failed", "failure_time"];
            if reserved.contains(&name.as_str()) || factors.iter().any(|g: &Factor| g.name == name)
            {
                return Err(SpecError::new(
                    at("name"),
                    format!("column `{name}` is taken (reserved: {})", reserved.join(", ")),
                ));
            }
            factors.push(Factor {
                name,
                path: f.path.clone(),
                also: f.also.clone(),
                kind,
                integer,
            });
        }
        // Each factor's extremes must give a valid scenario on their own.
        for (i, f) in factors.iter().enumerate() {
            let probes: Vec<Value> = match &f.kind {
                FactorKind::Range { lo, hi, .. } => vec![f.number(*lo).0, f.number(*hi).0],
                FactorKind::List { values, .. } => values.clone(),
            };
            for v in probes {
                let mut s = base.clone();
                f.set(&mut s, v.clone())?;
                scenario_from(&s, &f.path).map_err(|e| {
                    SpecError::new(format!("factors[{i}]"), format!("value {v}: {e}"))
                })?;
            }
        }
        let (outer, inner_dims): (Vec<usize>, Vec<usize>) = if grid {
            ((0..factors.len()).collect(), Vec::new())
        } else {
            (0..factors.len()).partition(|&i| matches!(factors[i].kind, FactorKind::List { .. }))
        };
        let inner = Inner::new(&spec.design, inner_dims.len(), spec.seed)?;
        let mut total = inner.count();
        for &o in &outer {
            total = total
                .checked_mul(factors[o].levels())
                .ok_or_else(|| SpecError::new("factors", "the number of runs overflows 64 bits"))?;
        }
        let fields = metric_fields();
        let mut metrics = Vec::new();
        for (i, m) in spec.metrics.iter().enumerate() {
            let Some((_, vector)) = fields.iter().find(|(k, _)| k == m) else {
                let names: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
                return Err(SpecError::new(
                    format!("metrics[{i}]"),
                    format!("unknown metric `{m}`; allowed: {}", names.join(", ")),
                ));
            };
            if *vector {
                for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                    metrics.push(MetricColumn {
                        column: format!("{m}_{axis}"),
                        field: m.clone(),
                        axis: Some(a),
                    });
                }
            } else {
                metrics.push(MetricColumn { column: m.clone(), field: m.clone(), axis: None });
            }
        }
        let env = &spec.envelope;
        for (name, v) in [("max_angle_error", env.max_angle_error), ("max_rate", env.max_rate)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(SpecError::new(
                    format!("envelope.{name}"),
                    format!("{v}: allowed (0, inf)"),
                ));
            }
        }
        if spec.part_size == 0 {
            return Err(SpecError::new("part_size", "0: allowed 1 or more runs per part"));
        }
        if let Some((i, id)) = spec.log_ids.iter().enumerate().find(|(_, id)| **id >= total) {
            return Err(SpecError::new(
                format!("log_ids[{i}]"),
                format!("run {id} does not exist: allowed 0..{}", total - 1),
            ));
        }
        Ok(Campaign { spec, base, factors, outer, inner_dims, inner, metrics, total })
    }

    /// Number of runs.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// The run's seed and its factor values: the JSON set into the scenario, and as recorded.
    pub fn point(&self, id: u64) -> (u64, Vec<(Value, FactorValue)>) {
        let inner_count = self.inner.count();
        let (mut outer_index, inner_index) = (id / inner_count, id % inner_count);
        let mut values: Vec<Option<(Value, FactorValue)>> = vec![None; self.factors.len()];
        for &o in self.outer.iter().rev() {
            let n = self.factors[o].levels();
            values[o] = Some(self.factors[o].level(outer_index % n));
            outer_index /= n;
        }
        let u = self.inner.point(inner_index, self.inner_dims.len(), self.spec.seed);
        for (d, &f) in self.inner_dims.iter().enumerate() {
            values[f] = Some(self.factors[f].at_unit(u[d]));
        }
        let seed = run_seed(self.spec.seed, inner_index);
        (seed, values.into_iter().map(|v| v.unwrap_or_else(unreachable_list)).collect())
    }

    /// The scenario of run `id` (the file `ftc simulate` replays).
    pub fn scenario(&self, id: u64) -> Result<Scenario, String> {
        if id >= self.total {
            return Err(format!("run {id} does not exist: allowed 0..{}", self.total - 1));
        }
        let (_, values) = self.point(id);
        let mut s = self.base.clone();
        for (f, (v, _)) in self.factors.iter().zip(values) {
            f.set(&mut s, v).map_err(|e| e.to_string())?;
        }
        jsonpath::set(&mut s, "name", Value::from(format!("{}-{id}", self.spec.name)))
            .map_err(|e| e.to_string())?;
        scenario_from(&s, &format!("run {id}"))
    }

    /// Run one id; `keep_log` also returns the logged run. Without it the loop keeps no
    /// log: metrics stream from each step's row (the same figures, bit for bit).
    pub fn run(&self, id: u64, keep_log: bool) -> Result<(RunRow, Option<Run>), String> {
        let scenario = self.scenario(id)?;
        let (seed, values) = self.point(id);
        let mut cl =
            ClosedLoop::with_log(&scenario, keep_log).map_err(|e| format!("run {id}: {e}"))?;
        let r = &cl.run;
        let mut acc = Accumulator::new(&r.name, &r.controller, r.boundary, &scenario);
        let env = &self.spec.envelope;
        let mut first_outside = None;
        while let Some(row) = cl.step() {
            acc.push(&row);
            if first_outside.is_none() && outside(&row, env) {
                first_outside = Some(row[T]);
                if env.stop_early {
                    break;
                }
            }
        }
        let stopped = cl.run.stopped_early.is_some();
        // The loop stopped (non-finite state) after step k - 1: it failed at t_k.
        let stop_time = stopped.then_some(cl.k as f64 * scenario.step);
        let failure_time = first_outside.or(stop_time);
        let m = acc.finish(stopped);
        let row = RunRow {
            id,
            seed,
            factors: values.into_iter().map(|(_, r)| r).collect(),
            failed: failure_time.is_some(),
            failure_time,
            metrics: self.metric_values(&m),
        };
        Ok((row, keep_log.then_some(cl.run)))
    }

    fn metric_values(&self, m: &Metrics) -> Vec<f64> {
        let v = serde_json::to_value(m).unwrap_or(Value::Null);
        self.metrics
            .iter()
            .map(|c| {
                let x = &v[&c.field];
                match c.axis {
                    Some(a) => x[a].as_f64(),
                    None => x.as_f64(),
                }
                .unwrap_or(f64::NAN)
            })
            .collect()
    }
}

const T: usize = 0;
const ROLL: usize = 1;
const ROLL_REF: usize = 4;
const P: usize = 7;

/// Whether a row (CHANNELS order) lies outside the envelope; NaN counts as outside.
fn outside(row: &[f64; CHANNELS.len()], env: &Envelope) -> bool {
    (0..3).any(|i| {
        let e = (row[ROLL + i] - row[ROLL_REF + i]).abs();
        let w = row[P + i].abs();
        e.is_nan() || e >= env.max_angle_error || w.is_nan() || w >= env.max_rate
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_indices_match_the_channels() {
        assert_eq!([T, ROLL, ROLL_REF, P].map(|i| CHANNELS[i]), ["time", "roll", "roll_ref", "p"]);
        assert_eq!(
            [CHANNELS[ROLL + 2], CHANNELS[ROLL_REF + 2], CHANNELS[P + 2]],
            ["yaw", "yaw_ref", "r"]
        );
    }
}

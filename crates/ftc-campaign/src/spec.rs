//! The campaign file: a base scenario, the factors varied over it (by JSON path), the design
//! that places the runs, a seed, the metrics kept and the envelope that ends a run early.

use serde::{Deserialize, Serialize};
use std::fmt;

/// A campaign file, as written by the user.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Names the campaign; run scenarios are named `<name>-<id>`.
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// A preset name, a scenario file path, or a scenario object.
    pub base: serde_json::Value,
    /// Values set on the base before any factor, by JSON path (e.g. `{"duration": 10}`).
    #[serde(default)]
    pub set: serde_json::Map<String, serde_json::Value>,
    pub factors: Vec<FactorSpec>,
    pub design: DesignSpec,
    /// Drives the sampled designs; the run seed of every id derives from it.
    #[serde(default)]
    pub seed: u64,
    /// Metric names (fields of `ftc_core::metrics::Metrics`); arrays give `_x`, `_y`, `_z`.
    #[serde(default = "default_metrics")]
    pub metrics: Vec<String>,
    #[serde(default)]
    pub envelope: Envelope,
    /// Runs per Parquet part (the unit that is written at once and skipped by `--resume`).
    #[serde(default = "default_part_size")]
    pub part_size: u64,
    /// Run ids whose full log is written as CSV beside the parts.
    #[serde(default)]
    pub log_ids: Vec<u64>,
}

/// One varied quantity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactorSpec {
    /// JSON path into the scenario, e.g. `plant.com_offset[0]`.
    pub path: String,
    /// Further paths set to the same value (e.g. one loss of effectiveness on all axes).
    #[serde(default)]
    pub also: Vec<String>,
    /// Column name in the output; defaults to the path.
    #[serde(default)]
    pub name: Option<String>,
    /// `[min, max]`: sampled by the design (or `levels` points for a grid).
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    /// Grid points over `range` (grid design only).
    #[serde(default)]
    pub levels: Option<u64>,
    /// An explicit list of values (any JSON), always crossed as a full grid.
    #[serde(default)]
    pub values: Option<Vec<serde_json::Value>>,
    /// Output labels for non-numeric `values` (default: the value's JSON text).
    #[serde(default)]
    pub labels: Option<Vec<String>>,
}

/// How the runs are placed in the factor space.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum DesignSpec {
    /// Every combination of the factors' values/levels.
    Grid,
    /// `runs` independent uniform draws over the ranges.
    MonteCarlo { runs: u64 },
    /// `runs` points, one in each of `runs` strata per range factor.
    LatinHypercube { runs: u64 },
    /// The first `runs` points of an Owen-scrambled Sobol sequence (at most 2¹⁶).
    Sobol { runs: u64 },
}

impl DesignSpec {
    pub fn name(&self) -> &'static str {
        match self {
            DesignSpec::Grid => "grid",
            DesignSpec::MonteCarlo { .. } => "monte_carlo",
            DesignSpec::LatinHypercube { .. } => "latin_hypercube",
            DesignSpec::Sobol { .. } => "sobol",
        }
    }
}

/// The flight envelope: a run whose tracking error or body rate leaves it is stopped at that
/// sample and recorded as failed. Defaults are the bounds of `Metrics::bounded`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Envelope {
    /// Largest |γᵢ − γcᵢ| (rad).
    pub max_angle_error: f64,
    /// Largest |ωᵢ| (rad/s).
    pub max_rate: f64,
    /// Stop a run at its first sample outside (false: run the whole horizon anyway).
    pub stop_early: bool,
}

impl Default for Envelope {
    fn default() -> Self {
        Envelope {
            max_angle_error: ftc_core::metrics::BOUNDED_ANGLE,
            max_rate: ftc_core::metrics::BOUNDED_RATE,
            stop_early: true,
        }
    }
}

fn default_metrics() -> Vec<String> {
    [
        "rms_error",
        "max_error_overall",
        "time_outside_constraint",
        "largest_excursion",
        "saturated_fraction",
        "control_effort",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn default_part_size() -> u64 {
    512
}

/// A refused campaign file or option: where (JSON path or option) and why, with what is
/// allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpecError {
    pub path: String,
    pub message: String,
}

impl SpecError {
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        SpecError { path: path.into(), message: message.into() }
    }
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "`{}`: {}", self.path, self.message)
        }
    }
}

impl std::error::Error for SpecError {}

impl Spec {
    /// Parse a campaign file; unknown or mistyped fields are named by their JSON path.
    pub fn from_json(text: &str) -> Result<Spec, SpecError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        serde_path_to_error::deserialize(de)
            .map_err(|e| SpecError::new(e.path().to_string(), e.inner().to_string()))
    }

    pub fn from_file(path: &str) -> Result<Spec, SpecError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SpecError::new("", format!("{path}: {e}")))?;
        Spec::from_json(&text).map_err(|e| SpecError::new(e.path, format!("{path}: {}", e.message)))
    }
}

/// Which part of the id space a process runs: shard `index` of `count` (0-based), a
/// contiguous block of ids.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn new(index: u64, count: u64) -> Result<Shard, SpecError> {
        if count == 0 || index >= count {
            return Err(SpecError::new(
                "--shard",
                format!("shard {index}/{count}: need I/N with N ≥ 1 and 0 ≤ I < N"),
            ));
        }
        Ok(Shard { index, count })
    }

    /// Parse `I/N`.
    pub fn parse(s: &str) -> Result<Shard, SpecError> {
        let bad =
            || SpecError::new("--shard", format!("`{s}` is not I/N (integers, N ≥ 1, 0 ≤ I < N)"));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let i: u64 = i.trim().parse().map_err(|_| bad())?;
        let n: u64 = n.trim().parse().map_err(|_| bad())?;
        Shard::new(i, n).map_err(|_| bad())
    }

    /// The ids `[start, end)` of this shard among `total`.
    pub fn ids(&self, total: u64) -> std::ops::Range<u64> {
        let at = |k: u64| ((k as u128 * total as u128) / self.count as u128) as u64;
        at(self.index)..at(self.index + 1)
    }
}

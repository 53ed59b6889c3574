//! # ftc-campaign
//!
//! Fault campaigns over `ftc-core` scenarios. A campaign file names a base scenario, the
//! factors varied over it (any scenario field, by JSON path), a design (grid, Monte Carlo,
//! Latin hypercube, Sobol), a seed and the metrics kept. Each run id fixes its seed and its
//! factor values, so results do not depend on thread count or shard split. Runs that leave
//! the envelope stop early and are recorded as failed with their time. Output: Parquet, one
//! row per run. See `docs/campaigns.md`.

pub mod campaign;
pub mod csv;
pub mod design;
pub mod jsonpath;
#[cfg(feature = "runner")]
pub mod output;
#[cfg(feature = "runner")]
pub mod runner;
pub mod spec;

pub use campaign::{Campaign, RunRow};
#[cfg(feature = "runner")]
pub use runner::{run_rows, run_to_dir, Options, Progress, Summary};
pub use spec::{Shard, Spec, SpecError};

/// Parse and check a campaign file's text.
pub fn load_str(text: &str) -> Result<Campaign, SpecError> {
    Campaign::new(Spec::from_json(text)?)
}

/// Parse and check a campaign file.
pub fn load_file(path: &str) -> Result<Campaign, SpecError> {
    let spec = Spec::from_file(path)?;
    Campaign::new(spec).map_err(|e| SpecError::new(e.path, format!("{path}: {}", e.message)))
}

#[cfg(feature = "runner")]
/// The rows of a shard as the bytes of one Parquet file (rows sorted by id).
pub fn shard_parquet(
    c: &Campaign,
    shard: Shard,
    threads: Option<usize>,
) -> Result<Vec<u8>, String> {
    let rows = run_rows(c, shard, threads)?;
    output::to_parquet_bytes(&output::batch(c, &rows)?)
}

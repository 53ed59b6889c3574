//! Parquet parts: one row per run (id, seed, factors, failed, failure_time, metrics), each
//! part written under a temporary name and renamed, so a part that exists is complete.

use crate::campaign::{Campaign, FactorValue, RunRow};
use arrow_array::{ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::{ArrowWriter, ProjectionMask};
use parquet::basic::Compression;
use parquet::file::properties::WriterProperties;
use std::collections::HashMap;
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The key of the campaign file's JSON in each part's metadata.
pub const SPEC_KEY: &str = "ftc_campaign.spec";

pub fn schema(c: &Campaign) -> Arc<Schema> {
    let mut fields = vec![
        Field::new("id", DataType::UInt64, false),
        Field::new("seed", DataType::UInt64, false),
    ];
    for f in &c.factors {
        let t = if f.numeric() { DataType::Float64 } else { DataType::Utf8 };
        fields.push(Field::new(&f.name, t, false));
    }
    fields.push(Field::new("failed", DataType::Boolean, false));
    fields.push(Field::new("failure_time", DataType::Float64, true));
    for m in &c.metrics {
        fields.push(Field::new(&m.column, DataType::Float64, false));
    }
    let spec = serde_json::to_string(&c.spec).unwrap_or_default();
    Arc::new(Schema::new_with_metadata(fields, HashMap::from([(SPEC_KEY.to_string(), spec)])))
}

/// Rows (in the order given) as one record batch.
pub fn batch(c: &Campaign, rows: &[RunRow]) -> Result<RecordBatch, String> {
    let mut cols: Vec<ArrayRef> = vec![
        Arc::new(UInt64Array::from_iter_values(rows.iter().map(|r| r.id))),
        Arc::new(UInt64Array::from_iter_values(rows.iter().map(|r| r.seed))),
    ];
    for (j, f) in c.factors.iter().enumerate() {
        if f.numeric() {
            cols.push(Arc::new(Float64Array::from_iter_values(rows.iter().map(
                |r| match &r.factors[j] {
                    FactorValue::Number(x) => *x,
                    FactorValue::Label(_) => f64::NAN,
                },
            ))));
        } else {
            cols.push(Arc::new(StringArray::from_iter_values(rows.iter().map(
                |r| match &r.factors[j] {
                    FactorValue::Label(s) => s.clone(),
                    FactorValue::Number(x) => x.to_string(),
                },
            ))));
        }
    }
    cols.push(Arc::new(BooleanArray::from(rows.iter().map(|r| r.failed).collect::<Vec<_>>())));
    cols.push(Arc::new(Float64Array::from(
        rows.iter().map(|r| r.failure_time).collect::<Vec<_>>(),
    )));
    for j in 0..c.metrics.len() {
        cols.push(Arc::new(Float64Array::from_iter_values(rows.iter().map(|r| r.metrics[j]))));
    }
    RecordBatch::try_new(schema(c), cols).map_err(|e| e.to_string())
}

fn props() -> WriterProperties {
    WriterProperties::builder().set_compression(Compression::SNAPPY).build()
}

/// A batch as the bytes of a Parquet file.
pub fn to_parquet_bytes(b: &RecordBatch) -> Result<Vec<u8>, String> {
    let mut buf = Vec::new();
    let mut w =
        ArrowWriter::try_new(&mut buf, b.schema(), Some(props())).map_err(|e| e.to_string())?;
    w.write(b).map_err(|e| e.to_string())?;
    w.close().map_err(|e| e.to_string())?;
    Ok(buf)
}

/// The file name of a part holding ids `first..=last`.
pub fn part_name(first: u64, last: u64) -> String {
    format!("part-{first:012}-{last:012}.parquet")
}

/// Write bytes under a temporary name in `dir`, flush to disk, then rename to `name`.
pub fn write_atomic(dir: &Path, name: &str, bytes: &[u8]) -> Result<PathBuf, String> {
    use std::io::Write;
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let fin = dir.join(name);
    let mut f = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    f.write_all(bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    f.sync_all().map_err(|e| format!("{}: {e}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, &fin).map_err(|e| format!("{}: {e}", fin.display()))?;
    Ok(fin)
}

/// The finished parts in `dir` (temporary files are not parts).
pub fn parts(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut v = Vec::new();
    let rd = match std::fs::read_dir(dir) {
        Ok(rd) => rd,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(v),
        Err(e) => return Err(format!("{}: {e}", dir.display())),
    };
    for e in rd {
        let p = e.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if name.starts_with("part-") && name.ends_with(".parquet") {
            v.push(p);
        }
    }
    v.sort();
    Ok(v)
}

/// The run ids held by the parts in `dir`.
pub fn ids_present(dir: &Path) -> Result<HashSet<u64>, String> {
    let mut ids = HashSet::new();
    for p in parts(dir)? {
        let f = std::fs::File::open(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        let b = ParquetRecordBatchReaderBuilder::try_new(f)
            .map_err(|e| format!("{}: {e}", p.display()))?;
        let mask = ProjectionMask::columns(b.parquet_schema(), ["id"]);
        for batch in b.with_projection(mask).build().map_err(|e| e.to_string())? {
            let batch = batch.map_err(|e| format!("{}: {e}", p.display()))?;
            let col = batch
                .column(0)
                .as_any()
                .downcast_ref::<UInt64Array>()
                .ok_or_else(|| format!("{}: column `id` is not UInt64", p.display()))?;
            ids.extend(col.values().iter().copied());
        }
    }
    Ok(ids)
}

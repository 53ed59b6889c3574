//! Runs a shard of a campaign on a rayon pool, part by part.
//!
//! The id space is cut into fixed blocks of `part_size` ids; each block's missing ids of the
//! shard are run in parallel, then written as one Parquet part (temporary name, then rename).
//! Rows depend only on their id, so thread count and shard split change nothing but the
//! file boundaries.

use crate::campaign::{Campaign, RunRow};
use crate::output;
use crate::spec::Shard;
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// The campaign file as it was resolved, kept in the output directory.
pub const SPEC_FILE: &str = "_campaign.json";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// A bar with rate and ETA on a terminal, plain lines otherwise.
    Auto,
    /// Plain lines only.
    Plain,
    Off,
}

#[derive(Debug, Clone)]
pub struct Options {
    /// Worker threads (None: rayon's default, one per core).
    pub threads: Option<usize>,
    pub shard: Shard,
    pub resume: bool,
    pub progress: Progress,
}

impl Default for Options {
    fn default() -> Self {
        Options { threads: None, shard: Shard::ALL, resume: false, progress: Progress::Auto }
    }
}

/// What a call did.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub ran: u64,
    pub skipped: u64,
    pub failed: u64,
    pub parts: u64,
    pub seconds: f64,
}

fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, String> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if n == 0 {
            return Err("--threads: 0 is not allowed: give 1 or more".into());
        }
        b = b.num_threads(n);
    }
    b.build().map_err(|e| e.to_string())
}

/// Run the ids of a shard in memory, rows sorted by id.
pub fn run_rows(c: &Campaign, shard: Shard, threads: Option<usize>) -> Result<Vec<RunRow>, String> {
    let ids: Vec<u64> = shard.ids(c.total()).collect();
    pool(threads)?.install(|| {
        ids.par_iter().map(|&id| c.run(id, false).map(|(r, _)| r)).collect::<Result<Vec<_>, _>>()
    })
}

struct Meter {
    bar: Option<indicatif::ProgressBar>,
    plain: bool,
    done: AtomicU64,
    todo: u64,
    start: Instant,
    last: std::sync::Mutex<Instant>,
}

impl Meter {
    fn new(mode: Progress, todo: u64) -> Meter {
        let tty = std::io::stderr().is_terminal();
        let bar = (mode == Progress::Auto && tty).then(|| {
            let b = indicatif::ProgressBar::new(todo);
            let style = indicatif::ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} runs  {per_sec}  ETA {eta}",
            );
            if let Ok(s) = style {
                b.set_style(s.progress_chars("=> "));
            }
            b
        });
        Meter {
            plain: bar.is_none() && mode != Progress::Off,
            bar,
            done: AtomicU64::new(0),
            todo,
            start: Instant::now(),
            last: std::sync::Mutex::new(Instant::now()),
        }
    }

    fn inc(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(b) = &self.bar {
            b.inc(1);
        } else if self.plain {
            let Ok(mut last) = self.last.lock() else { return };
            if last.elapsed().as_secs_f64() >= 2.0 || done == self.todo {
                *last = Instant::now();
                let t = self.start.elapsed().as_secs_f64();
                let rate = done as f64 / t.max(1e-9);
                let eta = (self.todo - done) as f64 / rate.max(1e-9);
                eprintln!(
                    "campaign: {done}/{} runs ({:.0} %), {rate:.1} runs/s, ETA {eta:.0} s",
                    self.todo,
                    100.0 * done as f64 / self.todo.max(1) as f64
                );
            }
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}

/// Check `dir` against this campaign (or claim it) and return the ids already present.
fn prepare(
    c: &Campaign,
    dir: &Path,
    resume: bool,
) -> Result<std::collections::HashSet<u64>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let spec = serde_json::to_string_pretty(&c.spec).map_err(|e| e.to_string())? + "\n";
    let spec_path = dir.join(SPEC_FILE);
    let parts = output::parts(dir)?;
    match std::fs::read_to_string(&spec_path) {
        Ok(old) if old != spec => {
            return Err(format!(
                "{} holds another campaign ({} differs from this spec): use another --out",
                dir.display(),
                spec_path.display()
            ))
        }
        Ok(_) => {}
        Err(_) if parts.is_empty() => {
            output::write_atomic(dir, SPEC_FILE, spec.as_bytes())?;
        }
        Err(_) => {
            return Err(format!(
                "{} holds parts but no {SPEC_FILE}: not a campaign directory of this tool",
                dir.display()
            ))
        }
    }
    if !resume && !parts.is_empty() {
        return Err(format!(
            "{} already holds {} parts: pass --resume to continue it, or use an empty --out",
            dir.display(),
            parts.len()
        ));
    }
    if resume {
        output::ids_present(dir)
    } else {
        Ok(Default::default())
    }
}

/// Run a shard of the campaign into `dir`: Parquet parts, and the CSV log of each
/// `log_ids` run as `_logs/run-<id>.csv` (names starting with `_` are not dataset files).
pub fn run_to_dir(c: &Campaign, dir: &Path, o: &Options) -> Result<Summary, String> {
    let present = prepare(c, dir, o.resume)?;
    let range = o.shard.ids(c.total());
    let todo = range.clone().filter(|id| !present.contains(id)).count() as u64;
    let skipped = (range.end - range.start) - todo;
    let pool = pool(o.threads)?;
    let meter = Meter::new(o.progress, todo);
    let size = c.spec.part_size;
    let mut summary = Summary { ran: 0, skipped, failed: 0, parts: 0, seconds: 0.0 };
    let start = Instant::now();
    let mut block = range.start / size;
    while block * size < range.end {
        let lo = (block * size).max(range.start);
        let hi = ((block + 1) * size).min(range.end);
        block += 1;
        let ids: Vec<u64> = (lo..hi).filter(|id| !present.contains(id)).collect();
        if ids.is_empty() {
            continue;
        }
        let results = pool.install(|| {
            ids.par_iter()
                .map(|&id| {
                    let r = c.run(id, c.spec.log_ids.contains(&id));
                    meter.inc();
                    r
                })
                .collect::<Result<Vec<_>, _>>()
        })?;
        let mut rows = Vec::with_capacity(results.len());
        for (row, log) in results {
            if let Some(run) = log {
                crate::csv::write(&run, &dir.join("_logs").join(format!("run-{}.csv", row.id)))?;
            }
            rows.push(row);
        }
        summary.ran += rows.len() as u64;
        summary.failed += rows.iter().filter(|r| r.failed).count() as u64;
        let bytes = output::to_parquet_bytes(&output::batch(c, &rows)?)?;
        let (first, last) = (ids[0], ids[ids.len() - 1]);
        output::write_atomic(dir, &output::part_name(first, last), &bytes)?;
        summary.parts += 1;
    }
    meter.finish();
    summary.seconds = start.elapsed().as_secs_f64();
    Ok(summary)
}

//! A campaign's Parquet content depends only on the spec: not on threads, shards or resume.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use arrow_array::RecordBatch;
use ftc_campaign::{load_str, output, run_to_dir, Campaign, Options, Progress, Shard};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use std::path::{Path, PathBuf};

/// 2 controllers x 40 Sobol points of 2 s runs (80 runs), parts of 16 runs.
const SPEC: &str = r#"{
  "name": "determinism",
  "base": "paper-case1-dx-p3cm",
  "set": {"duration": 2.0, "transient": 0.5},
  "factors": [
    {"path": "controller", "name": "controller", "values": [{"type": "ftc"}, {"type": "smc_ndo"}],
     "labels": ["ftc", "smc_ndo"]},
    {"path": "plant.com_offset[0]", "range": [-0.08, 0.08]},
    {"path": "plant.effectiveness[0]", "also": ["plant.effectiveness[1]"], "range": [0.05, 1.0]},
    {"path": "plant.fault_time", "range": [0.2, 1.5]}
  ],
  "design": {"type": "sobol", "runs": 40},
  "seed": 11,
  "part_size": 16
}"#;

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ftc-campaign-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn read_dir(dir: &Path) -> Vec<RecordBatch> {
    let mut out = Vec::new();
    for p in output::parts(dir).unwrap() {
        let f = std::fs::File::open(p).unwrap();
        for b in ParquetRecordBatchReaderBuilder::try_new(f).unwrap().build().unwrap() {
            out.push(b.unwrap());
        }
    }
    out
}

/// All rows, concatenated in id order (parts are named by their first id).
fn table(dir: &Path) -> RecordBatch {
    let batches = read_dir(dir);
    let t = arrow_select::concat::concat_batches(&batches[0].schema(), &batches).unwrap();
    let ids = t.column(0).as_any().downcast_ref::<arrow_array::UInt64Array>().unwrap();
    assert!(ids.values().windows(2).all(|w| w[0] < w[1]), "ids not strictly increasing");
    t
}

fn run(c: &Campaign, dir: &Path, threads: usize, shard: Shard, resume: bool) {
    let o = Options { threads: Some(threads), shard, resume, progress: Progress::Off };
    run_to_dir(c, dir, &o).unwrap();
}

#[test]
fn same_content_for_1_and_2_threads_and_1_and_3_shards() {
    let c = load_str(SPEC).unwrap();
    assert_eq!(c.total(), 80);
    let (a, b, s) = (tmp("t1"), tmp("t2"), tmp("s3"));
    run(&c, &a, 1, Shard::ALL, false);
    run(&c, &b, 2, Shard::ALL, false);
    for i in 0..3 {
        run(&c, &s, 2, Shard::new(i, 3).unwrap(), i > 0);
    }
    let (ta, tb, ts) = (table(&a), table(&b), table(&s));
    assert_eq!(ta.num_rows(), 80);
    assert_eq!(ta, tb, "1 thread vs 2 threads");
    assert_eq!(ta, ts, "1 shard vs 3 shards");
    // Shard boundaries (26, 53) split the 16-run blocks: more parts, same rows.
    assert!(output::parts(&s).unwrap().len() > output::parts(&a).unwrap().len());
    // Some runs fail and some do not, so `failed` and `failure_time` are exercised.
    let failed = ta.column_by_name("failed").unwrap();
    let failed = failed.as_any().downcast_ref::<arrow_array::BooleanArray>().unwrap();
    let n = failed.true_count();
    assert!(n > 0 && n < 80, "{n} of 80 failed");
    for d in [a, b, s] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn resume_skips_present_ids_and_completes_the_campaign() {
    let c = load_str(SPEC).unwrap();
    let (full, part) = (tmp("full"), tmp("resume"));
    run(&c, &full, 2, Shard::ALL, false);
    run(&c, &part, 2, Shard::new(1, 2).unwrap(), false);
    let before = output::parts(&part).unwrap();
    let o =
        Options { threads: Some(2), resume: true, progress: Progress::Off, ..Default::default() };
    let s = run_to_dir(&c, &part, &o).unwrap();
    assert_eq!((s.ran, s.skipped), (40, 40));
    for p in &before {
        assert!(p.exists(), "resume must keep {}", p.display());
    }
    assert_eq!(table(&full), table(&part));
    // Running again without --resume is refused: the directory already holds parts.
    let e = run_to_dir(&c, &part, &Options { progress: Progress::Off, ..Default::default() })
        .unwrap_err();
    assert!(e.contains("--resume"), "{e}");
    let _ = std::fs::remove_dir_all(full);
    let _ = std::fs::remove_dir_all(part);
}

#[test]
fn early_stop_keeps_the_verdict_and_the_failure_time() {
    let stop = load_str(SPEC).unwrap();
    let full = load_str(&SPEC.replace(
        r#""part_size": 16"#,
        r#""part_size": 16,
        "envelope": {"stop_early": false}"#,
    ))
    .unwrap();
    let mut failed = 0;
    for id in 0..stop.total() {
        let (a, la) = stop.run(id, true).unwrap();
        // Without a log the metrics stream from the rows: the same row, bit for bit.
        assert_eq!(stop.run(id, false).unwrap().0, a, "run {id}");
        let (b, lb) = full.run(id, true).unwrap();
        assert_eq!((a.failed, a.failure_time), (b.failed, b.failure_time), "run {id}");
        let (la, lb) = (la.unwrap(), lb.unwrap());
        if a.failed {
            failed += 1;
            // Stopped at the failing sample: the log ends there, the full one runs on.
            let t = a.failure_time.unwrap();
            assert_eq!(*la.data[0].last().unwrap(), t, "run {id}");
            assert!(lb.len() > la.len());
        } else {
            assert_eq!(a.metrics, b.metrics, "run {id}");
            assert_eq!(la.len(), lb.len());
        }
        // With the default envelope, `failed` is exactly "not bounded" of the full run.
        let s = full.scenario(id).unwrap();
        let m = ftc_core::metrics::compute(&lb, &s);
        assert_eq!(a.failed, !m.bounded, "run {id}");
    }
    assert!(failed > 0);
}

#[test]
fn run_scenario_is_what_simulate_replays() {
    let c = load_str(SPEC).unwrap();
    let id = 57;
    let s = c.scenario(id).unwrap();
    let (seed, values) = c.point(id);
    assert_eq!(s.name, "determinism-57");
    // id 57 = outer 1 (smc_ndo) x inner 17.
    assert_eq!(s.controller.name(), "smc_ndo");
    let x = values[1].0.as_f64().unwrap();
    assert_eq!(s.plant.com_offset[0], x);
    assert!((-0.08..0.08).contains(&x));
    assert_eq!(s.plant.effectiveness[0], s.plant.effectiveness[1]);
    assert_eq!(s.duration, 2.0);
    // The same inner point for both controllers (ids 17 and 57), other points elsewhere.
    assert_eq!(c.point(17).1[1].0, values[1].0);
    assert_eq!(c.point(17).0, seed);
    assert_ne!(c.point(18).1[1].0, values[1].0);
    let (row, log) = c.run(id, true).unwrap();
    let replay = ftc_core::sim::simulate(&s).unwrap();
    let log = log.unwrap();
    let n = log.len();
    for (a, b) in log.data.iter().zip(replay.data.iter()) {
        assert_eq!(a[..], b[..n]);
    }
    assert_eq!(row.id, id);
}

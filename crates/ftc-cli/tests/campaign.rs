//! `ftc campaign` and `ftc simulate` as a user runs them: bad specs are refused with the
//! JSON path and what is allowed, exit 2, and leave nothing behind.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::PathBuf;
use std::process::Command;

fn ftc() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ftc"))
}

fn tmp(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ftc-cli-campaign-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const GOOD: &str = r#"{"name": "c", "base": "paper-case1-dx-p3cm", "set": {"duration": 0.5},
  "factors": [{"path": "plant.com_offset[0]", "range": [-0.05, 0.05]}],
  "design": {"type": "monte_carlo", "runs": 6}, "seed": 3, "part_size": 4}"#;

/// Run `ftc campaign` on `spec` (extra args after), expecting exit 2 and `needles` in stderr;
/// the output directory must not exist afterwards.
fn refused(tag: &str, spec: &str, extra: &[&str], needles: &[&str]) {
    let d = tmp(tag);
    let f = d.join("spec.json");
    std::fs::write(&f, spec).unwrap();
    let out_dir = d.join("out");
    let out =
        ftc().arg("campaign").arg(&f).arg("--out").arg(&out_dir).args(extra).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{tag}: {err}");
    assert!(!err.contains("panicked"), "{tag}: {err}");
    for n in needles {
        assert!(err.contains(n), "{tag}: `{n}` missing from: {err}");
    }
    assert!(!out_dir.exists(), "{tag}: a refused spec must write nothing");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_specs_are_refused_with_path_and_allowed_values() {
    refused("unknown-field", &GOOD.replace("\"seed\"", "\"sed\""), &[], &["sed", "seed"]);
    refused(
        "unknown-path",
        &GOOD.replace("plant.com_offset[0]", "plant.com_ofset[0]"),
        &[],
        &["factors[0].path", "com_ofset", "com_offset", "effectiveness"],
    );
    refused(
        "empty-range",
        &GOOD.replace("[-0.05, 0.05]", "[0.05, 0.05]"),
        &[],
        &["factors[0].range", "empty", "min < max"],
    );
    refused(
        "out-of-range-factor",
        &GOOD
            .replace("plant.com_offset[0]", "plant.effectiveness[0]")
            .replace("[-0.05, 0.05]", "[0.5, 1.5]"),
        &[],
        &["factors[0]", "effectiveness", "[0, 1]"],
    );
    refused(
        "unknown-metric",
        &GOOD.replace("\"seed\": 3", "\"metrics\": [\"rms_eror\"]"),
        &[],
        &["metrics[0]", "rms_eror", "rms_error", "time_outside_constraint"],
    );
    refused(
        "unknown-design",
        &GOOD.replace("monte_carlo", "halton"),
        &[],
        &["design", "halton", "grid", "latin_hypercube", "sobol"],
    );
    refused("shard-malformed", GOOD, &["--shard", "3/3"], &["--shard", "3/3", "0 ≤ I < N"]);
    refused("shard-text", GOOD, &["--shard", "a/b"], &["--shard", "I/N"]);
    refused("threads", GOOD, &["--threads", "0"], &["--threads", "≥ 1"]);
}

#[test]
fn campaign_writes_parts_and_show_replays_a_run() {
    let d = tmp("good");
    let f = d.join("spec.json");
    std::fs::write(&f, GOOD).unwrap();
    let out_dir = d.join("out");
    let out = ftc()
        .arg("campaign")
        .arg(&f)
        .arg("--out")
        .arg(&out_dir)
        .args(["--progress", "plain"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let mut names: Vec<String> = std::fs::read_dir(&out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "_campaign.json",
            "part-000000000000-000000000003.parquet",
            "part-000000000004-000000000005.parquet"
        ]
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("6/6 runs") && err.contains("runs/s"), "{err}");
    // --show prints run 4's scenario; `ftc simulate` takes it as a file.
    let shown = ftc().arg("campaign").arg(&f).args(["--show", "4"]).output().unwrap();
    assert!(shown.status.success());
    let s: serde_json::Value = serde_json::from_slice(&shown.stdout).unwrap();
    assert_eq!(s["name"], "c-4");
    assert_eq!(s["duration"], 0.5);
    let x = s["plant"]["com_offset"][0].as_f64().unwrap();
    assert!((-0.05..0.05).contains(&x) && x != 0.03, "{x}");
    let bad = ftc().arg("campaign").arg(&f).args(["--show", "6"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("allowed 0..5"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn simulate_writes_nothing_without_out() {
    let d = tmp("quiet");
    let out = ftc().current_dir(&d).args(["simulate", "paper-case2", "--duration", "0.2"]).output();
    let out = out.unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0, "simulate without --out wrote files");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn simulate_csv_values_are_the_core_run_bit_for_bit() {
    let d = tmp("bits");
    let csv = d.join("r.csv");
    let out = ftc()
        .args(["simulate", "paper-case2-smc-ndo", "--duration", "1", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    let mut s = ftc_core::scenario::resolve_preset("paper-case2-smc-ndo").unwrap().remove(0);
    s.duration = 1.0;
    let run = ftc_core::sim::simulate(&s).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), run.len());
    for (k, line) in rows.iter().enumerate() {
        for (i, cell) in line.split(',').enumerate() {
            let v: f64 = cell.parse().unwrap();
            assert_eq!(v.to_bits(), run.data[i][k].to_bits(), "row {k} col {i}");
        }
    }
    let _ = std::fs::remove_dir_all(&d);
}

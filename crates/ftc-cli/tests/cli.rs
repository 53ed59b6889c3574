//! The CLI as a user runs it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

fn ftc() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ftc"))
}

#[test]
fn presets_lists_the_paper_cases() {
    let out = ftc().arg("presets").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for name in ["paper-case1", "paper-case2", "paper-case2-smc-ndo", "paper-case1-dx-p4.5cm"] {
        assert!(text.contains(name), "{name} missing from:\n{text}");
    }
}

#[test]
fn simulate_writes_csv_and_summary() {
    let dir = std::env::temp_dir().join(format!("ftc-cli-test-{}", std::process::id()));
    let csv = dir.join("run.csv");
    let out = ftc()
        .args(["simulate", "paper-case2", "--duration", "2", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for member in ["paper-case2-constrained", "paper-case2-unconstrained", "paper-case2-smc-ndo"] {
        let text = std::fs::read_to_string(dir.join(format!("run.{member}.csv"))).unwrap();
        assert!(text.starts_with("time,roll,pitch,yaw"));
        assert_eq!(text.lines().count(), 2001, "{member}");
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run.summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary.as_array().unwrap().len(), 3);
    assert!(summary[0]["rms_error"].as_array().unwrap().len() == 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_scenario_file_fails_with_path_and_field() {
    let dir = std::env::temp_dir().join(format!("ftc-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.json");
    std::fs::write(&f, r#"{"name": "x", "plant": {"effectivness": [1, 1, 1]}}"#).unwrap();
    let out = ftc().args(["simulate"]).arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.json") && err.contains("effectivness"), "{err}");
    std::fs::write(&f, r#"{"name": "x", "plant": {"effectiveness": [1, 1.5, 1]}}"#).unwrap();
    let out = ftc().args(["simulate"]).arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("effectiveness[1]") && err.contains("[0, 1]"), "{err}");
    std::fs::write(&f, "{ not json").unwrap();
    let out = ftc().args(["simulate"]).arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = ftc().args(["simulate", "no-such-preset"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("known presets"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `ftc <sub> --help` prints that subcommand's usage (with its own flags) and exits 0.
#[test]
fn each_subcommand_has_help() {
    let subs: [(&str, &[&str]); 9] = [
        ("presets", &[]),
        ("airframe", &["check", "ssv"]),
        ("show", &["<PRESET>"]),
        ("registry", &[]),
        ("channels", &[]),
        ("simulate", &["<preset|file.json>", "--out", "--summary", "--duration"]),
        ("metrics", &["<run.csv>", "--scenario", "--stopped-early"]),
        ("campaign", &["<SPEC.json>", "--out", "--threads", "--shard", "--resume", "--show"]),
        ("completions", &["bash", "zsh", "fish"]),
    ];
    for (sub, flags) in subs {
        let out = ftc().args([sub, "--help"]).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{sub}: {text}");
        assert!(text.contains(&format!("Usage: ftc {sub}")), "{sub}:\n{text}");
        for f in flags {
            assert!(text.contains(f), "{sub}: `{f}` missing from:\n{text}");
        }
    }
    let top = ftc().arg("--help").output().unwrap();
    assert!(top.status.success());
    let text = String::from_utf8_lossy(&top.stdout);
    let subs = ["presets", "show", "registry", "channels", "simulate", "metrics", "campaign"];
    for sub in subs.into_iter().chain(["airframe", "completions"]) {
        assert!(text.contains(sub), "{sub} missing from:\n{text}");
    }
}

#[test]
fn version_names_the_package_version() {
    let out = ftc().arg("--version").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.trim(), format!("ftc {}", env!("CARGO_PKG_VERSION")));
}

/// A bad flag, a missing argument or a bad value: exit 2, the error names it, usage follows,
/// and nothing runs.
#[test]
fn usage_errors_exit_2_with_usage() {
    let cases: [(&[&str], &[&str]); 6] = [
        (&["simulate", "paper-case2", "--bogus"], &["--bogus", "Usage: ftc simulate"]),
        (&["simulate"], &["<preset|file.json>", "Usage: ftc simulate"]),
        (&["simulate", "paper-case2", "--duration", "x"], &["--duration", "x"]),
        (&["campaign", "spec.json"], &["--out", "Usage: ftc campaign"]),
        (&["campaign", "spec.json", "--out", "d", "--progress", "loud"], &["loud", "plain"]),
        (&["frobnicate"], &["frobnicate", "Usage: ftc"]),
    ];
    for (args, needles) in cases {
        let out = ftc().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` missing from:\n{err}");
        }
        assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    }
}

#[test]
fn completions_cover_the_subcommands() {
    for shell in ["bash", "zsh", "fish"] {
        let out = ftc().args(["completions", shell]).output().unwrap();
        assert!(out.status.success(), "{shell}");
        let text = String::from_utf8_lossy(&out.stdout);
        for word in ["simulate", "campaign", "duration", "shard", "progress"] {
            assert!(text.contains(word), "{shell}: `{word}` missing");
        }
    }
    let out = ftc().args(["completions", "tcsh"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn airframe_check_prints_the_figures_of_every_family_file() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/airframes");
    let files: Vec<String> =
        ["crazyflie", "small", "iris", "lee"].iter().map(|a| format!("{dir}/{a}.json")).collect();
    let out = ftc().args(["airframe", "check"]).args(&files).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    for f in &files {
        assert!(text.contains(f.as_str()), "{text}");
    }
    // lee: hover at ϖ_max/√2 = 707.1 rad/s, thrust-to-weight 2, τ_m = 0.05 s.
    assert!(text.contains("707.1 rad/s") && text.contains("2.000"), "{text}");
    assert!(text.contains("motor bandwidth 1/tau_m   20.0 rad/s"), "{text}");
    assert_eq!(text.matches("moment authority at hover").count(), 4);
}

#[test]
fn airframe_check_refuses_a_bad_file_naming_its_json_path() {
    let dir = std::env::temp_dir().join(format!("ftc-cli-airframe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let lee = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/airframes/lee.json");
    let text = std::fs::read_to_string(lee).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, text.replace("\"value\": 4.34", "\"value\": -4.34")).unwrap();
    let out = ftc().args(["airframe", "check", lee]).arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.json: field `mass.value`") && err.contains("-4.34"), "{err}");
    assert!(err.contains("1 of 2 file(s) refused"), "{err}");
    // The good file's figures are still printed.
    assert!(String::from_utf8_lossy(&out.stdout).contains("lee.json"));
    let ssv = dir.join("lee.ssv");
    let out = ftc().args(["airframe", "ssv", lee, "--out"]).arg(&ssv).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&ssv).unwrap();
    assert!(text.contains(r#"name="QuadrotorPlant.rotor_level"><ssv:Boolean value="true"/>"#));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `ftc metrics` on the CSV `simulate --out` wrote gives the summary `simulate` wrote, to the
/// byte; a CSV that is not a run is refused with exit 2, naming the file and the header.
#[test]
fn metrics_of_a_logged_run_equal_the_simulate_summary() {
    let dir = std::env::temp_dir().join(format!("ftc-cli-metrics-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    let preset = "hardened-case2-constrained";
    let sim = ftc().args(["simulate", preset, "--duration", "3", "--out"]).arg(&csv).output();
    assert!(sim.unwrap().status.success());
    let text = String::from_utf8(ftc().args(["show", preset]).output().unwrap().stdout).unwrap();
    // The run flew 3 s: the scenario file says so, or `steps` would not match.
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["duration"] = 3.0.into();
    let spec = dir.join("s.json");
    std::fs::write(&spec, v.to_string()).unwrap();
    let out = ftc().arg("metrics").arg(&csv).arg("--scenario").arg(&spec).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let got: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let summary = std::fs::read_to_string(dir.join("run.summary.json")).unwrap();
    let want: serde_json::Value = serde_json::from_str(&summary).unwrap();
    assert_eq!(got, want);
    // `ftc channels` names the CSV's columns in order.
    let channels = ftc().arg("channels").output().unwrap().stdout;
    let channels: Vec<String> = serde_json::from_slice(&channels).unwrap();
    let run_csv = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(run_csv.lines().next().unwrap(), channels.join(","));

    let out = ftc().arg("metrics").arg(&spec).args(["--scenario", preset]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("s.json: CSV header"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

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

//! The `fmu-fuzz` binary's arguments as a user gives them: help for each check, usage errors
//! that exit 2 before any FMU is loaded.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

fn fmu_fuzz() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fmu-fuzz"))
}

/// `fmu-fuzz <check> --help` prints that check's usage with its own flags and exits 0.
#[test]
fn each_check_has_help() {
    let checks: [(&str, &[&str]); 4] = [
        ("fuzz", &["--calls", "--seed", "--fmi", "--statuses", "--fmu", "FtcController"]),
        ("params", &["--markdown"]),
        ("threads", &["--instances", "--steps", "--fmu"]),
        ("soak", &["--seconds", "--controller", "--sine", "--per-minute", "PidController"]),
    ];
    for (check, flags) in checks {
        let out = fmu_fuzz().args([check, "--help"]).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{check}: {text}");
        assert!(text.contains(&format!("Usage: fmu-fuzz {check}")), "{check}:\n{text}");
        for f in flags {
            assert!(text.contains(f), "{check}: `{f}` missing from:\n{text}");
        }
    }
    let out = fmu_fuzz().arg("--version").output().unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        format!("fmu-fuzz {}", env!("CARGO_PKG_VERSION"))
    );
}

/// A bad flag, value or FMU name, or no check: exit 2, the error names what was wrong (and
/// the allowed values), usage follows, and nothing runs.
#[test]
fn usage_errors_exit_2_with_usage() {
    let cases: [(&[&str], &[&str]); 6] = [
        (&["fuzz", "--bogus"], &["--bogus", "Usage: fmu-fuzz fuzz"]),
        (&["fuzz", "--fmi", "4"], &["--fmi", "4", "both"]),
        (&["fuzz", "--calls", "many"], &["--calls", "many"]),
        (&["threads", "--fmu", "Nope"], &["Nope", "QuadrotorPlant"]),
        (&["soak", "--controller", "QuadrotorPlant"], &["--controller", "FtcController"]),
        (&[], &["Usage: fmu-fuzz"]),
    ];
    for (args, needles) in cases {
        let out = fmu_fuzz().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` missing from:\n{err}");
        }
        assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    }
}

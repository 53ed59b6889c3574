//! Short forms of the FMU robustness checks, through the real C ABI. The shared
//! libraries are the cdylibs cargo builds for this crate's dependencies
//! (`target/<profile>/deps/libfmu_*.so`), so these run on a fresh clone without
//! `cargo xtask fmu`. Long forms: `cargo run --release -p fmu-fuzz -- <fuzz|params|threads|soak>`
//! (see docs/reliability.md).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmu_fuzz::ffi::{find_library, Api, FMUS};
use fmu_fuzz::md::ModelDescription;
use fmu_fuzz::sim::Fmu;

/// 25 000 fuzzed calls per FMU and seed, two seeds: every status allowed, no failure.
#[test]
fn call_sequence_fuzz_short() {
    for (model, _) in FMUS {
        let api = Api::load(&find_library(model).unwrap()).unwrap();
        let md = ModelDescription::of(model).unwrap();
        for seed in [11, 12] {
            let r = fmu_fuzz::fuzz::run(&api, &md, seed, 25_000);
            println!("{}", r.summary());
            assert_eq!(r.failure_count, 0, "{}: {:#?}", r.summary(), r.failures);
            // The run reached every part of the surface it is meant to reach.
            let calls: std::collections::BTreeSet<&str> =
                r.statuses.keys().map(|(c, _)| c.as_str()).collect();
            for c in [
                "fmi2DoStep",
                "fmi2SetFMUstate",
                "fmi2DeSerializeFMUstate",
                "fmi2FreeFMUstate",
                "fmi2ExitInitializationMode",
                "fmi2SetReal",
                "fmi2GetReal",
            ] {
                assert!(calls.contains(c), "{model}: {c} never called");
            }
            let ok_steps = r
                .statuses
                .get(&("fmi2DoStep".to_string(), "fmi2OK".to_string()))
                .copied()
                .unwrap_or(0);
            assert!(ok_steps > 500, "{model}: only {ok_steps} successful steps");
            assert!(r.corrupt_blobs_rejected > 50 && r.states_restored > 50, "{}", r.summary());
            assert!(!r.statuses.keys().any(|(_, s)| s == "fmi2Fatal"), "{}", r.summary());
        }
    }
}

/// The same seed gives the same run (statuses and counts).
#[test]
fn fuzz_is_reproducible_from_its_seed() {
    let api = Api::load(&find_library("QuadrotorPlant").unwrap()).unwrap();
    let md = ModelDescription::of("QuadrotorPlant").unwrap();
    let a = fmu_fuzz::fuzz::run(&api, &md, 99, 5_000);
    let b = fmu_fuzz::fuzz::run(&api, &md, 99, 5_000);
    assert_eq!(a.statuses, b.statuses);
    assert_eq!(a.summary(), b.summary());
}

/// 16 instances of each FMU in 16 threads equal 16 sequential runs bit for bit.
#[test]
fn sixteen_threads_equal_sequential_runs() {
    for (model, _) in FMUS {
        let fmu = Fmu::load(model).unwrap();
        let (seq, par) = fmu_fuzz::threads::compare(&fmu, 16, 1_500).unwrap();
        assert_eq!(seq.len(), 16);
        assert_eq!(seq, par, "{model}: parallel runs differ from sequential ones");
        let mut fps: Vec<u64> = seq.iter().map(|r| r.fingerprint.0).collect();
        fps.sort();
        fps.dedup();
        assert_eq!(fps.len(), 16, "{model}: the 16 runs must be distinct trajectories");
    }
}

/// Every parameter outside its range is refused with fmi2Error and a message naming it,
/// its value and its range; so are the invalid combinations.
#[test]
fn every_bad_parameter_is_refused_with_a_named_message() {
    let (results, combos, summary) = fmu_fuzz::params::run_all().unwrap();
    println!("{summary}");
    assert!(results.len() > 150, "{summary}");
    for r in &results {
        assert!(r.ok(), "{}.{}: {:#?}", r.model, r.name, r.probes);
    }
    for c in &combos {
        assert!(c.refused_at == "init" && c.message_ok, "{c:#?}");
    }
}

/// The table in docs/reliability.md is the one `fmu-fuzz params --markdown` prints.
#[test]
fn parameter_table_in_docs_is_current() {
    let (results, combos, _) = fmu_fuzz::params::run_all().unwrap();
    let table = fmu_fuzz::params::markdown(&results, &combos);
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/reliability.md"))
            .unwrap();
    let (begin, end) = ("<!-- parameter table: begin -->\n", "<!-- parameter table: end -->");
    let i = doc.find(begin).expect("begin marker") + begin.len();
    let j = doc.find(end).expect("end marker");
    assert!(
        doc[i..j] == table,
        "docs/reliability.md parameter table is stale: regenerate with \
        `cargo run --release -p fmu-fuzz -- params --markdown`"
    );
}

/// Soak, short form: 60 s at 1 kHz closed loop through the three FMUs, both controllers,
/// twice: bounded, finite, bit-identical.
#[test]
fn closed_loop_soak_short() {
    for c in ["FtcController", "SmcNdoController"] {
        let a = fmu_fuzz::soak::run(c, 60, false).unwrap();
        let b = fmu_fuzz::soak::run(c, 60, false).unwrap();
        println!("{}", a.summary());
        assert_eq!(a.nonfinite, 0, "{}", a.summary());
        assert_eq!(a.out_of_bounds, 0, "{}", a.summary());
        assert_eq!(a.fingerprint, b.fingerprint, "{c}: two runs differ");
    }
}

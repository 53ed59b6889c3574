//! Short forms of the FMU robustness checks, through the real C ABI. The shared
//! libraries are the cdylibs cargo builds for this crate's dependencies
//! (`target/<profile>/deps/libfmu_*.so`), so these run on a fresh clone without
//! `cargo xtask fmu`. Long forms: `cargo run --release -p fmu-fuzz -- <fuzz|params|threads|soak>`
//! (see docs/reliability.md).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmu_fuzz::ffi::{find_library, Api, Fmu, FMUS};
use fmu_fuzz::ffi3::Api3;
use fmu_fuzz::fuzz3::ModelDescription3;
use fmu_fuzz::md::ModelDescription;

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

/// The FMI 3.0 surface, short form: 20 000 fuzzed fmi3 calls per FMU and seed (13, 14), every
/// status allowed by the FMI 3.0 mirror, no failure, and the run reached the interfaces,
/// the event mode, the clock and the cross-version calls it is meant to reach.
#[test]
fn fmi3_call_sequence_fuzz_short() {
    for (model, _) in FMUS {
        let path = find_library(model).unwrap();
        let (api, api3) = (Api::load(&path).unwrap(), Api3::load(&path).unwrap());
        let md = ModelDescription::of(model).unwrap();
        let md3 = ModelDescription3::of(model).unwrap();
        for seed in [13, 14] {
            let r = fmu_fuzz::fuzz3::run3(&api, &api3, &md, &md3, seed, 20_000);
            println!("{}", r.summary());
            assert_eq!(r.failure_count, 0, "{}: {:#?}", r.summary(), r.failures);
            assert!(r.calls >= 20_000);
            let n = |call: &str, st: &str| {
                r.statuses.get(&(call.to_string(), st.to_string())).copied().unwrap_or(0)
            };
            let mut reached = vec![
                ("fmi3InstantiateCoSimulation", "instance"),
                ("fmi3InstantiateModelExchange", "NULL"),
                ("fmi3DoStep", "fmi3OK"),
                ("fmi3DoStep", "fmi3Error"),
                ("fmi3GetFloat64", "fmi3OK"),
                ("fmi3SetFloat64", "fmi3OK"),
                ("fmi3GetInt64", "fmi3OK"),
                ("fmi3GetFloat32", "fmi3Error"),
                ("fmi3SetFMUState", "fmi3OK"),
                ("fmi3DeserializeFMUState", "fmi3OK"),
                ("fmi3DeserializeFMUState", "fmi3Error"),
                ("fmi3FreeFMUState", "fmi3OK"),
                ("fmi3Reset", "fmi3OK"),
                ("fmi2DeSerializeFMUstate", "fmi2Error"),
                ("fmi2DoStep", "fmi2Error"),
                ("fmi3GetIntervalDecimal", "fmi3Error"),
            ];
            if md3.clock_vr.is_some() {
                reached.extend([
                    ("fmi3InstantiateScheduledExecution", "instance"),
                    ("fmi3ActivateModelPartition", "fmi3OK"),
                    ("fmi3EnterEventMode", "fmi3OK"),
                    ("fmi3SetClock", "fmi3OK"),
                    ("fmi3UpdateDiscreteStates", "fmi3OK"),
                    ("fmi3EnterStepMode", "fmi3OK"),
                    ("fmi3GetIntervalDecimal", "fmi3OK"),
                    ("fmi3GetClock", "fmi3OK"),
                ]);
            } else {
                reached.push(("fmi3InstantiateScheduledExecution", "NULL"));
            }
            for (call, st) in reached {
                assert!(n(call, st) > 0, "{model}: {call} never returned {st}: {}", r.summary());
            }
            assert!(n("fmi3DoStep", "fmi3OK") + n("fmi3ActivateModelPartition", "fmi3OK") > 300);
            assert!(!r.statuses.keys().any(|(_, s)| s == "fmi3Fatal"), "{}", r.summary());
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

/// The FMI 3.0 fuzzer is reproducible from its seed too.
#[test]
fn fmi3_fuzz_is_reproducible_from_its_seed() {
    let path = find_library("SmcNdoController").unwrap();
    let (api, api3) = (Api::load(&path).unwrap(), Api3::load(&path).unwrap());
    let md = ModelDescription::of("SmcNdoController").unwrap();
    let md3 = ModelDescription3::of("SmcNdoController").unwrap();
    let a = fmu_fuzz::fuzz3::run3(&api, &api3, &md, &md3, 99, 5_000);
    let b = fmu_fuzz::fuzz3::run3(&api, &api3, &md, &md3, 99, 5_000);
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

/// Soak, short form: 60 s at 1 kHz closed loop through the three FMUs, every controller,
/// twice: bounded, finite, bit-identical.
#[test]
fn closed_loop_soak_short() {
    for c in fmu_fuzz::soak::CONTROLLERS {
        let a = fmu_fuzz::soak::run(c, 60, false).unwrap();
        let b = fmu_fuzz::soak::run(c, 60, false).unwrap();
        println!("{}", a.summary());
        assert_eq!(a.nonfinite, 0, "{}", a.summary());
        assert_eq!(a.out_of_bounds, 0, "{}", a.summary());
        assert_eq!(a.fingerprint, b.fingerprint, "{c}: two runs differ");
    }
}

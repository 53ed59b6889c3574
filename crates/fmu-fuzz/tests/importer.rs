//! The importer the parameter, thread and soak checks run on (fmu-harness's `Unit`), through
//! both FMI versions of one library: what it adds to the calls the harness binary makes
//! (integers, arrays, refusals carrying the FMU's messages) works alike in both.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmu_fuzz::ffi::{Fmu, Unit};
use fmu_support::md3::ModelDescription;
use std::path::Path;

/// AttitudeReference with its roll steps switched off (`roll_step_count` = 0, an integer),
/// stepped 1.5 s: both versions give the same outputs bit for bit, and the roll reference
/// stays 0 past the first step time (1 s, where the default profile steps to 0.087 rad).
/// A count out of range and arrays of different lengths are refused, naming the call.
#[test]
fn both_versions_set_integers_and_read_arrays_alike() {
    let fmu = Fmu::load("AttitudeReference").unwrap();
    let md3 = ModelDescription::of("AttitudeReference").unwrap();
    let three = Unit::open3(&fmu.path, &md3, "three", Path::new("/tmp")).unwrap();
    let units = [fmu.instance("two").unwrap(), three];
    let names: Vec<String> = units[0].float_outputs().map(|v| v.name.clone()).collect();
    let mut traces = Vec::new();
    for (u, (call, status)) in
        units.iter().zip([("fmi2SetInteger", "fmi2Error"), ("fmi3SetInt32", "fmi3Error")])
    {
        let count = u.vr("roll_step_count").unwrap();
        let e = u.set_integers(&[count], &[5]).unwrap_err();
        assert!(e.contains(&format!("{call} returned {status} (3): ")), "{e}");
        assert!(e.contains("`roll_step_count`"), "the FMU's message: {e}");
        u.set_integers(&[count], &[0]).unwrap();
        let e = u.set_reals(&[count, count], &[1.0]).unwrap_err();
        assert!(e.contains("set_reals: 2 value references but 1 values"), "{e}");
        u.initialize(0.0).unwrap();
        let vrs: Vec<u32> = names.iter().map(|n| u.vr(n).unwrap()).collect();
        let mut y = vec![f64::NAN; vrs.len()];
        let (mut t, mut trace) = (0.0, Vec::new());
        for _ in 0..1500 {
            u.do_step(t, 1e-3).unwrap();
            t += 1e-3;
            u.get_reals(&vrs, &mut y).unwrap();
            trace.extend(y.iter().map(|x| x.to_bits()));
        }
        assert_eq!(u.get(u.vr("roll_ref").unwrap()).unwrap(), 0.0, "roll steps are off");
        traces.push(trace);
    }
    assert_eq!(traces[0], traces[1], "FMI 2.0 and 3.0 differ");
}

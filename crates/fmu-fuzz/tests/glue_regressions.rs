//! One test per fmu-glue fix the fuzzer (or a review) found, through the C ABI: each pins the
//! behaviour the fix introduced (the fuzzer first showed the old behaviour, quoted per test).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmu_fuzz::ffi::{status_name, Fmu, Unit, ERROR, OK};
use std::ptr::null_mut;

fn messages(i: &Unit) -> String {
    i.sink.take().into_iter().map(|e| e.message).collect::<Vec<_>>().join(" | ")
}

/// One FMU for the importer, and its fmi-sys binding for the calls the importer does not
/// make (on the importer's instances: the same library, loaded twice, is mapped once).
fn load(model: &str) -> (Fmu, Api) {
    let fmu = Fmu::load(model).unwrap();
    let api = Api::load(&fmu.path).unwrap();
    (fmu, api)
}

/// An instance name of white space only is refused, as FMI 2.0 asks (2.1.5: at least one
/// character that is not white space). Before, fmi2Instantiate accepted "  \t" (the FMI 3.0
/// functions already refused it).
#[test]
fn fmi2_instantiate_refuses_a_blank_name() {
    let (fmu, _) = load("AttitudeReference");
    for name in ["", "  \t"] {
        match fmu.instance(name) {
            Ok(_) => panic!("fmi2Instantiate accepted the instance name {name:?}"),
            Err(e) => assert!(e.contains("empty or only white space"), "{e}"),
        }
    }
    assert!(fmu.instance(" a\tb ").is_ok());
}

/// A state belongs to the instance that made it: freeing it through another instance is
/// refused (before: freed under its owner, which then held a dangling handle).
#[test]
fn fmu_state_of_another_instance_is_not_freed() {
    let (fmu, api) = load("AttitudeReference");
    let a = fmu.instance("a").unwrap();
    let ca = a.component();
    let b = fmu.instance("b").unwrap();
    let cb = b.component();
    let mut s = null_mut();
    // SAFETY: live instance, valid out-pointer.
    assert_eq!(unsafe { api.fmi2GetFMUstate(ca, &mut s) }, OK);
    let mut copy = s;
    // SAFETY: a live handle of this FMU.
    let st = unsafe { api.fmi2FreeFMUstate(cb, &mut copy) };
    assert_eq!(st, ERROR, "{}", status_name(st));
    assert!(messages(&b).contains("another instance"));
    // The owner can still use and free it.
    // SAFETY: as above.
    assert_eq!(unsafe { api.fmi2SetFMUstate(ca, s) }, OK);
    // SAFETY: as above.
    assert_eq!(unsafe { api.fmi2FreeFMUstate(ca, &mut s) }, OK);
    assert!(s.is_null());
}

/// A state is only used by the instance that made it: setting or serializing another
/// instance's state is refused without reading it (before: the handle was dereferenced and
/// the foreign state restored). The standard's way across instances, serialize then
/// deserialize, works.
#[test]
fn fmu_state_of_another_instance_is_not_read() {
    let (fmu, api) = load("AttitudeReference");
    let a = fmu.instance("a").unwrap();
    let ca = a.component();
    let b = fmu.instance("b").unwrap();
    let cb = b.component();
    a.initialize(0.0).unwrap();
    b.initialize(0.0).unwrap();
    a.do_step(0.0, 0.001).unwrap();
    let mut s = null_mut();
    // SAFETY: live instance, valid out-pointer.
    assert_eq!(unsafe { api.fmi2GetFMUstate(ca, &mut s) }, OK);
    // SAFETY: live instance; the handle is a's, which b must refuse.
    let st = unsafe { api.fmi2SetFMUstate(cb, s) };
    assert_eq!(st, ERROR, "{}", status_name(st));
    assert!(messages(&b).contains("another instance"));
    let mut n = 0usize;
    // SAFETY: as above, valid out-pointer.
    let st = unsafe { api.fmi2SerializedFMUstateSize(cb, s, &mut n) };
    assert_eq!((st, n), (ERROR, 0), "{}", status_name(st));
    // SAFETY: a's own handle, valid out-pointer.
    assert_eq!(unsafe { api.fmi2SerializedFMUstateSize(ca, s, &mut n) }, OK);
    let mut buf = vec![0u8; n];
    // SAFETY: buffer of n bytes.
    assert_eq!(unsafe { api.fmi2SerializeFMUstate(ca, s, buf.as_mut_ptr().cast(), n) }, OK);
    let mut t = null_mut();
    // SAFETY: n readable bytes, valid out-pointer.
    assert_eq!(unsafe { api.fmi2DeSerializeFMUstate(cb, buf.as_ptr().cast(), n, &mut t) }, OK);
    // SAFETY: b's own handle now.
    assert_eq!(unsafe { api.fmi2SetFMUstate(cb, t) }, OK);
    let mut tb = 0.0;
    // SAFETY: live instance, valid out-pointer.
    let st = unsafe {
        api.fmi2GetRealStatus(cb, fmi_sys::fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut tb)
    };
    assert_eq!((st, tb), (OK, 0.001));
    // SAFETY: each instance frees its own state.
    unsafe {
        assert_eq!(api.fmi2FreeFMUstate(ca, &mut s), OK);
        assert_eq!(api.fmi2FreeFMUstate(cb, &mut t), OK);
    }
}

/// A step that leaves an output non-finite fails and names it (before: fmi2OK with
/// sliding_x = NaN).
#[test]
fn step_with_non_finite_output_fails_and_names_it() {
    let (fmu, api) = load("SmcNdoController");
    let i = fmu.instance("smc").unwrap();
    let ci = i.component();
    i.initialize(0.0).unwrap();
    let pitch = i.vr("pitch").unwrap();
    i.set_reals(&[pitch], &[-f64::MAX]).unwrap();
    // SAFETY: live instance.
    let st = unsafe { api.fmi2DoStep(ci, 0.0, 0.001, 1) };
    assert_eq!(st, ERROR, "{}", status_name(st));
    let m = messages(&i);
    assert!(m.contains("is not finite") && m.contains("output `"), "{m}");
}

/// A step whose end time overflows is refused (before: accepted, time became inf).
#[test]
fn step_ending_past_f64_max_is_refused() {
    let (fmu, api) = load("AttitudeReference");
    let i = fmu.instance("ref").unwrap();
    let ci = i.component();
    i.initialize(0.0).unwrap();
    let h = f64::MAX / 1.5;
    // SAFETY: live instance.
    assert_eq!(unsafe { api.fmi2DoStep(ci, 0.0, h, 1) }, OK);
    // SAFETY: live instance.
    let st = unsafe { api.fmi2DoStep(ci, h, h, 1) };
    assert_eq!(st, ERROR, "{}", status_name(st));
    assert!(messages(&i).contains("not finite"));
    let mut t = 0.0;
    assert_eq!(
        // SAFETY: live instance, valid out-pointer.
        unsafe {
            api.fmi2GetRealStatus(ci, fmi_sys::fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        },
        OK
    );
    assert_eq!(t, h);
}

/// A serialized state re-sealed with a valid checksum but a NaN in its payload is refused
/// by fmi2SetFMUstate (before: restored, NaN input accepted).
#[test]
fn restored_state_with_nan_value_is_refused() {
    let (fmu, api) = load("QuadrotorPlant");
    let i = fmu.instance("plant").unwrap();
    let ci = i.component();
    i.initialize(0.0).unwrap();
    let mx = i.vr("Mx").unwrap();
    let marker = 0.123_456_789_f64;
    i.set_reals(&[mx], &[marker]).unwrap();
    let mut s = null_mut();
    let mut n = 0usize;
    // SAFETY: live instance and handles, buffers of the reported size.
    unsafe {
        assert_eq!(api.fmi2GetFMUstate(ci, &mut s), OK);
        assert_eq!(api.fmi2SerializedFMUstateSize(ci, s, &mut n), OK);
    }
    let mut blob = vec![0u8; n];
    // SAFETY: buffer of n bytes.
    assert_eq!(unsafe { api.fmi2SerializeFMUstate(ci, s, blob.as_mut_ptr() as *mut _, n) }, OK);
    // Replace the input's value by NaN and re-seal (FNV-1a 64 of everything before the sum).
    let pos = blob
        .windows(8)
        .position(|w| w == marker.to_le_bytes())
        .expect("input value in the payload");
    blob[pos..pos + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    let body = blob.len() - 8;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in &blob[..body] {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    blob[body..].copy_from_slice(&h.to_le_bytes());
    let mut t = null_mut();
    assert_eq!(
        // SAFETY: bytes of the given length, new handle.
        unsafe { api.fmi2DeSerializeFMUstate(ci, blob.as_ptr() as *const _, blob.len(), &mut t,) },
        OK,
        "envelope is valid"
    );
    // SAFETY: a live handle of this FMU.
    let st = unsafe { api.fmi2SetFMUstate(ci, t) };
    assert_eq!(st, ERROR, "{}", status_name(st));
    let m = messages(&i);
    assert!(m.contains("`Mx`") && m.contains("not finite"), "{m}");
    // SAFETY: our handles.
    unsafe {
        assert_eq!(api.fmi2FreeFMUstate(ci, &mut t), OK);
        assert_eq!(api.fmi2FreeFMUstate(ci, &mut s), OK);
    }
}

// ------------------------------------------------------------------ FMI 3.0 (fuzz3)

use fmi_sys::fmi3::{fmi3Instance, fmi3IntervalQualifier};
use fmu_fuzz::ffi::{find_library, Api, LogSink};
use fmu_fuzz::ffi3::{logger3_for, status_name3, Api3, ERROR3, OK3};
use fmu_fuzz::fuzz3::ModelDescription3;

/// One FMU's FMI 2.0 and FMI 3.0 tables and its FMI 3.0 description.
struct Lib3 {
    api2: Api,
    api: Api3,
    md: ModelDescription3,
}

fn lib3(model: &str) -> Lib3 {
    let path = find_library(model).unwrap();
    Lib3 {
        api2: Api::load(&path).unwrap(),
        api: Api3::load(&path).unwrap(),
        md: ModelDescription3::of(model).unwrap(),
    }
}

#[derive(Clone, Copy)]
enum Iface {
    Cs,
    CsEvent,
    Se,
}

/// A valid FMI 3.0 instance logging into `sink` (all categories on).
fn inst3(l: &Lib3, sink: &LogSink, iface: Iface) -> fmi3Instance {
    let token = std::ffi::CString::new(l.md.md.guid.clone()).unwrap();
    let (logger, env) = logger3_for(sink);
    let name = c"regression".as_ptr();
    // SAFETY: valid strings; `sink` outlives the instance in every test.
    let c = unsafe {
        match iface {
            Iface::Cs | Iface::CsEvent => l.api.fmi3InstantiateCoSimulation(
                name,
                token.as_ptr(),
                std::ptr::null(),
                false,
                true,
                matches!(iface, Iface::CsEvent),
                false,
                std::ptr::null(),
                0,
                env,
                logger,
                None,
            ),
            Iface::Se => l.api.fmi3InstantiateScheduledExecution(
                name,
                token.as_ptr(),
                std::ptr::null(),
                false,
                true,
                env,
                logger,
                None,
                None,
                None,
            ),
        }
    };
    assert!(!c.is_null(), "{:?}", sink.take());
    c
}

fn log_text(sink: &LogSink) -> String {
    sink.take().into_iter().map(|e| e.message).collect::<Vec<_>>().join(" | ")
}

/// Initialise an FMI 3.0 instance at t = 0 (the event mode with eventModeUsed).
fn init3(l: &Lib3, c: fmi3Instance) {
    // SAFETY: live instance.
    unsafe {
        assert_eq!(l.api.fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), OK3);
        assert_eq!(l.api.fmi3ExitInitializationMode(c), OK3);
    }
}

/// fmi2FreeInstance refuses an instance made by fmi3Instantiate*, as fmi3FreeInstance
/// refuses an FMI 2.0 one (before: it freed it, and the importer's later fmi3FreeInstance
/// or any fmi3 call used freed memory). The fuzzer showed it as "fmi2FreeInstance of an
/// FMI 3.0 instance was not refused (log [... \"freeing instance\"])".
#[test]
fn fmi2_free_instance_refuses_an_fmi3_instance() {
    let l = lib3("AttitudeReference");
    let sink = LogSink::new(16);
    let c = inst3(&l, &sink, Iface::Cs);
    sink.clear();
    // SAFETY: an FMI 3.0 instance of this library, which fmi2FreeInstance must leave alone.
    unsafe { l.api2.fmi2FreeInstance(c as fmi_sys::fmi2::fmi2Component) };
    let m = log_text(&sink);
    // Checked before the instance is used again: had it been freed, it must not be touched.
    assert!(m.contains("fmi3Instantiate") && !m.contains("freeing instance"), "{m}");
    init3(&l, c);
    // SAFETY: still live; freed once, the FMI 3.0 way.
    unsafe { l.api.fmi3FreeInstance(c) };
}

/// A fixed parameter is refused in the event mode as in the step mode (before: accepted in
/// the event mode, which marked the model for re-initialisation: the next
/// fmi3GetIntervalDecimal rebuilt the controller mid-run, or failed on the new value). The
/// fuzzer showed it as "fmi3SetFloat64 returned fmi3OK, allowed [fmi3Error]; CsEvent
/// Event" and "fmi3GetIntervalDecimal: parameter `chi_initial[0]` = -30 is not allowed".
#[test]
fn fixed_parameter_is_refused_in_the_event_mode() {
    let l = lib3("FtcController");
    let sink = LogSink::new(16);
    let c = inst3(&l, &sink, Iface::CsEvent);
    init3(&l, c);
    let vr = [l.md.md.vr("sample_time").unwrap()];
    sink.clear();
    // SAFETY: live instance in the event mode; arrays of one.
    let s = unsafe { l.api.fmi3SetFloat64(c, vr.as_ptr(), 1, [0.002].as_ptr(), 1) };
    let m = log_text(&sink);
    assert_eq!(s, ERROR3, "{}: {m}", status_name3(s));
    assert!(m.contains("`sample_time`") && m.contains("fixed"), "{m}");
    let clock = [l.md.clock_vr.unwrap()];
    let (mut x, mut q) = ([0.0], [0 as fmi3IntervalQualifier]);
    // SAFETY: arrays of one.
    let s = unsafe {
        l.api.fmi3GetIntervalDecimal(c, clock.as_ptr(), 1, x.as_mut_ptr(), q.as_mut_ptr())
    };
    assert_eq!((s, x[0]), (OK3, 0.001), "{}", log_text(&sink));
    // SAFETY: live instance, freed once.
    unsafe { l.api.fmi3FreeInstance(c) };
}

/// fmi3GetClock is a call of the event mode (Co-Simulation) and the clock activation mode
/// (Scheduled Execution), also with nValueReferences = 0 (before: fmi3OK in any state).
#[test]
fn get_clock_is_refused_outside_its_modes() {
    let l = lib3("SmcNdoController");
    let sink = LogSink::new(16);
    let get_clock = |c: fmi3Instance| {
        // SAFETY: live instance; no value references.
        unsafe { l.api.fmi3GetClock(c, std::ptr::null(), 0, std::ptr::null_mut()) }
    };
    for (iface, legal) in [(Iface::Cs, false), (Iface::CsEvent, true), (Iface::Se, true)] {
        let c = inst3(&l, &sink, iface);
        assert_eq!(get_clock(c), ERROR3, "Instantiated");
        assert!(log_text(&sink).contains("illegal call sequence"));
        init3(&l, c);
        assert_eq!(get_clock(c), if legal { OK3 } else { ERROR3 });
        // SAFETY: live instance, freed once.
        unsafe { l.api.fmi3FreeInstance(c) };
    }
}

/// The get and set of the types the FMUs have no variables of follow the get and set
/// states even with nValueReferences = 0 (before: fmi3OK in every state, a get in the
/// Instantiated state or a set after fmi3Terminate included).
#[test]
fn absent_type_calls_follow_the_get_and_set_states() {
    let l = lib3("QuadrotorPlant");
    let sink = LogSink::new(16);
    let c = inst3(&l, &sink, Iface::Cs);
    let (mut f, mut s) = ([0f32; 1], [std::ptr::null(); 1]);
    // SAFETY: live instance; no value references, value arrays of one.
    let (get, set) = unsafe {
        (
            l.api.fmi3GetFloat32(c, std::ptr::null(), 0, f.as_mut_ptr(), 0),
            l.api.fmi3SetFloat32(c, std::ptr::null(), 0, f.as_ptr(), 0),
        )
    };
    assert_eq!((get, set), (ERROR3, OK3), "Instantiated: {}", log_text(&sink));
    init3(&l, c);
    // SAFETY: live instance in the step mode.
    assert_eq!(unsafe { l.api.fmi3Terminate(c) }, OK3);
    // SAFETY: as above.
    let (get, set) = unsafe {
        (
            l.api.fmi3GetString(c, std::ptr::null(), 0, s.as_mut_ptr(), 0),
            l.api.fmi3SetString(c, std::ptr::null(), 0, s.as_ptr(), 0),
        )
    };
    assert_eq!((get, set), (OK3, ERROR3), "Terminated: {}", log_text(&sink));
    // SAFETY: live instance, freed once.
    unsafe { l.api.fmi3FreeInstance(c) };
}

//! Call-sequence fuzzing of the FMI 2.0 functions through the C ABI: random legal and illegal
//! calls and arguments on up to three live instances, each status checked against a mirror of
//! the Co-Simulation state machine (what it tries and checks: docs/reliability.md, section 1).

use crate::ffi::{callbacks, status_name, Api, LogSink, ERROR, OK};
use crate::md::{ModelDescription, Ty, Variable};
use crate::mirror::{Drive, Fuzz, Live};
pub use crate::shared::Report;
use crate::shared::{null_if, Call, Core, Version, WrongVersion, MAX_LIVE, V2};
use crate::states::{state_names, FreeArm, FreeArm::*, Handle};
use crate::Rng;
use fmi_sys::fmi2::*;
use fmu_support::status::Status;
use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr::null_mut;

// The call families, one file each beside the mirror and the driver kept here.
mod fmu_state;
mod status;

/// The FMI 2.0 Co-Simulation states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum St {
    Instantiated,
    Init,
    StepComplete,
    Terminated,
    Error,
}

pub(crate) type Snap = crate::mirror::Snap<V2>;
pub type Fuzzer<'a> = Fuzz<'a, V2>;

const R: Ty = Ty::Real;
const B: Ty = Ty::Boolean;

impl Version for V2 {
    type Api = Api;
    type Byte = fmi2Byte;
    type St = St;
    type SnapX = ();
    type Iface = ();
    type Extra<'a> = ();
    const INSTANTIATED: St = St::Instantiated;
    const ERROR: St = St::Error;
    const STATE_NAMES: [&'static str; 6] = state_names!("2", "FMUstate", "DeSerialize");
    const FREE_ARMS: [FreeArm; 10] =
        [NullPointer, NullHandle, NullHandle, Other, Own, Own, Own, Own, Own, Own];
    const VALID_BLOBS: usize = 2;
    const WRONG_VERSION: WrongVersion = WrongVersion::Pick;
    const FREE_INSTANCE: &'static str = "fmi2FreeInstance";
    /// Counted, not in the histogram.
    fn count_free(core: &mut Core<V2>, _: &str, _: Option<Status>) {
        core.report.calls += 1;
    }
    fn status_name(s: fmi2Status) -> &'static str {
        status_name(s)
    }
    fn fresh_x(_: &()) {}
    fn empty_snap() -> Snap {
        Snap::fresh(&[], ())
    }
    fn mirror(_: &(), m: &Snap) -> String {
        format!("{m:?}")
    }
    const GET_STATES: &'static [St] = &[St::Init, St::StepComplete, St::Terminated, St::Error];
    const SET_STATES: &'static [St] = &[St::Instantiated, St::Init, St::StepComplete];
    const RUN_STATES: &'static [St] = &[St::StepComplete];
    const INIT: St = St::Init;
    const STEP: St = St::StepComplete;
    const GET_TYPES: &'static [Ty] =
        &[R, R, R, R, R, R, Ty::Integer, Ty::Integer, B, B, Ty::String];
    const SET_TYPES: [Ty; 3] = [Ty::Integer, B, Ty::String];
    const N_VALUES: bool = false;
    const EXPERIMENT_INITS: bool = false;
    const STEP_OUTS: bool = false;
    /// Integer calls take Enumeration references too.
    fn same_family(call: Ty, var: Ty) -> bool {
        var == call || (call == Ty::Integer && var == Ty::Enumeration)
    }
    fn specials(_: &()) -> Vec<(u32, Option<Ty>)> {
        Vec::new()
    }
    fn time_vr(_: &()) -> Option<u32> {
        None
    }
    fn steps(_: ()) -> bool {
        true
    }
    fn clock_step(_: (), _: &Snap) -> Option<f64> {
        None
    }
    fn tame_x(_: &()) -> bool {
        true
    }
    fn after_set_x(_: &(), _: &mut (), _: u32, _: f64) {}
    unsafe fn make(api: &Api, c: Handle, call: Call) -> (&'static str, Status) {
        let b = |x: bool| x as fmi2Boolean;
        match call {
            Call::Terminate => ("fmi2Terminate", api.fmi2Terminate(c)),
            Call::Reset => ("fmi2Reset", api.fmi2Reset(c)),
            Call::Logging(on, n, cats) => {
                ("fmi2SetDebugLogging", api.fmi2SetDebugLogging(c, b(on), n, cats))
            }
            Call::Get(ty, (vr, n, _), out, null) => {
                let mut ints = vec![i32::MIN; out.ints.len()];
                let mut strs = vec![std::ptr::null(); out.ints.len()];
                let (pr, pi) =
                    (null_if(null, out.reals.as_mut_ptr()), null_if(null, ints.as_mut_ptr()));
                let ps = null_if(null, strs.as_mut_ptr());
                let r = match ty {
                    R => ("fmi2GetReal", api.fmi2GetReal(c, vr, n, pr)),
                    B => ("fmi2GetBoolean", api.fmi2GetBoolean(c, vr, n, pi)),
                    Ty::String => ("fmi2GetString", api.fmi2GetString(c, vr, n, ps)),
                    _ => ("fmi2GetInteger", api.fmi2GetInteger(c, vr, n, pi)),
                };
                out.ints.iter_mut().zip(ints).for_each(|(o, x)| *o = i64::from(x));
                r
            }
            Call::SetReals((vr, n, _), v) => ("fmi2SetReal", api.fmi2SetReal(c, vr, n, v)),
            Call::SetInts(ty, (vr, n, _), v) => {
                let ints = v.map(|x| x as fmi2Integer);
                match ty {
                    B => ("fmi2SetBoolean", api.fmi2SetBoolean(c, vr, n, ints.as_ptr())),
                    Ty::String => {
                        let strs = [c"x".as_ptr(); 2];
                        ("fmi2SetString", api.fmi2SetString(c, vr, n, strs.as_ptr()))
                    }
                    _ => ("fmi2SetInteger", api.fmi2SetInteger(c, vr, n, ints.as_ptr())),
                }
            }
            Call::Experiment((td, tol), start, (sd, stop)) => {
                let f = api.fmi2SetupExperiment(c, b(td), tol, start, b(sd), stop);
                ("fmi2SetupExperiment", f)
            }
            Call::DoStep(t, h, prior, _) => ("fmi2DoStep", api.fmi2DoStep(c, t, h, b(prior))),
        }
    }
}

/// A real for an input or a bad argument: mostly moderate, else wide or special (NaN,
/// ±Inf, ±1e300, the extremes, denormals, ±0).
pub(crate) fn wild_real(rng: &mut Rng) -> f64 {
    let specials = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        5e-324,
        -0.0,
        0.0,
        1e-300,
        1e12,
        -1e12,
    ];
    match rng.below(10) {
        0..=5 => rng.uniform(-2.0, 2.0),
        6 => rng.uniform(-100.0, 100.0),
        _ => *rng.pick(&specials),
    }
}

/// A value for a Real parameter: mostly inside its range, else at, just beyond or far
/// beyond an edge, or special.
pub(crate) fn param_value(rng: &mut Rng, v: &Variable) -> f64 {
    let (lo, hi) = (v.min.unwrap_or(-1e300), v.max.unwrap_or(1e300));
    match rng.below(8) {
        0..=2 => v.start_f64().unwrap_or(0.0),
        3 => {
            let x = rng.uniform(lo.max(-1e6), hi.min(1e6));
            if x.is_finite() {
                x
            } else {
                0.0
            }
        }
        4 => *rng.pick(&[lo, hi]),
        5 => *rng.pick(&[lo.next_down(), hi.next_up(), lo - 1.0, hi * 2.0 + 1.0]),
        _ => wild_real(rng),
    }
}

/// Run `calls` fuzzed calls against `api` (the library of the FMU described by `md`).
pub fn run(api: &Api, md: &ModelDescription, seed: u64, calls: u64) -> Report {
    Fuzz::<V2>::new(api, md, md.model.clone(), seed, calls, ()).run()
}

impl Drive for Fuzzer<'_> {
    // ------------------------------------------------------------------ actions

    fn action(&mut self) {
        // While an instance holds a state restored from a corrupt payload, exercise it and
        // reset it soon.
        if let Some(i) = self.live.iter().position(|l| l.m.tainted) {
            match self.core.rng.below(6) {
                0 => self.reset(Some(i)),
                1 => self.get_values(Some(i)),
                2 => self.get_fmu_state(Some(i)),
                _ => self.do_step(Some(i), true),
            }
            return;
        }
        let w = self.core.rng.below(100);
        let inst = self.pick_instance();
        match w {
            0..=4 => self.instantiate(),
            5..=6 => self.free_instance(),
            7..=9 => self.set_debug_logging(inst),
            10..=21 => self.progress(inst),
            22..=24 => self.experiment(inst, true),
            25..=26 => self.simple(inst, "fmi2EnterInitializationMode"),
            27..=28 => self.simple(inst, "fmi2ExitInitializationMode"),
            29 => self.simple(inst, "fmi2Terminate"),
            30..=31 => self.reset(inst),
            32..=39 => self.get_values(inst),
            40..=47 => self.set_reals(inst, false),
            48..=52 => self.set_reals(inst, true),
            53..=54 => self.set_ints(inst),
            55..=72 => self.do_step(inst, false),
            73..=75 => self.status_calls(inst),
            76..=79 => self.get_fmu_state(inst),
            80..=82 => self.set_fmu_state(inst),
            83..=85 => self.free_fmu_state(inst),
            86..=88 => self.serialize(inst),
            89..=93 => self.deserialize(inst),
            94..=97 => self.unsupported(),
            _ => self.platform(),
        }
    }

    fn teardown(&mut self) {
        let api = self.api;
        // SAFETY: live instance, freed once.
        self.free_all(api.states, |c| unsafe { api.fmi2FreeInstance(c) });
    }
}

impl Fuzzer<'_> {
    fn platform(&mut self) {
        let api = self.api;
        // SAFETY: no arguments; returns a static string.
        let tp = unsafe { std::ffi::CStr::from_ptr(api.fmi2GetTypesPlatform()) }
            .to_string_lossy()
            .into_owned();
        // SAFETY: as above.
        let ver = unsafe { std::ffi::CStr::from_ptr(api.fmi2GetVersion()) }
            .to_string_lossy()
            .into_owned();
        self.core.report.calls += 2;
        if tp != "default" || ver != "2.0" {
            self.core.fail(format!("fmi2GetTypesPlatform/fmi2GetVersion gave `{tp}`/`{ver}`"));
        }
    }

    fn instantiate(&mut self) {
        let api = self.api;
        let sink = LogSink::new(32);
        let mut cb = callbacks(&sink);
        self.core.next_name += 1;
        let name = CString::new(format!("fuzz{}", self.core.next_name)).unwrap_or_default();
        let guid = CString::new(self.md.guid.clone()).unwrap_or_default();
        let full = self.live.len() >= MAX_LIVE;
        let variant = if full {
            1 + self.core.rng.below(8)
        } else if self.core.rng.chance(0.7) {
            0
        } else {
            self.core.rng.below(9)
        };
        let mut p_name: *const c_char = name.as_ptr();
        let mut ty = fmi2Type_fmi2CoSimulation;
        let mut p_guid: *const c_char = guid.as_ptr();
        let mut p_cb: *const fmi2CallbackFunctions = &cb;
        let mut expect_log = true;
        match variant {
            0 => expect_log = false,
            1 => p_name = std::ptr::null(),
            2 => p_name = c"".as_ptr(),
            3 => ty = *self.core.rng.pick(&[fmi2Type_fmi2ModelExchange, 2, 255]),
            4 => p_guid = std::ptr::null(),
            5 => p_guid = c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            6 => {
                p_cb = std::ptr::null();
                expect_log = false;
            }
            7 => {
                cb.logger = None;
                p_cb = &cb;
                expect_log = false;
            }
            _ => p_guid = c"".as_ptr(),
        }
        let res: *const c_char = match self.core.rng.below(3) {
            0 => std::ptr::null(),
            1 => c"file:///tmp/resources/".as_ptr(),
            _ => c"\x01\x7f not a URI %s %n".as_ptr(),
        };
        let logging = self.core.rng.chance(0.15) as fmi2Boolean;
        let visible = self.core.rng.below(3) as fmi2Boolean;
        // SAFETY: every pointer is NULL or valid for the call.
        let c = unsafe { api.fmi2Instantiate(p_name, ty, p_guid, res, p_cb, visible, logging) };
        self.core.count("fmi2Instantiate", if c.is_null() { "NULL" } else { "instance" });
        let logs = sink.take();
        if variant == 0 {
            if c.is_null() {
                self.core
                    .fail(format!("fmi2Instantiate with valid arguments returned NULL: {logs:?}"));
                return;
            }
            self.core.report.instances += 1;
            let cats = Live::<V2>::categories(logging != 0);
            let m = self.fresh();
            let (name, logger, iface, states) = (Some(name), true, (), Vec::new());
            self.live.push(Live { c, sink, name, logger, iface, m, cats, states });
        } else {
            if !c.is_null() {
                self.core.fail(format!(
                    "fmi2Instantiate variant {variant} (invalid argument) returned an instance"
                ));
                // SAFETY: it is an instance; free it.
                unsafe { api.fmi2FreeInstance(c) };
                return;
            }
            if expect_log && !logs.iter().any(|e| e.status == ERROR) {
                self.core.fail(format!(
                    "fmi2Instantiate variant {variant} refused without an error message"
                ));
            }
        }
    }

    fn free_instance(&mut self) {
        let api = self.api;
        // SAFETY: a live instance (freed once) or NULL.
        self.free_instance_with(|c| unsafe { api.fmi2FreeInstance(c) });
    }

    /// Move an instance one legal step toward StepComplete (keeps the deep states reached).
    fn progress(&mut self, inst: Option<usize>) {
        let Some(i) = inst else {
            self.instantiate();
            return;
        };
        match self.live[i].m.st {
            St::Instantiated => {
                if self.core.rng.chance(0.5) {
                    self.experiment(Some(i), false)
                } else {
                    self.simple(Some(i), "fmi2EnterInitializationMode")
                }
            }
            St::Init => {
                if self.core.rng.chance(0.2) {
                    self.get_values(Some(i))
                } else {
                    self.simple(Some(i), "fmi2ExitInitializationMode")
                }
            }
            St::StepComplete => {
                self.set_reals(Some(i), false);
                self.do_step(Some(i), true)
            }
            St::Terminated | St::Error => self.reset(Some(i)),
        }
    }

    fn simple(&mut self, inst: Option<usize>, name: &'static str) {
        let api = self.api;
        // SAFETY: `c` is a live instance or NULL (refused).
        let f = |c| unsafe {
            match name {
                "fmi2EnterInitializationMode" => api.fmi2EnterInitializationMode(c),
                "fmi2ExitInitializationMode" => api.fmi2ExitInitializationMode(c),
                _ => api.fmi2Terminate(c),
            }
        };
        let allowed = |m: &Snap, _| -> &'static [fmi2Status] {
            match (name, m.st) {
                ("fmi2EnterInitializationMode", St::Instantiated) => &[OK],
                ("fmi2ExitInitializationMode", St::Init)
                    if m.params_changed || !m.start.is_finite() || m.start.abs() > 1e9 =>
                {
                    &[OK, ERROR]
                }
                ("fmi2ExitInitializationMode", St::Init) => &[OK],
                ("fmi2Terminate", St::StepComplete) => &[OK],
                _ => &[ERROR],
            }
        };
        let then = |m: &mut Snap, _| match name {
            "fmi2EnterInitializationMode" => m.st = St::Init,
            "fmi2ExitInitializationMode" => {
                m.st = St::StepComplete;
                m.initialised();
            }
            _ => m.st = St::Terminated,
        };
        self.transition(inst, name, f, allowed, then);
    }
}

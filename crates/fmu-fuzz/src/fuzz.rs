//! Call-sequence fuzzing of the FMI 2.0 functions through the C ABI: random legal and illegal
//! calls and arguments on up to three live instances, each status checked against a mirror of
//! the Co-Simulation state machine (what it tries and checks: docs/reliability.md, section 1).

use crate::blobs::WrongVersion;
use crate::ffi::{callbacks, status_name, Api, LogSink, ERROR, OK};
use crate::md::{ModelDescription, Ty, Variable};
use crate::mirror::Fuzz;
pub use crate::shared::Report;
use crate::shared::{null_if, outcome, Action, Arm, Call, Core, InstArgs, Version, V2};
use crate::states::{state_names, FreeArm, FreeArm::*, Handle};
use crate::Rng;
use fmi_sys::fmi2::*;
use fmu_support::status::Status;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

// The call families, one file each beside the mirror and the driver kept here.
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

impl crate::states::Hooks for Fuzzer<'_> {
    type V = V2;
}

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
    /// Integer calls take Enumeration references too.
    fn same_family(call: Ty, var: Ty) -> bool {
        var == call || (call == Ty::Integer && var == Ty::Enumeration)
    }
    const TERMINATED: St = St::Terminated;
    const ACTIONS: &'static [(usize, Action<V2>)] = &[
        (5, |f, _| f.instantiate()),
        (2, |f, _| f.free_instance()),
        (3, |f, i| f.set_debug_logging(i)),
        (12, |f, i| f.progress(i)),
        (3, |f, i| f.experiment(i, true)),
        (2, |f, i| f.enter_init(i)),
        (2, |f, i| f.exit_init(i)),
        (1, |f, i| f.terminate(i)),
        (2, |f, i| f.reset(i)),
        (8, |f, i| f.get_values(i)),
        (8, |f, i| f.set_reals(i, false)),
        (5, |f, i| f.set_reals(i, true)),
        (2, |f, i| f.set_ints(i)),
        (18, |f, i| f.do_step(i, false)),
        (3, |f, i| f.status_calls(i)),
        (4, |f, i| f.get_fmu_state(i)),
        (3, |f, i| f.set_fmu_state(i)),
        (3, |f, i| f.free_fmu_state(i)),
        (3, |f, i| f.serialize(i)),
        (5, |f, i| f.deserialize(i)),
        (4, |f, _| f.unsupported()),
        (2, |f, _| f.platform()),
    ];
    /// Its own arms: a bad fmuType, NULL callbacks, no logger.
    const OWN_ARMS: u8 = 3;
    const RESOURCE: &'static CStr = c"file:///tmp/resources/";
    const NAME_PREFIX: &'static str = "fuzz";
    /// Half the time the experiment is left to its defaults.
    fn begin(fz: &mut Fuzzer, i: usize) {
        if fz.core.rng.chance(0.5) {
            fz.experiment(Some(i), false)
        } else {
            fz.enter_init(Some(i))
        }
    }
    fn advance(fz: &mut Fuzzer, i: usize, _: bool) {
        fz.do_step(Some(i), true)
    }
    fn exited(m: &mut Snap, _: ()) {
        m.st = St::StepComplete;
    }
    unsafe fn instantiate(
        fz: &mut Fuzzer,
        a: &InstArgs,
        arm: Arm,
        sink: &LogSink,
    ) -> (&'static str, Handle, bool, Option<()>, bool) {
        let mut cb = callbacks(sink);
        let mut ty = fmi2Type_fmi2CoSimulation;
        match arm {
            Arm::Own(0) => ty = *fz.core.rng.pick(&[fmi2Type_fmi2ModelExchange, 2, 255]),
            Arm::Own(2) => cb.logger = None,
            _ => {}
        }
        let p_cb: *const fmi2CallbackFunctions = if arm == Arm::Own(1) { null() } else { &cb };
        let (vis, log) = (a.visible as fmi2Boolean, a.logging as fmi2Boolean);
        let c = fz.api.fmi2Instantiate(a.name, ty, a.token, a.res, p_cb, vis, log);
        let logger = !p_cb.is_null() && cb.logger.is_some();
        ("fmi2Instantiate", c, arm == Arm::Valid, Some(()), logger)
    }
    unsafe fn free_instance(api: &Api, c: Handle) {
        api.fmi2FreeInstance(c)
    }
    unsafe fn make(api: &Api, c: Handle, call: Call) -> (&'static str, Status) {
        let b = |x: bool| x as fmi2Boolean;
        match call {
            Call::ExitInit => ("fmi2ExitInitializationMode", api.fmi2ExitInitializationMode(c)),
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

    /// fmi2EnterInitializationMode, accepted after instantiation (and setting up).
    fn enter_init(&mut self, inst: Option<usize>) {
        let api = self.api;
        let allowed = |m: &Snap, _| outcome(m.st == St::Instantiated, true);
        // SAFETY: a live instance or NULL (refused).
        let f = |c| ("fmi2EnterInitializationMode", unsafe { api.fmi2EnterInitializationMode(c) });
        self.transition(inst, f, allowed, |m, _| m.st = St::Init);
    }
}

//! Call-sequence fuzzing of the FMI 3.0 functions of the same libraries, as [`crate::fuzz`]
//! does for FMI 2.0: three interfaces, event mode, the input clock, FMI 2.0 handles and states
//! given to FMI 3.0 and back (what it tries and checks: docs/reliability.md, section 1a).

use crate::blobs::WrongVersion;
use crate::ffi::{Api, LogSink};
use crate::ffi3::{logger3_for, status_name3, Api3, ERROR3 as ERROR, FATAL3 as FATAL, OK3 as OK};
use crate::fuzz::{wild_real, Report};
use crate::md::{ModelDescription, Ty};
use crate::mirror::Fuzz;
use crate::shared::V3;
use crate::shared::{null_if, outcome, Action, Arm, Call, Core, InstArgs, Instance, Version};
use crate::states::{state_names, FreeArm, FreeArm::*, Handle, Hooks};
use fmi_sys::fmi3::*;
use fmu_support::status::Status;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::Ordering;

mod cross;
mod fmu_state;
mod model;
mod step;
pub use model::ModelDescription3;

/// The interface an FMI 3.0 instance was made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Iface {
    /// fmi3InstantiateCoSimulation with eventModeUsed = false.
    Cs,
    /// fmi3InstantiateCoSimulation with eventModeUsed = true (clocked models only).
    CsEvent,
    /// fmi3InstantiateScheduledExecution (clocked models only).
    Se,
}

/// The mirror's states: `Step` is the step mode (Co-Simulation) or the clock activation
/// mode (Scheduled Execution).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum St {
    Instantiated,
    Init,
    Step,
    Event,
    Terminated,
    Error,
}

const MASK_GET: [St; 5] = [St::Init, St::Step, St::Event, St::Terminated, St::Error];
const MASK_SET: [St; 4] = [St::Instantiated, St::Init, St::Step, St::Event];

/// What the FMI 3.0 mirror adds.
#[derive(Clone, Debug)]
pub struct Clocked {
    /// fmi3SetClock activated the input clock in this event mode.
    clock_active: bool,
    /// The parameter `sample_time` (the clock's interval), NaN for a model without clock.
    sample: f64,
    /// Model updates run since initialisation by clock activations (event mode and
    /// Scheduled Execution): a long open-loop run may fail, a short one must not.
    updates: u64,
}

pub(crate) type Snap = crate::mirror::Snap<V3>;
pub type Fuzzer3<'a> = Fuzz<'a, V3>;

/// The FMI 2.0 instance of the same library (cross-version calls, FMI 2.0 states).
pub struct Live2 {
    c: fmi_sys::fmi2::fmi2Component,
    sink: Box<LogSink>,
    /// Initialised (StepComplete) at time `time`.
    time: Option<f64>,
    states: Vec<fmi_sys::fmi2::fmi2FMUstate>,
}

const MAX_STALE: usize = 8;
/// Updates of the clocked partition after which a run is no longer certain to succeed.
const TAME_UPDATES: u64 = 200;

/// What the FMI 3.0 fuzzer adds: the FMI 2.0 side of the same library, the independent
/// variable, the clock and its interval, the handles freed.
pub struct Extra3<'a> {
    api2: &'a Api,
    md2: &'a ModelDescription,
    time_vr: u32,
    clock_vr: Option<u32>,
    live2: Option<Live2>,
    /// Handles this run freed (their addresses may be given to a new state later).
    stale: Vec<fmi3FMUState>,
    sample_vr: Option<u32>,
    sample_start: f64,
}

impl Version for V3 {
    type Api = Api3;
    type Byte = fmi3Byte;
    type St = St;
    type SnapX = Clocked;
    type Iface = Iface;
    type Extra<'a> = Extra3<'a>;
    const INSTANTIATED: St = St::Instantiated;
    const ERROR: St = St::Error;
    const STATE_NAMES: [&'static str; 6] = state_names!("3", "FMUState", "Deserialize");
    const FREE_ARMS: [FreeArm; 10] =
        [NullPointer, NullHandle, Other, Foreign, Own, Own, Own, Own, Own, Own];
    const VALID_BLOBS: usize = 3;
    const WRONG_VERSION: WrongVersion = WrongVersion::Flip;
    const FREE_INSTANCE: &'static str = "fmi3FreeInstance";
    fn count_free(core: &mut Core<V3>, name: &str, status: Option<Status>) {
        core.count(name, status.map_or("void", status_name3));
    }
    fn status_name(s: fmi3Status) -> &'static str {
        status_name3(s)
    }
    fn fresh_x(x: &Extra3) -> Clocked {
        Clocked { clock_active: false, sample: x.sample_start, updates: 0 }
    }
    fn empty_snap() -> Snap {
        Snap::fresh(&[], Clocked { clock_active: false, sample: f64::NAN, updates: 0 })
    }
    fn mirror(iface: &Iface, m: &Snap) -> String {
        format!("{iface:?} {m:?}")
    }
    const GET_STATES: &'static [St] = &MASK_GET;
    const SET_STATES: &'static [St] = &MASK_SET;
    const RUN_STATES: &'static [St] = &[St::Step, St::Event];
    const INIT: St = St::Init;
    const STEP: St = St::Step;
    const GET_TYPES: &'static [Ty] = &[R, R, R, Ty::Integer, Ty::Enumeration, Ty::Boolean];
    const SET_TYPES: [Ty; 3] = [Ty::Integer, Ty::Enumeration, Ty::Boolean];
    const N_VALUES: bool = true;
    const EXPERIMENT_INITS: bool = true;
    const STEP_OUTS: bool = true;
    /// Int32 for Integer, Int64 for Enumeration: no sharing, unlike FMI 2.0.
    fn same_family(call: Ty, var: Ty) -> bool {
        call == var
    }
    /// `time` and the clock (an unknown reference for a model without one).
    fn specials(x: &Extra3) -> Vec<(u32, Option<Ty>)> {
        vec![(x.time_vr, Some(R)), (x.clock_vr.unwrap_or(x.time_vr + 1), None)]
    }
    fn time_vr(x: &Extra3) -> Option<u32> {
        Some(x.time_vr)
    }
    fn steps(iface: Iface) -> bool {
        iface != Iface::Se
    }
    fn clock_step(iface: Iface, m: &Snap) -> Option<f64> {
        (iface == Iface::CsEvent).then_some(m.x.sample)
    }
    fn tame_x(x: &Clocked) -> bool {
        x.updates <= TAME_UPDATES
    }
    fn after_set_x(x: &Extra3, m: &mut Clocked, vr: u32, val: f64) {
        if Some(vr) == x.sample_vr {
            m.sample = val;
        }
    }
    const TERMINATED: St = St::Terminated;
    const ACTIONS: &'static [(usize, Action<V3>)] = &[
        (5, |f, _| f.instantiate()),
        (2, |f, _| f.free_instance()),
        (2, |f, i| f.set_debug_logging(i)),
        (12, |f, i| f.progress(i)),
        (3, |f, i| f.experiment(i, true)),
        (2, |f, i| f.exit_init(i)),
        (1, |f, i| f.terminate(i)),
        (2, |f, i| f.reset(i)),
        (1, |f, i| f.enter_mode(i, true)),
        (1, |f, i| f.enter_mode(i, false)),
        (7, |f, i| f.get_values(i)),
        (6, |f, i| f.set_reals(i, false)),
        (4, |f, i| f.set_reals(i, true)),
        (2, |f, i| f.set_ints(i)),
        (2, |f, i| f.no_such_type(i)),
        (8, |f, i| f.do_step(i, false)),
        (3, |f, i| f.activate(i, false)),
        (2, |f, i| f.set_clock(i, false)),
        (2, |f, i| f.update_discrete_states(i)),
        (2, |f, i| f.clock_timing(i)),
        (3, |f, i| f.get_fmu_state(i)),
        (2, |f, i| f.set_fmu_state(i)),
        (3, |f, i| f.free_fmu_state(i)),
        (3, |f, i| f.serialize(i)),
        (4, |f, i| f.deserialize(i)),
        (6, |f, i| f.cross_version(i)),
        (8, |f, i| f.unsupported(i)),
        (2, |f, _| f.version()),
    ];
    /// Its own arms: the FMI 2.0 GUID as the token, nRequiredIntermediateVariables > 0.
    const OWN_ARMS: u8 = 2;
    const RESOURCE: &'static CStr = c"/tmp/resources/";
    const NAME_PREFIX: &'static str = "fuzz3_";
    const LOG_NAMES: bool = false;
    fn begin(fz: &mut Fuzzer3, i: usize) {
        fz.experiment(Some(i), false)
    }
    /// One valid move of a stepping instance: a step (Co-Simulation), an activation
    /// (Scheduled Execution), or the event-mode cycle (enter, set the clock, update, leave).
    fn advance(fz: &mut Fuzzer3, i: usize, sane: bool) {
        let m = &fz.live[i].m;
        match (fz.live[i].iface, m.st) {
            (Iface::Se, _) => fz.activate(Some(i), true),
            (Iface::CsEvent, St::Event) if m.x.clock_active => fz.update_discrete_states(Some(i)),
            (Iface::CsEvent, St::Event) if !sane && fz.core.rng.chance(0.7) => {
                fz.set_clock(Some(i), true)
            }
            (Iface::CsEvent, St::Event) => fz.enter_mode(Some(i), false),
            (Iface::CsEvent, St::Step) if fz.core.rng.chance(0.5) => fz.enter_mode(Some(i), true),
            _ => fz.do_step(Some(i), true),
        }
    }

    fn exited(m: &mut Snap, iface: Iface) {
        m.st = if iface == Iface::CsEvent { St::Event } else { St::Step };
        m.x.updates = 0;
    }
    fn finish(fz: &mut Fuzzer3) {
        fz.free_fmi2()
    }
    /// Co-Simulation (eventModeUsed false or true), Scheduled Execution, Model Exchange.
    unsafe fn instantiate(
        fz: &mut Fuzzer3,
        a: &InstArgs,
        arm: Arm,
        sink: &LogSink,
    ) -> (&'static str, Handle, bool, Option<Iface>, bool) {
        let (api, rng) = (fz.api, &mut fz.core.rng);
        let iface = match rng.below(20) {
            0..=6 => Some(Iface::Cs),
            7..=12 => Some(Iface::CsEvent),
            13..=18 => Some(Iface::Se),
            _ => None,
        };
        let cs = matches!(iface, Some(Iface::Cs | Iface::CsEvent));
        let guid2 = CString::new(fz.x.md2.guid.clone()).unwrap_or_default();
        let (mut token, mut n_required, required) = (a.token, 0usize, [0u32; 2]);
        let (mut logger, env) = logger3_for(sink);
        match arm {
            Arm::Own(0) => token = guid2.as_ptr(),
            // Only Co-Simulation takes nRequiredIntermediateVariables.
            Arm::Own(1) if cs => n_required = 1 + rng.below(2),
            // Valid: the standard allows no logger.
            Arm::Valid if rng.chance(0.1) => logger = None,
            _ => {}
        }
        let (name, res, visible, logging) = (a.name, a.res, a.visible, a.logging);
        let (early, event) = (rng.chance(0.5), iface == Some(Iface::CsEvent));
        let k = match iface {
            Some(Iface::Se) => 1,
            None => 2,
            _ => 0,
        };
        // `required` holds 2 ≥ n_required entries; the logger's environment is `sink`.
        let (call, f) = nth_call!(k, api;
            fmi3InstantiateCoSimulation(name, token, res, visible, logging, event, early,
                required.as_ptr(), n_required, env, logger, None),
            fmi3InstantiateScheduledExecution(name, token, res, visible, logging, env, logger,
                None, None, None),
            fmi3InstantiateModelExchange(name, token, res, visible, logging, env, logger),
        );
        let iface_ok = iface == Some(Iface::Cs) || (iface.is_some() && fz.clocked());
        let arm_ok = arm == Arm::Valid || arm == Arm::Own(1) && !cs;
        (call, f(), iface_ok && arm_ok, iface, logger.is_some())
    }
    unsafe fn free_instance(api: &Api3, c: Handle) {
        api.fmi3FreeInstance(c)
    }
    unsafe fn make(api: &Api3, c: Handle, call: Call) -> (&'static str, Status) {
        match call {
            Call::ExitInit => ("fmi3ExitInitializationMode", api.fmi3ExitInitializationMode(c)),
            Call::Terminate => ("fmi3Terminate", api.fmi3Terminate(c)),
            Call::Reset => ("fmi3Reset", api.fmi3Reset(c)),
            Call::Logging(on, n, cats) => {
                ("fmi3SetDebugLogging", api.fmi3SetDebugLogging(c, on, n, cats))
            }
            Call::Get(ty, (vr, n, nv), out, null) => {
                let cap = out.ints.len();
                // Booleans as bytes: a value other than 0 or 1 is seen, not read as a bool.
                let (mut i32s, mut bools) = (vec![i32::MIN; cap], vec![0xa5u8; cap]);
                let p32 = null_if(null, i32s.as_mut_ptr());
                let (pr, pb) =
                    (null_if(null, out.reals.as_mut_ptr()), null_if(null, bools.as_mut_ptr()));
                let p64 = null_if(null, out.ints.as_mut_ptr());
                let r = match ty {
                    R => ("fmi3GetFloat64", api.fmi3GetFloat64(c, vr, n, pr, nv)),
                    Ty::Integer => ("fmi3GetInt32", api.fmi3GetInt32(c, vr, n, p32, nv)),
                    Ty::Enumeration => ("fmi3GetInt64", api.fmi3GetInt64(c, vr, n, p64, nv)),
                    _ => ("fmi3GetBoolean", api.fmi3GetBoolean(c, vr, n, pb.cast(), nv)),
                };
                let wide = |o: &mut i64, x| *o = i64::from(x);
                match ty {
                    Ty::Integer => out.ints.iter_mut().zip(i32s).for_each(|(o, x)| wide(o, x)),
                    Ty::Boolean => {
                        out.ints.iter_mut().zip(bools).for_each(|(o, x)| wide(o, x.into()))
                    }
                    _ => {}
                }
                r
            }
            Call::SetReals((vr, n, nv), v) => {
                ("fmi3SetFloat64", api.fmi3SetFloat64(c, vr, n, v, nv))
            }
            Call::SetInts(ty, (vr, n, nv), v) => match ty {
                Ty::Integer => {
                    let v = v.map(|x| x as i32);
                    ("fmi3SetInt32", api.fmi3SetInt32(c, vr, n, v.as_ptr(), nv))
                }
                Ty::Enumeration => ("fmi3SetInt64", api.fmi3SetInt64(c, vr, n, v.as_ptr(), nv)),
                _ => {
                    let v = v.map(|x| x % 2 == 0);
                    ("fmi3SetBoolean", api.fmi3SetBoolean(c, vr, n, v.as_ptr(), nv))
                }
            },
            Call::Experiment((td, tol), start, (sd, stop)) => {
                let f = api.fmi3EnterInitializationMode(c, td, tol, start, sd, stop);
                ("fmi3EnterInitializationMode", f)
            }
            Call::DoStep(t, h, prior, out) => {
                let [ev, term, early] = &mut out.flags;
                let p_last: *mut f64 = if out.null_last { null_mut() } else { &mut out.last };
                ("fmi3DoStep", api.fmi3DoStep(c, t, h, prior, ev, term, early, p_last))
            }
        }
    }
}

const R: Ty = Ty::Real;

/// Run `calls` fuzzed FMI 3.0 calls against the library whose FMI 2.0 and FMI 3.0 tables
/// are `api2` and `api` (described by `md2` and `md3`).
pub fn run3(
    api2: &Api,
    api: &Api3,
    md2: &ModelDescription,
    md3: &ModelDescription3,
    seed: u64,
    calls: u64,
) -> Report {
    let md = &md3.md;
    let sample = md3.clock_vr.and_then(|_| md.by_name("sample_time"));
    let x = Extra3 {
        api2,
        md2,
        time_vr: md3.time_vr,
        clock_vr: md3.clock_vr,
        live2: None,
        stale: Vec::new(),
        sample_vr: sample.map(|v| v.vr),
        sample_start: sample.and_then(|v| v.start_f64()).unwrap_or(f64::NAN),
    };
    Fuzz::<V3>::new(api, md, format!("{} (FMI 3.0)", md.model), seed, calls, x).run()
}

impl Fuzzer3<'_> {
    fn clocked(&self) -> bool {
        self.x.clock_vr.is_some()
    }

    fn version(&mut self) {
        let api = self.api;
        // SAFETY: no arguments; returns a static string.
        let v = unsafe { std::ffi::CStr::from_ptr(api.fmi3GetVersion()) }.to_string_lossy();
        let ok = v == "3.0";
        self.core.count("fmi3GetVersion", if ok { "3.0" } else { "other" });
        if !ok {
            self.core.fail(format!("fmi3GetVersion gave `{v}`"));
        }
    }

    /// fmi3EnterEventMode (`event`: from the step mode, with eventModeUsed) or
    /// fmi3EnterStepMode (from the event mode).
    fn enter_mode(&mut self, inst: Option<usize>, event: bool) {
        let api = self.api;
        let allowed = move |m: &Snap, iface| match event {
            true => outcome(m.st == St::Step && iface == Iface::CsEvent, true),
            false => outcome(m.st == St::Event, true),
        };
        // SAFETY: a live instance or NULL (refused).
        let f = move |c| unsafe {
            match event {
                true => ("fmi3EnterEventMode", api.fmi3EnterEventMode(c)),
                false => ("fmi3EnterStepMode", api.fmi3EnterStepMode(c)),
            }
        };
        let then = move |m: &mut Snap, _| {
            m.st = if event { St::Event } else { St::Step };
            m.x.clock_active &= event;
        };
        self.transition(inst, f, allowed, then);
    }
}

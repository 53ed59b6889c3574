//! Call-sequence fuzzing of the FMI 3.0 functions of the same libraries, as [`crate::fuzz`]
//! does for FMI 2.0: three interfaces, event mode, the input clock, FMI 2.0 handles and states
//! given to FMI 3.0 and back (what it tries and checks: docs/reliability.md, section 1a).

use crate::ffi::{Api, LogSink};
use crate::ffi3::{logger3_for, status_name3, Api3, ERROR3 as ERROR, FATAL3 as FATAL, OK3 as OK};
use crate::fuzz::{wild_real, Report};
use crate::md::{ModelDescription, Ty};
use crate::mirror::{Drive, Fuzz, Live};
use crate::shared::{null_if, outcome, Call, Core, Instance, Version, WrongVersion, MAX_LIVE, V3};
use crate::states::{state_names, FreeArm, FreeArm::*, Handle, Hooks};
use fmi_sys::fmi3::*;
use fmu_support::status::Status;
use std::ffi::CString;
use std::os::raw::c_char;
use std::ptr::{null, null_mut};
use std::sync::atomic::Ordering;

mod cross;
mod fmu_state;
mod model;
mod step;
mod values;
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
    unsafe fn make(api: &Api3, c: Handle, call: Call) -> (&'static str, Status) {
        match call {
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
}

impl Drive for Fuzzer3<'_> {
    // ------------------------------------------------------------------ actions

    fn action(&mut self) {
        if let Some(i) = self.live.iter().position(|l| l.m.tainted) {
            match self.core.rng.below(6) {
                0 => self.reset(Some(i)),
                1 => self.get_values(Some(i)),
                2 => self.get_fmu_state(Some(i)),
                _ => self.advance(i, true),
            }
            return;
        }
        let w = self.core.rng.below(100);
        let inst = self.pick_instance();
        match w {
            0..=4 => self.instantiate(),
            5..=6 => self.free_instance(),
            7..=8 => self.set_debug_logging(inst),
            9..=20 => self.progress(inst),
            21..=23 => self.experiment(inst, true),
            24..=25 => self.simple(inst, "fmi3ExitInitializationMode"),
            26 => self.simple(inst, "fmi3Terminate"),
            27..=28 => self.reset(inst),
            29 => self.simple(inst, "fmi3EnterEventMode"),
            30 => self.simple(inst, "fmi3EnterStepMode"),
            31..=37 => self.get_values(inst),
            38..=43 => self.set_reals(inst, false),
            44..=47 => self.set_reals(inst, true),
            48..=49 => self.set_ints(inst),
            50..=51 => self.no_such_type(inst),
            52..=59 => self.do_step(inst, false),
            60..=62 => self.activate(inst, false),
            63..=64 => self.set_clock(inst, false),
            65..=66 => self.update_discrete_states(inst),
            67..=68 => self.clock_timing(inst),
            69..=71 => self.get_fmu_state(inst),
            72..=73 => self.set_fmu_state(inst),
            74..=76 => self.free_fmu_state(inst),
            77..=79 => self.serialize(inst),
            80..=83 => self.deserialize(inst),
            84..=89 => self.cross_version(inst),
            90..=97 => self.unsupported(inst),
            _ => self.version(),
        }
    }

    fn teardown(&mut self) {
        let api = self.api;
        // SAFETY: live instance, freed once.
        self.free_all(api.states, |c| unsafe { api.fmi3FreeInstance(c) });
        self.free_fmi2();
    }
}

impl Fuzzer3<'_> {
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

    /// fmi3InstantiateCoSimulation (both eventModeUsed), ScheduledExecution and
    /// ModelExchange, valid or with one bad argument.
    fn instantiate(&mut self) {
        let api = self.api;
        let sink = LogSink::new(32);
        self.core.next_name += 1;
        let name = CString::new(format!("fuzz3_{}", self.core.next_name)).unwrap_or_default();
        let token = CString::new(self.md.guid.clone()).unwrap_or_default();
        let guid2 = CString::new(self.x.md2.guid.clone()).unwrap_or_default();
        let full = self.live.len() >= MAX_LIVE;
        let kind = self.core.rng.below(20);
        // 0 valid; 1 valid without logger; 2.. one bad argument.
        let variant = if full {
            2 + self.core.rng.below(7)
        } else if self.core.rng.chance(0.7) {
            self.core.rng.below(100) / 90
        } else {
            self.core.rng.below(9)
        };
        let (mut p_name, mut p_token): (*const c_char, *const c_char) =
            (name.as_ptr(), token.as_ptr());
        let mut n_required = 0usize;
        let required = [0u32; 2];
        let (mut logger, env) = logger3_for(&sink);
        match variant {
            0 => {}
            1 => logger = None,
            2 => p_name = null(),
            3 => p_name = *self.core.rng.pick(&[c"".as_ptr(), c"  \t".as_ptr()]),
            4 => p_token = null(),
            5 => p_token = c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            6 => p_token = guid2.as_ptr(),
            // Only Co-Simulation takes nRequiredIntermediateVariables.
            7 => n_required = if kind <= 12 { 1 + self.core.rng.below(2) } else { 0 },
            _ => p_token = c"".as_ptr(),
        }
        let res: *const c_char = match self.core.rng.below(3) {
            0 => null(),
            1 => c"/tmp/resources/".as_ptr(),
            _ => c"\x01\x7f not a path %s %n".as_ptr(),
        };
        let logging = self.core.rng.chance(0.15);
        let iface = match kind {
            0..=6 => Some(Iface::Cs),
            7..=12 => Some(Iface::CsEvent),
            13..=18 => Some(Iface::Se),
            _ => None,
        };
        let (visible, early) = (self.core.rng.chance(0.5), self.core.rng.chance(0.5));
        let event = iface == Some(Iface::CsEvent);
        let k = match iface {
            Some(Iface::Se) => 1,
            None => 2,
            _ => 0,
        };
        // Every pointer is NULL or valid for the call; `required` holds 2 ≥ n_required entries;
        // the logger's environment is `sink`, kept while the instance lives.
        let (call_name, f) = nth_call!(k, api;
            fmi3InstantiateCoSimulation(p_name, p_token, res, visible, logging, event, early,
                required.as_ptr(), n_required, env, logger, None),
            fmi3InstantiateScheduledExecution(p_name, p_token, res, visible, logging, env, logger,
                None, None, None),
            fmi3InstantiateModelExchange(p_name, p_token, res, visible, logging, env, logger),
        );
        let c = f();
        let made = !c.is_null();
        self.core.count(call_name, if made { "instance" } else { "NULL" });
        let logs = sink.take();
        let iface_ok = match iface {
            None => false,
            Some(Iface::Cs) => true,
            Some(_) => self.clocked(),
        };
        let want = (variant <= 1 || (variant == 7 && n_required == 0)) && iface_ok;
        if made != want {
            self.core.fail(format!(
                "{call_name} ({iface:?}, variant {variant}) returned {}, expected {}: {logs:?}",
                if made { "an instance" } else { "NULL" },
                if want { "an instance" } else { "NULL" },
            ));
            if made {
                // SAFETY: an instance this library just made; freed once.
                unsafe { api.fmi3FreeInstance(c) };
            }
            return;
        }
        if !made {
            if logger.is_some() && !logs.iter().any(|e| e.status == ERROR) {
                self.core
                    .fail(format!("{call_name} ({iface:?}, variant {variant}) refused silently"));
            }
            return;
        }
        self.core.report.instances += 1;
        let cats = Live::<V3>::categories(logging);
        let (iface, logger, name, states) =
            (iface.unwrap_or(Iface::Cs), logger.is_some(), None, vec![]);
        let m = self.fresh();
        self.live.push(Live { c, sink, name, logger, iface, m, cats, states });
    }

    fn free_instance(&mut self) {
        let api = self.api;
        // SAFETY: a live instance (freed once, with the states it still holds) or NULL.
        self.free_instance_with(|c| unsafe { api.fmi3FreeInstance(c) });
    }

    /// Move an instance one legal step along its interface's cycle.
    fn progress(&mut self, inst: Option<usize>) {
        let Some(i) = inst else {
            self.instantiate();
            return;
        };
        match self.live[i].m.st {
            St::Instantiated => self.experiment(Some(i), false),
            St::Init => {
                if self.core.rng.chance(0.2) {
                    self.set_reals(Some(i), false)
                } else {
                    self.simple(Some(i), "fmi3ExitInitializationMode")
                }
            }
            St::Step => {
                if self.core.rng.chance(0.5) {
                    self.set_reals(Some(i), false);
                }
                self.advance(i, false)
            }
            St::Event => self.advance(i, false),
            St::Terminated | St::Error => self.reset(Some(i)),
        }
    }

    /// One valid move of a stepping instance: a step (Co-Simulation), an activation
    /// (Scheduled Execution), or the event-mode cycle (enter, set the clock, update, leave).
    fn advance(&mut self, i: usize, sane: bool) {
        let m = &self.live[i].m;
        match (self.live[i].iface, m.st) {
            (Iface::Se, _) => self.activate(Some(i), true),
            (Iface::CsEvent, St::Event) if m.x.clock_active => self.update_discrete_states(Some(i)),
            (Iface::CsEvent, St::Event) if !sane && self.core.rng.chance(0.7) => {
                self.set_clock(Some(i), true)
            }
            (Iface::CsEvent, St::Event) => self.simple(Some(i), "fmi3EnterStepMode"),
            (Iface::CsEvent, St::Step) if self.core.rng.chance(0.5) => {
                self.simple(Some(i), "fmi3EnterEventMode")
            }
            _ => self.do_step(Some(i), true),
        }
    }

    /// The one-argument transitions: exit initialization, event mode, step mode, terminate.
    fn simple(&mut self, inst: Option<usize>, name: &'static str) {
        let api = self.api;
        // SAFETY: `c` is a live instance or NULL (refused).
        let f = |c| unsafe {
            match name {
                "fmi3ExitInitializationMode" => api.fmi3ExitInitializationMode(c),
                "fmi3EnterEventMode" => api.fmi3EnterEventMode(c),
                "fmi3EnterStepMode" => api.fmi3EnterStepMode(c),
                _ => api.fmi3Terminate(c),
            }
        };
        let allowed = |m: &Snap, iface| -> &'static [fmi3Status] {
            match (name, m.st) {
                ("fmi3ExitInitializationMode", St::Init)
                    if m.params_changed || m.start.abs() > 1e9 =>
                {
                    &[OK, ERROR]
                }
                ("fmi3ExitInitializationMode", St::Init) => &[OK],
                ("fmi3EnterEventMode", St::Step) if iface == Iface::CsEvent => &[OK],
                ("fmi3EnterStepMode", St::Event) => &[OK],
                ("fmi3Terminate", St::Step | St::Event) => &[OK],
                _ => &[ERROR],
            }
        };
        let then = |m: &mut Snap, iface| match name {
            "fmi3ExitInitializationMode" => {
                m.st = if iface == Iface::CsEvent { St::Event } else { St::Step };
                m.initialised();
                m.x.updates = 0;
            }
            "fmi3EnterEventMode" => m.st = St::Event,
            "fmi3EnterStepMode" => {
                m.st = St::Step;
                m.x.clock_active = false;
            }
            _ => m.st = St::Terminated,
        };
        self.transition(inst, name, f, allowed, then);
    }
}

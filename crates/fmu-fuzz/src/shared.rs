//! What the FMI 2.0 and FMI 3.0 call-sequence fuzzers share, written once over a
//! [`Version`]: the report, the call wrapper and its checks, failure recording, the
//! fmiXSetDebugLogging arguments and the set verdict (the serialized-state variants are in
//! [`crate::blobs`]). The state mirrors and the calls themselves stay per version
//! ([`crate::fuzz`], [`crate::fuzz3`]).

use crate::blobs::WrongVersion;
use crate::ffi::LogSink;
use crate::md::Ty;
use crate::mirror::{Fuzz, Snap};
use crate::states::{FreeArm, Handle};
use crate::Rng;
use fmu_support::status::{Status, ERROR, FATAL, OK};
use std::collections::BTreeMap;
use std::ffi::{CStr, CString};
use std::marker::PhantomData;
use std::os::raw::c_char;
use std::ptr::null;
use std::sync::atomic::Ordering;

/// The FMI version a fuzzer drives: its functions, how its statuses are named, the states
/// of its mirror and what its mirror, instances and fuzzer add to what both versions keep
/// ([`crate::mirror`]), and how its FMU states are named and varied ([`crate::states`]).
pub trait Version: Sized + Clone + std::fmt::Debug + 'static {
    type Api: crate::ffi::Binding<Byte = Self::Byte>;
    /// `fmi2Byte` or `fmi3Byte`.
    type Byte;
    type St: Copy + std::fmt::Debug + PartialEq + 'static;
    type SnapX: Clone + std::fmt::Debug;
    type Iface: Copy + std::fmt::Debug;
    type Extra<'a>;
    const INSTANTIATED: Self::St;
    const ERROR: Self::St;
    /// fmiXGetFMUState, SetFMUState, FreeFMUState, SerializedFMUStateSize,
    /// SerializeFMUState, DeserializeFMUState.
    const STATE_NAMES: [&'static str; 6];
    /// fmiXFreeFMUState: what a draw of 0..10 frees.
    const FREE_ARMS: [FreeArm; 10];
    /// How many of the nine blob variants keep a serialized state as it is.
    const VALID_BLOBS: usize;
    const WRONG_VERSION: WrongVersion;
    /// fmiXFreeInstance.
    const FREE_INSTANCE: &'static str;
    fn status_name(s: Status) -> &'static str;
    /// Count a call of `name` without a status (`status`: None) or a call made while freeing.
    fn count_free(core: &mut Core<Self>, name: &str, status: Option<Status>);
    /// What the mirror of a new or reset instance adds.
    fn fresh_x(x: &Self::Extra<'_>) -> Self::SnapX;
    /// The placeholder mirror of a state no instance of ours made.
    fn empty_snap() -> Snap<Self>;
    /// The mirror's view of an instance, for a failure message.
    fn mirror(iface: &Self::Iface, m: &Snap<Self>) -> String;

    // What the call families written once ([`crate::calls`]) ask of the version; the
    // defaults are FMI 2.0's.
    /// The mirror states that allow a get, a set; those where the model runs (a fixed
    /// parameter is refused there).
    const GET_STATES: &'static [Self::St];
    const SET_STATES: &'static [Self::St];
    const RUN_STATES: &'static [Self::St];
    const INIT: Self::St;
    /// The types a get draws (FMI 2.0's String: a type the FMUs have no variables of).
    const GET_TYPES: &'static [Ty];
    /// Calls take an nValues beside nValueReferences (FMI 3.0).
    const N_VALUES: bool = false;
    /// Does a variable of type `var` belong to the call family of type `call`?
    fn same_family(call: Ty, var: Ty) -> bool;
    /// References beside the table variables, each with the type family it reads as (FMI
    /// 3.0's `time`, a Float64, and its clock, of none).
    fn specials(_: &Self::Extra<'_>) -> Vec<(u32, Option<Ty>)> {
        Vec::new()
    }
    /// The independent variable's reference (FMI 3.0's `time`).
    fn time_vr(_: &Self::Extra<'_>) -> Option<u32> {
        None
    }
    /// The mirror's state of a stepping instance (FMI 2.0's StepComplete).
    const STEP: Self::St;
    /// The types of an integer set (FMI 2.0: Integer, Boolean, String).
    const SET_TYPES: [Ty; 3];
    /// The experiment's call enters initialisation (FMI 3.0).
    const EXPERIMENT_INITS: bool = false;
    /// fmiXDoStep has out-arguments (FMI 3.0).
    const STEP_OUTS: bool = false;
    /// Does an instance of `iface` step (not Scheduled Execution)?
    fn steps(_: Self::Iface) -> bool {
        true
    }
    /// With the event mode the importer runs the clock: a step only advances time; a step
    /// of the clock's interval then (FMI 3.0's CsEvent).
    fn clock_step(_: Self::Iface, _: &Snap<Self>) -> Option<f64> {
        None
    }
    /// What the version's mirror adds keeps an update certain (FMI 3.0: few clock ticks).
    fn tame_x(_: &Self::SnapX) -> bool {
        true
    }
    /// The mirror after an accepted set of `x` to `vr` (FMI 3.0: the clock's interval).
    fn after_set_x(_: &Self::Extra<'_>, _: &mut Self::SnapX, _: u32, _: f64) {}
    const TERMINATED: Self::St;
    /// The driver's actions: weights (of 100) and what each does to the instance drawn.
    const ACTIONS: &'static [(usize, Action<Self>)];
    /// How many bad arguments of its own an instantiation may take (`Arm::Own(0..n)`, after
    /// those both versions take); a resource location; the prefix of instance names.
    const OWN_ARMS: u8;
    const RESOURCE: &'static CStr;
    const NAME_PREFIX: &'static str;
    /// The logger passes the instance name (FMI 2.0).
    const LOG_NAMES: bool = true;
    /// Begin initialising instance `i` (in the Instantiated state) the sane way.
    fn begin(fz: &mut Fuzz<'_, Self>, i: usize);
    /// One valid move of instance `i`, which runs (FMI 2.0: a step).
    fn advance(fz: &mut Fuzz<'_, Self>, i: usize, sane: bool);
    /// The mirror after an accepted exit from initialisation (after [`Snap::initialised`]).
    fn exited(m: &mut Snap<Self>, iface: Self::Iface);
    /// What the end of a run frees beside the instances.
    fn finish(_: &mut Fuzz<'_, Self>) {}
    /// Instantiate with `a` and the version's own part of `arm`, the logger writing to
    /// `sink`: the function's name, the instance (or NULL), whether an instance is due, its
    /// interface (None: one the FMUs lack) and whether it has a logger.
    ///
    /// # Safety
    /// The pointers of `a` are NULL or C strings; `sink` outlives the instance.
    #[allow(clippy::type_complexity)]
    unsafe fn instantiate(
        fz: &mut Fuzz<'_, Self>,
        a: &InstArgs,
        arm: Arm,
        sink: &LogSink,
    ) -> (&'static str, Handle, bool, Option<Self::Iface>, bool);
    /// fmiXFreeInstance.
    ///
    /// # Safety
    /// `c` is a live instance (freed once) or NULL.
    unsafe fn free_instance(api: &Self::Api, c: Handle);
    /// Make `call` to `c` through fmi-sys's binding: its name and status.
    ///
    /// # Safety
    /// `c` is a live instance or NULL; every pointer in `call` is NULL or valid for it.
    unsafe fn make(api: &Self::Api, c: Handle, call: Call<'_>) -> (&'static str, Status);
}

/// One action of the driver, given the instance drawn.
pub type Action<V> = fn(&mut Fuzz<'_, V>, Option<usize>);

/// What an instantiation changes: nothing, an argument both versions take, or one of the
/// version's own (`Own(k)`, k < [`Version::OWN_ARMS`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arm {
    Valid,
    NullName,
    /// "" or white space only (both refused: FMI 2.0 2.1.5, FMI 3.0 2.3.1).
    EmptyName,
    NullToken,
    ZeroToken,
    EmptyToken,
    Own(u8),
}

impl Arm {
    /// The arms both versions take, in draw order (the version's own follow them).
    pub const SHARED: [Arm; 6] = [
        Arm::Valid,
        Arm::NullName,
        Arm::EmptyName,
        Arm::NullToken,
        Arm::ZeroToken,
        Arm::EmptyToken,
    ];

    /// The `k`-th arm: a shared one, then the version's own.
    pub fn nth(k: usize) -> Arm {
        match k.checked_sub(Arm::SHARED.len()) {
            None => Arm::SHARED[k],
            Some(own) => Arm::Own(own as u8),
        }
    }
}

/// The arguments of an instantiation both versions take.
pub struct InstArgs {
    pub name: *const c_char,
    /// GUID (FMI 2.0) or instantiationToken.
    pub token: *const c_char,
    pub res: *const c_char,
    pub visible: bool,
    pub logging: bool,
}

/// Value references, nValueReferences and nValues (FMI 3.0).
pub type Refs = (*const u32, usize, usize);

/// A call both versions make alike, with its arguments.
pub enum Call<'a> {
    ExitInit,
    Terminate,
    Reset,
    /// On, nCategories, the categories (NULL or n entries).
    Logging(bool, usize, *const *const c_char),
    /// A get of a type's family into the values (integers and Booleans widened; NULL arrays
    /// if the flag), the arrays longer than nValueReferences and nValues.
    Get(Ty, Refs, &'a mut Values, bool),
    /// Floats (NULL or at least nValueReferences and nValues).
    SetReals(Refs, *const f64),
    /// Of a type of [`Version::SET_TYPES`], narrowed; nValueReferences, nValues ≤ 2.
    SetInts(Ty, Refs, &'a [i64; 2]),
    /// Tolerance (defined, value), start, stop (defined, value).
    Experiment((bool, f64), f64, (bool, f64)),
    /// From t, of h, noSetFMUStatePriorToCurrentPoint; FMI 3.0's out-arguments.
    DoStep(f64, f64, bool, &'a mut StepOut),
}

/// The value arrays a get writes: floats, and integers, enumerations and Booleans widened.
pub struct Values {
    pub reals: Vec<f64>,
    pub ints: Vec<i64>,
}

/// FMI 3.0's out-arguments of fmi3DoStep: the three flags, lastSuccessfulTime (passed
/// NULL with `null_last`).
pub struct StepOut {
    pub flags: [bool; 3],
    pub last: f64,
    pub null_last: bool,
}

impl StepOut {
    /// The flags true and the time NaN (what an accepted step never leaves).
    pub fn new(null_last: bool) -> StepOut {
        StepOut { flags: [true; 3], last: f64::NAN, null_last }
    }
}

impl Values {
    /// `cap` of each, NaN and i64::MIN (what no call writes).
    pub fn new(cap: usize) -> Values {
        Values { reals: vec![f64::NAN; cap], ints: vec![i64::MIN; cap] }
    }
}

/// FMI 2.0 (implemented in [`crate::fuzz`]).
#[derive(Clone, Debug)]
pub struct V2;
/// FMI 3.0 (implemented in [`crate::fuzz3`]).
#[derive(Clone, Debug)]
pub struct V3;

pub const MAX_LIVE: usize = 3;
pub const MAX_STATES: usize = 6;
pub const MAX_BLOBS: usize = 8;
const MAX_FAILURES: usize = 20;

/// The log categories of every FMU (both versions).
pub const CATEGORIES: [&str; 7] = [
    "logEvents",
    "logCalls",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logAll",
];

/// Results of one fuzzing run on one FMU.
#[derive(Debug, Default)]
pub struct Report {
    pub model: String,
    pub seed: u64,
    pub calls: u64,
    /// (function, status) → count.
    pub statuses: BTreeMap<(String, String), u64>,
    pub instances: u64,
    pub states_saved: u64,
    pub states_restored: u64,
    pub corrupt_blobs_rejected: u64,
    pub corrupt_payloads_accepted: u64,
    pub tainted_restores: u64,
    pub model_step_errors: u64,
    /// Reads of a non-finite value from an instance restored from a corrupt payload (each
    /// checked to be in the Error state, else a failure).
    pub tainted_nonfinite_reads: u64,
    pub log_messages: u64,
    pub failures: Vec<String>,
    pub failure_count: u64,
}

impl Report {
    pub fn status_totals(&self) -> BTreeMap<String, u64> {
        let mut t = BTreeMap::new();
        for ((_, s), n) in &self.statuses {
            *t.entry(s.clone()).or_insert(0) += n;
        }
        t
    }
    pub fn summary(&self) -> String {
        let totals: Vec<String> =
            self.status_totals().iter().map(|(s, n)| format!("{s} {n}")).collect();
        format!(
            "{}: seed {}, {} calls, {} instances, {} distinct (call, status) pairs; statuses: {}; \
                states saved {}, restored {}, corrupt blobs rejected {}, corrupt payloads \
                accepted by the envelope {} (restored {}, non-finite reads from them {}, all in \
                the Error state), model step errors {}, log messages {}; failures {}",
            self.model,
            self.seed,
            self.calls,
            self.instances,
            self.statuses.len(),
            totals.join(", "),
            self.states_saved,
            self.states_restored,
            self.corrupt_blobs_rejected,
            self.corrupt_payloads_accepted,
            self.tainted_restores,
            self.tainted_nonfinite_reads,
            self.model_step_errors,
            self.log_messages,
            self.failure_count
        )
    }
}

/// What the call wrapper asks of a live instance.
pub trait Instance {
    fn sink(&self) -> &LogSink;
    /// Restored from a payload we corrupted: any of OK and Error may come back.
    fn tainted(&self) -> bool;
    /// Error messages are logged (the categories are on and there is a logger).
    fn errors_logged(&self) -> bool;
    /// The instance name every logged message must carry (FMI 3.0's logger passes none).
    fn log_name(&self) -> Option<String>;
    /// The mirror's view, for a failure message.
    fn mirror(&self) -> String;
}

/// The generator, the report and the call counter of one run.
pub struct Core<V> {
    pub rng: Rng,
    pub report: Report,
    pub budget: u64,
    pub next_name: u64,
    v: PhantomData<V>,
}

impl<V: Version> Core<V> {
    pub fn new(model: String, seed: u64, calls: u64) -> Core<V> {
        Core {
            rng: Rng::new(seed),
            report: Report { model, seed, ..Default::default() },
            budget: calls,
            next_name: 0,
            v: PhantomData,
        }
    }

    pub fn fail(&mut self, msg: String) {
        self.report.failure_count += 1;
        if self.report.failures.len() < MAX_FAILURES {
            self.report
                .failures
                .push(format!("call #{} (seed {}): {msg}", self.report.calls, self.report.seed));
        }
    }

    pub fn count(&mut self, name: &str, status: &str) {
        self.report.calls += 1;
        *self.report.statuses.entry((name.to_string(), status.to_string())).or_insert(0) += 1;
    }

    /// Make one call to `live` (None: NULL or a handle that is not a live instance) and
    /// check it: its status is in `allowed` (OK or Error for a tainted instance), never
    /// Fatal (the glue's status for a caught panic), no logged message mentions a panic,
    /// an Error comes with an error message while errors are logged, and every message
    /// carries the instance's name.
    pub fn call<L: Instance>(
        &mut self,
        name: &str,
        live: Option<&L>,
        allowed: &[Status],
        f: impl FnOnce() -> Status,
    ) -> Status {
        self.call_n(live, allowed, || (name, f())).1
    }

    /// [`Self::call`] of a call that gives its name with its status.
    pub fn call_n<'n, L: Instance>(
        &mut self,
        live: Option<&L>,
        allowed: &[Status],
        f: impl FnOnce() -> (&'n str, Status),
    ) -> (&'n str, Status) {
        if let Some(l) = live {
            l.sink().clear();
        }
        let (name, s) = f();
        self.count(name, V::status_name(s));
        let ok = if live.is_some_and(|l| l.tainted()) {
            s == OK || s == ERROR
        } else {
            allowed.contains(&s)
        };
        let logs = live.map(|l| l.sink().take()).unwrap_or_default();
        if logs.iter().any(|e| e.message.contains("panic")) {
            self.fail(format!("{name}: a panic reached the FMI boundary ({logs:?})"));
        }
        if !ok || s == FATAL {
            let want: Vec<&str> = allowed.iter().map(|s| V::status_name(*s)).collect();
            let st = live.map_or_else(|| "no instance".into(), |l| l.mirror());
            let msgs: Vec<&str> = logs.iter().map(|e| e.message.as_str()).collect();
            self.fail(format!(
                "{name} returned {}, allowed {want:?}; mirror {st}; log: {msgs:?}",
                V::status_name(s)
            ));
        } else if s == ERROR
            && live.is_some_and(|l| l.errors_logged())
            && !logs.iter().any(|e| e.status == ERROR && e.category == "logStatusError")
        {
            let e = V::status_name(ERROR);
            self.fail(format!("{name} returned {e} without an error message (log: {logs:?})"));
        }
        if let Some(who) = live.and_then(|l| l.log_name()) {
            for e in logs.iter().filter(|e| e.instance != who) {
                self.fail(format!(
                    "{name}: logged with instance name `{}`, not `{who}`",
                    e.instance
                ));
            }
        }
        (name, s)
    }

    /// Count what an instance's logger received, at its end, and check it: no message holds
    /// an unescaped `%` (FMI 2.0 messages are printf formats), none still kept reports a
    /// panic.
    pub fn account_logs(&mut self, sink: &LogSink) {
        self.report.log_messages += sink.total.load(Ordering::Relaxed);
        let bad = sink.unescaped_percent.load(Ordering::Relaxed);
        if bad > 0 {
            self.fail(format!("{bad} logged messages hold an unescaped `%`"));
        }
        let panics = sink.take().iter().filter(|e| e.message.contains("panic")).count();
        if panics > 0 {
            self.fail(format!("{panics} logged messages report a panic"));
        }
    }

    /// Keep `blob` among at most [`MAX_BLOBS`] (a random one dropped when full).
    pub fn push_blob<B>(&mut self, blobs: &mut Vec<B>, blob: B) {
        if blobs.len() >= MAX_BLOBS {
            let k = self.rng.below(blobs.len());
            blobs.swap_remove(k);
        }
        blobs.push(blob);
    }
}

/// The statuses a call may return: Error for invalid arguments, else OK where the outcome is
/// `certain`, else either.
pub fn outcome(valid: bool, certain: bool) -> &'static [Status] {
    if !valid {
        &[ERROR]
    } else if certain {
        &[OK]
    } else {
        &[OK, ERROR]
    }
}

/// NULL if `null`, else `p`.
pub fn null_if<T>(null: bool, p: *mut T) -> *mut T {
    if null {
        std::ptr::null_mut()
    } else {
        p
    }
}

/// The arguments of one fmiXSetDebugLogging call: on or off, for all categories, one to
/// three of them, or a bad list (an unknown name, a NULL array with n > 0, a NULL entry).
pub struct LogArgs {
    pub on: bool,
    /// The categories named (indices into [`CATEGORIES`]).
    chosen: Vec<usize>,
    _names: Vec<CString>,
    ptrs: Vec<*const c_char>,
    pub n: usize,
    null_array: bool,
    /// The FMU must accept the call (from a live instance).
    pub valid: bool,
}

impl LogArgs {
    pub fn draw(rng: &mut Rng) -> LogArgs {
        let on = rng.chance(0.3);
        let names: Vec<CString> =
            CATEGORIES.iter().map(|s| CString::new(*s).unwrap_or_default()).collect();
        let mut ptrs: Vec<*const c_char> = Vec::new();
        let mut chosen: Vec<usize> = Vec::new();
        let (n, null_array, valid) = match rng.below(6) {
            0 => (0, true, true),
            1 | 2 => {
                for _ in 0..1 + rng.below(3) {
                    let k = rng.below(7);
                    chosen.push(k);
                    ptrs.push(names[k].as_ptr());
                }
                (ptrs.len(), false, true)
            }
            3 => {
                ptrs.extend([names[4].as_ptr(), c"logEverythingPlease".as_ptr()]);
                (2, false, false)
            }
            4 => (2, true, false),
            _ => {
                ptrs.extend([names[0].as_ptr(), null()]);
                (2, false, false)
            }
        };
        LogArgs { on, chosen, _names: names, ptrs, n, null_array, valid }
    }

    /// The category array to pass (valid while `self` lives).
    pub fn array(&self) -> *const *const c_char {
        if self.null_array {
            null()
        } else {
            self.ptrs.as_ptr()
        }
    }

    /// What an accepted call turns on or off (`logAll` off turns every category off).
    pub fn apply(&self, cats: &mut [bool; 7]) {
        if self.chosen.is_empty() {
            *cats = [self.on; 7];
        }
        for &k in &self.chosen {
            cats[k] = self.on;
            if k == 6 && !self.on {
                *cats = [false; 7];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::LogEntry;

    /// An instance whose logger received what the call pushes.
    struct Logged(Box<LogSink>);

    impl Instance for Logged {
        fn sink(&self) -> &LogSink {
            &self.0
        }
        fn tainted(&self) -> bool {
            false
        }
        fn errors_logged(&self) -> bool {
            false
        }
        fn log_name(&self) -> Option<String> {
            None
        }
        fn mirror(&self) -> String {
            String::new()
        }
    }

    /// The call wrapper of either version fails a call that logs a panic, though its status
    /// is the one allowed.
    fn logged_panic_fails<V: Version>() {
        let mut core = Core::<V>::new("M".into(), 1, 10);
        let live = Logged(LogSink::new(4));
        let message = "thread 'main' panicked at src/lib.rs".to_string();
        let entry =
            LogEntry { instance: String::new(), status: ERROR, category: "".into(), message };
        let s = core.call("fmiXDoStep", Some(&live), &[OK], || {
            live.0.push(entry);
            OK
        });
        assert_eq!((s, core.report.failure_count), (OK, 1), "{:?}", core.report.failures);
        assert!(core.report.failures[0].contains("a panic reached the FMI boundary"));
    }

    #[test]
    fn instantiation_arms_are_the_shared_ones_then_the_versions_own() {
        let arms: Vec<Arm> = (0..9).map(Arm::nth).collect();
        assert_eq!(arms[..6], Arm::SHARED);
        assert_eq!(arms[6..], [Arm::Own(0), Arm::Own(1), Arm::Own(2)]);
    }

    #[test]
    fn a_logged_panic_fails_the_call_in_both_versions() {
        logged_panic_fails::<V2>();
        logged_panic_fails::<V3>();
    }
}

//! The fuzzer of one FMU, generic over the FMI version: the mirror of each live instance
//! (state, times, parameters changed, inputs tame), the live instances, the serialized states
//! and the generator, and what both versions do with them (the call wrapper, picking an
//! instance, the log categories, the reads that must be finite, the mirror after a set, the
//! teardown). What a version adds is in its [`Version`]'s associated types; its calls are in
//! [`crate::fuzz`] and [`crate::fuzz3`].

use crate::ffi::Binding;
use crate::ffi::LogSink;
use crate::fuzz::wild_real;
use crate::md::{ModelDescription, Variable};
use crate::shared::{Core, Instance, Report, Version};
use crate::states::{Handle, Hooks};
use fmu_support::status::{Status, ERROR, OK};
use std::ffi::CString;

/// What the mirror knows about one instance (also what a saved FMU state holds).
#[derive(Clone, Debug)]
pub struct Snap<V: Version> {
    pub st: V::St,
    pub start: f64,
    pub stop: Option<f64>,
    pub time: f64,
    pub last: f64,
    /// A parameter was set since instantiation/reset: initialisation may be refused (the
    /// combination is checked when initialisation ends).
    pub params_changed: bool,
    /// Input values by position in the model's input list.
    pub inputs: Vec<f64>,
    /// Restored from a payload we corrupted: the state is unknown until reset.
    pub tainted: bool,
    /// Since initialisation every input stayed moderate and every step was short: the
    /// model's state is tame, a short valid step must succeed.
    pub calm: bool,
    /// What the version's mirror adds.
    pub x: V::SnapX,
}

impl<V: Version> Snap<V> {
    pub fn fresh(starts: &[f64], x: V::SnapX) -> Snap<V> {
        Snap {
            st: V::INSTANTIATED,
            start: 0.0,
            stop: None,
            time: 0.0,
            last: 0.0,
            params_changed: false,
            inputs: starts.to_vec(),
            tainted: false,
            calm: true,
            x,
        }
    }
    pub fn inputs_moderate(&self) -> bool {
        self.inputs.iter().all(|x| x.abs() <= 2.0)
    }
    /// A step from `t` of `h` the standard allows (the state aside): finite, positive,
    /// from the mirror's time and within the stop time.
    pub fn valid_step(&self, t: f64, h: f64) -> bool {
        let eps = 1e-9 * self.time.abs().max(1.0);
        h.is_finite()
            && h > 0.0
            && t.is_finite()
            && (t - self.time).abs() <= eps
            && (t + h).is_finite()
            && self.stop.is_none_or(|stop| t + h <= stop + eps)
    }
}

/// One live instance.
pub struct Live<V: Version> {
    pub c: Handle,
    pub sink: Box<LogSink>,
    /// The name every logged message must carry (FMI 3.0's logger passes none).
    pub name: Option<CString>,
    /// Made with a logger (FMI 3.0 allows none; then nothing is logged).
    pub logger: bool,
    pub iface: V::Iface,
    pub m: Snap<V>,
    pub cats: [bool; 7],
    /// FMU states made through this instance (it owns them).
    pub states: Vec<(Handle, Snap<V>)>,
}

impl<V: Version> Instance for Live<V> {
    fn sink(&self) -> &LogSink {
        &self.sink
    }
    fn tainted(&self) -> bool {
        self.m.tainted
    }
    fn errors_logged(&self) -> bool {
        self.logger && (self.cats[4] || self.cats[6])
    }
    fn log_name(&self) -> Option<String> {
        self.name.as_ref().map(|n| n.to_string_lossy().into_owned())
    }
    fn mirror(&self) -> String {
        V::mirror(&self.iface, &self.m)
    }
}

/// The fuzzer of one FMU through one FMI version.
pub struct Fuzz<'a, V: Version> {
    pub(crate) api: &'a V::Api,
    pub(crate) md: &'a ModelDescription,
    pub(crate) core: Core<V>,
    pub(crate) live: Vec<Live<V>>,
    /// Serialized states and the mirror state they hold (None: refused whatever its shape).
    pub(crate) blobs: Vec<(Vec<u8>, Option<Snap<V>>)>,
    pub(crate) inputs: Vec<Variable>,
    pub(crate) input_starts: Vec<f64>,
    /// Per input: the lowest value the model's step accepts (the XML declares no min; the
    /// step refuses a value below it with an Error, after the set accepted it).
    pub(crate) input_lows: Vec<f64>,
    /// What the version's fuzzer adds.
    pub(crate) x: V::Extra<'a>,
}

impl<'a, V: Version> Fuzz<'a, V> {
    /// A fuzzer of `md`'s FMU through `api`, its report named `model`.
    pub fn new(
        api: &'a V::Api,
        md: &'a ModelDescription,
        model: String,
        seed: u64,
        calls: u64,
        x: V::Extra<'a>,
    ) -> Self {
        let inputs: Vec<Variable> = md.vars.iter().filter(|v| v.is_input()).cloned().collect();
        let input_starts = inputs.iter().map(|v| v.start_f64().unwrap_or(0.0)).collect();
        // The plant's collective `thrust` (N) must be >= 0 (a negative one fails the step);
        // other inputs: any finite.
        let low = |v: &Variable| match (md.model.as_str(), v.name.as_str()) {
            ("QuadrotorPlant", "thrust") => 0.0,
            _ => f64::NEG_INFINITY,
        };
        let input_lows = inputs.iter().map(low).collect();
        Fuzz {
            api,
            md,
            core: Core::new(model, seed, calls),
            live: Vec::new(),
            blobs: Vec::new(),
            inputs,
            input_starts,
            input_lows,
            x,
        }
    }

    /// Make the calls of the budget, then free everything.
    pub fn run(mut self) -> Report
    where
        Self: Hooks<V = V>,
    {
        while self.core.report.calls < self.core.budget {
            self.action();
        }
        let (api, fns) = (self.api, self.api.states());
        // Every live instance, its states first; its logs counted.
        for mut l in std::mem::take(&mut self.live) {
            for (mut s, _) in std::mem::take(&mut l.states) {
                // SAFETY: our live handle.
                unsafe { (fns.free)(l.c, &mut s) };
            }
            // SAFETY: a live instance, freed once.
            unsafe { V::free_instance(api, l.c) };
            self.core.account_logs(&l.sink);
        }
        V::finish(&mut self);
        self.core.report
    }

    /// Make one call to live instance `inst` (None: NULL or a handle that is not a live
    /// instance) and check its status against `allowed` ([`Core::call`]).
    pub(crate) fn call(
        &mut self,
        name: &'static str,
        inst: Option<usize>,
        allowed: &[Status],
        f: impl FnOnce() -> Status,
    ) -> Status {
        self.core.call(name, inst.map(|i| &self.live[i]), allowed, f)
    }

    /// [`Self::call`] of a call that gives its name with its status.
    pub(crate) fn call_n(
        &mut self,
        inst: Option<usize>,
        allowed: &[Status],
        f: impl FnOnce() -> (&'static str, Status),
    ) -> (&'static str, Status) {
        self.core.call_n(inst.map(|i| &self.live[i]), allowed, f)
    }

    pub(crate) fn pick_instance(&mut self) -> Option<usize> {
        if self.live.is_empty() {
            None
        } else {
            Some(self.core.rng.below(self.live.len()))
        }
    }

    /// A live instance, or NULL 4 % of the time.
    pub(crate) fn target(&mut self, inst: Option<usize>) -> (Handle, Option<usize>) {
        match inst {
            Some(i) if !self.core.rng.chance(0.04) => (self.live[i].c, Some(i)),
            _ => (std::ptr::null_mut(), None),
        }
    }

    /// As [`Self::target`], but never NULL for a sane call.
    pub(crate) fn target_or_live(
        &mut self,
        inst: Option<usize>,
        sane: bool,
    ) -> (Handle, Option<usize>) {
        match inst {
            Some(i) if sane => (self.live[i].c, Some(i)),
            _ => self.target(inst),
        }
    }

    /// The mirror of a new or reset instance.
    pub(crate) fn fresh(&self) -> Snap<V> {
        Snap::fresh(&self.input_starts, V::fresh_x(&self.x))
    }

    /// A one-argument transition (made by `f`) of `inst` or NULL: `allowed` gives its
    /// statuses from the mirror and interface, `then` the mirror after an accepted call.
    pub(crate) fn transition(
        &mut self,
        inst: Option<usize>,
        f: impl FnOnce(Handle) -> (&'static str, Status),
        allowed: impl FnOnce(&Snap<V>, V::Iface) -> &'static [Status],
        then: impl FnOnce(&mut Snap<V>, V::Iface),
    ) {
        let (c, inst) = self.target(inst);
        let Some(i) = inst else {
            self.call_n(None, &[ERROR], || f(c));
            return;
        };
        let iface = self.live[i].iface;
        let allowed = allowed(&self.live[i].m, iface);
        if self.call_n(Some(i), allowed, || f(c)).1 == OK {
            then(&mut self.live[i].m, iface);
        }
    }

    /// A wild communication point near `time` (on it, off by 1e-12 to 1, or any real) and
    /// step size (short, zero, negative, non-finite, huge, denormal or any real).
    pub(crate) fn wild_step(&mut self, time: f64) -> (f64, f64) {
        let rng = &mut self.core.rng;
        let t = match rng.below(6) {
            0..=2 => time,
            3 => time + *rng.pick(&[1e-3, -1e-3, 1.0, 1e-12, -1e-12]),
            4 => time * (1.0 + 1e-12),
            _ => wild_real(rng),
        };
        let h = match rng.below(6) {
            0 | 1 => rng.uniform(1e-6, 0.02),
            2 => *rng.pick(&[0.0, -0.001, -1.0, -0.0]),
            3 => *rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]),
            4 => *rng.pick(&[1e9, 1e300, 5e-324, 1.0, 100.0]),
            _ => wild_real(rng),
        };
        (t, h)
    }

    /// Is a model update from mirror state `m` certain to succeed: inputs in range and
    /// moderate, no parameter changed, a calm run from a moderate start, and what the
    /// version adds ([`Version::tame_x`])?
    pub(crate) fn tame(&self, m: &Snap<V>) -> bool {
        let inputs_in_range = m.inputs.iter().zip(&self.input_lows).all(|(x, lo)| *x >= *lo);
        inputs_in_range
            && !m.params_changed
            && m.calm
            && m.inputs_moderate()
            && m.start.abs() <= 1e6
            && V::tame_x(&m.x)
    }

    /// A model update of instance `i` failed (logged): its mirror is in the Error state.
    pub(crate) fn model_failed(&mut self, i: usize) {
        self.core.report.model_step_errors += 1;
        self.live[i].m.st = V::ERROR;
    }
}

//! The call families both versions make alike, written once over the [`Version`]: the same
//! generator and the same checks, what differs (function names, the states that allow a
//! call, FMI 3.0's nValues, `time` and clock) being the version's items.

use crate::ffi::LogSink;
use crate::fuzz::{param_value, wild_real};
use crate::md::{Ty, Variable};
use crate::mirror::{Fuzz, Live, Snap};
use crate::shared::{outcome, Arm, Call, InstArgs, LogArgs, StepOut, Values};
use crate::shared::{Version, MAX_LIVE};
use crate::states::Hooks;
use fmu_support::status::{ERROR, OK};
use std::ffi::CString;
use std::ptr::null;

impl<V: Version> Fuzz<'_, V> {
    /// nValues for `n` value references: `n`, or (FMI 3.0, 4 %) one more or one less.
    pub(crate) fn n_values(&mut self, n: usize) -> usize {
        if !V::N_VALUES || !self.core.rng.chance(0.04) {
            n
        } else if n > 0 && self.core.rng.chance(0.5) {
            n - 1
        } else {
            n + 1
        }
    }

    /// fmiXReset of `inst` or NULL: the mirror starts afresh.
    pub(crate) fn reset(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let want = if inst.is_some() { OK } else { ERROR };
        // SAFETY: a live instance or NULL.
        let (_, s) = self.call_n(inst, &[want], || unsafe { V::make(api, c, Call::Reset) });
        if let (Some(i), OK) = (inst, s) {
            self.live[i].m = self.fresh();
        }
    }

    /// fmiXSetDebugLogging to `inst` or NULL with drawn arguments ([`LogArgs`]); the
    /// mirror's categories follow an accepted call.
    pub(crate) fn set_debug_logging(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let a = LogArgs::draw(&mut self.core.rng);
        let want = if inst.is_some() && a.valid { OK } else { ERROR };
        // SAFETY: the array is NULL or holds n entries (each NULL or a C string).
        let f = || unsafe { V::make(api, c, Call::Logging(a.on, a.n, a.array())) };
        if let (Some(i), (_, OK)) = (inst, self.call_n(inst, &[want], f)) {
            a.apply(&mut self.live[i].cats);
        }
    }

    /// A get of floats, integers, enumerations or Booleans: value references of the call's
    /// family, of others, unknown or special (`time`, the clock), NULL arrays, nValues ≠ n.
    /// What an accepted call reads is checked: floats finite outside the Error state,
    /// `time` the mirror's bit for bit, integers within their min and max, enumerations
    /// items of their type, Booleans 0 or 1.
    pub(crate) fn get_values(&mut self, inst: Option<usize>) {
        let (api, md, (c, inst)) = (self.api, self.md, self.target(inst));
        let ty = *self.core.rng.pick(V::GET_TYPES);
        let same = |t| V::same_family(ty, t);
        let pool: Vec<u32> = md.vars.iter().filter(|v| same(v.ty)).map(|v| v.vr).collect();
        // Up to four references: mostly of the pool, sometimes unknown, of any variable (of
        // the call's family or not) or, for draws 2.. of the arms, special.
        let (specials, unknown) = (V::specials(&self.x), md.vars.len() as u32);
        let (mut vr, mut types_ok) = (Vec::new(), true);
        for _ in 0..self.core.rng.below(5) {
            let rng = &mut self.core.rng;
            let k = rng.below(20 + 2 * specials.len());
            let (r, ok) = match (k, specials.get(k.wrapping_sub(2))) {
                (0, _) => (*rng.pick(&[unknown, unknown + 7, u32::MAX, u32::MAX / 2]), false),
                (1, _) => {
                    let v = &md.vars[rng.below(md.vars.len())];
                    (v.vr, same(v.ty))
                }
                (_, Some((r, t))) => (*r, *t == Some(ty)),
                _ if !pool.is_empty() => (pool[rng.below(pool.len())], true),
                _ => continue,
            };
            vr.push(r);
            types_ok &= ok;
        }
        let n = vr.len();
        let nv = self.n_values(n);
        let null_values = n > 0 && self.core.rng.chance(0.04);
        let null_vr = n > 0 && self.core.rng.chance(0.04);
        let m = inst.map(|i| self.live[i].m.clone());
        let state_ok = m.as_ref().is_some_and(|m| V::GET_STATES.contains(&m.st));
        let valid = state_ok && !null_values && !null_vr && nv == n && types_ok;
        let init = |m: &Snap<V>| m.st == V::INIT && m.params_changed;
        let allowed = outcome(valid, !m.as_ref().is_some_and(init));
        let pvr = if null_vr { null() } else { vr.as_ptr() };
        let mut out = Values::new(n.max(nv) + 1);
        // SAFETY: `pvr` is NULL or n references; the arrays hold more than n and nv values.
        let (name, s) = self.call_n(inst, allowed, || unsafe {
            V::make(api, c, Call::Get(ty, (pvr, n, nv), &mut out, null_values))
        });
        let Some(m) = m.filter(|_| s == OK) else { return };
        if m.tainted {
            if ty == Ty::Real && out.reals[..n].iter().any(|x| !x.is_finite()) {
                self.tainted_nonfinite(inst);
            }
            return;
        }
        let time = V::time_vr(&self.x);
        for (k, r) in vr.iter().enumerate() {
            let (var, x, i) = (md.vars.get(*r as usize), out.reals[k], out.ints[k]);
            let bad = match (ty, var) {
                (Ty::Real, _) if Some(*r) == time => x.to_bits() != m.time.to_bits(),
                (Ty::Real, _) => !x.is_finite() && m.st != V::ERROR,
                (_, Some(v)) if v.ty == Ty::Enumeration => !(1..=v.items as i64).contains(&i),
                (Ty::Integer, Some(v)) => {
                    v.min.is_some_and(|lo| (i as f64) < lo)
                        || v.max.is_some_and(|hi| (i as f64) > hi)
                }
                (Ty::Boolean, _) => i != 0 && i != 1,
                _ => false,
            };
            if bad {
                let vname = var.map_or("time", |v| v.name.as_str());
                let got = if ty == Ty::Real { x.to_string() } else { i.to_string() };
                return self.core.fail(format!("{name} gave `{vname}` = {got}; mirror {m:?}"));
            }
        }
    }

    /// Read every floating-point output of instance `i` after a successful `after`: all
    /// must be finite, or, from an instance restored from a corrupt payload, come from the
    /// Error state ([`Self::tainted_nonfinite`]).
    pub(crate) fn check_outputs(&mut self, i: usize, after: &str) {
        let outputs = self.md.vars.iter().filter(|v| v.ty == Ty::Real && v.is_output());
        let (api, c, vr) = (self.api, self.live[i].c, outputs.map(|v| v.vr).collect::<Vec<_>>());
        let (n, mut out) = (vr.len(), Values::new(vr.len() + 1));
        // SAFETY: n references, arrays of n + 1 values.
        let read = || unsafe {
            V::make(api, c, Call::Get(Ty::Real, (vr.as_ptr(), n, n), &mut out, false))
        };
        if self.call_n(Some(i), &[OK], read).1 != OK {
            return;
        }
        let reals = &out.reals[..n];
        if self.live[i].m.tainted {
            if reals.iter().any(|x| !x.is_finite()) {
                self.tainted_nonfinite(Some(i));
            }
        } else if let Some(k) = reals.iter().position(|x| !x.is_finite()) {
            let name = self.md.vars[vr[k] as usize].name.clone();
            let m = format!("{:?}", self.live[i].m);
            self.core.fail(format!(
                "after a successful {after} `{name}` = {}; mirror {m}",
                out.reals[k]
            ));
        }
    }

    /// A non-finite value read from instance `inst`, restored from a corrupt payload:
    /// allowed only in the Error state (a state saved after a failed step). Ask the FMU
    /// which state it is in (if it has a logger): fmiXTerminate is refused with a message
    /// naming the state unless the state allows it; the state is then unknown: reset it.
    pub(crate) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        self.core.report.tainted_nonfinite_reads += 1;
        let Some(i) = inst else { return };
        if self.live[i].logger {
            let (api, c, cats) = (self.api, self.live[i].c, self.live[i].cats);
            let on = [c"logStatusError".as_ptr()];
            // SAFETY: a live instance; one valid category name.
            let logging = |x| unsafe { V::make(api, c, Call::Logging(x, 1, on.as_ptr())) };
            logging(true);
            self.live[i].sink.clear();
            // SAFETY: a live instance.
            let (name, s) = unsafe { V::make(api, c, Call::Terminate) };
            self.core.report.calls += 2;
            let logs = self.live[i].sink.take();
            let in_error =
                s == ERROR && logs.iter().any(|e| e.message.contains("not allowed in state Error"));
            if !in_error {
                let msgs: Vec<String> = logs.into_iter().map(|e| e.message).collect();
                self.core.fail(format!(
                    "a restored state gave a non-finite value outside the Error state \
                    ({name}: {}, {msgs:?})",
                    V::status_name(s)
                ));
            }
            if !cats[4] && !cats[6] {
                logging(false);
                self.core.report.calls += 1;
            }
        }
        self.reset(Some(i));
    }

    /// A set of floats to inputs or (`params`) parameters: values of the pool (a
    /// parameter's, else mostly moderate), of any variable, unknown or special references
    /// (`time` is independent, the clock no float: both refused), NULL values, nValues ≠ n;
    /// the mirror follows an accepted call.
    pub(crate) fn set_reals(&mut self, inst: Option<usize>, params: bool) {
        let api = self.api;
        let (c, inst) = self.target(inst);
        let reals = self.md.vars.iter().filter(|v| v.ty == Ty::Real);
        let pool: Vec<Variable> = reals
            .filter(|v| if params { v.is_parameter() } else { v.is_input() })
            .cloned()
            .collect();
        let n = if pool.is_empty() { self.core.rng.below(2) } else { 1 + self.core.rng.below(3) };
        let st = inst.map(|i| self.live[i].m.st);
        let running = st.is_some_and(|s| V::RUN_STATES.contains(&s));
        let mut certain_error = !st.is_some_and(|s| V::SET_STATES.contains(&s));
        let (mut vr, mut vals, mut uncertain) = (Vec::new(), Vec::new(), false);
        let (specials, unknown) = (V::specials(&self.x), self.md.vars.len() as u32);
        for _ in 0..n {
            let other = pool.is_empty() || self.core.rng.chance(0.1);
            let (r, x, verdict) = match other.then(|| self.core.rng.below(4)) {
                Some(0) => (unknown + self.core.rng.below(100) as u32, 1.0, Some(false)),
                Some(1) if !specials.is_empty() => {
                    (self.core.rng.pick(&specials).0, 0.0, Some(false))
                }
                // Any variable (a parameter's value or a wild real), or one of the pool (a
                // parameter's value, else mostly moderate).
                _ => {
                    let rng = &mut self.core.rng;
                    let v = if other {
                        &self.md.vars[rng.below(unknown as usize)]
                    } else {
                        &pool[rng.below(pool.len())]
                    };
                    let x = if v.is_parameter() && (other || params) {
                        param_value(rng, v)
                    } else if !other && !params && rng.chance(0.85) {
                        rng.uniform(-1.5, 1.5)
                    } else {
                        wild_real(rng)
                    };
                    (v.vr, x, set_verdict(v, x, running))
                }
            };
            certain_error |= verdict == Some(false);
            uncertain |= verdict.is_none();
            vr.push(r);
            vals.push(x);
        }
        let nv = self.n_values(n);
        let null_values = n > 0 && self.core.rng.chance(0.03);
        certain_error |= null_values || nv != n || inst.is_none();
        let allowed = outcome(!certain_error, !uncertain);
        vals.resize(n.max(nv) + 1, 0.0);
        let pv = if null_values { null() } else { vals.as_ptr() };
        // SAFETY: arrays of at least n and nv elements, or NULL.
        let (_, s) = self.call_n(inst, allowed, || unsafe {
            V::make(api, c, Call::SetReals((vr.as_ptr(), n, nv), pv))
        });
        let Some(i) = inst.filter(|_| s == OK) else { return };
        for (r, x) in vr.iter().zip(&vals) {
            let m = &mut self.live[i].m;
            if let Some(k) = self.inputs.iter().position(|v| v.vr == *r) {
                m.inputs[k] = *x;
                if x.abs() > 2.0 {
                    m.calm = false;
                }
            }
            m.params_changed |= self.md.vars.get(*r as usize).is_some_and(|v| v.is_parameter());
            V::after_set_x(&self.x, &mut m.x, *r, *x);
        }
    }

    /// A set of one integer, enumeration or Boolean (FMI 2.0: or String, of which the FMUs
    /// have none), with values in and out of range, references of the other families,
    /// unknown or special ones, nValueReferences = 0, nValues ≠ n.
    pub(crate) fn set_ints(&mut self, inst: Option<usize>) {
        let (api, md, (c, inst)) = (self.api, self.md, self.target(inst));
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok = st.is_some_and(|s| V::SET_STATES.contains(&s));
        let ty = *self.core.rng.pick(&V::SET_TYPES);
        let pool: Vec<&Variable> = md.vars.iter().filter(|v| V::same_family(ty, v.ty)).collect();
        let (var, ok) = if pool.is_empty() || self.core.rng.chance(0.1) {
            let v =
                (self.core.rng.below(3) > 0).then(|| &md.vars[self.core.rng.below(md.vars.len())]);
            (v, v.is_some_and(|v| V::same_family(ty, v.ty)))
        } else {
            (Some(pool[self.core.rng.below(pool.len())]), true)
        };
        let far = V::time_vr(&self.x).unwrap_or(u32::MAX / 2);
        let vr = var
            .map_or_else(|| *self.core.rng.pick(&[far, md.vars.len() as u32, u32::MAX]), |v| v.vr);
        let fixed = |v: &Variable| v.is_parameter() && v.variability != "tunable";
        let running = st.is_some_and(|s| V::RUN_STATES.contains(&s));
        let settable = var.is_some_and(|v| v.settable() && !(running && fixed(v)));
        let x: i64 = match self.core.rng.below(5) {
            0 => var.and_then(|v| v.start_f64()).unwrap_or(0.0) as i64,
            1 => *self.core.rng.pick(&[0, -1, i64::from(i32::MIN), i64::from(i32::MAX), 1000]),
            // FMI 3.0's Int64 takes values beyond i32.
            2 if ty == Ty::Enumeration => {
                *self.core.rng.pick(&[i64::MAX, i64::MIN, i64::from(i32::MAX) + 1])
            }
            _ => self.core.rng.below(6) as i64,
        };
        let in_range = match var {
            Some(v) if v.ty == Ty::Enumeration => (1..=v.items as i64).contains(&x),
            Some(v) if v.ty == Ty::Integer => {
                let (lo, hi) = (v.min.unwrap_or(f64::from(i32::MIN)), v.max);
                (lo as i64..=hi.unwrap_or(f64::from(i32::MAX)) as i64).contains(&x)
            }
            _ => true,
        };
        // A family without variables (FMI 2.0's String): mostly nValueReferences = 0.
        let empty = self.core.rng.chance(if pool.is_empty() { 0.5 } else { 0.05 });
        let n = usize::from(!empty);
        let nv = self.n_values(n);
        let good = inst.is_some() && state_ok && nv == n && (empty || (ok && settable && in_range));
        let (vrs, vals) = ([vr; 2], [x; 2]);
        // SAFETY: arrays of 2 ≥ n, nv elements.
        let (_, s) = self.call_n(inst, &[if good { OK } else { ERROR }], || unsafe {
            V::make(api, c, Call::SetInts(ty, (vrs.as_ptr(), n, nv), &vals))
        });
        if let (Some(i), OK, false) = (inst, s, empty) {
            if var.is_some_and(|v| v.is_parameter()) {
                self.live[i].m.params_changed = true;
            }
        }
    }

    /// The experiment's tolerance, start and stop (fmi2SetupExperiment,
    /// fmi3EnterInitializationMode), sane or wild, to `inst` or NULL.
    pub(crate) fn experiment(&mut self, inst: Option<usize>, wild: bool) {
        let (api, (c, inst)) = (self.api, self.target_or_live(inst, !wild));
        let rng = &mut self.core.rng;
        // Wild: the start mostly 0, else within ±10 s or any real, the stop shortly after,
        // before or any real; sane: the start mostly 0, else within ±5 s.
        let (tol_def, tol, start, stop_def, stop) = if wild {
            let start = match rng.below(6) {
                0 | 1 => 0.0,
                2 => rng.uniform(-10.0, 10.0),
                _ => wild_real(rng),
            };
            let stop = match rng.below(4) {
                0 => start + rng.uniform(0.0, 0.5),
                1 => start - 1.0,
                _ => wild_real(rng),
            };
            (rng.chance(0.5), wild_real(rng), start, rng.chance(0.5), stop)
        } else {
            let start = if rng.chance(0.7) { 0.0 } else { rng.uniform(-5.0, 5.0) };
            (rng.chance(0.5), 1e-6, start, rng.chance(0.3), start + rng.uniform(0.01, 2.0))
        };
        // A finite start, a stop (if any) not before it, a tolerance (if any) positive.
        let valid = inst.is_some_and(|i| self.live[i].m.st == V::INSTANTIATED)
            && start.is_finite()
            && (!stop_def || stop.is_finite() && stop >= start)
            && (!tol_def || tol.is_finite() && tol > 0.0);
        let want = if valid { OK } else { ERROR };
        // SAFETY: live instance or NULL.
        let (_, s) = self.call_n(inst, &[want], || unsafe {
            V::make(api, c, Call::Experiment((tol_def, tol), start, (stop_def, stop)))
        });
        if let (Some(i), OK) = (inst, s) {
            let m = &mut self.live[i].m;
            (m.start, m.time, m.last, m.stop) = (start, start, start, stop_def.then_some(stop));
            if V::EXPERIMENT_INITS {
                m.st = V::INIT;
            }
        }
    }

    /// fmiXDoStep with sane or wild arguments (FMI 3.0: NULL out-pointers sometimes): the
    /// mirror follows an accepted step, a failed one is logged; FMI 3.0's out-arguments
    /// (the flags false, lastSuccessfulTime the mirror's) and, at random, every output
    /// read after it are checked.
    pub(crate) fn do_step(&mut self, inst: Option<usize>, sane: bool) {
        let (api, (c, inst)) = (self.api, self.target_or_live(inst, sane));
        let mut out = StepOut::new(V::STEP_OUTS && !sane && self.core.rng.chance(0.03));
        let no_set_prior = self.core.rng.chance(0.3);
        let Some(i) = inst else {
            // SAFETY: NULL instance is refused; out-pointers valid.
            self.call_n(None, &[ERROR], || unsafe {
                V::make(api, c, Call::DoStep(0.0, 0.001, no_set_prior, &mut out))
            });
            return;
        };
        let (m, iface) = (self.live[i].m.clone(), self.live[i].iface);
        let clock_step = V::clock_step(iface, &m);
        let (t, h) = if sane || self.core.rng.chance(0.6) {
            let h = match clock_step {
                Some(h) if self.core.rng.chance(0.5) => h,
                _ => *self.core.rng.pick(&[0.001, 0.001, 0.002, 0.0005, 0.01]),
            };
            (m.time, h)
        } else {
            self.wild_step(m.time)
        };
        let arg_ok = V::steps(iface) && !out.null_last && m.st == V::STEP && m.valid_step(t, h);
        // Open loop the models drift (the plant reaches the Euler singularity at ±90° pitch,
        // the adaptive laws integrate a constant error): only early, tame steps are certain;
        // with the event mode the importer runs the clock: a step only advances time.
        let certain =
            clock_step.is_some() || (self.tame(&m) && h <= 0.05 && m.time - m.start <= 0.2);
        // SAFETY: live instance; out-pointers valid (or lastSuccessfulTime NULL, refused).
        let (name, s) = self.call_n(Some(i), outcome(arg_ok, certain), || unsafe {
            V::make(api, c, Call::DoStep(t, h, no_set_prior, &mut out))
        });
        if self.live[i].m.tainted || out.null_last {
            return;
        }
        if arg_ok && s == OK {
            let m = &mut self.live[i].m;
            (m.time, m.last, m.calm) = (t + h, t + h, m.calm && h <= 0.05);
            if V::STEP_OUTS && out.flags.iter().any(|f| *f) {
                let [ev, term, early] = out.flags;
                self.core.fail(format!(
                    "{name} OK with eventHandlingNeeded {ev}, terminateSimulation {term}, \
                     earlyReturn {early}"
                ));
            }
        } else if arg_ok && s == ERROR {
            self.model_failed(i);
        }
        let want = self.live[i].m.last;
        if V::STEP_OUTS && out.last.to_bits() != want.to_bits() {
            let last = out.last;
            self.core.fail(format!("{name} gave lastSuccessfulTime {last}, mirror {want}"));
        }
        if arg_ok && s == OK && self.core.rng.chance(0.5) {
            self.check_outputs(i, name);
        }
    }

    /// One random action: while an instance holds a state restored from a corrupt payload,
    /// exercise it and reset it soon; else one of the version's actions, by weight.
    pub(crate) fn action(&mut self)
    where
        Self: Hooks<V = V>,
    {
        if let Some(i) = self.live.iter().position(|l| l.m.tainted) {
            match self.core.rng.below(6) {
                0 => self.reset(Some(i)),
                1 => self.get_values(Some(i)),
                2 => self.get_fmu_state(Some(i)),
                _ => V::advance(self, i, true),
            }
            return;
        }
        let (mut w, inst) = (self.core.rng.below(100), self.pick_instance());
        for (weight, act) in V::ACTIONS {
            if w < *weight {
                return act(self, inst);
            }
            w -= weight;
        }
    }

    /// Move an instance one legal step along its cycle (keeps the deep states reached); with
    /// none, make one.
    pub(crate) fn progress(&mut self, inst: Option<usize>) {
        let Some(i) = inst else { return self.instantiate() };
        let st = self.live[i].m.st;
        if st == V::INSTANTIATED {
            V::begin(self, i)
        } else if st == V::INIT {
            match self.core.rng.below(10) {
                0 => self.get_values(Some(i)),
                1 => self.set_reals(Some(i), false),
                _ => self.exit_init(Some(i)),
            }
        } else if V::RUN_STATES.contains(&st) {
            if st == V::STEP && self.core.rng.chance(0.75) {
                self.set_reals(Some(i), false);
            }
            V::advance(self, i, false)
        } else {
            self.reset(Some(i))
        }
    }

    /// fmiXExitInitializationMode: certain unless a parameter changed or the start is huge
    /// (the combination is checked here).
    pub(crate) fn exit_init(&mut self, inst: Option<usize>) {
        let api = self.api;
        let allowed =
            |m: &Snap<V>, _| outcome(m.st == V::INIT, !m.params_changed && m.start.abs() <= 1e9);
        let then = |m: &mut Snap<V>, iface| {
            // At the start time, calm if the inputs are moderate.
            (m.time, m.last, m.calm) = (m.start, m.start, m.inputs_moderate());
            V::exited(m, iface)
        };
        // SAFETY: a live instance or NULL (refused).
        self.transition(inst, |c| unsafe { V::make(api, c, Call::ExitInit) }, allowed, then);
    }

    /// fmiXTerminate, accepted while the model runs.
    pub(crate) fn terminate(&mut self, inst: Option<usize>) {
        let api = self.api;
        let allowed = |m: &Snap<V>, _| outcome(V::RUN_STATES.contains(&m.st), true);
        let then = |m: &mut Snap<V>, _| m.st = V::TERMINATED;
        // SAFETY: a live instance or NULL (refused).
        self.transition(inst, |c| unsafe { V::make(api, c, Call::Terminate) }, allowed, then);
    }

    /// fmiXFreeInstance of a live instance or NULL ([`Self::free_instance_with`]).
    pub(crate) fn free_instance(&mut self)
    where
        Self: Hooks<V = V>,
    {
        let api = self.api;
        // SAFETY: a live instance (freed once, with the states it still holds) or NULL.
        self.free_instance_with(|c| unsafe { V::free_instance(api, c) });
    }

    /// An instantiation, valid or with one bad argument (a NULL, empty or blank name, a
    /// NULL, zero, empty or wrong GUID/token, the version's own): an instance exactly when
    /// it is due, a refusal logged when there is a logger; the instance joins the live ones.
    pub(crate) fn instantiate(&mut self) {
        let sink = LogSink::new(32);
        self.core.next_name += 1;
        let name = format!("{}{}", V::NAME_PREFIX, self.core.next_name);
        let name = CString::new(name).unwrap_or_default();
        let token = CString::new(self.md.guid.clone()).unwrap_or_default();
        let (arms, rng) = (Arm::SHARED.len() + V::OWN_ARMS as usize, &mut self.core.rng);
        let arm = if self.live.len() >= MAX_LIVE {
            Arm::nth(1 + rng.below(arms - 1))
        } else if rng.chance(0.7) {
            Arm::Valid
        } else {
            Arm::nth(rng.below(arms))
        };
        let res = [null(), V::RESOURCE.as_ptr(), c"\x01\x7f not a location %s %n".as_ptr()];
        let res = *rng.pick(&res);
        let (visible, logging) = (rng.chance(0.5), rng.chance(0.15));
        let mut a = InstArgs { name: name.as_ptr(), token: token.as_ptr(), res, visible, logging };
        match arm {
            Arm::NullName => a.name = null(),
            Arm::EmptyName => a.name = rng.pick(&[c"", c"  \t"]).as_ptr(),
            Arm::NullToken => a.token = null(),
            Arm::ZeroToken => a.token = c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            Arm::EmptyToken => a.token = c"".as_ptr(),
            _ => {}
        }
        // SAFETY: every pointer of `a` is NULL or a C string; `sink` is kept with the instance.
        let (call, c, want, iface, logger) = unsafe { V::instantiate(self, &a, arm, &sink) };
        let made = !c.is_null();
        self.core.count(call, if made { "instance" } else { "NULL" });
        let logs = sink.take();
        let what = |m: bool| if m { "an instance" } else { "NULL" };
        if made != want {
            let (m, w) = (what(made), what(want));
            self.core
                .fail(format!("{call} ({iface:?}, {arm:?}) returned {m}, expected {w}: {logs:?}"));
            if made {
                // SAFETY: an instance this library just made; freed once.
                unsafe { V::free_instance(self.api, c) };
            }
        } else if !made {
            if logger && !logs.iter().any(|e| e.status == ERROR) {
                self.core
                    .fail(format!("{call} ({iface:?}, {arm:?}) refused without an error message"));
            }
        } else if let Some(iface) = iface {
            self.core.report.instances += 1;
            // All categories with `logging`, else the status ones (Warning to Fatal).
            let cats = std::array::from_fn(|i| logging || (2..=5).contains(&i));
            let m = self.fresh();
            let name = V::LOG_NAMES.then_some(name);
            self.live.push(Live { c, sink, name, logger, iface, m, cats, states: Vec::new() });
        }
    }
}

/// Is setting Real (Float64) variable `v` to `x` certain to succeed (Some(true)), certain to
/// be refused (Some(false)), or either (None: `x` on a bound whose openness the XML min/max
/// cannot say)? `initialised`: the instance is past initialisation, where a fixed parameter
/// is refused.
pub fn set_verdict(v: &Variable, x: f64, initialised: bool) -> Option<bool> {
    if v.ty != Ty::Real || !v.settable() || !x.is_finite() {
        return Some(false);
    }
    if initialised && v.is_parameter() && v.variability != "tunable" {
        return Some(false);
    }
    if v.is_parameter() {
        let (lo, hi) = (v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY));
        if x < lo || x > hi {
            return Some(false);
        }
        if x == lo || x == hi {
            return None;
        }
    }
    Some(true)
}

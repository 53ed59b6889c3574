//! Handles of one FMI version given to the other's functions (the shared library exports
//! both), FMI 2.0 states fed to FMI 3.0 and back, the FMI 3.0 functions the FMUs do not
//! provide and the typed get/set of the types they have no variables of.

use super::*;
use crate::ffi::{callbacks, status_name, ERROR as ERROR2, OK as OK2};
use fmi_sys::fmi2::{fmi2Component, fmi2FMUstate, fmi2Type_fmi2CoSimulation};

impl Fuzzer3<'_> {
    /// Record an FMI 2.0 call of this run (to the FMI 2.0 instance or with an FMI 3.0
    /// handle) and check its status.
    fn call2(&mut self, name: &'static str, want: u32, s: u32, logs: &[crate::ffi::LogEntry]) {
        self.core.count(name, status_name(s));
        if logs.iter().any(|e| e.message.contains("panic")) {
            self.core.fail(format!("{name}: a panic reached the FMI boundary ({logs:?})"));
        }
        if s != want {
            let msgs: Vec<&str> = logs.iter().map(|e| e.message.as_str()).collect();
            self.core.fail(format!(
                "{name} returned {}, expected {}; log {msgs:?}",
                status_name(s),
                status_name(want)
            ));
        }
    }

    /// What the FMI 2.0 instance logged since this was last asked (its log is emptied).
    fn logs2(&self) -> Vec<crate::ffi::LogEntry> {
        self.x.live2.as_ref().map(|l| l.sink.take()).unwrap_or_default()
    }

    /// The FMI 2.0 instance of this library, made and initialised on first use.
    fn fmi2_instance(&mut self) -> Option<fmi2Component> {
        if let Some(l) = &self.x.live2 {
            return Some(l.c);
        }
        let api = self.x.api2;
        let sink = LogSink::new(16);
        let cb = callbacks(&sink);
        let guid = CString::new(self.x.md2.guid.clone()).unwrap_or_default();
        let (name, cs) = (c"fmi2_beside".as_ptr(), fmi2Type_fmi2CoSimulation);
        // SAFETY: valid strings and callbacks; `sink` is kept with the instance.
        let c = unsafe { api.fmi2Instantiate(name, cs, guid.as_ptr(), null(), &cb, 0, 0) };
        self.core.count("fmi2Instantiate", if c.is_null() { "NULL" } else { "instance" });
        if c.is_null() {
            self.core.fail(format!(
                "fmi2Instantiate beside the FMI 3.0 instances failed: {:?}",
                sink.take()
            ));
            return None;
        }
        // SAFETY: live FMI 2.0 instance.
        let s = unsafe {
            [
                api.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                api.fmi2EnterInitializationMode(c),
                api.fmi2ExitInitializationMode(c),
            ]
        };
        let names =
            ["fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode"];
        for (name, s) in names.into_iter().zip(s) {
            self.call2(name, OK2, s, &sink.take());
        }
        self.x.live2 = Some(Live2 { c, sink, time: Some(0.0), states: Vec::new() });
        Some(c)
    }

    pub(super) fn free_fmi2(&mut self) {
        let api = self.x.api2;
        if let Some(mut l) = self.x.live2.take() {
            for mut s in std::mem::take(&mut l.states) {
                // SAFETY: the FMI 2.0 instance's own handle.
                unsafe { api.fmi2FreeFMUstate(l.c, &mut s) };
            }
            // SAFETY: live FMI 2.0 instance, freed once.
            unsafe { api.fmi2FreeInstance(l.c) };
            self.core.report.log_messages += l.sink.total.load(Ordering::Relaxed);
        }
    }

    /// An FMI 3.0 call with the FMI 2.0 instance's handle: refused, with a message in the
    /// FMI 2.0 instance's log naming the mix-up.
    fn fmi3_call_on_fmi2(&mut self, c2: fmi2Component) {
        let api = self.api;
        let c = c2 as fmi3Instance;
        let vr = [0u32];
        let mut x = [0.0f64; 2];
        let (mut a, mut b, mut d, mut e, mut g) = (false, false, false, false, false);
        let mut t = 0.0;
        let mut s3: fmi3FMUState = null_mut();
        let mut q = [0 as fmi3IntervalQualifier];
        let clock = [self.x.clock_vr.unwrap_or(0)];
        // An FMI 2.0 instance of this library, which every fmi3 function refuses before using
        // it; every other pointer is valid for the call.
        let (name, mut f) = nth_call!(self.core.rng.below(14), api;
            fmi3GetFloat64(c, vr.as_ptr(), 1, x.as_mut_ptr(), 1),
            fmi3SetFloat64(c, vr.as_ptr(), 1, x.as_ptr(), 1),
            fmi3DoStep(c, 0.0, 0.001, false, &mut a, &mut b, &mut d, &mut t),
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3ExitInitializationMode(c),
            fmi3Terminate(c),
            fmi3Reset(c),
            fmi3EnterEventMode(c),
            fmi3SetClock(c, clock.as_ptr(), 1, [true].as_ptr()),
            fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut t),
            fmi3ActivateModelPartition(c, clock[0], 0.001),
            fmi3GetFMUState(c, &mut s3),
            fmi3GetIntervalDecimal(c, clock.as_ptr(), 1, x.as_mut_ptr(), q.as_mut_ptr()),
            fmi3SetDebugLogging(c, true, 0, null()),
        );
        self.logs2();
        let s = f();
        let logs = self.logs2();
        self.core.count(name, status_name3(s));
        let named = logs.iter().any(|e| e.status == ERROR && e.message.contains("fmi2Instantiate"));
        if s != ERROR || !named {
            self.core.fail(format!(
                "{name} with an FMI 2.0 instance returned {} (log {logs:?})",
                status_name3(s)
            ));
        }
    }

    /// An FMI 2.0 call with FMI 3.0 instance `i`: refused; the FMI 3.0 mirror is unchanged.
    fn fmi2_call_on_fmi3(&mut self, i: usize) {
        let api = self.x.api2;
        let c = self.live[i].c as fmi2Component;
        let vr = [0u32];
        let mut x = [0.0f64];
        let mut s2: fmi2FMUstate = null_mut();
        // An FMI 3.0 instance of this library, which every fmi2 function refuses before using
        // it; every other pointer is valid for the call.
        let (name, mut f) = nth_call!(self.core.rng.below(10), api;
            fmi2DoStep(c, 0.0, 0.001, 1),
            fmi2GetReal(c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2SetReal(c, vr.as_ptr(), 1, x.as_ptr()),
            fmi2Reset(c),
            fmi2Terminate(c),
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(c),
            fmi2GetFMUstate(c, &mut s2),
            fmi2SetDebugLogging(c, 1, 0, null()),
            fmi2GetRealStatus(c, 2, x.as_mut_ptr()),
        );
        self.live[i].sink.clear();
        let s = f();
        let logs = self.live[i].sink.take();
        self.call2(name, ERROR2, s, &logs);
        if self.live[i].errors_logged()
            && !logs.iter().any(|e| e.status == ERROR2 && e.message.contains("fmi3Instantiate"))
        {
            self.core
                .fail(format!("{name} with an FMI 3.0 instance: no message naming it ({logs:?})"));
        }
    }

    pub(super) fn cross_version(&mut self, inst: Option<usize>) {
        let Some(c2) = self.fmi2_instance() else { return };
        match self.core.rng.below(8) {
            0 | 1 => self.fmi3_call_on_fmi2(c2),
            2 => {
                // fmi3FreeInstance leaves an FMI 2.0 instance alone (and says so).
                self.logs2();
                // SAFETY: an FMI 2.0 instance, refused by fmi3FreeInstance.
                unsafe { self.api.fmi3FreeInstance(c2 as fmi3Instance) };
                self.core.count("fmi3FreeInstance", "void");
                let logs = self.logs2();
                let vr = [0u32];
                let mut x = [0.0f64];
                // SAFETY: the FMI 2.0 instance, still live when fmi3FreeInstance refused it.
                let s = unsafe { self.x.api2.fmi2GetReal(c2, vr.as_ptr(), 1, x.as_mut_ptr()) };
                self.call2("fmi2GetReal", OK2, s, &logs);
                if !logs.iter().any(|e| e.message.contains("fmi2Instantiate")) {
                    self.core.fail(format!("fmi3FreeInstance of an FMI 2.0 instance: {logs:?}"));
                }
            }
            3 | 4 => match inst {
                Some(i) => self.fmi2_call_on_fmi3(i),
                None => self.fmi3_call_on_fmi2(c2),
            },
            5 => match inst {
                Some(i) if self.live[i].errors_logged() => self.fmi2_free_of_fmi3(i),
                _ => self.fmi2_state_blob(c2),
            },
            6 => self.fmi2_state_blob(c2),
            _ => self.fmi3_blob_to_fmi2(c2),
        }
    }

    /// fmi2FreeInstance with an FMI 3.0 handle must refuse it (the importer frees it with
    /// fmi3FreeInstance later). If it freed it, the instance is gone: forget it.
    fn fmi2_free_of_fmi3(&mut self, i: usize) {
        let c = self.live[i].c;
        self.live[i].sink.clear();
        // SAFETY: an FMI 3.0 instance of this library.
        unsafe { self.x.api2.fmi2FreeInstance(c as fmi2Component) };
        self.core.count("fmi2FreeInstance", "void");
        let logs = self.live[i].sink.take();
        if !logs.iter().any(|e| e.status == ERROR && e.message.contains("fmi3Instantiate")) {
            self.core.fail(format!(
                "fmi2FreeInstance of an FMI 3.0 instance was not refused (log {logs:?}); the \
                 instance is taken as freed"
            ));
            let l = self.live.swap_remove(i);
            for (s, _) in l.states {
                self.forget_handle(s);
            }
        }
    }

    /// Save, serialize and keep a state of the FMI 2.0 instance (after a step, sometimes).
    fn fmi2_state_blob(&mut self, c2: fmi2Component) {
        let api = self.x.api2;
        if self.core.rng.chance(0.5) {
            let t = self.x.live2.as_ref().and_then(|l| l.time).unwrap_or(0.0);
            // SAFETY: live FMI 2.0 instance in StepComplete at time t.
            let s = unsafe { api.fmi2DoStep(c2, t, 0.001, 1) };
            self.call2("fmi2DoStep", OK2, s, &self.logs2());
            if let (Some(l), OK2) = (&mut self.x.live2, s) {
                l.time = Some(t + 0.001);
            }
        }
        let mut h: fmi2FMUstate = null_mut();
        let mut n = 0usize;
        // SAFETY: live FMI 2.0 instance; valid out-pointers.
        let s = unsafe { api.fmi2GetFMUstate(c2, &mut h) };
        self.call2("fmi2GetFMUstate", OK2, s, &self.logs2());
        if s != OK2 {
            return;
        }
        // SAFETY: its own handle, valid out-pointer.
        let s = unsafe { api.fmi2SerializedFMUstateSize(c2, h, &mut n) };
        self.call2("fmi2SerializedFMUstateSize", OK2, s, &self.logs2());
        let mut buf = vec![0u8; n];
        // SAFETY: buffer of n bytes.
        let s = unsafe { api.fmi2SerializeFMUstate(c2, h, buf.as_mut_ptr().cast(), n) };
        self.call2("fmi2SerializeFMUstate", OK2, s, &self.logs2());
        if let Some(l) = &mut self.x.live2 {
            if l.states.len() >= 2 {
                let mut old = l.states.remove(0);
                // SAFETY: its own handle.
                unsafe { api.fmi2FreeFMUstate(c2, &mut old) };
            }
            l.states.push(h);
        }
        if s == OK2 && n > 16 {
            self.core.push_blob(&mut self.blobs, (buf, None));
        }
    }

    /// A state serialized by an FMI 3.0 instance is refused by fmi2DeSerializeFMUstate;
    /// an FMI 3.0 handle by fmi2SetFMUstate.
    fn fmi3_blob_to_fmi2(&mut self, c2: fmi2Component) {
        let api = self.x.api2;
        let pick: Vec<usize> =
            (0..self.blobs.len()).filter(|k| self.blobs[*k].1.is_some()).collect();
        self.logs2();
        if pick.is_empty() || self.core.rng.chance(0.3) {
            let Some(h) = self.live.iter().find_map(|l| l.states.first().map(|s| s.0)) else {
                return;
            };
            // SAFETY: an FMI 3.0 state handle: looked up in the FMI 2.0 instance's list and
            // refused, never read.
            let s = unsafe { api.fmi2SetFMUstate(c2, h) };
            let logs = self.logs2();
            self.call2("fmi2SetFMUstate", ERROR2, s, &logs);
            return;
        }
        let b = self.blobs[pick[self.core.rng.below(pick.len())]].0.clone();
        let mut h: fmi2FMUstate = null_mut();
        // SAFETY: bytes of the given length, valid out-pointer.
        let s = unsafe { api.fmi2DeSerializeFMUstate(c2, b.as_ptr().cast(), b.len(), &mut h) };
        let logs = self.logs2();
        self.call2("fmi2DeSerializeFMUstate", ERROR2, s, &logs);
        if s == OK2 {
            if let Some(l) = &mut self.x.live2 {
                l.states.push(h);
            }
        }
    }

    /// The FMI 3.0 functions the FMUs do not provide: always fmi3Error.
    pub(super) fn unsupported(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let vr = [0u32, 1];
        let mut x = [0.0f64; 4];
        let p = x.as_mut_ptr();
        let mut u = [0u64; 2];
        let mut r = [0u64; 2];
        let mut q = [0 as fmi3IntervalQualifier; 2];
        let mut n = 0usize;
        let mut sz = [0usize; 2];
        let mut kinds = [0 as fmi3DependencyKind; 2];
        let mut vrs = [0u32; 2];
        let orders = [1i32, 1];
        let (mut a, mut b) = (false, false);
        let (p2, sz1) = (x[2..].as_mut_ptr(), sz[1..].as_mut_ptr());
        // Every pointer is valid for the sizes passed; the FMU refuses the call.
        let (name, f) = nth_call!(self.core.rng.below(24), api;
            fmi3GetNumberOfVariableDependencies(c, 0, &mut n),
            fmi3GetVariableDependencies(
                c, 0, sz.as_mut_ptr(), vrs.as_mut_ptr(), sz1, kinds.as_mut_ptr(), 2
            ),
            fmi3GetDirectionalDerivative(c, vr.as_ptr(), 2, vr.as_ptr(), 2, p, 2, p2, 2),
            fmi3GetAdjointDerivative(c, vr.as_ptr(), 2, vr.as_ptr(), 2, p, 2, p2, 2),
            fmi3EnterConfigurationMode(c),
            fmi3ExitConfigurationMode(c),
            fmi3GetIntervalFraction(
                c, vr.as_ptr(), 1, u.as_mut_ptr(), r.as_mut_ptr(), q.as_mut_ptr()
            ),
            fmi3GetShiftFraction(c, vr.as_ptr(), 1, u.as_mut_ptr(), r.as_mut_ptr()),
            fmi3SetIntervalDecimal(c, vr.as_ptr(), 1, p),
            fmi3SetIntervalFraction(c, vr.as_ptr(), 1, u.as_ptr(), r.as_ptr()),
            fmi3SetShiftDecimal(c, vr.as_ptr(), 1, p),
            fmi3SetShiftFraction(c, vr.as_ptr(), 1, u.as_ptr(), r.as_ptr()),
            fmi3EvaluateDiscreteStates(c),
            fmi3EnterContinuousTimeMode(c),
            fmi3CompletedIntegratorStep(c, true, &mut a, &mut b),
            fmi3SetTime(c, 1.0),
            fmi3SetContinuousStates(c, p, 4),
            fmi3GetContinuousStateDerivatives(c, p, 4),
            fmi3GetEventIndicators(c, p, 4),
            fmi3GetContinuousStates(c, p, 4),
            fmi3GetNominalsOfContinuousStates(c, p, 4),
            fmi3GetNumberOfEventIndicators(c, &mut n),
            fmi3GetNumberOfContinuousStates(c, &mut n),
            fmi3GetOutputDerivatives(c, vr.as_ptr(), 2, orders.as_ptr(), p, 2),
        );
        self.call(name, inst, &[ERROR], f);
    }
}

/// The FMI 2.0 status of a refused call has the FMI 3.0 value too.
const _: () = assert!(ERROR2 == ERROR && OK2 == OK && FATAL != OK2);

impl Fuzzer3<'_> {
    /// A typed get/set of a type the FMUs have no variables of: nValueReferences = 0 is
    /// accepted where the call's state allows it, any reference is unknown.
    pub(super) fn no_such_type(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let n = *self.core.rng.pick(&[0usize, 0, 1, 2]);
        let vr = [*self.core.rng.pick(&[0u32, 1, self.x.time_vr, u32::MAX]), 0];
        let p_vr = if n > 0 && self.core.rng.chance(0.1) { null() } else { vr.as_ptr() };
        let get = self.core.rng.chance(0.5);
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok =
            st.is_some_and(|s| if get { MASK_GET.contains(&s) } else { MASK_SET.contains(&s) });
        let want = if state_ok && n == 0 { OK } else { ERROR };
        let mut buf = [0u64; 4];
        let p = buf.as_mut_ptr();
        let mut sizes = [0usize; 2];
        let strs: [fmi3String; 2] = [c"x".as_ptr(), c"y".as_ptr()];
        let bins: [fmi3Binary; 2] = [b"ab".as_ptr(), b"cd".as_ptr()];
        let mut strs_out: [fmi3String; 2] = [null(); 2];
        let mut bins_out: [fmi3Binary; 2] = [null(); 2];
        let k = self.core.rng.below(9) + if get { 0 } else { 9 };
        // Every value array holds at least 2 ≥ n elements of its type (`buf` is 32 bytes,
        // aligned for any of the numeric types); `p_vr` is NULL or 2 references.
        let (name, f) = nth_call!(k, api;
            fmi3GetFloat32(c, p_vr, n, p.cast(), n),
            fmi3GetInt8(c, p_vr, n, p.cast(), n),
            fmi3GetUInt8(c, p_vr, n, p.cast(), n),
            fmi3GetInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt32(c, p_vr, n, p.cast(), n),
            fmi3GetUInt64(c, p_vr, n, p.cast(), n),
            fmi3GetString(c, p_vr, n, strs_out.as_mut_ptr(), n),
            fmi3GetBinary(c, p_vr, n, sizes.as_mut_ptr(), bins_out.as_mut_ptr(), n),
            fmi3SetFloat32(c, p_vr, n, p.cast(), n),
            fmi3SetInt8(c, p_vr, n, p.cast(), n),
            fmi3SetUInt8(c, p_vr, n, p.cast(), n),
            fmi3SetInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt32(c, p_vr, n, p.cast(), n),
            fmi3SetUInt64(c, p_vr, n, p.cast(), n),
            fmi3SetString(c, p_vr, n, strs.as_ptr(), n),
            fmi3SetBinary(c, p_vr, n, [2usize, 2].as_ptr(), bins.as_ptr(), n),
        );
        self.call(name, inst, &[want], f);
    }
}

//! A well-behaved importer: one instance used the ordinary way (for the parameter, thread
//! and soak checks). Every call's status is checked; a refusal becomes an `Err` with the
//! FMU's logged messages.

use crate::ffi::{callbacks, find_library, status_name, Api, LogSink, ERROR, OK};
use crate::md::ModelDescription;
use fmi_sys::fmi2::*;
use std::ffi::CString;
use std::sync::Arc;

/// One loaded FMU: its library and model description.
pub struct Fmu {
    pub api: Api,
    pub md: ModelDescription,
}

impl Fmu {
    pub fn load(model: &str) -> Result<Arc<Fmu>, String> {
        let path = find_library(model)?;
        Ok(Arc::new(Fmu { api: Api::load(&path)?, md: ModelDescription::of(model)? }))
    }
}

pub struct Instance {
    pub fmu: Arc<Fmu>,
    pub c: fmi2Component,
    pub sink: Box<LogSink>,
    pub time: f64,
    name: CString,
}

// SAFETY: an FMI 2.0 instance may be used from any one thread at a time (the FMUs have no
// global state; canBeInstantiatedOnlyOncePerProcess = false). `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(fmu: &Arc<Fmu>, name: &str) -> Result<Instance, String> {
        let sink = LogSink::new(64);
        let cb = callbacks(&sink);
        let name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(fmu.md.guid.clone()).map_err(|e| e.to_string())?;
        let (cs, res) = (fmi2Type_fmi2CoSimulation, c"file:///tmp".as_ptr());
        // SAFETY: valid strings and callbacks; the sink outlives the instance (freed in Drop).
        let c =
            unsafe { fmu.api.fmi2Instantiate(name.as_ptr(), cs, guid.as_ptr(), res, &cb, 0, 0) };
        if c.is_null() {
            return Err(format!(
                "{}: fmi2Instantiate returned NULL: {:?}",
                fmu.md.model,
                sink.take()
            ));
        }
        Ok(Instance { fmu: fmu.clone(), c, sink, time: 0.0, name })
    }

    pub fn name(&self) -> &str {
        self.name.to_str().unwrap_or("")
    }

    fn check(&self, call: &str, s: fmi2Status) -> Result<(), String> {
        if s == OK {
            Ok(())
        } else {
            let msgs: Vec<String> = self.sink.take().into_iter().map(|e| e.message).collect();
            Err(format!(
                "{}: {call} returned {}: {}",
                self.fmu.md.model,
                status_name(s),
                msgs.join(" | ")
            ))
        }
    }

    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.fmu.md.vr(name)
    }

    pub fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), String> {
        // SAFETY: arrays of equal length.
        let s = unsafe { self.fmu.api.fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetReal", s)
    }
    pub fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), String> {
        // SAFETY: arrays of equal length.
        let s = unsafe { self.fmu.api.fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), String> {
        let n = vr.len().min(out.len());
        // SAFETY: arrays of length n.
        let s = unsafe { self.fmu.api.fmi2GetReal(self.c, vr.as_ptr(), n, out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// SetupExperiment(start, no stop), EnterInitializationMode.
    pub fn enter_init(&mut self, start: f64) -> Result<(), String> {
        // SAFETY: live instance.
        let s = unsafe { self.fmu.api.fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) };
        self.check("fmi2SetupExperiment", s)?;
        // SAFETY: live instance.
        let s = unsafe { self.fmu.api.fmi2EnterInitializationMode(self.c) };
        self.check("fmi2EnterInitializationMode", s)?;
        self.time = start;
        Ok(())
    }
    /// ExitInitializationMode: the raw status (the parameter check wants to see refusals).
    pub fn exit_init_status(&mut self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { self.fmu.api.fmi2ExitInitializationMode(self.c) }
    }
    /// Initialise at t = 0 and return ExitInitializationMode's raw status with the error
    /// messages logged, joined by ` | `.
    pub fn init_errors(&mut self) -> Result<(fmi2Status, String), String> {
        self.enter_init(0.0)?;
        let s = self.exit_init_status();
        let msgs: Vec<String> =
            self.sink.take().into_iter().filter(|e| e.status == ERROR).map(|e| e.message).collect();
        Ok((s, msgs.join(" | ")))
    }
    pub fn exit_init(&mut self) -> Result<(), String> {
        let s = self.exit_init_status();
        self.check("fmi2ExitInitializationMode", s)
    }
    /// enter_init + exit_init.
    pub fn initialize(&mut self, start: f64) -> Result<(), String> {
        self.enter_init(start)?;
        self.exit_init()
    }

    pub fn do_step(&mut self, h: f64) -> Result<(), String> {
        // SAFETY: live instance.
        let s = unsafe { self.fmu.api.fmi2DoStep(self.c, self.time, h, 1) };
        self.check("fmi2DoStep", s)?;
        self.time += h;
        Ok(())
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: c came from fmi2Instantiate and is freed once.
        unsafe { self.fmu.api.fmi2FreeInstance(self.c) };
    }
}

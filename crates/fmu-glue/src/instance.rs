//! One FMU instance and the FMI 2.0 Co-Simulation state machine.
//!
//! Every `fmi2*` export (see [`crate::export`]) lands in a method here after the null check
//! of the component pointer. Each method first checks the call is allowed in the present
//! state (`MASK_*`), then its arguments; a refused call returns `fmi2Error`, logs why under
//! `logStatusError`, and leaves the instance unchanged. Only a failure inside the model's
//! `do_step` moves the instance to the `Error` state (then only get, reset, state restore
//! and free are accepted).

use crate::state::{self, StateReader, StateWriter};
use crate::sys::*;
use crate::table::{range_text, Causality, Kind, Var, Variability};
use crate::{Model, ModelError};
use std::ffi::{CStr, CString};

/// Instance states (bit flags so that each call has an allowed-state mask).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
}

impl State {
    fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::Terminated => "Terminated",
            State::Error => "Error",
        }
    }
    fn from_u8(v: u8) -> Option<State> {
        Some(match v {
            1 => State::Instantiated,
            2 => State::InitializationMode,
            4 => State::StepComplete,
            8 => State::StepFailed,
            16 => State::Terminated,
            32 => State::Error,
            _ => return None,
        })
    }
}

const ANY: u8 = 63;
pub const MASK_SETUP_EXPERIMENT: u8 = State::Instantiated as u8;
pub const MASK_ENTER_INIT: u8 = State::Instantiated as u8;
pub const MASK_EXIT_INIT: u8 = State::InitializationMode as u8;
pub const MASK_TERMINATE: u8 = State::StepComplete as u8 | State::StepFailed as u8;
pub const MASK_GET: u8 = State::InitializationMode as u8
    | State::StepComplete as u8
    | State::StepFailed as u8
    | State::Terminated as u8
    | State::Error as u8;
pub const MASK_SET: u8 =
    State::Instantiated as u8 | State::InitializationMode as u8 | State::StepComplete as u8;
pub const MASK_FMU_STATE: u8 = ANY;
pub const MASK_DO_STEP: u8 = State::StepComplete as u8;
pub const MASK_STATUS: u8 =
    State::StepComplete as u8 | State::StepFailed as u8 | State::Terminated as u8;

/// Log categories, in the order of `<LogCategories>`.
pub const CATEGORIES: [(&str, &str); 7] = [
    ("logEvents", "Instance life cycle: initialization, termination, reset, FMU state"),
    ("logCalls", "Every call with its arguments (verbose)"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error, with the reason"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Every message of every category"),
];
const CAT_EVENTS: usize = 0;
const CAT_CALLS: usize = 1;
const CAT_ERROR: usize = 4;
const CAT_FATAL: usize = 5;
const CAT_ALL: usize = 6;

const INSTANCE_MAGIC: u64 = 0x5146_5443_464d_5532; // "QFTCFMU2"
const SNAPSHOT_MAGIC: u64 = 0x5146_5443_534e_4150; // "QFTCSNAP"

/// An FMU state handed out by fmi2GetFMUstate: the sealed byte blob.
pub struct Snapshot {
    magic: u64,
    pub bytes: Vec<u8>,
}

pub struct Instance<M: Model> {
    magic: u64,
    pub model: M,
    pub vars: Vec<Var<M>>,
    pub state: State,
    pub guid: String,
    pub instance_name: CString,
    pub resource_location: Option<CString>,
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    categories: [bool; CATEGORIES.len()],
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// A parameter changed since the model was last initialised.
    dirty: bool,
    /// FMU states allocated through this instance (fmi2GetFMUstate, fmi2DeSerializeFMUstate)
    /// and not yet freed: fmi2FreeInstance frees them.
    pub snapshots: Vec<*mut Snapshot>,
    /// Positions of the Real outputs in `vars` (checked for finiteness after every step
    /// without scanning the whole table).
    real_outputs: Vec<usize>,
}

pub type Status = fmi2Status;
pub const OK: Status = fmi2Status_fmi2OK;
pub const WARNING: Status = fmi2Status_fmi2Warning;
pub const ERROR: Status = fmi2Status_fmi2Error;
pub const FATAL: Status = fmi2Status_fmi2Fatal;

/// Text of a C string argument, or None for null.
///
/// # Safety
/// `p` is null or a NUL-terminated string.
pub unsafe fn c_str(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller passes a NUL-terminated string (FMI contract).
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Build the slice of `n` elements behind `p`; None (and the caller errors) when p is null
/// but n > 0. n = 0 gives an empty slice whatever p is.
///
/// # Safety
/// When non-null, `p` points to at least `n` valid elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null and n elements per the FMI contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// As [`slice`], writable.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null and n writable elements per the FMI contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// Log before an instance exists (fmi2Instantiate failures).
///
/// # Safety
/// `functions` fields are valid FMI callbacks.
pub unsafe fn log_raw(
    functions: &fmi2CallbackFunctions,
    instance_name: &str,
    status: Status,
    category: &str,
    msg: &str,
) {
    if let Some(logger) = functions.logger {
        let name = cstring(instance_name);
        let cat = cstring(category);
        let text = cstring(&msg.replace('%', "%%"));
        // SAFETY: FMI logger callback; the message is passed pre-formatted with '%' escaped.
        unsafe {
            logger(
                functions.componentEnvironment,
                name.as_ptr(),
                status,
                cat.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate after its argument checks (done by the caller, which can log).
    pub fn new(
        instance_name: &str,
        guid: String,
        resource_location: Option<String>,
        functions: &fmi2CallbackFunctions,
        logging_on: bool,
    ) -> Result<Self, String> {
        let mut categories = [false; CATEGORIES.len()];
        // Warnings, errors and fatal messages are on by default; loggingOn turns on all.
        for (i, c) in categories.iter_mut().enumerate() {
            *c = logging_on || (2..=5).contains(&i);
        }
        let vars = M::variables();
        let real_outputs = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. })
            })
            .map(|(i, _)| i)
            .collect();
        Ok(Instance {
            magic: INSTANCE_MAGIC,
            model: M::new()?,
            vars,
            real_outputs,
            state: State::Instantiated,
            guid,
            instance_name: cstring(instance_name),
            resource_location: resource_location.map(|s| cstring(&s)),
            logger: functions.logger,
            environment: functions.componentEnvironment,
            categories,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            dirty: true,
            snapshots: Vec::new(),
        })
    }

    /// True when `p` looks like a live instance of this model (best effort).
    pub fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    fn enabled(&self, cat: usize) -> bool {
        self.categories[cat] || self.categories[CAT_ALL]
    }

    pub fn log(&self, status: Status, cat: usize, msg: &str) {
        if !self.enabled(cat) {
            return;
        }
        if let Some(logger) = self.logger {
            let c = cstring(CATEGORIES[cat].0);
            let text = cstring(&msg.replace('%', "%%"));
            // SAFETY: the logger the master gave at instantiation; strings outlive the call.
            unsafe {
                logger(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    c.as_ptr(),
                    text.as_ptr(),
                )
            };
        }
    }

    /// Log an error and return fmi2Error.
    pub fn error(&self, call: &str, msg: &str) -> Status {
        self.log(ERROR, CAT_ERROR, &format!("{call}: {msg}"));
        ERROR
    }

    pub fn fatal(&mut self, call: &str, msg: &str) -> Status {
        self.state = State::Error;
        self.log(FATAL, CAT_FATAL, &format!("{call}: {msg}"));
        FATAL
    }

    pub fn event(&self, msg: &str) {
        self.log(OK, CAT_EVENTS, msg);
    }

    /// Per-call trace; the message is only built when `logCalls` (or `logAll`) is on.
    pub fn trace(&self, msg: impl FnOnce() -> String) {
        if self.enabled(CAT_CALLS) {
            self.log(OK, CAT_CALLS, &msg());
        }
    }

    /// Refuse a call in the wrong state.
    pub fn allowed(&self, call: &str, mask: u8) -> Result<(), Status> {
        if self.state as u8 & mask != 0 {
            Ok(())
        } else {
            let allowed: Vec<&str> = [
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ]
            .iter()
            .filter(|s| **s as u8 & mask != 0)
            .map(|s| s.name())
            .collect();
            Err(self.error(
                call,
                &format!(
                    "illegal call sequence: not allowed in state {}; allowed in {}",
                    self.state.name(),
                    allowed.join(", ")
                ),
            ))
        }
    }

    // ---------------------------------------------------------------- life cycle

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Status {
        if categories.is_empty() {
            self.categories = [logging_on; CATEGORIES.len()];
            return OK;
        }
        // Check every name before changing anything.
        for name in categories {
            if !CATEGORIES.iter().any(|(c, _)| c == name) {
                let known: Vec<&str> = CATEGORIES.iter().map(|c| c.0).collect();
                return self.error(
                    "fmi2SetDebugLogging",
                    &format!(
                        "unknown log category `{name}`; known categories: {}",
                        known.join(", ")
                    ),
                );
            }
        }
        for name in categories {
            if let Some(i) = CATEGORIES.iter().position(|(c, _)| c == name) {
                self.categories[i] = logging_on;
                if i == CAT_ALL && !logging_on {
                    self.categories = [false; CATEGORIES.len()];
                }
            }
        }
        OK
    }

    pub fn setup_experiment(
        &mut self,
        tolerance_defined: bool,
        tolerance: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> Status {
        const CALL: &str = "fmi2SetupExperiment";
        if let Err(s) = self.allowed(CALL, MASK_SETUP_EXPERIMENT) {
            return s;
        }
        if !start.is_finite() {
            return self.error(CALL, &format!("startTime = {start} is not finite"));
        }
        if stop_defined && !(stop.is_finite() && stop >= start) {
            return self.error(
                CALL,
                &format!(
                    "stopTime = {stop} is not allowed: allowed range [startTime = {start}, inf)"
                ),
            );
        }
        if tolerance_defined && !(tolerance.is_finite() && tolerance > 0.0) {
            return self.error(
                CALL,
                &format!("tolerance = {tolerance} is not allowed: allowed range (0, inf)"),
            );
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = if stop_defined { Some(stop) } else { None };
        self.dirty = true;
        self.trace(|| {
            format!(
                "{CALL}(startTime = {start}, stopTime = {})",
                if stop_defined { stop.to_string() } else { "undefined".into() }
            )
        });
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2EnterInitializationMode", MASK_ENTER_INIT) {
            return s;
        }
        self.state = State::InitializationMode;
        self.dirty = true;
        self.event("entered initialization mode");
        OK
    }

    /// Rebuild the model from the parameters if they changed (initial outputs).
    fn ensure_initialized(&mut self, call: &str) -> Result<(), Status> {
        if self.dirty {
            if let Err(e) = self.model.initialize(self.start_time) {
                return Err(self.error(call, &self.param_message(&e)));
            }
            self.dirty = false;
        }
        Ok(())
    }

    /// The model's error, with the FMU variable(s) whose registry element the core's
    /// `ParamError` names.
    fn param_message(&self, e: &ModelError) -> String {
        let ModelError::Param(p) = e else { return e.to_string() };
        let names: Vec<&str> = self
            .vars
            .iter()
            .filter(|v| v.core_name.as_deref() == Some(p.name))
            .map(|v| v.name.as_str())
            .collect();
        if names.is_empty() {
            e.to_string()
        } else {
            format!(
                "{e} [FMU variable{} {}]",
                if names.len() > 1 { "s" } else { "" },
                names.join(", ")
            )
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const CALL: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.allowed(CALL, MASK_EXIT_INIT) {
            return s;
        }
        self.dirty = true;
        if let Err(s) = self.ensure_initialized(CALL) {
            return s;
        }
        self.state = State::StepComplete;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.event(&format!("initialized at t = {}", self.start_time));
        OK
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.allowed("fmi2Terminate", MASK_TERMINATE) {
            return s;
        }
        self.state = State::Terminated;
        self.event(&format!("terminated at t = {}", self.time));
        OK
    }

    pub fn reset(&mut self) -> Status {
        match M::new() {
            Ok(m) => self.model = m,
            Err(e) => return self.error("fmi2Reset", &e),
        }
        self.state = State::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.terminated = false;
        self.dirty = true;
        self.event("reset to the instantiated state with start values");
        OK
    }

    // ---------------------------------------------------------------- variables

    fn var(&self, call: &str, vr: fmi2ValueReference, want: &str) -> Result<&Var<M>, Status> {
        match self.vars.get(vr as usize) {
            None => Err(self.error(
                call,
                &format!(
                    "unknown value reference {vr} (this FMU has value references 0..{})",
                    self.vars.len().saturating_sub(1)
                ),
            )),
            Some(v) => {
                let t = v.type_name();
                let ok = t == want || (want == "Integer" && t == "Enumeration");
                if ok {
                    Ok(v)
                } else {
                    Err(self.error(
                        call,
                        &format!("value reference {vr} (`{}`) is of type {t}, not {want}", v.name),
                    ))
                }
            }
        }
    }

    /// Check that variable `v` may be written now.
    fn check_settable(&self, call: &str, vr: u32, v: &Var<M>) -> Result<(), Status> {
        if !v.settable() {
            return Err(self.error(
                call,
                &format!(
                    "value reference {vr} (`{}`) has causality {} and cannot be set",
                    v.name,
                    v.causality.as_str()
                ),
            ));
        }
        if self.state == State::StepComplete
            && v.causality == Causality::Parameter
            && v.variability != Variability::Tunable
        {
            return Err(self.error(call, &format!("parameter `{}` (value reference {vr}) has variability {}; set it before fmi2ExitInitializationMode", v.name, v.variability.as_str())));
        }
        Ok(())
    }

    pub fn before_get(
        &mut self,
        call: &str,
        n: usize,
        values_null: bool,
        vr_null: bool,
    ) -> Result<(), Status> {
        self.allowed(call, MASK_GET)?;
        if n > 0 && (values_null || vr_null) {
            return Err(self.error(
                call,
                &format!("nvr = {n} but the value or value-reference array is NULL"),
            ));
        }
        if self.state == State::InitializationMode {
            self.ensure_initialized(call)?;
        }
        Ok(())
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Status {
        const CALL: &str = "fmi2GetReal";
        for (i, r) in vr.iter().enumerate() {
            match self.var(CALL, *r, "Real") {
                Ok(Var { kind: Kind::Real { get, .. }, .. }) => out[i] = get(&self.model),
                Ok(_) => return ERROR,
                Err(s) => return s,
            }
        }
        OK
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Status {
        const CALL: &str = "fmi2GetInteger";
        for (i, r) in vr.iter().enumerate() {
            match self.var(CALL, *r, "Integer") {
                Ok(Var {
                    kind: Kind::Integer { get, .. } | Kind::Enumeration { get, .. }, ..
                }) => out[i] = get(&self.model),
                Ok(_) => return ERROR,
                Err(s) => return s,
            }
        }
        OK
    }

    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [fmi2Boolean]) -> Status {
        const CALL: &str = "fmi2GetBoolean";
        for (i, r) in vr.iter().enumerate() {
            match self.var(CALL, *r, "Boolean") {
                Ok(Var { kind: Kind::Boolean { get, .. }, .. }) => {
                    out[i] = get(&self.model) as fmi2Boolean
                }
                Ok(_) => return ERROR,
                Err(s) => return s,
            }
        }
        OK
    }

    /// Validate every value first, then write them all (a refused call changes nothing).
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Status {
        const CALL: &str = "fmi2SetReal";
        for (r, v) in vr.iter().zip(values) {
            let var = match self.var(CALL, *r, "Real") {
                Ok(x) => x,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, *r, var) {
                return s;
            }
            if !v.is_finite() {
                let allowed = match &var.kind {
                    Kind::Real { range: Some(range), .. } => {
                        format!(" (allowed range {})", range_text(range))
                    }
                    _ => String::new(),
                };
                return self.error(CALL, &format!("`{}` (value reference {r}) = {v} is not finite{allowed}; value rejected, previous value kept", var.name));
            }
            if let Kind::Real { range: Some(range), .. } = &var.kind {
                if !range.contains(*v) {
                    return self.error(CALL, &format!("parameter `{}` (value reference {r}) = {v} is not allowed: allowed range {}; value rejected", var.name, range_text(range)));
                }
            }
        }
        for (r, v) in vr.iter().zip(values) {
            if let Some(Var { kind: Kind::Real { set: Some(set), .. }, causality, .. }) =
                self.vars.get(*r as usize)
            {
                set(&mut self.model, *v);
                if *causality == Causality::Parameter {
                    self.dirty = true;
                }
            }
        }
        OK
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Status {
        const CALL: &str = "fmi2SetInteger";
        for (r, v) in vr.iter().zip(values) {
            let var = match self.var(CALL, *r, "Integer") {
                Ok(x) => x,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, *r, var) {
                return s;
            }
            match &var.kind {
                Kind::Integer { min, max, .. } if !(*min..=*max).contains(v) => {
                    return self.error(CALL, &format!("parameter `{}` (value reference {r}) = {v} is not allowed: allowed range [{min}, {max}]; value rejected", var.name));
                }
                Kind::Enumeration { ty, .. } if !ty.contains(*v) => {
                    let items: Vec<String> = ty
                        .items
                        .iter()
                        .enumerate()
                        .map(|(i, (n, _))| format!("{}={n}", i + 1))
                        .collect();
                    return self.error(CALL, &format!("parameter `{}` (value reference {r}) = {v} is not an item of {}: allowed {}; value rejected", var.name, ty.name, items.join(", ")));
                }
                _ => {}
            }
        }
        for (r, v) in vr.iter().zip(values) {
            if let Some(Var {
                kind:
                    Kind::Integer { set: Some(set), .. } | Kind::Enumeration { set: Some(set), .. },
                causality,
                ..
            }) = self.vars.get(*r as usize)
            {
                set(&mut self.model, *v);
                if *causality == Causality::Parameter {
                    self.dirty = true;
                }
            }
        }
        OK
    }

    pub fn set_boolean(&mut self, vr: &[u32], values: &[fmi2Boolean]) -> Status {
        const CALL: &str = "fmi2SetBoolean";
        for r in vr {
            let var = match self.var(CALL, *r, "Boolean") {
                Ok(x) => x,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, *r, var) {
                return s;
            }
        }
        for (r, v) in vr.iter().zip(values) {
            if let Some(Var { kind: Kind::Boolean { set: Some(set), .. }, causality, .. }) =
                self.vars.get(*r as usize)
            {
                set(&mut self.model, *v != 0);
                if *causality == Causality::Parameter {
                    self.dirty = true;
                }
            }
        }
        OK
    }

    pub fn get_string(&mut self, vr: &[u32]) -> Status {
        match vr.first() {
            None => OK,
            Some(r) => match self.var("fmi2GetString", *r, "String") {
                Ok(_) => OK,
                Err(s) => s,
            },
        }
    }

    // ---------------------------------------------------------------- stepping

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        const CALL: &str = "fmi2DoStep";
        if let Err(s) = self.allowed(CALL, MASK_DO_STEP) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(
                CALL,
                &format!("communicationStepSize = {h} is not allowed: allowed range (0, inf)"),
            );
        }
        let eps = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > eps {
            return self.error(CALL, &format!("currentCommunicationPoint = {t} does not match the FMU's time {} (tolerance {eps:e}); call fmi2SetFMUstate to go back", self.time));
        }
        if !(t + h).is_finite() {
            return self.error(
                CALL,
                &format!(
                    "step from t = {t} by h = {h} would end at t = {}, which is not finite",
                    t + h
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + eps {
                return self
                    .error(CALL, &format!("step to t = {} would pass stopTime = {stop}", t + h));
            }
        }
        self.trace(|| format!("{CALL}(t = {t}, h = {h})"));
        // A step that leaves a Real output non-finite failed, whatever the model says: no
        // NaN or Inf leaves the FMU with fmi2OK.
        let result = self.model.do_step(t, h).map_err(|e| e.to_string()).and_then(|()| match self
            .real_outputs
            .iter()
            .filter_map(|&i| self.vars.get(i))
            .find_map(|v| match &v.kind {
                Kind::Real { get, .. } if !get(&self.model).is_finite() => {
                    Some((v.name.as_str(), get(&self.model)))
                }
                _ => None,
            }) {
            Some((name, x)) => Err(format!("output `{name}` = {x} is not finite")),
            None => Ok(()),
        });
        match result {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                OK
            }
            Err(msg) => {
                self.state = State::Error;
                self.error(CALL, &format!("step from t = {t} by h = {h} failed: {msg}; the instance is now in the Error state (fmi2Reset or fmi2SetFMUstate to continue)"))
            }
        }
    }

    pub fn get_real_status(&mut self, kind: fmi2StatusKind, value: &mut f64) -> Status {
        const CALL: &str = "fmi2GetRealStatus";
        if let Err(s) = self.allowed(CALL, MASK_STATUS) {
            return s;
        }
        if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
            *value = self.last_successful_time;
            OK
        } else {
            self.error(
                CALL,
                &format!("status kind {kind} is not supported; only fmi2LastSuccessfulTime (2) is"),
            )
        }
    }

    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind, value: &mut fmi2Boolean) -> Status {
        const CALL: &str = "fmi2GetBooleanStatus";
        if let Err(s) = self.allowed(CALL, MASK_STATUS) {
            return s;
        }
        if kind == fmi2StatusKind_fmi2Terminated {
            *value = self.terminated as fmi2Boolean;
            OK
        } else {
            self.error(
                CALL,
                &format!("status kind {kind} is not supported; only fmi2Terminated (3) is"),
            )
        }
    }

    // ---------------------------------------------------------------- FMU state

    /// The payload: glue fields, every settable variable's value, and the model state.
    pub fn snapshot_bytes(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u8(self.state as u8);
        w.f64(self.start_time);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.f64(self.time);
        w.f64(self.last_successful_time);
        w.bool(self.terminated);
        w.bool(self.dirty);
        w.u32(self.vars.len() as u32);
        for v in &self.vars {
            match &v.kind {
                Kind::Real { get, .. } => {
                    w.u8(1);
                    w.f64(get(&self.model));
                }
                Kind::Integer { get, .. } | Kind::Enumeration { get, .. } => {
                    w.u8(2);
                    w.i32(get(&self.model));
                }
                Kind::Boolean { get, .. } => {
                    w.u8(3);
                    w.bool(get(&self.model));
                }
            }
        }
        let mut m = StateWriter::new();
        if !self.dirty {
            self.model.save_state(&mut m);
        }
        w.bytes(&m.buf);
        state::seal(&self.guid, &w.buf)
    }

    /// Restore from sealed bytes. On any error nothing is changed.
    pub fn restore(&mut self, sealed: &[u8]) -> Result<(), String> {
        let payload = state::open(&self.guid, sealed)?;
        let mut r = StateReader::new(payload);
        let st = r.u8()?;
        let st = State::from_u8(st).ok_or_else(|| format!("FMU state corrupt: state code {st}"))?;
        let start_time = r.f64()?;
        let stop_defined = r.bool()?;
        let stop = r.f64()?;
        let time = r.f64()?;
        let last = r.f64()?;
        let terminated = r.bool()?;
        let dirty = r.bool()?;
        let n = r.u32()? as usize;
        if n != self.vars.len() {
            return Err(format!("FMU state holds {n} variables, this FMU has {}", self.vars.len()));
        }
        enum Val {
            R(f64),
            I(i32),
            B(bool),
        }
        let mut vals = Vec::with_capacity(n);
        for v in &self.vars {
            let tag = r.u8()?;
            let val = match (tag, &v.kind) {
                (1, Kind::Real { .. }) => Val::R(r.f64()?),
                (2, Kind::Integer { .. } | Kind::Enumeration { .. }) => Val::I(r.i32()?),
                (3, Kind::Boolean { .. }) => Val::B(r.bool()?),
                _ => return Err(format!("FMU state corrupt: type tag {tag} for `{}`", v.name)),
            };
            vals.push(val);
        }
        let model_bytes = r.bytes()?;
        r.finish()?;
        if ![start_time, time, last].iter().all(|x| x.is_finite())
            || (stop_defined && !stop.is_finite())
        {
            return Err(format!("FMU state corrupt: non-finite time (start {start_time}, time {time}, last successful {last}, stop {stop})"));
        }
        // Build the restored model aside, so a failure leaves the instance untouched.
        let mut model = M::new()?;
        for (v, val) in self.vars.iter().zip(vals) {
            match (&v.kind, val) {
                (Kind::Real { set: Some(set), .. }, Val::R(x)) => set(&mut model, x),
                (
                    Kind::Integer { set: Some(set), .. } | Kind::Enumeration { set: Some(set), .. },
                    Val::I(x),
                ) => set(&mut model, x),
                (Kind::Boolean { set: Some(set), .. }, Val::B(x)) => set(&mut model, x),
                _ => {}
            }
        }
        if !dirty {
            model.initialize(start_time).map_err(|e| e.to_string())?;
            let mut mr = StateReader::new(model_bytes);
            model.load_state(&mut mr)?;
            mr.finish()?;
        }
        // A state must pass the checks fmi2Set* and fmi2DoStep apply: every parameter inside
        // its range, every Real finite (except in a state saved after a failed step, the
        // Error state, where only get, reset, state restore and free are accepted).
        for v in &self.vars {
            match &v.kind {
                Kind::Real { get, range, .. } => {
                    let x = get(&model);
                    if !x.is_finite() && st != State::Error {
                        return Err(format!("FMU state corrupt: `{}` = {x} is not finite", v.name));
                    }
                    if let (Some(r), Causality::Parameter) = (range, v.causality) {
                        if !r.contains(x) {
                            return Err(format!("FMU state corrupt: parameter `{}` = {x} is outside its allowed range {}", v.name, range_text(r)));
                        }
                    }
                }
                Kind::Integer { get, min, max, .. } if !(*min..=*max).contains(&get(&model)) => {
                    return Err(format!(
                        "FMU state corrupt: `{}` = {} is outside [{min}, {max}]",
                        v.name,
                        get(&model)
                    ));
                }
                Kind::Enumeration { get, ty, .. } if !ty.contains(get(&model)) => {
                    return Err(format!(
                        "FMU state corrupt: `{}` = {} is not an item of {}",
                        v.name,
                        get(&model),
                        ty.name
                    ));
                }
                _ => {}
            }
        }
        self.model = model;
        self.state = st;
        self.start_time = start_time;
        self.stop_time = if stop_defined { Some(stop) } else { None };
        self.time = time;
        self.last_successful_time = last;
        self.terminated = terminated;
        self.dirty = dirty;
        Ok(())
    }
}

impl Snapshot {
    pub fn new(bytes: Vec<u8>) -> Box<Snapshot> {
        Box::new(Snapshot { magic: SNAPSHOT_MAGIC, bytes })
    }
    pub fn is_valid(&self) -> bool {
        self.magic == SNAPSHOT_MAGIC
    }
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

/// Everything fmi2Instantiate checks before an instance exists. Returns the instance or
/// logs through `functions` and returns None.
///
/// # Safety
/// String arguments are null or NUL-terminated; `functions` is null or valid.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> Option<Box<Instance<M>>> {
    if functions.is_null() {
        return None;
    }
    // SAFETY: non-null, points to the master's callback struct; copied by value.
    let functions = unsafe { *functions };
    functions.logger?;
    // SAFETY: FMI strings.
    let name = unsafe { c_str(instance_name) }.unwrap_or_default();
    let fail = |msg: &str| {
        // SAFETY: callbacks checked above.
        unsafe {
            log_raw(
                &functions,
                if name.is_empty() { M::MODEL_NAME } else { &name },
                ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            )
        };
        None
    };
    if name.is_empty() {
        return fail("instanceName is NULL or empty");
    }
    if fmu_type != fmi2Type_fmi2CoSimulation {
        return fail(&format!("fmuType = {fmu_type} is not supported: {} is a Co-Simulation FMU (fmi2CoSimulation = 1)", M::MODEL_NAME));
    }
    let want = match crate::xml::guid::<M>() {
        Ok(g) => g,
        Err(e) => return fail(&e),
    };
    // SAFETY: FMI string.
    match unsafe { c_str(guid) } {
        None => return fail("fmuGUID is NULL"),
        Some(g) if g != want => return fail(&format!("fmuGUID `{g}` does not match this binary's GUID `{want}` (modelDescription.xml and binary are from different builds)")),
        _ => {}
    }
    // SAFETY: FMI string.
    let resources = unsafe { c_str(resource_location) };
    let inst = match Instance::<M>::new(&name, want, resources, &functions, logging_on != 0) {
        Ok(i) => i,
        Err(e) => return fail(&e),
    };
    inst.event(&format!("instantiated {} (GUID {})", M::MODEL_NAME, inst.guid));
    Some(Box::new(inst))
}

/// Convert an instance pointer; None for null or a pointer that is not a live instance.
///
/// # Safety
/// `c` is null or was returned by fmi2Instantiate of this model and not yet freed.
pub unsafe fn instance<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the FMI contract `c` is our Box<Instance<M>> pointer.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.is_valid() {
        Some(inst)
    } else {
        None
    }
}

/// Helper for exports: C string array to Vec<String>.
///
/// # Safety
/// `p` points to `n` NUL-terminated strings when n > 0.
pub unsafe fn strings(p: *const fmi2String, n: usize) -> Option<Vec<String>> {
    // SAFETY: forwarded contract.
    let s = unsafe { slice(p, n) }?;
    let mut out = Vec::with_capacity(n);
    for q in s {
        // SAFETY: each entry a NUL-terminated string or NULL.
        out.push(unsafe { c_str(*q) }?);
    }
    Some(out)
}

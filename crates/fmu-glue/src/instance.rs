//! One FMU instance and the FMI 2.0 Co-Simulation state machine.
//!
//! Every `fmi2*` export (see [`crate::export`]) lands in a method of [`Instance`] after the
//! null check of the component pointer. Each method first checks the call is allowed in the
//! present state (`MASK_*`), then its arguments; a refused call returns `fmi2Error`, logs why
//! under `logStatusError`, and leaves the instance unchanged. Only a failure inside the
//! model's `do_step` moves the instance to the `Error` state (then only get, reset, state
//! restore and free are accepted).
//!
//! The methods are split by what they serve: the life cycle and stepping here, logging in
//! [`crate::logging`], get/set in [`crate::variables`], FMU states in [`crate::snapshot`].

use crate::codes::CATEGORIES;
pub use crate::codes::{Status, ERROR, FATAL, OK, WARNING};
use crate::pointers::{c_str, cstring};
use crate::sink::{log_raw, Logger};
use crate::state::Snapshot;
use crate::sys::*;
use crate::table::{Causality, Kind, Var};
use crate::{Model, ModelError};
use std::ffi::CString;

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
    /// FMI 3.0 Co-Simulation with `eventModeUsed`: clocks are set and discrete states
    /// updated here, between steps.
    EventMode = 64,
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
            State::EventMode => "EventMode",
        }
    }
    pub(crate) fn from_u8(v: u8) -> Option<State> {
        Some(match v {
            1 => State::Instantiated,
            2 => State::InitializationMode,
            4 => State::StepComplete,
            8 => State::StepFailed,
            16 => State::Terminated,
            32 => State::Error,
            64 => State::EventMode,
            _ => return None,
        })
    }
}

const ANY: u8 = 127;
pub const MASK_SETUP_EXPERIMENT: u8 = State::Instantiated as u8;
pub const MASK_ENTER_INIT: u8 = State::Instantiated as u8;
pub const MASK_EXIT_INIT: u8 = State::InitializationMode as u8;
pub const MASK_TERMINATE: u8 =
    State::StepComplete as u8 | State::StepFailed as u8 | State::EventMode as u8;
pub const MASK_GET: u8 = State::InitializationMode as u8
    | State::StepComplete as u8
    | State::EventMode as u8
    | State::StepFailed as u8
    | State::Terminated as u8
    | State::Error as u8;
pub const MASK_SET: u8 = State::Instantiated as u8
    | State::InitializationMode as u8
    | State::StepComplete as u8
    | State::EventMode as u8;
pub const MASK_FMU_STATE: u8 = ANY;
pub const MASK_DO_STEP: u8 = State::StepComplete as u8;
pub const MASK_STATUS: u8 =
    State::StepComplete as u8 | State::StepFailed as u8 | State::Terminated as u8;

/// The FMI 3.0 interface an instance was made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// fmi3InstantiateCoSimulation. Without `event_mode_used` a clocked model ticks its
    /// clock itself inside fmi3DoStep, every sample period, as the FMI 2.0 FMU does; with
    /// it the importer activates the clock in the event mode.
    CoSimulation { event_mode_used: bool },
    /// fmi3InstantiateScheduledExecution: the importer activates the model partition.
    ScheduledExecution,
}

/// What an FMI 3.0 instance adds to the shared state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fmi3 {
    pub interface: Interface,
    /// fmi3SetClock set the input clock in the event mode; fmi3UpdateDiscreteStates runs
    /// the partition and clears it.
    pub clock_active: bool,
}

const INSTANCE_MAGIC: u64 = 0x5146_5443_464d_5532; // "QFTCFMU2"

/// One live FMU instance: the model, its variable table and the glue's own state. The
/// fields the other glue modules use are `pub(crate)`.
pub struct Instance<M: Model> {
    magic: u64,
    pub model: M,
    pub vars: Vec<Var<M>>,
    pub state: State,
    pub guid: String,
    pub instance_name: CString,
    pub resource_location: Option<CString>,
    pub(crate) logger: Logger,
    /// `Some` for an instance made by fmi3Instantiate*: which interface, and its clock.
    pub fmi3: Option<Fmi3>,
    pub(crate) categories: [bool; CATEGORIES.len()],
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// A parameter changed since the model was last initialised.
    pub(crate) dirty: bool,
    /// FMU states made by this instance (fmi2GetFMUstate, fmi2DeSerializeFMUstate) and not
    /// yet freed; a handle is the address of one of these boxes. Dropped (freed) with the
    /// instance, as fmi2FreeInstance must. Boxed on purpose: a handle must keep its address
    /// while the list grows and shrinks.
    #[allow(clippy::vec_box)]
    pub(crate) snapshots: Vec<Box<Snapshot>>,
    /// Positions of the Real outputs in `vars` (checked for finiteness after every step
    /// without scanning the whole table).
    real_outputs: Vec<usize>,
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate after its argument checks (done by the caller, which can log).
    pub fn new(
        instance_name: &str,
        guid: String,
        resource_location: Option<String>,
        logger: Logger,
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
            logger,
            fmi3: None,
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

    /// An FMI 3.0 Co-Simulation instance made with `eventModeUsed = true`.
    pub fn event_mode_used(&self) -> bool {
        matches!(
            self.fmi3,
            Some(Fmi3 { interface: Interface::CoSimulation { event_mode_used: true }, .. })
        )
    }

    /// True when `p` looks like a live instance of this model (best effort).
    pub fn is_valid(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// A state's name as this instance's standard calls it: FMI 3.0 names the state after
    /// a completed step the step mode (Co-Simulation) or the clock activation mode
    /// (Scheduled Execution).
    pub fn state_name(&self, s: State) -> &'static str {
        match (s, self.fmi3) {
            (State::StepComplete, Some(Fmi3 { interface: Interface::ScheduledExecution, .. })) => {
                "ClockActivationMode"
            }
            (State::StepComplete, Some(_)) => "StepMode",
            _ => s.name(),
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
                State::EventMode,
            ]
            .iter()
            .filter(|s| **s as u8 & mask != 0 && (self.fmi3.is_some() || **s != State::EventMode))
            .map(|s| self.state_name(*s))
            .collect();
            Err(self.error(
                call,
                &format!(
                    "illegal call sequence: not allowed in state {}; allowed in {}",
                    self.state_name(self.state),
                    allowed.join(", ")
                ),
            ))
        }
    }

    // ---------------------------------------------------------------- life cycle

    pub fn setup_experiment(
        &mut self,
        call: &str,
        tolerance_defined: bool,
        tolerance: f64,
        start: f64,
        stop_defined: bool,
        stop: f64,
    ) -> Status {
        if let Err(s) = self.allowed(call, MASK_SETUP_EXPERIMENT) {
            return s;
        }
        if !start.is_finite() {
            return self.error(call, &format!("startTime = {start} is not finite"));
        }
        if stop_defined && !(stop.is_finite() && stop >= start) {
            return self.error(
                call,
                &format!(
                    "stopTime = {stop} is not allowed: allowed range [startTime = {start}, inf)"
                ),
            );
        }
        if tolerance_defined && !(tolerance.is_finite() && tolerance > 0.0) {
            return self.error(
                call,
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
                "{call}(startTime = {start}, stopTime = {})",
                if stop_defined { stop.to_string() } else { "undefined".into() }
            )
        });
        OK
    }

    pub fn enter_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.allowed(call, MASK_ENTER_INIT) {
            return s;
        }
        self.state = State::InitializationMode;
        self.dirty = true;
        self.event("entered initialization mode");
        OK
    }

    /// Rebuild the model from the parameters if they changed (initial outputs).
    pub(crate) fn ensure_initialized(&mut self, call: &str) -> Result<(), Status> {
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

    /// Initialise the model and enter the step mode, or the event mode for an FMI 3.0
    /// instance with `eventModeUsed`.
    pub fn exit_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.allowed(call, MASK_EXIT_INIT) {
            return s;
        }
        self.dirty = true;
        if let Err(s) = self.ensure_initialized(call) {
            return s;
        }
        self.state = match self.fmi3 {
            Some(Fmi3 { interface: Interface::CoSimulation { event_mode_used: true }, .. }) => {
                State::EventMode
            }
            _ => State::StepComplete,
        };
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.event(&format!("initialized at t = {}", self.start_time));
        OK
    }

    pub fn terminate(&mut self, call: &str) -> Status {
        if let Err(s) = self.allowed(call, MASK_TERMINATE) {
            return s;
        }
        self.state = State::Terminated;
        self.event(&format!("terminated at t = {}", self.time));
        OK
    }

    pub fn reset(&mut self, call: &str) -> Status {
        match M::new() {
            Ok(m) => self.model = m,
            Err(e) => return self.error(call, &e),
        }
        if let Some(f) = &mut self.fmi3 {
            f.clock_active = false;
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

    // ---------------------------------------------------------------- stepping

    /// A communication step. `tick` false only for an FMI 3.0 instance whose clock the
    /// importer drives in the event mode: time advances, the model holds its outputs.
    pub fn do_step(&mut self, call: &str, t: f64, h: f64, tick: bool) -> Status {
        if let Err(s) = self.allowed(call, MASK_DO_STEP) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(
                call,
                &format!("communicationStepSize = {h} is not allowed: allowed range (0, inf)"),
            );
        }
        let eps = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > eps {
            return self.error(
                call,
                &format!(
                    "currentCommunicationPoint = {t} does not match the \
                FMU's time {} (tolerance {eps:e}); restore an FMU state to go back",
                    self.time
                ),
            );
        }
        if !(t + h).is_finite() {
            return self.error(
                call,
                &format!(
                    "step from t = {t} by h = {h} would end at t = {}, which is not finite",
                    t + h
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + eps {
                return self
                    .error(call, &format!("step to t = {} would pass stopTime = {stop}", t + h));
            }
        }
        self.trace(|| format!("{call}(t = {t}, h = {h})"));
        let result = if tick { self.run_model(t, h) } else { Ok(()) };
        match result {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                OK
            }
            Err(msg) => {
                self.state = State::Error;
                self.error(
                    call,
                    &format!(
                        "step from t = {t} by h = {h} failed: {msg}; the \
                    instance is now in the Error state (reset or restore an FMU state to continue)"
                    ),
                )
            }
        }
    }

    /// The model's step from `t` by `h`, failed if it leaves a Real output non-finite,
    /// whatever the model says: no NaN or Inf leaves the FMU with an OK status.
    pub(crate) fn run_model(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.model.do_step(t, h).map_err(|e| e.to_string())?;
        match self.real_outputs.iter().filter_map(|&i| self.vars.get(i)).find_map(|v| {
            match &v.kind {
                Kind::Real { get, .. } if !get(&self.model).is_finite() => {
                    Some((v.name.as_str(), get(&self.model)))
                }
                _ => None,
            }
        }) {
            Some((name, x)) => Err(format!("output `{name}` = {x} is not finite")),
            None => Ok(()),
        }
    }

    /// fmi2GetRealStatus: the last successful time, the one Real status this FMU has.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind, value: &mut f64) -> Status {
        let (want, t) = (fmi2StatusKind_fmi2LastSuccessfulTime, self.last_successful_time);
        self.status("fmi2GetRealStatus", kind, (want, "fmi2LastSuccessfulTime"), value, t)
    }

    /// fmi2GetBooleanStatus: whether the model asked to terminate, the one Boolean status.
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind, value: &mut fmi2Boolean) -> Status {
        let (want, t) = (fmi2StatusKind_fmi2Terminated, self.terminated as fmi2Boolean);
        self.status("fmi2GetBooleanStatus", kind, (want, "fmi2Terminated"), value, t)
    }

    /// `x` into `out` if `kind` is the one kind (`want`, named) the call provides.
    fn status<T>(
        &mut self,
        call: &str,
        kind: fmi2StatusKind,
        (want, name): (fmi2StatusKind, &str),
        out: &mut T,
        x: T,
    ) -> Status {
        if let Err(s) = self.allowed(call, MASK_STATUS) {
            return s;
        }
        if kind == want {
            *out = x;
            OK
        } else {
            self.error(
                call,
                &format!("status kind {kind} is not supported; only {name} ({want}) is"),
            )
        }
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
    // SAFETY: non-null (checked above); FMI 2.0 makes `functions` point to the master's
    // fmi2CallbackFunctions for the call. The struct is plain data, copied by value.
    let functions = unsafe { *functions };
    functions.logger?;
    // SAFETY: FMI 2.0: instanceName is NULL or a NUL-terminated string (c_str's contract).
    let name = unsafe { c_str(instance_name) }.unwrap_or_default();
    let fail = |msg: &str| {
        // SAFETY: `functions.logger` is the master's logger (checked non-null above), which
        // FMI 2.0 allows calling with its componentEnvironment from fmi2Instantiate on.
        unsafe {
            log_raw(
                &functions,
                if name.trim().is_empty() { M::MODEL_NAME } else { &name },
                ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            )
        };
        None
    };
    // FMI 2.0 (2.1.5): non-empty, with at least one character that is not white space.
    if name.trim().is_empty() {
        return fail("instanceName is NULL, empty or only white space");
    }
    if fmu_type != fmi2Type_fmi2CoSimulation {
        return fail(&format!(
            "fmuType = {fmu_type} is not supported: {} is a Co-Simulation FMU \
            (fmi2CoSimulation = 1)",
            M::MODEL_NAME
        ));
    }
    let want = match crate::xml::fmi2::guid::<M>() {
        Ok(g) => g,
        Err(e) => return fail(&e),
    };
    // SAFETY: FMI 2.0: fmuGUID is NULL or a NUL-terminated string (c_str's contract).
    match unsafe { c_str(guid) } {
        None => return fail("fmuGUID is NULL"),
        Some(g) if g != want => {
            return fail(&format!(
                "fmuGUID `{g}` does not match this binary's \
            GUID `{want}` (modelDescription.xml and binary are from different builds)"
            ))
        }
        _ => {}
    }
    // SAFETY: FMI 2.0: fmuResourceLocation is NULL or a NUL-terminated string.
    let resources = unsafe { c_str(resource_location) };
    let logger = Logger::Fmi2(functions.logger, functions.componentEnvironment);
    let inst = match Instance::<M>::new(&name, want, resources, logger, logging_on != 0) {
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
    // SAFETY: this function's contract (FMI 2.0: a component is a value fmi2Instantiate of
    // this library returned and fmi2FreeInstance has not been given): `c` is the pointer of
    // our leaked Box<Instance<M>>, live and aligned. The magic number below catches some
    // violations of that contract (a component of another model, a cleared instance).
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.is_valid() {
        Some(inst)
    } else {
        None
    }
}

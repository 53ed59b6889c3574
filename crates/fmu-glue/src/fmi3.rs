//! What FMI 3.0 adds to the state machine of [`crate::instance`]: instantiation of the
//! Co-Simulation and Scheduled Execution interfaces, the event mode, the input clock of a
//! sampled controller, and the typed get/set of FMI 3.0 mapped onto the table's types.
//!
//! One model, one variable table, one state machine: an FMI 3.0 instance is an
//! [`Instance`] with `fmi3` set. The states map as follows (FMI 3.0, 2.3):
//! - `StepComplete` is the step mode (Co-Simulation) or the clock activation mode
//!   (Scheduled Execution);
//! - `EventMode` is entered only by Co-Simulation instances made with `eventModeUsed`.
//!
//! The input clock `sample_clock` is a fixed periodic clock (FMI 3.0, 2.2.8): its interval
//! is the parameter `sample_time`, which the importer reads with fmi3GetIntervalDecimal.
//! - Scheduled Execution: fmi3ActivateModelPartition runs one update at the activation
//!   time.
//! - Co-Simulation with `eventModeUsed`: fmi3SetClock in the event mode, then
//!   fmi3UpdateDiscreteStates runs the update, and fmi3DoStep only advances time.
//! - Co-Simulation without it: fmi3DoStep ticks the clock itself every `sample_time`, the
//!   FMI 2.0 FMU's substepping (FMI 3.0, 4.4: the FMU handles its events internally).
//!
//! Inputs and outputs are not clocked variables: the standard allows clocked variables to
//! be accessed only while their clock is active, which would shut out Co-Simulation
//! importers without the event mode. The outputs declare their dependency on the clock in
//! `<ModelStructure>` instead.

use crate::instance::{Fmi3, Instance, Interface, State, Status, ERROR, MASK_GET, OK};
use crate::pointers::c_str;
use crate::sink::{log_raw3, Logger};
use crate::sys3::*;
use crate::table::Kind;
use crate::variables::VarType;
use crate::{Model, CLOCK_NAME, CLOCK_VR, TIME_VR};

/// The arguments of fmi3InstantiateCoSimulation / ScheduledExecution after conversion.
pub struct Instantiate {
    pub call: &'static str,
    pub instance_name: fmi3String,
    pub token: fmi3String,
    pub resource_path: fmi3String,
    pub logging_on: bool,
    pub environment: fmi3InstanceEnvironment,
    pub logger: fmi3LogMessageCallback,
    pub interface: Interface,
    pub n_intermediate: usize,
}

/// Everything fmi3Instantiate* checks before an instance exists; None (logged) on failure.
///
/// # Safety
/// The string arguments are NULL or NUL-terminated; `logger`, when set, is the importer's
/// callback, callable with `environment` (FMI 3.0, 2.3.1).
pub unsafe fn instantiate<M: Model>(a: Instantiate) -> Option<Box<Instance<M>>> {
    // SAFETY: instanceName is NULL or NUL-terminated (this function's contract).
    let name = unsafe { c_str(a.instance_name) }.unwrap_or_default();
    let fail = |msg: &str| {
        // SAFETY: the logger is NULL or the importer's, callable with its environment from
        // fmi3Instantiate* on (this function's contract).
        unsafe {
            log_raw3(
                a.logger,
                a.environment,
                ERROR,
                "logStatusError",
                &format!("{}: {msg}", a.call),
            )
        };
        None
    };
    if name.trim().is_empty() {
        return fail("instanceName is NULL, empty or only white space");
    }
    match a.interface {
        Interface::CoSimulation { event_mode_used: true } if !M::CLOCKED => {
            return fail(&format!(
                "eventModeUsed = true, but {} has no event mode (hasEventMode = false)",
                M::MODEL_NAME
            ));
        }
        Interface::ScheduledExecution if !M::CLOCKED => {
            return fail(&format!(
                "{} has no Scheduled Execution interface (it has no clock); use \
                 fmi3InstantiateCoSimulation",
                M::MODEL_NAME
            ));
        }
        _ => {}
    }
    if a.n_intermediate > 0 {
        return fail(&format!(
            "nRequiredIntermediateVariables = {}, but this FMU provides no intermediate \
             update (providesIntermediateUpdate = false)",
            a.n_intermediate
        ));
    }
    let want = match crate::xml::fmi3::token::<M>() {
        Ok(g) => g,
        Err(e) => return fail(&e),
    };
    // SAFETY: instantiationToken is NULL or NUL-terminated (this function's contract).
    match unsafe { c_str(a.token) } {
        None => return fail("instantiationToken is NULL"),
        Some(g) if g != want => {
            return fail(&format!(
                "instantiationToken `{g}` does not match this binary's token `{want}` \
                 (modelDescription.xml and binary are from different builds, or an FMI 2.0 \
                 GUID was passed)"
            ))
        }
        _ => {}
    }
    // SAFETY: resourcePath is NULL or NUL-terminated (this function's contract).
    let resources = unsafe { c_str(a.resource_path) };
    let logger = Logger::Fmi3(a.logger, a.environment);
    let mut inst = match Instance::<M>::new(&name, want, resources, logger, a.logging_on) {
        Ok(i) => i,
        Err(e) => return fail(&e),
    };
    inst.fmi3 = Some(Fmi3 { interface: a.interface, clock_active: false });
    inst.event(&format!("instantiated {} (FMI 3.0, {:?})", M::MODEL_NAME, a.interface));
    Some(Box::new(inst))
}

impl<M: Model> Instance<M> {
    fn interface(&self) -> Option<Interface> {
        self.fmi3.map(|f| f.interface)
    }

    /// Refuse a call the instance's interface does not have.
    fn require(&self, call: &str, ok: bool, what: &str) -> Result<(), Status> {
        if ok {
            Ok(())
        } else {
            Err(self.error(
                call,
                &format!("not available: {what} (this instance is {:?})", self.interface()),
            ))
        }
    }

    /// fmi3EnterInitializationMode: the experiment's times, then the initialization mode.
    pub fn enter_initialization_mode3(
        &mut self,
        call: &str,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let s = self.setup_experiment(
            call,
            tolerance.is_some(),
            tolerance.unwrap_or(0.0),
            start,
            stop.is_some(),
            stop.unwrap_or(0.0),
        );
        if s != OK {
            return s;
        }
        self.enter_initialization_mode(call)
    }

    /// fmi3EnterEventMode (Co-Simulation with `eventModeUsed`, from the step mode).
    pub fn enter_event_mode(&mut self, call: &str) -> Status {
        if let Err(s) =
            self.require(call, self.event_mode_used(), "the event mode needs eventModeUsed = true")
        {
            return s;
        }
        if let Err(s) = self.allowed(call, State::StepComplete as u8) {
            return s;
        }
        self.state = State::EventMode;
        self.trace(|| format!("{call} at t = {}", self.time));
        OK
    }

    /// fmi3EnterStepMode (from the event mode).
    pub fn enter_step_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.allowed(call, State::EventMode as u8) {
            return s;
        }
        if let Some(f) = &mut self.fmi3 {
            f.clock_active = false;
        }
        self.state = State::StepComplete;
        OK
    }

    /// Is `vr` this model's input clock? Otherwise fmi3Error naming the call.
    fn clock_ref(&self, call: &str, vr: u32) -> Result<(), Status> {
        if M::CLOCKED && vr == CLOCK_VR {
            Ok(())
        } else if M::CLOCKED {
            Err(self.error(
                call,
                &format!(
                    "value reference {vr} is not a clock; the only clock is `{CLOCK_NAME}` \
                     (value reference {CLOCK_VR})"
                ),
            ))
        } else {
            Err(self.error(call, &format!("value reference {vr}: this FMU has no clocks")))
        }
    }

    /// fmi3SetClock: activate the input clock in the event mode.
    pub fn set_clock(&mut self, call: &str, vr: &[u32], values: &[bool]) -> Status {
        if let Err(s) = self.require(
            call,
            self.event_mode_used(),
            "fmi3SetClock needs Co-Simulation with eventModeUsed = true (Scheduled Execution \
             activates the clock with fmi3ActivateModelPartition)",
        ) {
            return s;
        }
        if let Err(s) = self.allowed(call, State::EventMode as u8) {
            return s;
        }
        for (r, v) in vr.iter().zip(values) {
            if let Err(s) = self.clock_ref(call, *r) {
                return s;
            }
            if !*v {
                return self.error(
                    call,
                    &format!("`{CLOCK_NAME}` cannot be deactivated (canBeDeactivated = false)"),
                );
            }
        }
        if let (Some(f), false) = (&mut self.fmi3, vr.is_empty()) {
            f.clock_active = true;
        }
        OK
    }

    /// fmi3GetClock: this FMU has input clocks only, which cannot be read. The call
    /// belongs to the event mode, or the clock activation mode of Scheduled Execution.
    pub fn get_clock(&mut self, call: &str, vr: &[u32]) -> Status {
        let mode = match self.interface() {
            Some(Interface::ScheduledExecution) => State::StepComplete,
            _ => State::EventMode,
        };
        if let Err(s) = self.allowed(call, mode as u8) {
            return s;
        }
        match vr.first() {
            None => OK,
            Some(r) => match self.clock_ref(call, *r) {
                Ok(()) => self.error(
                    call,
                    &format!(
                        "`{CLOCK_NAME}` is an input clock; fmi3GetClock reads output clocks, \
                         and this FMU has none"
                    ),
                ),
                Err(s) => s,
            },
        }
    }

    /// One update of the clocked partition at the instance's time.
    fn activate(&mut self, call: &str) -> Status {
        let Some(dt) = self.model.clock_interval() else {
            return self.error(call, "this model has no clock");
        };
        let t = self.time;
        match self.run_model(t, dt) {
            Ok(()) => {
                self.last_successful_time = t;
                OK
            }
            Err(msg) => {
                self.state = State::Error;
                self.error(
                    call,
                    &format!(
                        "clock activation at t = {t} failed: {msg}; the instance is now in the \
                         Error state (reset or restore an FMU state to continue)"
                    ),
                )
            }
        }
    }

    /// fmi3UpdateDiscreteStates: runs the partition when the clock was set. Returns the
    /// status and whether a next time event is defined (never: the importer schedules
    /// the input clock).
    pub fn update_discrete_states(&mut self, call: &str) -> Status {
        if let Err(s) = self.allowed(call, State::EventMode as u8) {
            return s;
        }
        let active = self.fmi3.is_some_and(|f| f.clock_active);
        if let Some(f) = &mut self.fmi3 {
            f.clock_active = false;
        }
        if active {
            self.trace(|| format!("{call}: `{CLOCK_NAME}` active at t = {}", self.time));
            self.activate(call)
        } else {
            OK
        }
    }

    /// fmi3ActivateModelPartition (Scheduled Execution).
    pub fn activate_model_partition(&mut self, call: &str, vr: u32, at: f64) -> Status {
        if let Err(s) = self.require(
            call,
            self.interface() == Some(Interface::ScheduledExecution),
            "fmi3ActivateModelPartition belongs to Scheduled Execution",
        ) {
            return s;
        }
        if let Err(s) = self.allowed(call, State::StepComplete as u8) {
            return s;
        }
        if let Err(s) = self.clock_ref(call, vr) {
            return s;
        }
        let eps = 1e-9 * self.time.abs().max(1.0);
        if !at.is_finite() || at < self.time - eps {
            return self.error(
                call,
                &format!(
                    "activationTime = {at} is not allowed: allowed range [{}, inf) (time does \
                     not go back; restore an FMU state to go back)",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if at > stop + eps {
                return self
                    .error(call, &format!("activationTime = {at} is past stopTime = {stop}"));
            }
        }
        self.time = at;
        self.activate(call)
    }

    /// fmi3GetIntervalDecimal / fmi3GetShiftDecimal of the input clock: interval
    /// `sample_time` (qualifier fmi3IntervalChanged), shift 0.
    pub fn clock_timing(
        &mut self,
        call: &str,
        vr: &[u32],
        out: &mut [f64],
        qualifiers: Option<&mut [fmi3IntervalQualifier]>,
        shift: bool,
    ) -> Status {
        if let Err(s) = self.allowed(call, MASK_GET) {
            return s;
        }
        if let Err(s) = self.ensure_initialized(call) {
            return s;
        }
        for r in vr {
            if let Err(s) = self.clock_ref(call, *r) {
                return s;
            }
        }
        let interval = self.model.clock_interval().unwrap_or(0.0);
        for x in out.iter_mut() {
            *x = if shift { 0.0 } else { interval };
        }
        if let Some(q) = qualifiers {
            for x in q.iter_mut() {
                *x = fmi3IntervalQualifier_fmi3IntervalChanged;
            }
        }
        OK
    }

    /// fmi3DoStep: the FMI 2.0 step, with the clock ticked inside unless the importer
    /// drives it in the event mode.
    pub fn do_step3(&mut self, call: &str, t: f64, h: f64) -> Status {
        if let Err(s) = self.require(
            call,
            matches!(self.interface(), Some(Interface::CoSimulation { .. })),
            "fmi3DoStep belongs to Co-Simulation",
        ) {
            return s;
        }
        let tick = !self.event_mode_used();
        self.do_step(call, t, h, tick)
    }

    /// Refuse `time` and the clock in a typed get/set of table variables; `time` reads.
    fn special(&self, call: &str, vr: u32, want: VarType) -> Result<Option<f64>, Status> {
        if vr == TIME_VR {
            return if want == VarType::Real {
                Ok(Some(self.time))
            } else {
                Err(self.error(call, &format!("value reference {vr} (`time`) is of type Float64")))
            };
        }
        if M::CLOCKED && vr == CLOCK_VR {
            return Err(self.error(
                call,
                &format!(
                    "value reference {vr} (`{CLOCK_NAME}`) is a Clock: use fmi3SetClock, \
                     fmi3ActivateModelPartition or fmi3GetIntervalDecimal"
                ),
            ));
        }
        Ok(None)
    }

    /// fmi3GetFloat64: the table's Reals and `time`.
    pub fn get_float64(&mut self, call: &str, vr: &[u32], out: &mut [f64]) -> Status {
        for (k, r) in vr.iter().enumerate() {
            match self.special(call, *r, VarType::Real) {
                Ok(Some(t)) => out[k] = t,
                Ok(None) => {
                    let s = self.get_real(call, std::slice::from_ref(r), &mut out[k..=k]);
                    if s != OK {
                        return s;
                    }
                }
                Err(s) => return s,
            }
        }
        OK
    }

    /// fmi3SetFloat64: `time` is independent and cannot be set.
    pub fn set_float64(&mut self, call: &str, vr: &[u32], values: &[f64]) -> Status {
        for r in vr {
            match self.special(call, *r, VarType::Real) {
                Ok(Some(_)) => {
                    return self.error(
                        call,
                        &format!(
                            "value reference {r} (`time`) is the independent variable and \
                             cannot be set"
                        ),
                    )
                }
                Ok(None) => {}
                Err(s) => return s,
            }
        }
        self.set_real(call, vr, values)
    }

    /// FMI 3.0 has no shared integer call family: Int32 serves Integer variables,
    /// Int64 serves enumerations (FMI 3.0, 2.4.7.5). Refuse the other kind up front.
    fn check_int_kind(&self, call: &str, vr: &[u32], enums: bool) -> Result<(), Status> {
        for r in vr {
            self.special(call, *r, VarType::Integer)?;
            if let Some(v) = self.vars.get(*r as usize) {
                let is_enum = matches!(v.kind, Kind::Enumeration { .. });
                let is_int = matches!(v.kind, Kind::Integer { .. });
                if (enums && is_int) || (!enums && is_enum) {
                    return Err(self.error(
                        call,
                        &format!(
                            "value reference {r} (`{}`) is of type {}, not {}",
                            v.name,
                            if is_enum {
                                "Enumeration (use fmi3GetInt64/fmi3SetInt64)"
                            } else {
                                "Int32"
                            },
                            if enums { "Enumeration" } else { "Int32" }
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    pub fn get_int32(&mut self, call: &str, vr: &[u32], out: &mut [i32]) -> Status {
        if let Err(s) = self.check_int_kind(call, vr, false) {
            return s;
        }
        self.get_integer(call, vr, out)
    }

    pub fn set_int32(&mut self, call: &str, vr: &[u32], values: &[i32]) -> Status {
        if let Err(s) = self.check_int_kind(call, vr, false) {
            return s;
        }
        self.set_integer(call, vr, values)
    }

    /// fmi3GetInt64: enumerations.
    pub fn get_int64(&mut self, call: &str, vr: &[u32], out: &mut [i64]) -> Status {
        if let Err(s) = self.check_int_kind(call, vr, true) {
            return s;
        }
        let mut v = vec![0i32; vr.len()];
        let s = self.get_integer(call, vr, &mut v);
        for (o, x) in out.iter_mut().zip(&v) {
            *o = i64::from(*x);
        }
        s
    }

    /// fmi3SetInt64: enumerations; a value outside i32 is refused before anything changes.
    pub fn set_int64(&mut self, call: &str, vr: &[u32], values: &[i64]) -> Status {
        if let Err(s) = self.check_int_kind(call, vr, true) {
            return s;
        }
        let mut v = Vec::with_capacity(values.len());
        for (r, x) in vr.iter().zip(values) {
            match i32::try_from(*x) {
                Ok(x) => v.push(x),
                Err(_) => {
                    return self.error(
                        call,
                        &format!("value reference {r} = {x} is not an item of its enumeration"),
                    )
                }
            }
        }
        self.set_integer(call, vr, &v)
    }

    pub fn get_boolean3(&mut self, call: &str, vr: &[u32], out: &mut [bool]) -> Status {
        for r in vr {
            if let Err(s) = self.special(call, *r, VarType::Boolean) {
                return s;
            }
        }
        let mut v = vec![0; vr.len()];
        let s = self.get_boolean(call, vr, &mut v);
        for (o, x) in out.iter_mut().zip(&v) {
            *o = *x != 0;
        }
        s
    }

    pub fn set_boolean3(&mut self, call: &str, vr: &[u32], values: &[bool]) -> Status {
        for r in vr {
            if let Err(s) = self.special(call, *r, VarType::Boolean) {
                return s;
            }
        }
        let v: Vec<i32> = values.iter().map(|b| i32::from(*b)).collect();
        self.set_boolean(call, vr, &v)
    }
}

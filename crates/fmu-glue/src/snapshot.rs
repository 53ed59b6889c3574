//! FMU states (fmi2Get/Set/Free/Serialize/DeSerializeFMUstate): what a snapshot holds, how
//! it is restored, and which handles an instance owns.
//!
//! A handle is the address of a `Box<Snapshot>` the instance keeps in `snapshots`. The
//! glue never dereferences a handle: it looks the address up in the instance's own list, so
//! a NULL, freed, foreign or made-up handle is refused with a message, never read. A state
//! moves to another instance the standard's way: serialize it here, deserialize it there.
//! fmi2FreeInstance frees the states that are left (the list is dropped with the instance).

use crate::instance::{Instance, State, Status, MASK_FMU_STATE, OK};
pub use crate::state::Snapshot;
use crate::state::{self, StateReader, StateWriter};
use crate::sys::fmi2FMUstate;
use crate::table::{range_text, Causality, Kind};
use crate::Model;

const CLOCK_BIT: u8 = 0x80;

const NOT_OWNED: &str = "is NULL, was freed, or is not a state of this instance (a state of \
another instance moves here through fmi2SerializeFMUstate and fmi2DeSerializeFMUstate)";

impl<M: Model> Instance<M> {
    /// Position in `snapshots` of the state behind `handle`, if this instance made it and
    /// has not freed it. Compares addresses only: the handle is never dereferenced.
    fn owned(&self, handle: fmi2FMUstate) -> Option<usize> {
        let p = handle as *const Snapshot;
        self.snapshots.iter().position(|b| std::ptr::eq(&**b, p))
    }

    /// The bytes of an owned state, or fmi2Error naming the call.
    pub fn snapshot(&self, call: &str, handle: fmi2FMUstate) -> Result<&[u8], Status> {
        match self.owned(handle) {
            Some(k) => Ok(&self.snapshots[k].bytes),
            None => Err(self.error(call, &format!("FMUstate {NOT_OWNED}"))),
        }
    }

    /// Store `bytes` in the state behind `*handle` if this instance owns it (the standard's
    /// reuse of a handle), else in a new state whose handle is written to `*handle`.
    fn store(&mut self, handle: &mut fmi2FMUstate, bytes: Vec<u8>) {
        match self.owned(*handle) {
            Some(k) => self.snapshots[k].bytes = bytes,
            None => {
                let b = Box::new(Snapshot { bytes });
                *handle = &*b as *const Snapshot as fmi2FMUstate;
                self.snapshots.push(b);
            }
        }
    }

    /// fmi2GetFMUstate.
    pub fn get_fmu_state(&mut self, call: &str, handle: &mut fmi2FMUstate) -> Status {
        if let Err(s) = self.allowed(call, MASK_FMU_STATE) {
            return s;
        }
        let bytes = self.snapshot_bytes();
        self.store(handle, bytes);
        self.event(&format!("FMU state saved at t = {}", self.time));
        OK
    }

    /// fmi2SetFMUstate.
    pub fn set_fmu_state(&mut self, call: &str, handle: fmi2FMUstate) -> Status {
        if let Err(s) = self.allowed(call, MASK_FMU_STATE) {
            return s;
        }
        let bytes = match self.snapshot(call, handle) {
            Ok(b) => b.to_vec(),
            Err(s) => return s,
        };
        match self.restore(&bytes) {
            Ok(()) => {
                self.event(&format!("FMU state restored at t = {}", self.time));
                OK
            }
            Err(m) => self.error(call, &m),
        }
    }

    /// fmi2FreeFMUstate: `*handle == NULL` is a no-op (the standard's second free through a
    /// handle the first free set to NULL).
    pub fn free_fmu_state(&mut self, call: &str, handle: &mut fmi2FMUstate) -> Status {
        if handle.is_null() {
            return OK;
        }
        let Some(k) = self.owned(*handle) else {
            return self.error(
                call,
                &format!(
                    "FMUstate {NOT_OWNED}; it was not freed (free it with the instance that \
                    made it, or fmi2FreeInstance of that instance)"
                ),
            );
        };
        drop(self.snapshots.swap_remove(k));
        *handle = std::ptr::null_mut();
        OK
    }

    /// fmi2SerializeFMUstate / fmi3SerializeFMUState: the state behind `handle` into the
    /// start of `out` (the importer's buffer of `size` bytes, None for NULL). A buffer smaller
    /// than the state is refused, naming `size_call`, the call that tells the size.
    pub fn serialize_into(
        &self,
        call: &str,
        size_call: &str,
        handle: fmi2FMUstate,
        size: usize,
        out: Option<&mut [u8]>,
    ) -> Status {
        let bytes = match self.snapshot(call, handle) {
            Ok(b) => b,
            Err(s) => return s,
        };
        if size < bytes.len() {
            return self.error(
                call,
                &format!(
                    "buffer of {size} bytes is smaller than the state ({} bytes, see \
                     {size_call})",
                    bytes.len()
                ),
            );
        }
        match out {
            Some(dst) => {
                dst[..bytes.len()].copy_from_slice(bytes);
                OK
            }
            None => self.error(call, "serializedState buffer is NULL"),
        }
    }

    /// fmi2DeSerializeFMUstate: checked (seal, GUID, version) before a state is made.
    pub fn deserialize_fmu_state(
        &mut self,
        call: &str,
        bytes: &[u8],
        handle: &mut fmi2FMUstate,
    ) -> Status {
        if let Err(m) = state::open(&self.guid, bytes) {
            return self.error(call, &m);
        }
        self.store(handle, bytes.to_vec());
        OK
    }

    /// The payload: glue fields, every settable variable's value, and the model state.
    pub fn snapshot_bytes(&self) -> Vec<u8> {
        let mut w = StateWriter::new();
        // The top bit carries an FMI 3.0 input clock set in the event mode (never set in
        // FMI 2.0, whose states keep their bytes).
        let clock = self.fmi3.is_some_and(|f| f.clock_active);
        w.u8(self.state as u8 | if clock { CLOCK_BIT } else { 0 });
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
        let code = r.u8()?;
        let clock = code & CLOCK_BIT != 0;
        let st = State::from_u8(code & !CLOCK_BIT)
            .ok_or_else(|| format!("FMU state corrupt: state code {code}"))?;
        if (clock && self.fmi3.is_none()) || (st == State::EventMode && !self.event_mode_used()) {
            return Err(format!(
                "FMU state corrupt: state code {code} is not a state of this interface"
            ));
        }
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
            return Err(format!(
                "FMU state corrupt: non-finite time (start {start_time}, time \
                {time}, last successful {last}, stop {stop})"
            ));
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
                            return Err(format!(
                                "FMU state corrupt: parameter `{}` = {x} is outside \
                                its allowed range {}",
                                v.name,
                                range_text(r)
                            ));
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
        if let Some(f) = &mut self.fmi3 {
            f.clock_active = clock;
        }
        self.start_time = start_time;
        self.stop_time = if stop_defined { Some(stop) } else { None };
        self.time = time;
        self.last_successful_time = last;
        self.terminated = terminated;
        self.dirty = dirty;
        Ok(())
    }
}

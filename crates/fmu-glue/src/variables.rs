//! fmi2Get*/fmi2Set*: value references checked against the table (type, causality,
//! variability, range) before anything is read or written; a refused call changes nothing.

use crate::instance::{Instance, State, Status, ERROR, MASK_GET, OK};
use crate::sys::*;
use crate::table::{range_text, Causality, Kind, Var, Variability};
use crate::Model;

/// The FMI 2.0 type of a variable, as the call families see it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    Enumeration,
    String,
}

impl VarType {
    /// The element name in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::Enumeration => "Enumeration",
            VarType::String => "String",
        }
    }

    /// May a variable of type `self` be accessed by the call family for `want`?
    /// fmi2GetInteger/fmi2SetInteger also serve enumerations (FMI 2.0, 2.1.7).
    pub fn accessed_by(self, want: VarType) -> bool {
        self == want || (want == VarType::Integer && self == VarType::Enumeration)
    }
}

impl<M> Var<M> {
    /// This variable's FMI type.
    pub fn var_type(&self) -> VarType {
        match self.kind {
            Kind::Real { .. } => VarType::Real,
            Kind::Integer { .. } => VarType::Integer,
            Kind::Boolean { .. } => VarType::Boolean,
            Kind::Enumeration { .. } => VarType::Enumeration,
        }
    }
}

impl<M: Model> Instance<M> {
    pub(crate) fn var(
        &self,
        call: &str,
        vr: fmi2ValueReference,
        want: VarType,
    ) -> Result<&Var<M>, Status> {
        match self.vars.get(vr as usize) {
            None => Err(self.error(
                call,
                &format!(
                    "unknown value reference {vr} (this FMU has value references 0..{})",
                    self.vars.len().saturating_sub(1)
                ),
            )),
            Some(v) => {
                let t = v.var_type();
                if t.accessed_by(want) {
                    Ok(v)
                } else {
                    Err(self.error(
                        call,
                        &format!(
                            "value reference {vr} (`{}`) is of type {}, not {}",
                            v.name,
                            t.name(),
                            want.name()
                        ),
                    ))
                }
            }
        }
    }

    /// The variable behind `vr` if it is of type `want` and may be written now.
    pub(crate) fn settable(&self, call: &str, vr: u32, want: VarType) -> Result<&Var<M>, Status> {
        let v = self.var(call, vr, want)?;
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
        // After initialisation (the step mode, and FMI 3.0's event mode) only tunable
        // parameters may change: a fixed one would mark the model for re-initialisation.
        if matches!(self.state, State::StepComplete | State::EventMode)
            && v.causality == Causality::Parameter
            && v.variability != Variability::Tunable
        {
            return Err(self.error(
                call,
                &format!(
                    "parameter `{}` (value reference {vr}) has \
                variability {}; set it before ExitInitializationMode",
                    v.name,
                    v.variability.as_str()
                ),
            ));
        }
        Ok(v)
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

    pub fn get_real(&mut self, call: &str, vr: &[u32], out: &mut [f64]) -> Status {
        for (i, r) in vr.iter().enumerate() {
            match self.var(call, *r, VarType::Real) {
                Ok(Var { kind: Kind::Real { get, .. }, .. }) => out[i] = get(&self.model),
                Ok(_) => return ERROR,
                Err(s) => return s,
            }
        }
        OK
    }

    pub fn get_integer(&mut self, call: &str, vr: &[u32], out: &mut [i32]) -> Status {
        for (i, r) in vr.iter().enumerate() {
            match self.var(call, *r, VarType::Integer) {
                Ok(Var {
                    kind: Kind::Integer { get, .. } | Kind::Enumeration { get, .. }, ..
                }) => out[i] = get(&self.model),
                Ok(_) => return ERROR,
                Err(s) => return s,
            }
        }
        OK
    }

    pub fn get_boolean(&mut self, call: &str, vr: &[u32], out: &mut [fmi2Boolean]) -> Status {
        for (i, r) in vr.iter().enumerate() {
            match self.var(call, *r, VarType::Boolean) {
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
    pub fn set_real(&mut self, call: &str, vr: &[u32], values: &[f64]) -> Status {
        for (r, v) in vr.iter().zip(values) {
            let var = match self.settable(call, *r, VarType::Real) {
                Ok(x) => x,
                Err(s) => return s,
            };
            if !v.is_finite() {
                let allowed = match &var.kind {
                    Kind::Real { range: Some(range), .. } => {
                        format!(" (allowed range {})", range_text(range))
                    }
                    _ => String::new(),
                };
                return self.error(
                    call,
                    &format!(
                        "`{}` (value reference {r}) = {v} is not \
                    finite{allowed}; value rejected, previous value kept",
                        var.name
                    ),
                );
            }
            if let Kind::Real { range: Some(range), .. } = &var.kind {
                if !range.contains(*v) {
                    return self.error(
                        call,
                        &format!(
                            "parameter `{}` (value reference {r}) = {v} \
                        is not allowed: allowed range {}; value rejected",
                            var.name,
                            range_text(range)
                        ),
                    );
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

    pub fn set_integer(&mut self, call: &str, vr: &[u32], values: &[i32]) -> Status {
        for (r, v) in vr.iter().zip(values) {
            let var = match self.settable(call, *r, VarType::Integer) {
                Ok(x) => x,
                Err(s) => return s,
            };
            match &var.kind {
                Kind::Integer { min, max, .. } if !(*min..=*max).contains(v) => {
                    return self.error(
                        call,
                        &format!(
                            "parameter `{}` (value reference {r}) = {v} \
                        is not allowed: allowed range [{min}, {max}]; value rejected",
                            var.name
                        ),
                    );
                }
                Kind::Enumeration { ty, .. } if !ty.contains(*v) => {
                    let items: Vec<String> = ty
                        .items
                        .iter()
                        .enumerate()
                        .map(|(i, (n, _))| format!("{}={n}", i + 1))
                        .collect();
                    return self.error(
                        call,
                        &format!(
                            "parameter `{}` (value reference {r}) = {v} \
                        is not an item of {}: allowed {}; value rejected",
                            var.name,
                            ty.name,
                            items.join(", ")
                        ),
                    );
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

    pub fn set_boolean(&mut self, call: &str, vr: &[u32], values: &[fmi2Boolean]) -> Status {
        if let Some(Err(s)) =
            vr.iter().map(|r| self.settable(call, *r, VarType::Boolean)).find(|x| x.is_err())
        {
            return s;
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

    /// fmi2GetString: this FMU has no String variables, so nothing is written and any
    /// value reference is refused as of the wrong type.
    pub fn get_string(&mut self, call: &str, vr: &[u32], _out: &mut [fmi2String]) -> Status {
        match vr.first() {
            None => OK,
            Some(r) => self.var(call, *r, VarType::String).map_or_else(|s| s, |_| OK),
        }
    }

    /// fmi2SetString: every value reference is refused, so no string is read.
    pub fn set_string(&mut self, call: &str, vr: &[u32], _values: &[fmi2String]) -> Status {
        match vr.first() {
            None => OK,
            Some(r) => self.error(
                call,
                &format!("unknown value reference {r}: this FMU has no String variables"),
            ),
        }
    }
}

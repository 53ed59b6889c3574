//! # fmu-glue
//!
//! One generic FMI 2.0 Co-Simulation glue, written once and shared by every FMU of the
//! project (the role `fmi2Functions.c` plays in the Reference FMUs). A model is a small
//! [`Model`]: a variable table ([`Var`]), `initialize`, `do_step` and state (de)serialisation.
//! The glue owns everything else:
//!
//! - the FMI 2.0 CS state machine with allowed-state masks ([`instance`]), get/set
//!   ([`variables`]) and the C argument conversions ([`pointers`]);
//! - argument checks (null pointers, `nvr`, unknown or wrongly typed value references,
//!   non-finite and out-of-range values, illegal call sequences), each refused with
//!   `fmi2Error` and a logged message naming the call and the variable;
//! - the logger ([`logging`]; categories `logEvents`, `logCalls`, `logStatusWarning`,
//!   `logStatusError`,
//!   `logStatusFatal`, `logAll`) with `componentEnvironment` passed on every call;
//! - FMU state get/set/free/serialize/deserialize in a versioned, checksummed format
//!   ([`state`]); handles checked against the instance's own list, never dereferenced
//!   ([`snapshot`]);
//! - `catch_unwind` around every export ([`export_fmi2!`]): a panic never crosses the C ABI;
//! - the exports as tables, one row per function and one macro arm per function shape, each
//!   export bound to fmi-sys's type of that function, so a wrong signature does not compile
//!   ([`boundary`]); status codes and log categories in the leaf module [`codes`];
//! - the `modelDescription.xml` and `documentation/index.html` text, generated from the same
//!   table the binary uses ([`xml`]).
//!
//! There is no global mutable state: every instance owns its model, table and settings.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod boundary;
pub mod codes;
pub mod error;
pub mod export;
pub mod export3;
pub mod fmi3;
pub mod instance;
pub mod logging;
pub mod pointers;
pub mod sink;
pub mod snapshot;
pub mod state;
pub mod table;
pub mod variables;
pub mod xml;
pub mod xml3;

pub use error::ModelError;
pub use fmi_sys::fmi2 as sys;
pub use fmi_sys::fmi3 as sys3;
pub use ftc_core::Range;
pub use state::{StateReader, StateWriter};
pub use table::{params_from, Causality, EnumType, Initial, Kind, Var, Variability};
pub use variables::VarType;

/// FMI 3.0 value reference of the independent variable `time` (FMI 3.0 requires one; FMI 2.0
/// has none). Outside the table's range, so table value references are the same in both.
pub const TIME_VR: u32 = 1_000_000;
/// FMI 3.0 value reference of a clocked model's input clock `sample_clock`.
pub const CLOCK_VR: u32 = 1_000_001;
/// The input clock's name.
pub const CLOCK_NAME: &str = "sample_clock";

/// Tool name written into `generationTool`.
pub const GENERATION_TOOL: &str = concat!("quad-ftc fmu-glue ", env!("CARGO_PKG_VERSION"));

/// The paper every FMU implements (cited in descriptions and documentation).
pub const PAPER: &str = "S. Yang, Z. Zou, Y. Li, H. Shi, Q. Fu: Adaptive Fault-Tolerant Tracking \
Control of Quadrotor UAVs against Uncertainties of Inertial Matrices and State Constraints. \
Drones 2023, 7, 107 (doi:10.3390/drones7020107)";

/// What the glue needs from one FMU model.
///
/// Variable values live in the model (read and written through the accessors of its
/// [`Var`] table); the core objects are (re)built by [`Model::initialize`].
pub trait Model: Sized + 'static {
    /// `modelIdentifier` and `modelName` (also the shared library's file stem).
    const MODEL_NAME: &'static str;
    /// One-line description for modelDescription.xml.
    const DESCRIPTION: &'static str;
    /// A model with every parameter at the core's default (the start values). Fails only
    /// if the core rejects its own defaults.
    fn new() -> Result<Self, String>;
    /// The variable table. Value references are the positions in this list.
    fn variables() -> Vec<Var<Self>>;
    /// Validate the parameters and rebuild the core objects in their initial state at
    /// `start_time`. Inputs are kept. A [`ModelError::Param`] names the core parameter; the
    /// glue adds the FMU variable(s) whose `core_name` it is.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;
    /// Advance from `t` to `t + h` (h > 0, finite; `t` is the checked communication point).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError>;
    /// Write the dynamic core state (everything not in the variable table): the core's
    /// `save_state` with a [`StateWriter`] as its visitor.
    fn save_state(&self, w: &mut StateWriter);
    /// Read what [`Model::save_state`] wrote, after `initialize` with the same parameters
    /// (the core's `load_state` with a [`StateReader`]).
    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String>;
    /// The period of the model's input clock: `Some(sample_time)` for a sampled controller,
    /// which then gets a Scheduled Execution interface and a periodic clock in FMI 3.0.
    /// `do_step(t, sample_time)` is one update of that partition.
    fn clock_interval(&self) -> Option<f64> {
        None
    }
    /// Whether the model has an input clock (a constant of the type, unlike the interval).
    const CLOCKED: bool = false;
    /// An HTML fragment for documentation/index.html (sample time, substepping, notes).
    fn documentation() -> String {
        String::new()
    }
}

/// Controller substepping: a communication step `h` is split into
/// `n = max(1, ceil(h / sample_time − 1e-9))` equal updates of `h / n` with the inputs
/// held. `h == sample_time` gives one update of exactly `h`.
pub fn substeps(h: f64, sample_time: f64) -> Result<(usize, f64), String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("communication step h = {h} is not allowed: allowed range (0, inf)"));
    }
    if !(sample_time.is_finite() && sample_time > 0.0) {
        return Err(format!("sample_time = {sample_time} is not allowed: allowed range (0, inf)"));
    }
    let ratio = h / sample_time;
    let n = if ratio <= 1.0 { 1.0 } else { (ratio - 1e-9).ceil().max(1.0) };
    if n > 1e6 {
        return Err(format!(
            "communication step h = {h} needs {n} controller updates of sample_time = \
             {sample_time}; at most 1e6 are allowed"
        ));
    }
    let n = n as usize;
    Ok((n, if n == 1 { h } else { h / n as f64 }))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn substeps_split_and_exact_single_update() {
        assert_eq!(substeps(0.001, 0.001).unwrap(), (1, 0.001));
        assert_eq!(substeps(0.0005, 0.001).unwrap(), (1, 0.0005));
        let (n, dt) = substeps(0.01, 0.001).unwrap();
        assert_eq!(n, 10);
        assert!((dt - 0.001).abs() < 1e-18);
        assert_eq!(substeps(0.0015, 0.001).unwrap().0, 2);
        assert!(substeps(0.0, 0.001).is_err());
        assert!(substeps(f64::NAN, 0.001).is_err());
        assert!(substeps(1e3, 1e-6).is_err());
    }
}

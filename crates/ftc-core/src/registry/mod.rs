//! The parameter registry: for every parameter of every parameter struct, its name, paper
//! symbol, equation, unit, allowed range and a typed accessor. Static tables, no allocation.
//!
//! Everything that needs a parameter's metadata reads it here: each struct's `validate()`
//! (a walk over its table, [`check_table`], plus the few cross-field checks), the FMU
//! variable tables and their modelDescription.xml, `docs/fmu.md`, the browser sliders
//! (exported by `ftc-wasm`) and the scenario-file errors. A range is written nowhere else.
//!
//! Tables: [`FTC`] ([`crate::FtcParams`], RBF layers included), [`SMC_NDO`]
//! ([`crate::SmcNdoParams`]), [`PID`] ([`crate::PidParams`]), [`PLANT`]
//! ([`crate::PlantParams`], disturbance included),
//! [`signal`] (the fields of a reference [`crate::Signal`]) and `SCENARIO` (feature `std`).
//!
//! # Adding a parameter
//! One entry in the struct's table, in the position its FMU variable should take (the
//! table order, element by element, is the FMU's value-reference order, so append rather
//! than insert; the one exception is [`FTC_INTERLEAVED`], two pairs of entries whose
//! elements alternate node by node):
//!
//! ```text
//! vector!(moment_limit, 3, flat!("moment_limit", "x", "y", "z"), "u_max", "(9)", "N.m",
//!     Range::left_open(0.0, 1e4), "Saturation limit u_max,{n} of eq. (9)."),
//! ```
//!
//! `scalar!` for an `f64`, `vector!` for an `[f64; N]` (element names `name[i]` are
//! generated), `flag!` for a `bool`, `choice!` for an enum, `count!` for a `u32`. The
//! description is the FMU's, `{n}` standing for the element number 1…N. Validation, the
//! FMU variable, the documentation and the wasm export follow from the entry.

use crate::error::{ParamError, Range};

mod ftc;
#[cfg(feature = "std")]
mod json;
mod pid;
mod plant;
pub mod ports;
#[cfg(feature = "std")]
mod scenario;
pub mod signal;
mod smc_ndo;

pub use ftc::{FTC, FTC_INTERLEAVED, PENALTY};
#[cfg(feature = "std")]
pub use json::to_json;
pub use pid::{PID, PID_SAMPLE_TIME};
pub use plant::{ECCENTRIC, PLANT};
#[cfg(feature = "std")]
pub use scenario::SCENARIO;
pub use smc_ndo::{SMC_NDO, SMC_SAMPLE_TIME};

/// A slider's span and step in the browser demo (a subset of the allowed range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning {
    /// Short key of the slider in the page URL (`#k1=…`).
    pub key: &'static str,
    /// Label next to the symbol.
    pub label: &'static str,
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

/// The items of an enum parameter ([`Access::Choice`]); the FMU's Enumeration type.
#[derive(Debug, PartialEq, Eq)]
pub struct Choices {
    /// Type name (FMI `SimpleType`).
    pub name: &'static str,
    pub description: &'static str,
    /// (scenario-file spelling, description), in order; FMI item values are 1, 2, ….
    pub items: &'static [(&'static str, &'static str)],
}

impl Choices {
    /// Whether `v` is an FMI item value (1-based).
    pub fn contains(&self, v: i32) -> bool {
        v >= 1 && (v as usize) <= self.items.len()
    }
}

/// What a parameter is, without an accessor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// Field path as in the scenario file (`k1`, `disturbance.amplitude`).
    pub name: &'static str,
    /// One name per element: `k1[0]`, `k1[1]`, `k1[2]`, or `[name]` for a scalar. The
    /// [`ParamError`] of an element carries this name.
    pub elements: &'static [&'static str],
    /// One flat name per element: the FMU variable (`k1_x`).
    pub flat: &'static [&'static str],
    /// The paper's symbol (Unicode).
    pub symbol: &'static str,
    /// The defining equation, e.g. `(28)`; empty when the paper has none.
    pub equation: &'static str,
    /// Unit (FMI spelling: `N.m`, `kg.m2`, `1/s`); empty for dimensionless.
    pub unit: &'static str,
    /// One sentence; `{n}` stands for the element number 1…N.
    pub description: &'static str,
    /// Allowed values (numbers only; ignored for flags and choices).
    pub range: Range,
    /// The demo's slider, if the parameter has one.
    pub tuning: Option<Tuning>,
    /// Whether the default value is the paper's, and where it says so.
    pub origin: Origin,
}

/// Whose a value is: printed in the paper, or chosen by us.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    Paper,
    Ours,
}

/// The source of an entry and its citation: for [`Source::Paper`] the section or equation
/// (`Section 6`, `Eq. (43)`, `Lemma 1`), for [`Source::Ours`] why the paper does not fix it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Origin {
    pub source: Source,
    pub cite: &'static str,
}

impl Source {
    /// `paper` or `ours` (the JSON and report spelling).
    pub fn as_str(self) -> &'static str {
        match self {
            Source::Paper => "paper",
            Source::Ours => "ours",
        }
    }
}

/// A value the paper gives at `cite`.
pub const fn paper(cite: &'static str) -> Origin {
    Origin { source: Source::Paper, cite }
}

/// A value of ours; `why` says what the paper leaves open.
pub const fn ours(why: &'static str) -> Origin {
    Origin { source: Source::Ours, cite: why }
}

/// How a parameter is read and written.
pub enum Access<P: 'static> {
    /// `f64` elements, by element index.
    Real { get: fn(&P, usize) -> f64, set: fn(&mut P, usize, f64) },
    /// A whole number.
    Count { get: fn(&P) -> u32, set: fn(&mut P, u32) },
    /// A switch.
    Flag { get: fn(&P) -> bool, set: fn(&mut P, bool) },
    /// One of `ty.items`, by index (0-based).
    Choice { ty: &'static Choices, get: fn(&P) -> usize, set: fn(&mut P, usize) },
}

/// A registry entry: the parameter and its accessor on `P`.
pub struct Param<P: 'static> {
    pub spec: Spec,
    pub access: Access<P>,
}

impl<P> Param<P> {
    /// Number of elements (1 for scalars, flags and choices).
    pub fn len(&self) -> usize {
        self.spec.elements.len()
    }
    pub fn is_empty(&self) -> bool {
        self.spec.elements.is_empty()
    }

    /// Check every element against the range. Flags and choices always pass.
    pub fn check(&self, p: &P) -> Result<(), ParamError> {
        let s = &self.spec;
        match self.access {
            Access::Real { get, .. } => {
                for (i, name) in s.elements.iter().enumerate() {
                    s.check_value(name, get(p, i))?;
                }
                Ok(())
            }
            Access::Count { get, .. } => s.check_value(s.elements[0], get(p) as f64),
            Access::Flag { .. } | Access::Choice { .. } => Ok(()),
        }
    }
}

impl Spec {
    /// `value` against the range; the error carries `name`.
    pub fn check_value(&self, name: &'static str, value: f64) -> Result<(), ParamError> {
        if self.range.contains(value) {
            Ok(())
        } else {
            Err(ParamError { name, value, allowed: self.range, reason: "" })
        }
    }

    /// The element name's index, if `element` is one of this parameter's.
    pub fn element_index(&self, element: &str) -> Option<usize> {
        self.elements.iter().position(|e| *e == element)
    }
}

/// Validate `p` against every entry of `table`, in table order; the first failure is
/// returned (name, value, allowed range).
pub fn check_table<P>(table: &[Param<P>], p: &P) -> Result<(), ParamError> {
    table.iter().try_for_each(|e| e.check(p))
}

/// The entry of `table` named `name` (a field path such as `kb` or `disturbance.phase`).
pub fn find<'a, P>(table: &'a [Param<P>], name: &str) -> Option<&'a Param<P>> {
    table.iter().find(|e| e.spec.name == name)
}

/// The entry and element index whose element name is `element` (`kb[1]`).
pub fn find_element<'a, P>(table: &'a [Param<P>], element: &str) -> Option<(&'a Param<P>, usize)> {
    table.iter().find_map(|e| e.spec.element_index(element).map(|i| (e, i)))
}

/// Element names `path[0]` … of an `[f64; N]` field, generated at compile time.
macro_rules! elements {
    (($($f:ident).+), 3) => {
        &[
            concat!(registry_path!($($f).+), "[0]"),
            concat!(registry_path!($($f).+), "[1]"),
            concat!(registry_path!($($f).+), "[2]"),
        ]
    };
    (($($f:ident).+), 4) => {
        &[
            concat!(registry_path!($($f).+), "[0]"),
            concat!(registry_path!($($f).+), "[1]"),
            concat!(registry_path!($($f).+), "[2]"),
            concat!(registry_path!($($f).+), "[3]"),
        ]
    };
    (($($f:ident).+), 7) => {
        &[
            concat!(registry_path!($($f).+), "[0]"),
            concat!(registry_path!($($f).+), "[1]"),
            concat!(registry_path!($($f).+), "[2]"),
            concat!(registry_path!($($f).+), "[3]"),
            concat!(registry_path!($($f).+), "[4]"),
            concat!(registry_path!($($f).+), "[5]"),
            concat!(registry_path!($($f).+), "[6]"),
        ]
    };
}

/// Flat names `base_suffix` per element (`flat!("k1", "x", "y", "z")`), or `base`.
macro_rules! flat {
    ($base:literal) => { &[$base] };
    ($base:literal, $($s:literal),+) => { &[$(concat!($base, "_", $s)),+] };
}

/// The [`Spec`] of an entry; every entry macro below fills it the same way.
macro_rules! spec {
    ($name:expr, $elements:expr, $flat:expr, $sym:expr, $eq:expr, $unit:expr, $range:expr,
     $origin:expr, $desc:expr, $tuning:expr) => {
        $crate::registry::Spec {
            name: $name,
            elements: $elements,
            flat: $flat,
            symbol: $sym,
            equation: $eq,
            unit: $unit,
            description: $desc,
            range: $range,
            tuning: $tuning,
            origin: $origin,
        }
    };
}

/// An `[f64; N]` field (path `a.b`) with its metadata.
macro_rules! vector {
    ($($f:ident).+, $n:tt, $flat:expr, $sym:literal, $eq:literal, $unit:literal, $range:expr,
     $origin:expr, $desc:literal $(, $tuning:expr)?) => {
        $crate::registry::Param {
            spec: spec!(registry_path!($($f).+), elements!(($($f).+), $n), $flat, $sym, $eq,
                $unit, $range, $origin, $desc, tuning_opt!($($tuning)?)),
            access: $crate::registry::Access::Real {
                get: |p, i| p.$($f).+[i],
                set: |p, i, v| p.$($f).+[i] = v,
            },
        }
    };
}

/// An `f64` field with its metadata.
macro_rules! scalar {
    ($($f:ident).+, $flat:expr, $sym:literal, $eq:literal, $unit:literal, $range:expr,
     $origin:expr, $desc:literal $(, $tuning:expr)?) => {
        $crate::registry::Param {
            spec: spec!(registry_path!($($f).+), &[registry_path!($($f).+)], $flat, $sym, $eq,
                $unit, $range, $origin, $desc, tuning_opt!($($tuning)?)),
            access: $crate::registry::Access::Real {
                get: |p, _| p.$($f).+,
                set: |p, _, v| p.$($f).+ = v,
            },
        }
    };
}

/// A one-element entry that is not a real number: `$access` is its [`Access`].
macro_rules! single {
    ($($f:ident).+, $flat:expr, $sym:literal, $eq:literal, $range:expr, $origin:expr,
     $desc:literal, $access:expr) => {
        $crate::registry::Param {
            spec: spec!(registry_path!($($f).+), &[registry_path!($($f).+)], $flat, $sym, $eq,
                "", $range, $origin, $desc, None),
            access: $access,
        }
    };
}

/// A `u32` field with its metadata.
macro_rules! count {
    ($($f:ident).+, $flat:expr, $sym:literal, $eq:literal, $range:expr, $origin:expr,
     $desc:literal) => {
        single!($($f).+, $flat, $sym, $eq, $range, $origin, $desc,
            $crate::registry::Access::Count { get: |p| p.$($f).+, set: |p, v| p.$($f).+ = v })
    };
}

/// A `bool` field with its metadata.
macro_rules! flag {
    ($($f:ident).+, $flat:expr, $sym:literal, $eq:literal, $origin:expr, $desc:literal) => {
        single!($($f).+, $flat, $sym, $eq, $crate::error::Range::UNIT, $origin, $desc,
            $crate::registry::Access::Flag { get: |p| p.$($f).+, set: |p, v| p.$($f).+ = v })
    };
}

/// An enum field: `ty` lists the items, `get`/`set` map the enum to and from the item index.
macro_rules! choice {
    ($($f:ident).+, $flat:expr, $sym:literal, $eq:literal, $origin:expr, $desc:literal,
     $ty:expr, $get:expr, $set:expr) => {
        single!($($f).+, $flat, $sym, $eq, $crate::error::Range::UNIT, $origin, $desc,
            $crate::registry::Access::Choice { ty: $ty, get: $get, set: $set })
    };
}

/// `a.b.c` → `"a.b.c"` (the scenario-file path of a field).
macro_rules! registry_path {
    ($first:ident $(. $rest:ident)*) => {
        concat!(stringify!($first) $(, ".", stringify!($rest))*)
    };
}
macro_rules! tuning_opt {
    () => {
        None
    };
    ($t:expr) => {
        Some($t)
    };
}

pub(crate) use {choice, count, elements, flag, flat, registry_path, scalar, single, spec};
pub(crate) use {tuning_opt, vector};

#[cfg(test)]
mod tests;

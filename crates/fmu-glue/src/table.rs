//! The variable table: one entry per FMI variable, the single source of truth for the
//! binary's get/set and for the generated modelDescription.xml. Parameters come from the
//! core's registry ([`params_from`]): name, unit, description and range are read there.

use ftc_core::registry::{Access, Param};
use ftc_core::Range;

/// An FMI enumeration type: the core registry's [`ftc_core::registry::Choices`]; item values
/// are 1, 2, … in list order.
pub use ftc_core::registry::Choices as EnumType;

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}
impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}
impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

pub type Getter<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
pub type Setter<M, T> = Box<dyn Fn(&mut M, T) + Send + Sync>;

/// Type, accessors and constraints of one variable.
pub enum Kind<M> {
    Real {
        get: Getter<M, f64>,
        set: Option<Setter<M, f64>>,
        unit: &'static str,
        range: Option<Range>,
    },
    Integer {
        get: Getter<M, i32>,
        set: Option<Setter<M, i32>>,
        min: i32,
        max: i32,
    },
    Boolean {
        get: Getter<M, bool>,
        set: Option<Setter<M, bool>>,
    },
    Enumeration {
        get: Getter<M, i32>,
        set: Option<Setter<M, i32>>,
        ty: &'static EnumType,
    },
}

/// One FMI variable. Its value reference is its index in the table.
pub struct Var<M> {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind<M>,
    /// The name the core's `ParamError` uses for this value (the registry's element name,
    /// e.g. `k1[0]`): an error naming it names this variable.
    pub core_name: Option<String>,
    /// For outputs: the parameters (by FMU name) their initial value depends on
    /// (ModelStructure/InitialUnknowns). Outputs never depend directly on inputs: every
    /// output changes only in fmi2DoStep.
    pub initial_dependencies: Vec<String>,
}

impl<M> Var<M> {
    fn base(
        name: &str,
        description: &str,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        kind: Kind<M>,
    ) -> Self {
        Var {
            name: name.to_string(),
            description: description.to_string(),
            causality,
            variability,
            initial,
            kind,
            core_name: None,
            initial_dependencies: Vec::new(),
        }
    }

    /// A parameter: fixed, initial = exact, start = the model's default.
    fn parameter(name: &str, description: &str, kind: Kind<M>) -> Self {
        let (c, v, i) = (Causality::Parameter, Variability::Fixed, Some(Initial::Exact));
        Self::base(name, description, c, v, i, kind)
    }
    /// An output (initial = calculated).
    fn calculated(name: &str, description: &str, variability: Variability, kind: Kind<M>) -> Self {
        Self::base(
            name,
            description,
            Causality::Output,
            variability,
            Some(Initial::Calculated),
            kind,
        )
    }

    /// A fixed Real parameter.
    pub fn param(
        name: &str,
        unit: &'static str,
        description: &str,
        (get, set): (Getter<M, f64>, Setter<M, f64>),
    ) -> Self {
        Self::parameter(name, description, Kind::Real { get, set: Some(set), unit, range: None })
    }
    /// A fixed Integer parameter with its inclusive range.
    pub fn param_int(
        name: &str,
        description: &str,
        min: i32,
        max: i32,
        (get, set): (Getter<M, i32>, Setter<M, i32>),
    ) -> Self {
        Self::parameter(name, description, Kind::Integer { get, set: Some(set), min, max })
    }
    /// A fixed Boolean parameter.
    pub fn param_bool(
        name: &str,
        description: &str,
        acc: (Getter<M, bool>, Setter<M, bool>),
    ) -> Self {
        Self::parameter(name, description, Kind::Boolean { get: acc.0, set: Some(acc.1) })
    }
    /// A fixed Enumeration parameter.
    pub fn param_enum(
        name: &str,
        description: &str,
        ty: &'static EnumType,
        (get, set): (Getter<M, i32>, Setter<M, i32>),
    ) -> Self {
        Self::parameter(name, description, Kind::Enumeration { get, set: Some(set), ty })
    }
    /// A continuous Real input (start required, no `initial`).
    pub fn input(
        name: &str,
        unit: &'static str,
        description: &str,
        (get, set): (Getter<M, f64>, Setter<M, f64>),
    ) -> Self {
        let kind = Kind::Real { get, set: Some(set), unit, range: None };
        Self::base(name, description, Causality::Input, Variability::Continuous, None, kind)
    }
    /// A continuous Real output.
    pub fn output(name: &str, unit: &'static str, description: &str, get: Getter<M, f64>) -> Self {
        let kind = Kind::Real { get, set: None, unit, range: None };
        Self::calculated(name, description, Variability::Continuous, kind)
    }
    /// A discrete Boolean output.
    pub fn output_bool(name: &str, description: &str, get: Getter<M, bool>) -> Self {
        Self::calculated(name, description, Variability::Discrete, Kind::Boolean { get, set: None })
    }
    /// A discrete Integer output.
    pub fn output_int(name: &str, description: &str, get: Getter<M, i32>) -> Self {
        let kind = Kind::Integer { get, set: None, min: i32::MIN, max: i32::MAX };
        Self::calculated(name, description, Variability::Discrete, kind)
    }

    /// Attach the allowed range (Real only) and the core's name for this value.
    pub fn range(mut self, range: Option<Range>, core_name: &str) -> Self {
        if let Kind::Real { range: r, .. } = &mut self.kind {
            *r = range;
        }
        self.core_name = Some(core_name.to_string());
        self
    }

    /// The core's name for this value, without a range.
    pub fn core(mut self, core_name: &str) -> Self {
        self.core_name = Some(core_name.to_string());
        self
    }

    /// Parameters the initial value of this output depends on.
    pub fn depends_on<S: AsRef<str>>(mut self, names: &[S]) -> Self {
        self.initial_dependencies = names.iter().map(|s| s.as_ref().to_string()).collect();
        self
    }

    pub fn type_name(&self) -> &'static str {
        match self.kind {
            Kind::Real { .. } => "Real",
            Kind::Integer { .. } => "Integer",
            Kind::Boolean { .. } => "Boolean",
            Kind::Enumeration { .. } => "Enumeration",
        }
    }

    /// Whether the value can be written at all (parameters and inputs).
    pub fn settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    /// The current value as text (start values and documentation).
    pub fn value_text(&self, m: &M) -> String {
        match &self.kind {
            Kind::Real { get, .. } => format_real(get(m)),
            Kind::Integer { get, .. } | Kind::Enumeration { get, .. } => get(m).to_string(),
            Kind::Boolean { get, .. } => (if get(m) { "true" } else { "false" }).to_string(),
        }
    }
}

/// Shortest round-trip text of a float that XML (xs:double) and Python both parse.
pub fn format_real(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "INF".into() } else { "-INF".into() };
    }
    format!("{v:?}")
}

/// One FMU parameter per element of every entry of a core registry table, in table order.
/// Name, unit, description (`{n}` → element number) and range come from the entry, the
/// accessor goes through `params`/`params_mut` to the model's parameter struct. Counts
/// become Integer parameters over the range's end points, flags Booleans, choices
/// Enumerations of the entry's items.
pub fn params_from<M: 'static, P: 'static>(
    table: &'static [Param<P>],
    params: fn(&M) -> &P,
    params_mut: fn(&mut M) -> &mut P,
) -> Vec<Var<M>> {
    let mut v = Vec::new();
    for e in table {
        let s = &e.spec;
        for (i, (flat, core)) in s.flat.iter().zip(s.elements).enumerate() {
            let desc = s.description.replace("{n}", &(i + 1).to_string());
            let var = match e.access {
                Access::Real { get, set } => Var::param(
                    flat,
                    s.unit,
                    &desc,
                    (
                        Box::new(move |m: &M| get(params(m), i)),
                        Box::new(move |m: &mut M, x| set(params_mut(m), i, x)),
                    ),
                )
                .range(Some(s.range), core),
                Access::Count { get, set } => Var::param_int(
                    flat,
                    &desc,
                    s.range.min as i32,
                    s.range.max as i32,
                    (
                        Box::new(move |m: &M| get(params(m)).min(i32::MAX as u32) as i32),
                        Box::new(move |m: &mut M, x| set(params_mut(m), x.max(0) as u32)),
                    ),
                )
                .core(core),
                Access::Flag { get, set } => Var::param_bool(
                    flat,
                    &desc,
                    (
                        Box::new(move |m: &M| get(params(m))),
                        Box::new(move |m: &mut M, x| set(params_mut(m), x)),
                    ),
                )
                .core(core),
                Access::Choice { ty, get, set } => Var::param_enum(
                    flat,
                    &desc,
                    ty,
                    (
                        Box::new(move |m: &M| get(params(m)) as i32 + 1),
                        Box::new(move |m: &mut M, x| set(params_mut(m), (x.max(1) - 1) as usize)),
                    ),
                )
                .core(core),
            };
            v.push(var);
        }
    }
    v
}

/// `r.contains(v)` as a sentence for messages.
pub fn range_text(r: &Range) -> String {
    r.to_string()
}

/// Build a getter/setter pair for a field path of the model: `rw!(Model, params.ka)`.
#[macro_export]
macro_rules! rw {
    ($m:ty, $($f:tt)+) => {
        (
            Box::new(|m: &$m| m.$($f)+) as $crate::table::Getter<$m, _>,
            Box::new(|m: &mut $m, v| { m.$($f)+ = v; }) as $crate::table::Setter<$m, _>,
        )
    };
}

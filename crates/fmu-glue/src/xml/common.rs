//! What the FMI 2.0 and FMI 3.0 descriptions share: units, escaping, the hash behind the
//! GUID and the token, and the elements written alike in both (the header, units and types,
//! log categories, variable attributes, initial dependencies).

use crate::codes::CATEGORIES;
use crate::state::{fnv1a64, FNV_OFFSET};
use crate::table::{format_real, range_text, EnumType, Kind, Var};
use crate::{Model, GENERATION_TOOL};
use std::fmt::Write;

/// (unit, type name, quantity, base-unit exponents kg, m, s, rad)
pub(crate) type Unit = (&'static str, &'static str, &'static str, [i32; 4]);

const UNITS: [Unit; 14] = [
    ("rad", "Angle", "Angle", [0, 0, 0, 1]),
    ("rad/s", "AngularVelocity", "AngularVelocity", [0, 0, -1, 1]),
    ("rad/s2", "AngularAcceleration", "AngularAcceleration", [0, 0, -2, 1]),
    ("N.m", "Torque", "Torque", [1, 2, -2, 0]),
    ("kg.m2", "MomentOfInertia", "MomentOfInertia", [1, 2, 0, 0]),
    ("kg", "Mass", "Mass", [1, 0, 0, 0]),
    ("m", "Length", "Length", [0, 1, 0, 0]),
    ("s", "Time", "Time", [0, 0, 1, 0]),
    ("1/s", "Rate", "Frequency", [0, 0, -1, 0]),
    ("N", "Force", "Force", [1, 1, -2, 0]),
    ("N.s2/rad2", "ThrustCoefficient", "ThrustCoefficient", [1, 1, 0, -2]),
    ("N.m.s2/rad2", "TorqueCoefficient", "TorqueCoefficient", [1, 2, 0, -2]),
    ("1/s2", "RateSquared", "RateSquared", [0, 0, -2, 0]),
    ("Hz", "Frequency", "Frequency", [0, 0, -1, 0]),
];

pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            _ => o.push(c),
        }
    }
    o
}

/// The GUID (FMI 2.0) or instantiation token (FMI 3.0) of a description written with a
/// placeholder in its place: two FNV-1a hashes of the text, as a braced UUID.
pub(crate) fn guid_from(text: &str) -> String {
    let a = fnv1a64(text.as_bytes(), FNV_OFFSET);
    let b = fnv1a64(text.as_bytes(), FNV_OFFSET ^ 0x9e37_79b9_7f4a_7c15);
    let hex = format!("{a:016x}{b:016x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

pub(crate) fn unit_entry(u: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|e| e.0 == u)
}

/// The start of a description: the table, a model at its defaults and the text up to
/// `<fmiModelDescription` with the attributes both versions write (`id` the GUID or token
/// attribute, `tail` what follows the naming convention).
pub(crate) fn header<M: Model>(
    version: &str,
    id: &str,
    tail: &str,
) -> Result<(Vec<Var<M>>, M, String), String> {
    let vars = M::variables();
    let m = M::new()?;
    let mut o = String::with_capacity(64 * 1024);
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"{version}\" modelName=\"{n}\" {id} \
         description=\"{d}\" author=\"quad-ftc contributors\" version=\"{ver}\" \
         copyright=\"quad-ftc contributors\" license=\"MIT OR Apache-2.0\" \
         generationTool=\"{tool}\" variableNamingConvention=\"flat\"{tail}>",
        n = M::MODEL_NAME,
        d = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
        tool = escape(GENERATION_TOOL),
    );
    Ok((vars, m, o))
}

/// The public functions of one version's description: `$id` (the GUID or token: a hash of
/// the text written by `$write` with `$placeholder` in its place) and `model_description`
/// (the text with that `$id`).
macro_rules! self_hashed {
    ($id:ident, $placeholder:literal, $write:ident, $what:literal) => {
        #[doc = concat!("The ", $what, " of model M: a hash of its description written with ")]
        #[doc = concat!("the placeholder `", $placeholder, "` in its place.")]
        pub fn $id<M: Model>() -> Result<String, String> {
            Ok($crate::xml::common::guid_from(&$write::<M>($placeholder)?))
        }

        #[doc = concat!("The complete description of model M, with its ", $what, ".")]
        pub fn model_description<M: Model>() -> Result<String, String> {
            $write::<M>(&$id::<M>()?)
        }
    };
}
pub(crate) use self_hashed;

/// How a version writes its type definitions.
pub(crate) struct TypeSyntax {
    /// The type of a unit, from (unit, type name, quantity).
    pub unit: fn(&str, &str, &str) -> String,
    /// The opening of an enumeration type, from (name, escaped description).
    pub open_enum: fn(&str, &str) -> String,
    /// The indent of an enumeration item and the closing of the type.
    pub item_indent: &'static str,
    pub close_enum: &'static str,
}

/// `<UnitDefinitions>` and `<TypeDefinitions>` of the units and enumerations `vars` use (in
/// UNITS and table order), then `<LogCategories>`, the default experiment and the opening
/// of `<ModelVariables>`: the part between the interface elements and the variables.
pub(crate) fn units_to_variables<M>(o: &mut String, vars: &[Var<M>], syntax: &TypeSyntax) {
    let units: Vec<&Unit> = UNITS
        .iter()
        .filter(|e| vars.iter().any(|v| matches!(&v.kind, Kind::Real { unit, .. } if *unit == e.0)))
        .collect();
    let mut enums: Vec<&'static EnumType> = Vec::new();
    for v in vars {
        if let Kind::Enumeration { ty, .. } = &v.kind {
            if !enums.iter().any(|t| t.name == ty.name) {
                enums.push(ty);
            }
        }
    }
    if !units.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        for (u, _, _, e) in &units {
            let mut b = String::new();
            for (name, x) in ["kg", "m", "s", "rad"].iter().zip(e) {
                if *x != 0 {
                    let _ = write!(b, " {name}=\"{x}\"");
                }
            }
            let _ = writeln!(o, "    <Unit name=\"{u}\">\n      <BaseUnit{b}/>\n    </Unit>");
        }
        o.push_str("  </UnitDefinitions>\n");
    }
    if !units.is_empty() || !enums.is_empty() {
        o.push_str("  <TypeDefinitions>\n");
        for (u, t, q, _) in &units {
            o.push_str(&(syntax.unit)(u, t, q));
        }
        for e in &enums {
            o.push_str(&(syntax.open_enum)(e.name, &escape(e.description)));
            for (i, (n, d)) in e.items.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "{}<Item name=\"{n}\" value=\"{}\" description=\"{}\"/>",
                    syntax.item_indent,
                    i + 1,
                    escape(d)
                );
            }
            o.push_str(syntax.close_enum);
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    o.push_str("  <LogCategories>\n");
    for (n, d) in CATEGORIES {
        let _ = writeln!(o, "    <Category name=\"{n}\" description=\"{}\"/>", escape(d));
    }
    o.push_str("  </LogCategories>\n");
    o.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"30\" stepSize=\"0.001\"/>\n");
    o.push_str("  <ModelVariables>\n");
}

/// A variable's attributes from its name to `initial` (the same in both versions).
pub(crate) fn variable_attributes<M>(o: &mut String, vr: usize, v: &Var<M>) {
    let _ = write!(
        o,
        " name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" \
         variability=\"{}\"",
        escape(&v.name),
        escape(&description(v)),
        v.causality.as_str(),
        v.variability.as_str()
    );
    if let Some(init) = v.initial {
        let _ = write!(o, " initial=\"{}\"", init.as_str());
    }
}

pub(crate) fn attr_range(o: &mut String, v: &Var<impl Sized>) {
    match &v.kind {
        Kind::Real { range: Some(r), .. } => {
            if r.min.is_finite() {
                let _ = write!(o, " min=\"{}\"", format_real(r.min));
            }
            if r.max.is_finite() {
                let _ = write!(o, " max=\"{}\"", format_real(r.max));
            }
        }
        Kind::Integer { min, max, .. } if v.settable() => {
            let _ = write!(o, " min=\"{min}\" max=\"{max}\"");
        }
        _ => {}
    }
}

/// A variable's description with its allowed range (settable Reals).
pub(crate) fn description<M>(v: &Var<M>) -> String {
    match &v.kind {
        Kind::Real { range: Some(r), .. } if v.settable() => {
            format!("{} Allowed: {}.", v.description, range_text(r))
        }
        _ => v.description.clone(),
    }
}

/// The outputs of `vars` with their position, and each one's initial dependencies: the
/// positions plus `offset` (1 for FMI 2.0 indices, 0 for FMI 3.0 value references), sorted
/// and space-separated.
pub(crate) fn outputs<M>(vars: &[Var<M>], offset: usize) -> Vec<(usize, String)> {
    let pos = |name: &str| vars.iter().position(|w| w.name == name).map(|p| p + offset);
    vars.iter()
        .enumerate()
        .filter(|(_, v)| v.causality == crate::table::Causality::Output)
        .map(|(i, v)| {
            let mut deps: Vec<usize> =
                v.initial_dependencies.iter().filter_map(|d| pos(d)).collect();
            deps.sort_unstable();
            deps.dedup();
            let d: Vec<String> = deps.iter().map(|x| x.to_string()).collect();
            (i, d.join(" "))
        })
        .collect()
}

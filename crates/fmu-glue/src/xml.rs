//! modelDescription.xml and documentation/index.html, generated from the variable table
//! the binary uses. The GUID is derived from the XML text itself (with a placeholder in
//! place of the GUID), so any change of a variable, unit, start value or range changes it.

use crate::logging::CATEGORIES;
use crate::state::{fnv1a64, FNV_OFFSET};
use crate::table::{format_real, range_text, Causality, EnumType, Kind, Var};
use crate::{Model, GENERATION_TOOL, PAPER};
use std::fmt::Write;

/// (unit, type name, quantity, base-unit exponents kg, m, s, rad)
const UNITS: [(&str, &str, &str, [i32; 4]); 14] = [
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

const GUID_PLACEHOLDER: &str = "@GUID@";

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

pub(crate) fn unit_entry(
    u: &str,
) -> Option<&'static (&'static str, &'static str, &'static str, [i32; 4])> {
    UNITS.iter().find(|e| e.0 == u)
}

/// The units used by a table (in UNITS order).
pub(crate) fn used_units<M>(
    vars: &[Var<M>],
) -> Vec<&'static (&'static str, &'static str, &'static str, [i32; 4])> {
    UNITS
        .iter()
        .filter(|e| vars.iter().any(|v| matches!(&v.kind, Kind::Real { unit, .. } if *unit == e.0)))
        .collect()
}

pub(crate) fn used_enums<M>(vars: &[Var<M>]) -> Vec<&'static EnumType> {
    let mut out: Vec<&'static EnumType> = Vec::new();
    for v in vars {
        if let Kind::Enumeration { ty, .. } = &v.kind {
            if !out.iter().any(|t| t.name == ty.name) {
                out.push(ty);
            }
        }
    }
    out
}

/// Check the table is consistent (names unique, units known, combinations legal,
/// dependencies resolvable). xtask and the unit tests call this.
pub fn check_table<M: Model>() -> Result<(), String> {
    let vars = M::variables();
    let m = M::new()?;
    for (i, v) in vars.iter().enumerate() {
        if vars[..i].iter().any(|w| w.name == v.name) {
            return Err(format!("{}: duplicate variable name `{}`", M::MODEL_NAME, v.name));
        }
        if let Kind::Real { unit, range, get, .. } = &v.kind {
            if !unit.is_empty() && unit_entry(unit).is_none() {
                return Err(format!("{}: `{}` has unknown unit `{unit}`", M::MODEL_NAME, v.name));
            }
            if v.settable() {
                let s = get(&m);
                if let Some(r) = range {
                    if !r.contains(s) {
                        return Err(format!(
                            "{}: start {s} of `{}` is outside its range {}",
                            M::MODEL_NAME,
                            v.name,
                            range_text(r)
                        ));
                    }
                }
            }
        }
        for d in &v.initial_dependencies {
            match vars.iter().find(|w| &w.name == d) {
                Some(w)
                    if w.causality == Causality::Parameter || w.causality == Causality::Input => {}
                _ => {
                    return Err(format!(
                        "{}: `{}` depends on `{d}`, which is not a parameter or input",
                        M::MODEL_NAME,
                        v.name
                    ))
                }
            }
        }
    }
    Ok(())
}

/// `<UnitDefinitions>` of the units a table uses (the same element in FMI 2.0 and 3.0).
pub(crate) fn unit_definitions(o: &mut String, units: &[&(&str, &str, &str, [i32; 4])]) {
    if units.is_empty() {
        return;
    }
    o.push_str("  <UnitDefinitions>\n");
    for (u, _, _, e) in units {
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

/// `<LogCategories>`: the glue's categories (the same element in FMI 2.0 and 3.0).
pub(crate) fn log_categories(o: &mut String) {
    o.push_str("  <LogCategories>\n");
    for (n, d) in CATEGORIES {
        let _ = writeln!(o, "    <Category name=\"{n}\" description=\"{}\"/>", escape(d));
    }
    o.push_str("  </LogCategories>\n");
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

pub(crate) fn description<M>(v: &Var<M>) -> String {
    match &v.kind {
        Kind::Real { range: Some(r), .. } if v.settable() => {
            format!("{} Allowed: {}.", v.description, range_text(r))
        }
        _ => v.description.clone(),
    }
}

fn model_description_with<M: Model>(guid: &str) -> Result<String, String> {
    let vars = M::variables();
    let m = M::new()?;
    let mut o = String::with_capacity(64 * 1024);
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{n}\" guid=\"{guid}\" \
            description=\"{d}\" author=\"quad-ftc contributors\" version=\"{ver}\" \
                copyright=\"quad-ftc contributors\" license=\"MIT OR Apache-2.0\" \
                    generationTool=\"{tool}\" variableNamingConvention=\"flat\" \
                        numberOfEventIndicators=\"0\">",
        n = M::MODEL_NAME,
        d = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
        tool = escape(GENERATION_TOOL),
    );
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" \
            canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
                maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" \
                    canBeInstantiatedOnlyOncePerProcess=\"false\" \
                    canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" \
                    canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        M::MODEL_NAME
    );
    let units = used_units(&vars);
    unit_definitions(&mut o, &units);
    let enums = used_enums(&vars);
    if !units.is_empty() || !enums.is_empty() {
        o.push_str("  <TypeDefinitions>\n");
        for (u, t, q, _) in &units {
            let _ = writeln!(
                o,
                "    <SimpleType name=\"{t}\">\n      <Real quantity=\"{q}\" \
                unit=\"{u}\"/>\n    </SimpleType>"
            );
        }
        for e in &enums {
            let _ = writeln!(
                o,
                "    <SimpleType name=\"{}\" description=\"{}\">\n      <Enumeration>",
                e.name,
                escape(e.description)
            );
            for (i, (n, d)) in e.items.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "        <Item name=\"{n}\" value=\"{}\" description=\"{}\"/>",
                    i + 1,
                    escape(d)
                );
            }
            o.push_str("      </Enumeration>\n    </SimpleType>\n");
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    log_categories(&mut o);
    o.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"30\" stepSize=\"0.001\"/>\n");
    o.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = write!(
            o,
            "    <!-- index {} -->\n    <ScalarVariable name=\"{}\" \
            valueReference=\"{i}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            i + 1,
            escape(&v.name),
            escape(&description(v)),
            v.causality.as_str(),
            v.variability.as_str()
        );
        if let Some(init) = v.initial {
            let _ = write!(o, " initial=\"{}\"", init.as_str());
        }
        o.push_str(">\n      <");
        let start = v.settable();
        match &v.kind {
            Kind::Real { unit, .. } => {
                o.push_str("Real");
                if let Some(e) = unit_entry(unit) {
                    let _ = write!(o, " declaredType=\"{}\"", e.1);
                }
            }
            Kind::Integer { .. } => o.push_str("Integer"),
            Kind::Boolean { .. } => o.push_str("Boolean"),
            Kind::Enumeration { ty, .. } => {
                let _ = write!(o, "Enumeration declaredType=\"{}\"", ty.name);
            }
        }
        if start {
            let _ = write!(o, " start=\"{}\"", v.value_text(&m));
        }
        attr_range(&mut o, v);
        o.push_str("/>\n    </ScalarVariable>\n");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let index = |name: &str| vars.iter().position(|w| w.name == name).map(|p| p + 1);
    let outputs: Vec<(usize, &Var<M>)> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        o.push_str("    <Outputs>\n");
        for (i, _) in &outputs {
            // Outputs change only in fmi2DoStep: no direct dependency on any input.
            let _ = writeln!(o, "      <Unknown index=\"{}\" dependencies=\"\"/>", i + 1);
        }
        o.push_str("    </Outputs>\n");
        o.push_str("    <InitialUnknowns>\n");
        for (i, v) in &outputs {
            let mut deps: Vec<usize> =
                v.initial_dependencies.iter().filter_map(|d| index(d)).collect();
            deps.sort_unstable();
            deps.dedup();
            let d: Vec<String> = deps.iter().map(|x| x.to_string()).collect();
            let _ = writeln!(
                o,
                "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
                i + 1,
                d.join(" ")
            );
        }
        o.push_str("    </InitialUnknowns>\n");
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(o)
}

pub(crate) fn guid_from(text: &str) -> String {
    let a = fnv1a64(text.as_bytes(), FNV_OFFSET);
    let b = fnv1a64(text.as_bytes(), FNV_OFFSET ^ 0x9e37_79b9_7f4a_7c15);
    let hex = format!("{a:016x}{b:016x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

/// The GUID of model M (a hash of its modelDescription.xml with a placeholder GUID).
pub fn guid<M: Model>() -> Result<String, String> {
    Ok(guid_from(&model_description_with::<M>(GUID_PLACEHOLDER)?))
}

/// The complete modelDescription.xml of model M.
pub fn model_description<M: Model>() -> Result<String, String> {
    let g = guid::<M>()?;
    model_description_with::<M>(&g)
}

/// documentation/index.html: variables, units, defaults, ranges, notes, the paper. `fmi3`
/// selects the FMI 3.0 FMU's page (its token, interfaces and clock).
pub fn documentation<M: Model>(fmi3: bool) -> Result<String, String> {
    let vars = M::variables();
    let m = M::new()?;
    let mut o = String::new();
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta \
            charset=\"utf-8\"><title>{n}</title>\n<style>body{{font-family:sans-serif;\
            max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px \
            solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}}code{{white-space:\
            nowrap}}</style></head><body>\n<h1>{n}</h1>\n<p>{d}</p>\n<p>{iface}, \
            {id} <code>{g}</code>, generated by {tool}.</p>\n<p>Implements: {paper}. Equation \
            numbers in the descriptions refer to that paper.</p>\n",
        n = M::MODEL_NAME,
        d = escape(M::DESCRIPTION),
        iface = match (fmi3, M::CLOCKED) {
            (false, _) => "FMI 2.0 Co-Simulation",
            (true, false) => "FMI 3.0 Co-Simulation",
            (true, true) => "FMI 3.0 Co-Simulation and Scheduled Execution",
        },
        id = if fmi3 { "instantiation token" } else { "GUID" },
        g = if fmi3 { crate::xml3::token::<M>()? } else { guid::<M>()? },
        tool = escape(GENERATION_TOOL),
        paper = escape(PAPER),
    );
    o.push_str(&M::documentation());
    if fmi3 && M::CLOCKED {
        let _ = writeln!(
            o,
            "<h2>Clock</h2><p><code>{}</code> (value reference {}) is a fixed periodic input \
             clock whose interval is the parameter <code>sample_time</code> (read it with \
             fmi3GetIntervalDecimal after setting the parameters; shift 0). Scheduled \
             Execution: fmi3ActivateModelPartition runs one controller update with the \
             inputs set before it. Co-Simulation with eventModeUsed: fmi3SetClock in the \
             event mode and fmi3UpdateDiscreteStates run the update; fmi3DoStep then only \
             advances time. Co-Simulation without the event mode: fmi3DoStep ticks the clock \
             itself, as the FMI 2.0 FMU does.</p>",
            crate::CLOCK_NAME,
            crate::CLOCK_VR
        );
    }
    o.push_str(
        "<h2>Variables</h2>\n<table><tr><th>vr</th><th>name</th><th>causality</th><th>type\
         </th><th>unit</th><th>default (start)</th><th>allowed</th><th>description</th></tr>\n",
    );
    for (i, v) in vars.iter().enumerate() {
        let (unit, allowed) = match &v.kind {
            Kind::Real { unit, range, .. } => {
                (unit.to_string(), range.map(|r| range_text(&r)).unwrap_or_default())
            }
            Kind::Integer { min, max, .. } if v.settable() => {
                (String::new(), format!("[{min}, {max}]"))
            }
            Kind::Enumeration { ty, .. } => (
                String::new(),
                ty.items
                    .iter()
                    .enumerate()
                    .map(|(k, (n, _))| format!("{}={n}", k + 1))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            _ => (String::new(), String::new()),
        };
        let start = if v.settable() { v.value_text(&m) } else { "(calculated)".into() };
        let _ = writeln!(
            o,
            "<tr><td>{i}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}\
             </td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            v.causality.as_str(),
            v.var_type().name(),
            escape(&unit),
            escape(&start),
            escape(&allowed),
            escape(&v.description)
        );
    }
    o.push_str("</table>\n<h2>Log categories</h2>\n<ul>\n");
    for (n, d) in CATEGORIES {
        let _ = writeln!(o, "<li><code>{n}</code>: {}</li>", escape(d));
    }
    o.push_str("</ul>\n</body></html>\n");
    Ok(o)
}

/// The model's section of `docs/fmu.md` (Markdown): inputs, outputs and a parameter table
/// with unit, default and the description the XML carries (registry range included).
pub fn markdown<M: Model>() -> Result<String, String> {
    let vars = M::variables();
    let m = M::new()?;
    let list = |c: Causality| {
        vars.iter()
            .filter(|v| v.causality == c)
            .map(|v| match &v.kind {
                Kind::Real { unit, .. } if !unit.is_empty() => format!("`{}` [{unit}]", v.name),
                _ => format!("`{}`", v.name),
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut o = format!("### {}\n\n", M::MODEL_NAME);
    for (label, c) in [("inputs", Causality::Input), ("outputs", Causality::Output)] {
        let l = list(c);
        if !l.is_empty() {
            let _ = write!(o, "**{label}**: {l}\n\n");
        }
    }
    o.push_str("| parameter | unit | default | description |\n|---|---|---|---|\n");
    for v in vars.iter().filter(|v| v.causality == Causality::Parameter) {
        let unit = match &v.kind {
            Kind::Real { unit, .. } => *unit,
            _ => "",
        };
        let cell = |t: &str| t.replace('|', "\\|");
        let _ = writeln!(
            o,
            "| `{}` | {unit} | {} | {} |",
            v.name,
            cell(&v.value_text(&m)),
            cell(&description(v))
        );
    }
    o.push_str("\n\n");
    Ok(o)
}

/// Entry point of each shell's `<Model>-describe` binary: `xml` prints
/// modelDescription.xml, `html` prints documentation/index.html, `md` its section of
/// `docs/fmu.md` (used by `cargo xtask fmu`).
pub fn describe_main<M: Model>() -> std::process::ExitCode {
    let what = std::env::args().nth(1).unwrap_or_default();
    let text = match what.as_str() {
        "xml" => check_table::<M>().and_then(|_| model_description::<M>()),
        "xml3" => check_table::<M>().and_then(|_| crate::xml3::model_description::<M>()),
        "terminals" => Ok(crate::xml3::terminals_and_icons::<M>().unwrap_or_default()),
        "html" => documentation::<M>(false),
        "html3" => documentation::<M>(true),
        "guid" => guid::<M>(),
        "token" => crate::xml3::token::<M>(),
        "md" => markdown::<M>(),
        _ => Err(format!(
            "usage: {}-describe <xml|xml3|terminals|html|html3|guid|token|md>",
            M::MODEL_NAME
        )),
    };
    match text {
        Ok(t) => {
            print!("{t}");
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{}-describe: {e}", M::MODEL_NAME);
            std::process::ExitCode::FAILURE
        }
    }
}

/// The drift check behind each shell's unit test: the checked-in
/// `modelDescription/<Model>.xml` must equal what the code generates.
pub fn check_no_drift<M: Model>(manifest_dir: &str) -> Result<(), String> {
    let path = std::path::Path::new(manifest_dir)
        .join("../../modelDescription")
        .join(format!("{}.xml", M::MODEL_NAME));
    compare_with_file(&path, &model_description::<M>()?)
}

/// Compare a checked-in description with the generated text; the error shows the first
/// differing line and how to bless.
pub(crate) fn compare_with_file(path: &std::path::Path, want: &str) -> Result<(), String> {
    let have = std::fs::read_to_string(path).map_err(|e| {
        format!("{}: {e}; run `cargo xtask fmu --bless` to write it", path.display())
    })?;
    if have == want {
        return Ok(());
    }
    let line = have
        .lines()
        .zip(want.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| have.lines().count().min(want.lines().count()));
    Err(format!(
        "{} has drifted from the variable table (first difference at line {}):\n  checked in: \
            {}\n  generated:  {}\nrun `cargo xtask fmu --bless` and commit the result",
        path.display(),
        line + 1,
        have.lines().nth(line).unwrap_or("<end of file>"),
        want.lines().nth(line).unwrap_or("<end of file>")
    ))
}

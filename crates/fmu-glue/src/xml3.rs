//! The FMI 3.0 modelDescription.xml and terminalsAndIcons/terminalsAndIcons.xml, generated
//! from the same variable table as the FMI 2.0 description (same names, value references,
//! units, start values and ranges). What FMI 3.0 adds:
//! - the independent variable `time` ([`TIME_VR`]), which FMI 3.0 requires;
//! - for a model with a clock ([`Model::CLOCKED`]), the input clock `sample_clock`
//!   ([`CLOCK_VR`]), a fixed periodic clock whose interval is the parameter `sample_time`
//!   (fmi3GetIntervalDecimal), and a `<ScheduledExecution>` element beside
//!   `<CoSimulation>`;
//! - terminals: the attitude measurement, the attitude reference and the moment command,
//!   each on every FMU that has all of its members.
//!
//! The instantiation token is a hash of the text with a placeholder token, as the FMI 2.0
//! GUID is, so it differs from the GUID and changes with any change of the description.

use crate::table::{format_real, Causality, Kind, Var};
use crate::xml::{
    attr_range, description, escape, guid_from, log_categories, unit_definitions, unit_entry,
    used_enums, used_units,
};
use crate::{Model, CLOCK_NAME, CLOCK_VR, GENERATION_TOOL, TIME_VR};
use std::fmt::Write;

const TOKEN_PLACEHOLDER: &str = "@TOKEN@";

/// A group of variables an importer can connect as one (FMI 3.0, 2.4.9.2).
pub struct Terminal {
    pub name: &'static str,
    pub kind: &'static str,
    pub description: &'static str,
    /// Member names; each is also the variable's name in every FMU of the project.
    pub members: &'static [&'static str],
}

/// The project's terminals. Matching rule `plug`: an importer connects two terminals only
/// if every member is present on both sides. The standard defines no terminal kind for
/// these signals, so the kinds are vendor-specific (`_quad-ftc_...`, as the standard
/// recommends for vendor kinds).
pub const TERMINALS: [Terminal; 3] = [
    Terminal {
        name: "attitude_measurement",
        kind: "_quad-ftc_AttitudeMeasurement",
        description: "Euler angles [rad] and body rates [rad/s]: plant output, controller input",
        members: &["roll", "pitch", "yaw", "p", "q", "r"],
    },
    Terminal {
        name: "attitude_reference",
        kind: "_quad-ftc_AttitudeReference",
        description: "Commanded Euler angles [rad] and their rates [rad/s]: reference output, \
                      controller input",
        members: &[
            "roll_ref",
            "pitch_ref",
            "yaw_ref",
            "roll_ref_rate",
            "pitch_ref_rate",
            "yaw_ref_rate",
        ],
    },
    Terminal {
        name: "moment_command",
        kind: "_quad-ftc_MomentCommand",
        description: "Commanded body moments [N.m]: controller output, plant input",
        members: &["Mx", "My", "Mz"],
    },
];

/// The terminals whose members are all input or output variables of `vars`.
pub fn terminals_of<M>(vars: &[Var<M>]) -> Vec<&'static Terminal> {
    TERMINALS
        .iter()
        .filter(|t| {
            t.members.iter().all(|m| {
                vars.iter().any(|v| {
                    v.name == *m && matches!(v.causality, Causality::Input | Causality::Output)
                })
            })
        })
        .collect()
}

fn model_description_with<M: Model>(token: &str) -> Result<String, String> {
    let vars = M::variables();
    let m = M::new()?;
    let mut o = String::with_capacity(64 * 1024);
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        o,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{n}\" \
         instantiationToken=\"{token}\" description=\"{d}\" author=\"quad-ftc contributors\" \
         version=\"{ver}\" copyright=\"quad-ftc contributors\" license=\"MIT OR Apache-2.0\" \
         generationTool=\"{tool}\" variableNamingConvention=\"flat\">",
        n = M::MODEL_NAME,
        d = escape(M::DESCRIPTION),
        ver = env!("CARGO_PKG_VERSION"),
        tool = escape(GENERATION_TOOL),
    );
    let common = "needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" \
                  canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" \
                  providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" \
                  providesPerElementDependencies=\"false\"";
    let _ = writeln!(
        o,
        "  <CoSimulation modelIdentifier=\"{id}\" {common} \
         canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"0\" \
         providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" \
         canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"{ev}\" \
         providesEvaluateDiscreteStates=\"false\"/>",
        id = M::MODEL_NAME,
        ev = M::CLOCKED,
    );
    if M::CLOCKED {
        let _ =
            writeln!(o, "  <ScheduledExecution modelIdentifier=\"{}\" {common}/>", M::MODEL_NAME);
    }
    let units = used_units(&vars);
    unit_definitions(&mut o, &units);
    let enums = used_enums(&vars);
    if !units.is_empty() || !enums.is_empty() {
        o.push_str("  <TypeDefinitions>\n");
        for (u, t, q, _) in &units {
            let _ = writeln!(o, "    <Float64Type name=\"{t}\" quantity=\"{q}\" unit=\"{u}\"/>");
        }
        for e in &enums {
            let _ = writeln!(
                o,
                "    <EnumerationType name=\"{}\" description=\"{}\">",
                e.name,
                escape(e.description)
            );
            for (i, (n, d)) in e.items.iter().enumerate() {
                let _ = writeln!(
                    o,
                    "      <Item name=\"{n}\" value=\"{}\" description=\"{}\"/>",
                    i + 1,
                    escape(d)
                );
            }
            o.push_str("    </EnumerationType>\n");
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    log_categories(&mut o);
    o.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"30\" stepSize=\"0.001\"/>\n");
    o.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        o,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" causality=\"independent\" \
         variability=\"continuous\" description=\"Simulation time\"/>"
    );
    if M::CLOCKED {
        let _ = writeln!(
            o,
            "    <Clock name=\"{CLOCK_NAME}\" valueReference=\"{CLOCK_VR}\" causality=\"input\" \
             variability=\"discrete\" intervalVariability=\"fixed\" priority=\"0\" \
             description=\"The controller's sample clock: one update per activation. Fixed \
             periodic; its interval is the parameter sample_time (fmi3GetIntervalDecimal), \
             shift 0.\"/>"
        );
    }
    for (i, v) in vars.iter().enumerate() {
        let elem = match &v.kind {
            Kind::Real { .. } => "Float64",
            Kind::Integer { .. } => "Int32",
            Kind::Boolean { .. } => "Boolean",
            Kind::Enumeration { .. } => "Enumeration",
        };
        let _ = write!(
            o,
            "    <{elem} name=\"{}\" valueReference=\"{i}\" description=\"{}\" \
             causality=\"{}\" variability=\"{}\"",
            escape(&v.name),
            escape(&description(v)),
            v.causality.as_str(),
            v.variability.as_str()
        );
        if let Some(init) = v.initial {
            let _ = write!(o, " initial=\"{}\"", init.as_str());
        }
        match &v.kind {
            Kind::Real { unit, .. } => {
                if let Some(e) = unit_entry(unit) {
                    let _ = write!(o, " declaredType=\"{}\"", e.1);
                }
            }
            Kind::Enumeration { ty, .. } => {
                let _ = write!(o, " declaredType=\"{}\"", ty.name);
            }
            _ => {}
        }
        if v.settable() {
            let start = match &v.kind {
                Kind::Real { get, .. } => format_real(get(&m)),
                _ => v.value_text(&m),
            };
            let _ = write!(o, " start=\"{start}\"");
        }
        attr_range(&mut o, v);
        o.push_str("/>\n");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let vr_of = |name: &str| vars.iter().position(|w| w.name == name);
    // Outputs change only in a step or a clock activation: no direct feedthrough from any
    // input; a clocked model's outputs depend on its clock.
    let clock_dep = if M::CLOCKED { CLOCK_VR.to_string() } else { String::new() };
    let outputs: Vec<(usize, &Var<M>)> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    for (i, _) in &outputs {
        let _ = writeln!(o, "    <Output valueReference=\"{i}\" dependencies=\"{clock_dep}\"/>");
    }
    for (i, v) in &outputs {
        let mut deps: Vec<usize> = v.initial_dependencies.iter().filter_map(|d| vr_of(d)).collect();
        deps.sort_unstable();
        deps.dedup();
        let d: Vec<String> = deps.iter().map(|x| x.to_string()).collect();
        let _ = writeln!(
            o,
            "    <InitialUnknown valueReference=\"{i}\" dependencies=\"{}\"/>",
            d.join(" ")
        );
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(o)
}

/// The instantiation token of model M.
pub fn token<M: Model>() -> Result<String, String> {
    Ok(guid_from(&model_description_with::<M>(TOKEN_PLACEHOLDER)?))
}

/// The complete FMI 3.0 modelDescription.xml of model M.
pub fn model_description<M: Model>() -> Result<String, String> {
    let t = token::<M>()?;
    model_description_with::<M>(&t)
}

/// terminalsAndIcons/terminalsAndIcons.xml, or None for a model without terminals.
pub fn terminals_and_icons<M: Model>() -> Option<String> {
    let vars = M::variables();
    let terms = terminals_of(&vars);
    if terms.is_empty() {
        return None;
    }
    let mut o = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  \
         <Terminals>\n",
    );
    for t in terms {
        let _ = writeln!(
            o,
            "    <Terminal name=\"{}\" matchingRule=\"plug\" terminalKind=\"{}\" \
             description=\"{}\">",
            t.name,
            t.kind,
            escape(t.description)
        );
        for m in t.members {
            let _ = writeln!(
                o,
                "      <TerminalMemberVariable variableName=\"{m}\" memberName=\"{m}\" \
                 variableKind=\"signal\"/>"
            );
        }
        o.push_str("    </Terminal>\n");
    }
    o.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    Some(o)
}

/// The FMI 3.0 drift check: `modelDescription/fmi3/<Model>.xml` must equal what the code
/// generates.
pub fn check_no_drift<M: Model>(manifest_dir: &str) -> Result<(), String> {
    let path = std::path::Path::new(manifest_dir)
        .join("../../modelDescription/fmi3")
        .join(format!("{}.xml", M::MODEL_NAME));
    crate::xml::compare_with_file(&path, &model_description::<M>()?)
}

//! The FMI 3.0 modelDescription.xml, from the same variable table as the FMI 2.0 description
//! (same names, value references, units, start values and ranges). What FMI 3.0 adds:
//! - the independent variable `time` ([`TIME_VR`]), which FMI 3.0 requires;
//! - for a model with a clock ([`Model::CLOCKED`]), the input clock `sample_clock`
//!   ([`CLOCK_VR`]), a fixed periodic clock whose interval is the parameter `sample_time`
//!   (fmi3GetIntervalDecimal), and a `<ScheduledExecution>` element beside
//!   `<CoSimulation>`.
//!
//! The instantiation token is a hash of the text with a placeholder token, as the FMI 2.0
//! GUID is, so it differs from the GUID and changes with any change of the description.

use super::common::{attr_range, header, outputs, unit_entry};
use super::common::{self_hashed, units_to_variables, variable_attributes, TypeSyntax};
use crate::table::{format_real, Kind};
use crate::{Model, CLOCK_NAME, CLOCK_VR, TIME_VR};
use std::fmt::Write;

const TYPES: TypeSyntax = TypeSyntax {
    unit: |u, t, q| format!("    <Float64Type name=\"{t}\" quantity=\"{q}\" unit=\"{u}\"/>\n"),
    open_enum: |n, d| format!("    <EnumerationType name=\"{n}\" description=\"{d}\">\n"),
    item_indent: "      ",
    close_enum: "    </EnumerationType>\n",
};

fn text<M: Model>(token: &str) -> Result<String, String> {
    let (vars, m, mut o) = header::<M>("3.0", &format!("instantiationToken=\"{token}\""), "")?;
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
    units_to_variables(&mut o, &vars, &TYPES);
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
        let _ = write!(o, "    <{elem}");
        variable_attributes(&mut o, i, v);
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
    // Outputs change only in a step or a clock activation: no direct feedthrough from any
    // input; a clocked model's outputs depend on its clock.
    let clock_dep = if M::CLOCKED { CLOCK_VR.to_string() } else { String::new() };
    let outputs = outputs(&vars, 0);
    for (i, _) in &outputs {
        let _ = writeln!(o, "    <Output valueReference=\"{i}\" dependencies=\"{clock_dep}\"/>");
    }
    for (i, d) in &outputs {
        let _ = writeln!(o, "    <InitialUnknown valueReference=\"{i}\" dependencies=\"{d}\"/>");
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(o)
}

self_hashed!(token, "@TOKEN@", text, "instantiation token");

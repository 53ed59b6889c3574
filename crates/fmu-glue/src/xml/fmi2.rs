//! The FMI 2.0 modelDescription.xml. The GUID is a hash of the text itself with a
//! placeholder in place of the GUID, so any change of a variable, unit, start value or range
//! changes it.

use super::common::{attr_range, header, outputs, unit_entry};
use super::common::{self_hashed, units_to_variables, variable_attributes, TypeSyntax};
use crate::table::Kind;
use crate::Model;
use std::fmt::Write;

const TYPES: TypeSyntax = TypeSyntax {
    unit: |u, t, q| {
        format!(
            "    <SimpleType name=\"{t}\">\n      <Real quantity=\"{q}\" \
             unit=\"{u}\"/>\n    </SimpleType>\n"
        )
    },
    open_enum: |n, d| {
        format!("    <SimpleType name=\"{n}\" description=\"{d}\">\n      <Enumeration>\n")
    },
    item_indent: "        ",
    close_enum: "      </Enumeration>\n    </SimpleType>\n",
};

fn text<M: Model>(guid: &str) -> Result<String, String> {
    let (vars, m, mut o) =
        header::<M>("2.0", &format!("guid=\"{guid}\""), " numberOfEventIndicators=\"0\"")?;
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
    units_to_variables(&mut o, &vars, &TYPES);
    for (i, v) in vars.iter().enumerate() {
        let _ = write!(o, "    <!-- index {} -->\n    <ScalarVariable", i + 1);
        variable_attributes(&mut o, i, v);
        o.push_str(">\n      <");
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
        if v.settable() {
            let _ = write!(o, " start=\"{}\"", v.value_text(&m));
        }
        attr_range(&mut o, v);
        o.push_str("/>\n    </ScalarVariable>\n");
    }
    o.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs = outputs(&vars, 1);
    if !outputs.is_empty() {
        o.push_str("    <Outputs>\n");
        for (i, _) in &outputs {
            // Outputs change only in fmi2DoStep: no direct dependency on any input.
            let _ = writeln!(o, "      <Unknown index=\"{}\" dependencies=\"\"/>", i + 1);
        }
        o.push_str("    </Outputs>\n    <InitialUnknowns>\n");
        for (i, d) in &outputs {
            let _ = writeln!(o, "      <Unknown index=\"{}\" dependencies=\"{d}\"/>", i + 1);
        }
        o.push_str("    </InitialUnknowns>\n");
    }
    o.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(o)
}

self_hashed!(guid, "@GUID@", text, "GUID");

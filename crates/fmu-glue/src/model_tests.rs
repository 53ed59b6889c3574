//! The checks every FMU crate runs on its model ([`model_tests!`]): the variable table is
//! consistent, its parameters are the registry's, its inputs and outputs the registry's
//! ports, and the checked-in modelDescription.xml (FMI 2.0 and 3.0) has not drifted.

use crate::table::{Causality, Kind};
use crate::Model;
use ftc_core::registry::ports::{self, Kind as PortKind};
use ftc_core::registry::Param;

/// Every element of `table` is a parameter of `M` with the element's core name, and a real
/// one has the entry's range and unit.
pub fn check_params<M: Model, P>(table: &[Param<P>]) -> Result<(), String> {
    let vars = M::variables();
    for e in table {
        for (flat, core) in e.spec.flat.iter().zip(e.spec.elements) {
            let v = vars.iter().find(|v| v.name == *flat).ok_or(format!("no variable {flat}"))?;
            if v.core_name.as_deref() != Some(*core) || v.causality != Causality::Parameter {
                return Err(format!("{flat}: core name {:?}, not parameter {core}", v.core_name));
            }
            if let Kind::Real { range, unit, .. } = &v.kind {
                if (*range, *unit) != (Some(e.spec.range), e.spec.unit) {
                    return Err(format!("{flat}: range {range:?} {unit}, not the registry's"));
                }
            }
        }
    }
    Ok(())
}

/// (name, causality, FMI type, unit) of every input and output, in value-reference order.
pub type PortRow = (String, &'static str, &'static str, String);

/// The rows of `M`'s variable table.
pub fn model_ports<M: Model>() -> Vec<PortRow> {
    let vars = M::variables();
    let io = vars.iter().filter(|v| matches!(v.causality, Causality::Input | Causality::Output));
    io.map(|v| {
        let unit = match &v.kind {
            Kind::Real { unit, .. } => unit.to_string(),
            _ => String::new(),
        };
        (v.name.clone(), v.causality.as_str(), v.type_name(), unit)
    })
    .collect()
}

/// The rows the registry's interface of `model` gives.
pub fn registry_ports(model: &str) -> Result<Vec<PortRow>, String> {
    let i = ports::interface(model).ok_or(format!("no registry interface for {model}"))?;
    Ok(i.ports
        .iter()
        .flat_map(|p| {
            let causality = match p.causality {
                ports::Causality::Input => "input",
                ports::Causality::Output => "output",
            };
            let ty = match p.kind {
                PortKind::Real => "Real",
                PortKind::Boolean => "Boolean",
                PortKind::Integer => "Integer",
            };
            p.elements.iter().map(move |e| (e.to_string(), causality, ty, p.unit.to_string()))
        })
        .collect())
}

/// `M`'s inputs and outputs are the registry's ports, element for element.
pub fn check_ports<M: Model>() -> Result<(), String> {
    let (have, want) = (model_ports::<M>(), registry_ports(M::MODEL_NAME)?);
    match have.iter().zip(&want).position(|(a, b)| a != b) {
        None if have.len() == want.len() => Ok(()),
        at => Err(format!(
            "{}: variable table {:?} vs registry {:?} (of {} and {})",
            M::MODEL_NAME,
            at.map(|k| &have[k]),
            at.map(|k| &want[k]),
            have.len(),
            want.len()
        )),
    }
}

/// The tests every FMU crate repeats: `model_tests!(Model)` or, with a parameter table,
/// `model_tests!(Model, ftc_core::registry::FTC)`.
#[macro_export]
macro_rules! model_tests {
    ($model:ty $(, $table:expr)?) => {
        #[cfg(test)]
        #[allow(clippy::unwrap_used, clippy::panic)]
        mod model_tests {
            use super::*;

            #[test]
            fn table_consistent_and_every_parameter_from_the_registry() {
                $crate::xml::check_table::<$model>().unwrap();
                <$model as $crate::Model>::new().unwrap();
                $($crate::model_tests::check_params::<$model, _>(&$table).unwrap();)?
            }

            #[test]
            fn inputs_and_outputs_are_the_registry_ports() {
                $crate::model_tests::check_ports::<$model>().unwrap();
            }

            #[test]
            fn checked_in_model_description_has_not_drifted() {
                if let Err(e) = $crate::xml::check_no_drift::<$model>(env!("CARGO_MANIFEST_DIR")) {
                    panic!("{e}");
                }
            }

            #[test]
            fn checked_in_fmi3_model_description_has_not_drifted() {
                if let Err(e) = $crate::xml3::check_no_drift::<$model>(env!("CARGO_MANIFEST_DIR"))
                {
                    panic!("{e}");
                }
            }
        }
    };
}

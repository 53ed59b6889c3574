//! The fuzzer's view of an FMI 3.0 description read by fmu-support: the table variables in
//! the FMI 2.0 [`ModelDescription`] shape (Float64 as Real, Int32 as Integer; value
//! reference = position, as in FMI 2.0), so the value generators of both fuzzers read the
//! same fields; what FMI 3.0 adds (the independent variable `time`, the input clock, the
//! interfaces) is kept beside them.

use crate::md::{ModelDescription, Ty, Variable};
use fmu_support::md3;

#[derive(Debug, Clone)]
pub struct ModelDescription3 {
    /// `guid` holds the `instantiationToken`; `vars` the table variables only.
    pub md: ModelDescription,
    /// Value reference of the independent variable (`causality="independent"`).
    pub time_vr: u32,
    /// Value reference of the input clock, for a model that has one.
    pub clock_vr: Option<u32>,
    /// `CoSimulation/@hasEventMode`.
    pub has_event_mode: bool,
    /// A `<ScheduledExecution>` element is present.
    pub scheduled_execution: bool,
}

impl ModelDescription3 {
    /// The checked-in FMI 3.0 description of one of this repo's five FMUs.
    pub fn of(model: &str) -> Result<ModelDescription3, String> {
        let d = md3::ModelDescription::of(model)?;
        ModelDescription3::from_md3(&d).map_err(|e| format!("{model} (FMI 3.0): {e}"))
    }

    /// Scalar Float64, Int32, Boolean, Enumeration and Clock variables only: any other type
    /// is an error (the fuzzer's calls for the types the FMUs lack rely on there being none).
    pub fn from_md3(d: &md3::ModelDescription) -> Result<ModelDescription3, String> {
        let (mut vars, mut time_vr, mut clock_vr) = (Vec::new(), None, None);
        for v in &d.vars {
            let ty = match v.ty.as_str() {
                "Float64" => Ty::Real,
                "Int32" => Ty::Integer,
                "Boolean" => Ty::Boolean,
                "Enumeration" => Ty::Enumeration,
                "Clock" => {
                    clock_vr = Some(v.vr);
                    continue;
                }
                t => {
                    return Err(format!(
                        "`{}` is of type {t}, which the fuzzer assumes absent",
                        v.name
                    ))
                }
            };
            if v.causality == "independent" {
                time_vr = Some(v.vr);
                continue;
            }
            vars.push(Variable {
                name: v.name.clone(),
                vr: v.vr,
                description: v.description.clone(),
                causality: v.causality.clone(),
                variability: v.variability.clone(),
                ty,
                start: v.start.clone(),
                min: v.min,
                max: v.max,
                items: v.items,
                declared_type: v.declared_type.clone(),
            });
        }
        if vars.iter().enumerate().any(|(i, v)| v.vr as usize != i) {
            return Err("table value references are not the positions 0..n".into());
        }
        let md = ModelDescription {
            model: d.model.clone(),
            guid: d.instantiation_token.clone(),
            model_identifier: d.model_identifier.clone(),
            vars,
        };
        Ok(ModelDescription3 {
            md,
            time_vr: time_vr.ok_or("no independent variable")?,
            clock_vr,
            has_event_mode: d.has_event_mode,
            scheduled_execution: d.scheduled_execution,
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn reads_every_checked_in_fmi3_description_like_its_fmi2_twin() {
        for (m, _) in crate::ffi::FMUS {
            let d3 = ModelDescription3::of(m).unwrap();
            let d2 = ModelDescription::of(m).unwrap();
            assert_eq!(d3.md.model, m);
            assert_ne!(d3.md.guid, d2.guid, "{m}: the token differs from the FMI 2.0 GUID");
            assert_eq!(d3.md.vars.len(), d2.vars.len(), "{m}");
            for (a, b) in d3.md.vars.iter().zip(&d2.vars) {
                assert_eq!(
                    (&a.name, a.vr, a.ty, &a.causality, &a.variability),
                    (&b.name, b.vr, b.ty, &b.causality, &b.variability)
                );
                assert_eq!((a.min, a.max, a.items), (b.min, b.max, b.items), "{m}.{}", a.name);
                assert_eq!((&a.start, &a.description), (&b.start, &b.description), "{m}");
            }
            assert_eq!(d3.time_vr, 1_000_000);
            let clocked = m.ends_with("Controller");
            assert_eq!(d3.clock_vr, clocked.then_some(1_000_001), "{m}");
            assert_eq!((d3.has_event_mode, d3.scheduled_execution), (clocked, clocked), "{m}");
        }
    }
}

//! The model's section of `docs/fmu.md`.

use super::common::description;
use crate::table::{Causality, Kind};
use crate::Model;
use std::fmt::Write;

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

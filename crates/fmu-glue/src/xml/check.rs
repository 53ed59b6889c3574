//! The checks of a model's table and of its checked-in descriptions: the table is
//! consistent, and `modelDescription/<Model>.xml` and `modelDescription/fmi3/<Model>.xml`
//! equal what the code generates (the drift check behind each shell's unit test).

use super::common::unit_entry;
use crate::table::{range_text, Causality, Kind};
use crate::Model;
use std::path::Path;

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

/// The drift check of the FMI 2.0 description: `modelDescription/<Model>.xml` must equal
/// what the code generates.
pub fn check_no_drift<M: Model>(manifest_dir: &str) -> Result<(), String> {
    compare_with_file(&checked_in::<M>(manifest_dir, ""), &super::fmi2::model_description::<M>()?)
}

/// The FMI 3.0 drift check: `modelDescription/fmi3/<Model>.xml`.
pub fn check_no_drift3<M: Model>(manifest_dir: &str) -> Result<(), String> {
    compare_with_file(
        &checked_in::<M>(manifest_dir, "fmi3"),
        &super::fmi3::model_description::<M>()?,
    )
}

fn checked_in<M: Model>(manifest_dir: &str, sub: &str) -> std::path::PathBuf {
    Path::new(manifest_dir)
        .join("../../modelDescription")
        .join(sub)
        .join(format!("{}.xml", M::MODEL_NAME))
}

/// Compare a checked-in description with the generated text; the error shows the first
/// differing line and how to bless.
fn compare_with_file(path: &Path, want: &str) -> Result<(), String> {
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

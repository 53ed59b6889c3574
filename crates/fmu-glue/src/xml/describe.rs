//! The `<Model>-describe` binary of each shell: every generated text on standard output
//! (used by `cargo xtask fmu`).

use super::check::check_table;
use super::{fmi2, fmi3, html, markdown, terminals};
use crate::Model;

/// Entry point of each shell's `<Model>-describe` binary: `xml` prints
/// modelDescription.xml, `html` prints documentation/index.html, `md` its section of
/// `docs/fmu.md` (used by `cargo xtask fmu`).
pub fn describe_main<M: Model>() -> std::process::ExitCode {
    let what = std::env::args().nth(1).unwrap_or_default();
    let text = match what.as_str() {
        "xml" => check_table::<M>().and_then(|_| fmi2::model_description::<M>()),
        "xml3" => check_table::<M>().and_then(|_| fmi3::model_description::<M>()),
        "terminals" => Ok(terminals::terminals_and_icons::<M>().unwrap_or_default()),
        "html" => html::documentation::<M>(false),
        "html3" => html::documentation::<M>(true),
        "guid" => fmi2::guid::<M>(),
        "token" => fmi3::token::<M>(),
        "md" => markdown::markdown::<M>(),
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

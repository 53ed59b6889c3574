//! The FMI 3.0 files under the path the FMU crates use: the description and token
//! ([`crate::xml::fmi3`]), the terminals ([`crate::xml::terminals`]) and the drift check of
//! `modelDescription/fmi3/<Model>.xml`.

pub use crate::xml::check::check_no_drift3 as check_no_drift;
pub use crate::xml::fmi3::{model_description, token};
pub use crate::xml::terminals::{terminals_and_icons, terminals_of, Terminal, TERMINALS};

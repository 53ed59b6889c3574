//! The files generated from the variable table the binary uses: modelDescription.xml of
//! FMI 2.0 ([`fmi2`]) and FMI 3.0 ([`fmi3`]) with the parts both share ([`common`]), the
//! FMI 3.0 terminals ([`terminals`]), documentation/index.html ([`html`]), the model's
//! section of docs/fmu.md ([`markdown`](mod@markdown)), the table and drift checks
//! ([`check`]) and the `<Model>-describe` entry point ([`describe`]). The FMI 3.0 items are
//! also reachable as [`crate::xml3`].

pub mod check;
pub mod common;
pub mod describe;
pub mod fmi2;
pub mod fmi3;
pub mod html;
pub mod markdown;
pub mod terminals;

pub use check::{check_no_drift, check_table};
pub use common::escape;
pub use describe::describe_main;
pub use fmi2::{guid, model_description};
pub use html::documentation;
pub use markdown::markdown;

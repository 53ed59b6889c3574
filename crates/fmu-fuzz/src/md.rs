//! The checked-in `modelDescription/<Model>.xml`, read with the reader shared with
//! fmu-harness (crate `fmu-support`).

pub use fmu_support::md::{parse, ModelDescription, Ty, Variable};

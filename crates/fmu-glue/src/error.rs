//! Why a model refused to initialize or step: the core's typed errors, carried as they are
//! so the glue can name the FMU variable without reading message text.

use ftc_core::{ParamError, UpdateError};
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter outside its registry range, or an inconsistent combination.
    Param(ParamError),
    /// A controller update refused (non-finite input, bad step).
    Update(UpdateError),
    /// Anything else (e.g. a plant state that became non-finite), already a sentence.
    Other(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Param(e) => e.fmt(f),
            ModelError::Update(e) => e.fmt(f),
            ModelError::Other(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Param(e)
    }
}
impl From<UpdateError> for ModelError {
    fn from(e: UpdateError) -> Self {
        ModelError::Update(e)
    }
}
impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError::Other(s)
    }
}

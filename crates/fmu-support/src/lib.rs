//! # fmu-support
//!
//! What the test importers of this repo share, so each FMI fact is written once:
//! - [`loader`]: loading an FMU's shared library (dlopen/LoadLibrary) and resolving a symbol;
//! - [`status`]: the FMI status codes and their names (2.0 and 3.0);
//! - [`log`]: the log sink an importer's logger writes into (printf escapes checked);
//! - [`callbacks`]: the loggers (FMI 2.0, 3.0) writing into it, allocateMemory/freeMemory;
//! - [`md`]: one reader for `modelDescription.xml` (GUID, model identifier, every
//!   ScalarVariable with its type, start, range and enumeration size);
//! - [`md3`]: the same for an FMI 3.0 `modelDescription.xml` (instantiation token, model
//!   identifier, event mode, Scheduled Execution, every variable element with its type,
//!   start, range and enumeration size).
//!
//! `fmu-fuzz` drives the FMUs through fmi-sys's typed functions over a library opened here;
//! `fmu-harness` (cross-built) resolves the few functions it calls with [`loader::sym`]. All
//! of them and the FFI benchmark give the FMUs the [`callbacks`] here; all read the model
//! description here.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod callbacks;
pub mod loader;
pub mod log;
pub mod md;
pub mod md3;
pub mod status;

//! # fmu-support
//!
//! What the two test importers of this repo share, so each FMI fact is written once:
//! - [`status`]: the FMI 2.0 status codes and their names;
//! - [`md`]: one reader for `modelDescription.xml` (GUID, model identifier, every
//!   ScalarVariable with its type, start, range and enumeration size);
//! - [`md3`]: the same for an FMI 3.0 `modelDescription.xml` (instantiation token, model
//!   identifier, every variable element with its type and start).
//!
//! `fmu-fuzz` drives the FMUs through fmi-sys's typed functions; `fmu-harness` is cross-built
//! and declares the few functions it calls itself. Both read the model description here.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod md;
pub mod md3;
pub mod status;

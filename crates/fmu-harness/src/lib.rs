//! # fmu-harness
//!
//! A test-only FMI 2.0 / FMI 3.0 Co-Simulation importer ([`fmi::Unit`]), with hand-declared
//! C signatures so that it cross-builds for every platform the FMUs ship; the `fmu-harness`
//! binary (closed loop, [`run`]) runs it there, and fmu-fuzz's parameter, thread and soak
//! checks use it natively.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod csv;
pub mod fmi;
pub mod run;

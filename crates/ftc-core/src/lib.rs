//! # ftc-core
//!
//! Adaptive fault-tolerant attitude control of a quadrotor against inertia uncertainty,
//! actuator faults, saturation and state constraints — Yang, Zou, Li, Shi, Fu, *Drones*
//! 2023, 7, 107. Equations are cited by their number in the paper; `docs/paper-map.md`
//! maps every one to code.
//!
//! - [`plant`]: eqs. (1)–(9), the rigid-body attitude plant with J* + ΔJ; optionally with
//!   the rotor-level actuators of [`rotor`] and the published airframes of [`airframe`].
//! - [`ftc`]: eqs. (17)–(43), the controller ([`Ftc`]).
//! - [`smc_ndo`]: the Case 2 baseline ([`SmcNdo`]).
//! - [`pid`]: a PX4-style cascaded attitude-P / rate-PID baseline ([`Pid`]).
//! - the reference γc(t): [`reference`].
//! - `scenario`, `sim`, `metrics` (feature `std`): scenario files, the closed loop and its figures.
//!
//! The crate is `no_std` without the default `std` feature; every per-step path is
//! allocation-free and built on nalgebra's fixed-size types.
#![cfg_attr(not(feature = "std"), no_std)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

#[cfg(feature = "alloc")]
extern crate alloc;

pub mod actuator;
pub mod airframe;
#[cfg(feature = "alloc")]
pub mod airframe_file;
pub mod controller;
pub mod disturbance;
pub mod error;
pub mod ftc;
pub mod inertia;
pub mod input_stage;
pub mod kinematics;
pub mod math;
pub mod nussbaum;
pub mod pid;
pub mod plant;
pub mod rbf;
pub mod reference;
pub mod registry;
pub mod rotor;
pub mod sensor;
pub mod smc_ndo;
pub mod state;
pub mod types;

#[cfg(feature = "std")]
pub mod metrics;
#[cfg(feature = "std")]
pub mod scenario;
#[cfg(feature = "std")]
pub mod sim;

pub use airframe::Airframe;
pub use controller::{AttitudeLaw, Controller, ControllerParams};
pub use error::{ParamError, Range, UpdateError, UpdateResult};
pub use ftc::{Ftc, FtcAblation, FtcParams, FtcStatus, HardenedRepairs, Law, PenaltyMode};
pub use inertia::EccentricModel;
pub use input_stage::{InputStage, InputStageParams};
pub use pid::{Pid, PidParams, PidStatus};
pub use plant::{Plant, PlantOutput, PlantParams, StepError};
pub use reference::{ReferenceProfile, Signal};
pub use rotor::RotorParams;
pub use sensor::{Sensor, SensorParams};
pub use smc_ndo::{SmcNdo, SmcNdoParams, SmcNdoStatus};
pub use types::{Measurement, Moments, Reference, Vec3};

/// The README's Rust blocks ("The core in 20 lines"), compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

//! One type for "any of the controllers", so the simulator and the shells pick at run time.

use crate::error::{ParamError, UpdateError};
use crate::ftc::{Ftc, FtcParams};
use crate::pid::{Pid, PidParams};
use crate::smc_ndo::{SmcNdo, SmcNdoParams};
use crate::types::{Measurement, Moments, Reference};
#[cfg(feature = "alloc")]
use serde::{Deserialize, Serialize};

/// Which controller and its parameters (the scenario file's `controller`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "alloc",
    derive(Serialize, Deserialize),
    serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)
)]
// FtcParams is much larger than SmcNdoParams; the value is built once per run, and a Box
// would put an allocation into the no_std construction path.
#[allow(clippy::large_enum_variant)]
pub enum ControllerParams {
    Ftc {
        #[cfg_attr(feature = "alloc", serde(default))]
        params: FtcParams,
    },
    SmcNdo {
        #[cfg_attr(feature = "alloc", serde(default))]
        params: SmcNdoParams,
    },
    Pid {
        #[cfg_attr(feature = "alloc", serde(default))]
        params: PidParams,
    },
}

impl Default for ControllerParams {
    fn default() -> Self {
        ControllerParams::Ftc { params: FtcParams::default() }
    }
}

impl ControllerParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        match self {
            ControllerParams::Ftc { params } => params.validate(),
            ControllerParams::SmcNdo { params } => params.validate(),
            ControllerParams::Pid { params } => params.validate(),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            ControllerParams::Ftc { .. } => "ftc",
            ControllerParams::SmcNdo { .. } => "smc_ndo",
            ControllerParams::Pid { .. } => "pid",
        }
    }
}

/// A running controller of either kind. The FTC variant is large (its critic history);
/// box it where stack space is scarce.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum Controller {
    Ftc(Ftc),
    SmcNdo(SmcNdo),
    Pid(Pid),
}

impl Controller {
    pub fn new(p: &ControllerParams) -> Result<Self, ParamError> {
        Ok(match p {
            ControllerParams::Ftc { params } => Controller::Ftc(Ftc::new(*params)?),
            ControllerParams::SmcNdo { params } => Controller::SmcNdo(SmcNdo::new(*params)?),
            ControllerParams::Pid { params } => Controller::Pid(Pid::new(*params)?),
        })
    }

    pub fn update(
        &mut self,
        m: &Measurement,
        r: &Reference,
        dt: f64,
    ) -> Result<Moments, UpdateError> {
        match self {
            Controller::Ftc(c) => c.update(m, r, dt),
            Controller::SmcNdo(c) => c.update(m, r, dt),
            Controller::Pid(c) => c.update(m, r, dt),
        }
    }

    pub fn reset(&mut self) {
        match self {
            Controller::Ftc(c) => c.reset(),
            Controller::SmcNdo(c) => c.reset(),
            Controller::Pid(c) => c.reset(),
        }
    }
}

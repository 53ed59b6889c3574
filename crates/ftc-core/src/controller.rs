//! What every attitude controller offers ([`AttitudeLaw`]), and one type for "any of the
//! controllers" ([`Controller`]), so the simulator and the shells pick at run time.

use crate::error::{ParamError, UpdateError, UpdateResult};
use crate::ftc::{Ftc, FtcParams, FtcStatus};
use crate::pid::{Pid, PidParams, PidStatus};
use crate::smc_ndo::{SmcNdo, SmcNdoParams, SmcNdoStatus};
use crate::types::{Measurement, Reference};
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

/// An attitude controller as its shells see it: built from its parameters, one update per
/// sample, a reset, and the diagnostics of the last update. The FMUs, `quad_ftc` and the
/// simulator drive every controller through this and nothing else.
pub trait AttitudeLaw: Sized {
    type Params: Copy;
    type Status;
    /// The scenario file's `controller.type`.
    const NAME: &'static str;
    /// Validates `params` and builds the controller in its initial state.
    fn new(params: Self::Params) -> Result<Self, ParamError>;
    /// One sample: the commanded body moments τ (N·m). A non-finite input is refused and
    /// leaves the state untouched.
    fn update(&mut self, m: &Measurement, r: &Reference, dt: f64) -> UpdateResult;
    /// Back to the initial state, parameters kept.
    fn reset(&mut self);
    fn params(&self) -> &Self::Params;
    /// Replaces the parameters live, adaptive states kept; invalid ones are refused.
    fn set_params(&mut self, params: Self::Params) -> Result<(), ParamError>;
    /// Diagnostics of the last update.
    fn status(&self) -> &Self::Status;
    /// (state updates refused for a non-finite value, inputs refused), both cumulative.
    fn rejections(&self) -> (u32, u32);
    /// The saturation feedback before the next `update`: the moment the allocator realised
    /// from the last command (N·m), `None` = not connected. A law without anti-windup on it
    /// ignores it.
    fn set_allocated(&mut self, _allocated: Option<[f64; 3]>) -> Result<(), UpdateError> {
        Ok(())
    }
}

// Each controller already has these as inherent methods; the trait names what they share.
macro_rules! attitude_law {
    ($law:ty, $params:ty, $status:ty, $name:literal $(, $feedback:ident)?) => {
        impl AttitudeLaw for $law {
            type Params = $params;
            type Status = $status;
            const NAME: &'static str = $name;
            fn new(params: $params) -> Result<Self, ParamError> {
                <$law>::new(params)
            }
            fn update(&mut self, m: &Measurement, r: &Reference, dt: f64) -> UpdateResult {
                <$law>::update(self, m, r, dt)
            }
            fn reset(&mut self) {
                <$law>::reset(self)
            }
            fn params(&self) -> &$params {
                <$law>::params(self)
            }
            fn set_params(&mut self, params: $params) -> Result<(), ParamError> {
                <$law>::set_params(self, params)
            }
            fn status(&self) -> &$status {
                <$law>::status(self)
            }
            fn rejections(&self) -> (u32, u32) {
                let s = <$law>::status(self);
                (s.rejected_updates, s.rejected_inputs)
            }
            $(
                fn $feedback(&mut self, a: Option<[f64; 3]>) -> Result<(), UpdateError> {
                    <$law>::$feedback(self, a)
                }
            )?
        }
    };
}
attitude_law!(Ftc, FtcParams, FtcStatus, "ftc", set_allocated);
attitude_law!(SmcNdo, SmcNdoParams, SmcNdoStatus, "smc_ndo");
attitude_law!(Pid, PidParams, PidStatus, "pid");

/// A running controller of any kind. The FTC variant is large (its critic history);
/// box it where stack space is scarce.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum Controller {
    Ftc(Ftc),
    SmcNdo(SmcNdo),
    Pid(Pid),
}

/// `each!(controller, c => expr)`: `expr` with `c` bound to whichever controller runs.
macro_rules! each {
    ($ctrl:expr, $c:ident => $e:expr) => {
        match $ctrl {
            Controller::Ftc($c) => $e,
            Controller::SmcNdo($c) => $e,
            Controller::Pid($c) => $e,
        }
    };
}

impl Controller {
    pub fn new(p: &ControllerParams) -> Result<Self, ParamError> {
        Ok(match p {
            ControllerParams::Ftc { params } => Controller::Ftc(Ftc::new(*params)?),
            ControllerParams::SmcNdo { params } => Controller::SmcNdo(SmcNdo::new(*params)?),
            ControllerParams::Pid { params } => Controller::Pid(Pid::new(*params)?),
        })
    }

    pub fn update(&mut self, m: &Measurement, r: &Reference, dt: f64) -> UpdateResult {
        each!(self, c => AttitudeLaw::update(c, m, r, dt))
    }

    pub fn reset(&mut self) {
        each!(self, c => AttitudeLaw::reset(c))
    }

    /// [`AttitudeLaw::set_allocated`] of the running controller.
    pub fn set_allocated(&mut self, allocated: Option<[f64; 3]>) -> Result<(), UpdateError> {
        each!(self, c => AttitudeLaw::set_allocated(c, allocated))
    }

    /// The scenario file's `controller.type` of the running controller.
    pub fn name(&self) -> &'static str {
        fn name_of<L: AttitudeLaw>(_: &L) -> &'static str {
            L::NAME
        }
        each!(self, c => name_of(c))
    }

    /// (state updates refused, inputs refused) of the running controller.
    pub fn rejections(&self) -> (u32, u32) {
        each!(self, c => AttitudeLaw::rejections(c))
    }
}

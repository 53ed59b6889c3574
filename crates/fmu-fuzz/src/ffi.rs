//! Finding and loading an FMU's shared library, bound by fmi-sys, and fmu-support's
//! callbacks (logger, allocateMemory, freeMemory, componentEnvironment) as fmi-sys's type.

use fmi_sys::fmi2::*;
pub use fmu_harness::fmi::Unit;
use fmu_support::callbacks::Callbacks2;
use std::path::PathBuf;

pub use fmu_support::log::{LogEntry, LogSink};
pub use fmu_support::status::{status_name, DISCARD, ERROR, FATAL, OK, PENDING, WARNING};

// The shared status codes have fmi-sys's (the header's) type and values.
const _: [fmi2Status; 6] = [OK, WARNING, DISCARD, ERROR, FATAL, PENDING];
const _: () = assert!(
    OK == fmi2Status_fmi2OK
        && WARNING == fmi2Status_fmi2Warning
        && DISCARD == fmi2Status_fmi2Discard
        && ERROR == fmi2Status_fmi2Error
        && FATAL == fmi2Status_fmi2Fatal
        && PENDING == fmi2Status_fmi2Pending
);

/// The five FMUs: model identifier and cargo library name.
pub const FMUS: [(&str, &str); 5] = [
    ("FtcController", "fmu_ftc_controller"),
    ("SmcNdoController", "fmu_smc_ndo_controller"),
    ("PidController", "fmu_pid_controller"),
    ("QuadrotorPlant", "fmu_quadrotor_plant"),
    ("AttitudeReference", "fmu_attitude_reference"),
];

/// Where the shared library of `model` is: `$FMU_LIB_DIR/lib<crate>.so` or
/// `$FMU_LIB_DIR/<Model>.so` (`.dll`, `.dylib` elsewhere) if that variable is
/// set, else next to the running executable (`target/<profile>/deps/`, where cargo puts the
/// cdylibs of this crate's dependencies, then `target/<profile>/`).
pub fn find_library(model: &str) -> Result<PathBuf, String> {
    let krate = FMUS
        .iter()
        .find(|(m, _)| *m == model)
        .map(|(_, c)| *c)
        .ok_or_else(|| format!("unknown FMU `{model}`"))?;
    let file = format!("{}{krate}{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX);
    let mut dirs: Vec<PathBuf> = Vec::new();
    if let Some(d) = std::env::var_os("FMU_LIB_DIR") {
        dirs.push(PathBuf::from(d));
    } else {
        let exe = std::env::current_exe().map_err(|e| format!("current_exe: {e}"))?;
        if let Some(dir) = exe.parent() {
            dirs.push(dir.join("deps"));
            dirs.push(dir.to_path_buf());
            if let Some(up) = dir.parent() {
                dirs.push(up.to_path_buf());
            }
        }
    }
    // Inside an unpacked .fmu (binaries/<platform>/) the library is named after the model.
    let fmi_name = format!("{model}{}", std::env::consts::DLL_SUFFIX);
    for d in &dirs {
        for f in [&file, &fmi_name] {
            let p = d.join(f);
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    Err(format!(
        "{file} not found in {dirs:?}; build it with `cargo build -p fmu-fuzz` (or set \
        FMU_LIB_DIR)"
    ))
}

/// One of the five FMUs as the well-behaved checks use it: its library and checked-in FMI
/// 2.0 description, instantiated through fmu-harness's importer.
pub struct Fmu {
    pub path: PathBuf,
    pub md: crate::md::ModelDescription,
}

impl Fmu {
    pub fn load(model: &str) -> Result<Fmu, String> {
        Ok(Fmu { path: find_library(model)?, md: crate::md::ModelDescription::of(model)? })
    }

    /// A new Co-Simulation instance (resource location `file:///tmp`: the FMUs read none).
    pub fn instance(&self, name: &str) -> Result<Unit, String> {
        Unit::open(&self.path, &self.md, name, std::path::Path::new("/tmp"))
    }
}

/// One FMI version's functions: fmi-sys's binding of a library loaded through fmu-support,
/// with every function required (a missing symbol is an error at load, not a panic at the
/// call) and the six FMU-state functions taken out for the flows both versions share.
macro_rules! api {
    ($(#[$doc:meta])* $api:ident($binding:ty, $byte:ty);
     states: $get:ident $set:ident $free:ident $size:ident $ser:ident $de:ident;
     $($sym:ident)*) => {
        $(#[$doc])*
        pub struct $api {
            b: $binding,
            pub(crate) states: $crate::states::StateFns<$byte>,
        }
        impl std::ops::Deref for $api {
            type Target = $binding;
            fn deref(&self) -> &$binding {
                &self.b
            }
        }
        impl $crate::ffi::Binding for $api {
            type Byte = $byte;
            fn states(&self) -> $crate::states::StateFns<$byte> {
                self.states
            }
        }
        impl $api {
            /// Load the library and resolve every symbol.
            pub fn load(path: &std::path::Path) -> Result<$api, String> {
                let at = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
                // SAFETY: each symbol has the header's signature (checked by the glue's
                // `const _: fmi…TYPE` assertions at build time).
                let b = unsafe { <$binding>::from_library(fmu_support::loader::open(path)?) }
                    .map_err(|e| at(&e))?;
                $(b.$sym.as_ref().map_err(|e| at(e))?;)*
                let states = $crate::states::StateFns {
                    get: *b.$get.as_ref().map_err(|e| at(e))?,
                    set: *b.$set.as_ref().map_err(|e| at(e))?,
                    free: *b.$free.as_ref().map_err(|e| at(e))?,
                    size: *b.$size.as_ref().map_err(|e| at(e))?,
                    serialize: *b.$ser.as_ref().map_err(|e| at(e))?,
                    deserialize: *b.$de.as_ref().map_err(|e| at(e))?,
                };
                Ok($api { b, states })
            }
        }
    };
}
pub(crate) use api;

/// A loaded binding of one FMI version: its FMU-state functions.
pub trait Binding {
    /// `fmi2Byte` or `fmi3Byte`.
    type Byte;
    fn states(&self) -> crate::states::StateFns<Self::Byte>;
}

api! {
    /// Every fmi2* function of one loaded FMU library.
    Api(Fmi2Binding, fmi2Byte);
    states: fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
        fmi2SerializeFMUstate fmi2DeSerializeFMUstate;
    fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
    fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
    fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetDirectionalDerivative
    fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode
    fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives
    fmi2GetEventIndicators fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates
    fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep
    fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus
    fmi2GetStringStatus
}

pub use fmu_support::callbacks::{ALLOCATIONS, FREES};

// fmu-support's callback struct is the header's, as fmi-sys binds it.
const _: () = assert!(
    size_of::<Callbacks2>() == size_of::<fmi2CallbackFunctions>()
        && align_of::<Callbacks2>() == align_of::<fmi2CallbackFunctions>()
);

/// The callback struct an importer passes to fmi2Instantiate, logging into `sink`
/// (fmu-support's, as fmi-sys's type: each field has the same type in both).
pub fn callbacks(sink: &LogSink) -> fmi2CallbackFunctions {
    let c = fmu_support::callbacks::callbacks2(sink);
    fmi2CallbackFunctions {
        logger: c.logger,
        allocateMemory: c.allocate_memory,
        freeMemory: c.free_memory,
        stepFinished: c.step_finished,
        componentEnvironment: c.component_environment,
    }
}

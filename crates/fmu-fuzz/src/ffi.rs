//! Loading an FMU's shared library through libloading, and the callbacks an importer gives
//! to `fmi2Instantiate` (logger, allocateMemory, freeMemory, componentEnvironment).

use fmi_sys::fmi2::*;
use std::ffi::{c_void, CStr};
use std::os::raw::c_char;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};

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

/// Allocations made through our allocateMemory / freeMemory (the FMUs declare
/// canNotUseMemoryManagementFunctions = true, so these stay 0; counted to show it).
pub static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
pub static FREES: AtomicU64 = AtomicU64::new(0);

/// A C string from the FMU as text (`<NULL>` for NULL).
///
/// # Safety
/// `p` is NULL or NUL-terminated.
pub(crate) unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger. FMI declares it variadic (printf-style); the glue passes a complete message
/// with `%` escaped as `%%` and no further arguments, so a non-variadic function with the
/// five fixed parameters receives them correctly (x86-64 System V and AArch64 pass the fixed
/// arguments of a variadic call exactly like a normal call).
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    // SAFETY: env is the componentEnvironment we passed.
    if let Some(sink) = unsafe { sink(env) } {
        // SAFETY: NUL-terminated strings from the FMU.
        let (instance, category, raw) = unsafe { (text(instance), text(category), text(message)) };
        sink.push_printf(instance, status, category, &raw);
    }
}

/// The sink an instance logs into: the environment given at instantiation (or none).
///
/// # Safety
/// `env` is NULL or a [`LogSink`] that outlives the instance.
pub(crate) unsafe fn sink<'a>(env: *mut c_void) -> Option<&'a LogSink> {
    // SAFETY: the caller's contract.
    unsafe { (env as *const LogSink).as_ref() }
}

unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: plain calloc, as the standard specifies for allocateMemory.
    unsafe { libc_calloc(n, size) }
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    FREES.fetch_add(1, Ordering::Relaxed);
    // SAFETY: p came from allocate_memory (or is NULL, which free accepts).
    unsafe { libc_free(p) }
}

extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}

/// The callback struct an importer passes to fmi2Instantiate, logging into `sink`.
pub fn callbacks(sink: &LogSink) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    let fixed: Fixed = logger;
    type Variadic = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    );
    // SAFETY: see `logger`: same fixed parameters, no variadic arguments are ever read.
    let variadic: Variadic = unsafe { std::mem::transmute::<Fixed, Variadic>(fixed) };
    fmi2CallbackFunctions {
        logger: Some(variadic),
        allocateMemory: Some(allocate_memory),
        freeMemory: Some(free_memory),
        stepFinished: None,
        componentEnvironment: sink as *const LogSink as *mut c_void,
    }
}

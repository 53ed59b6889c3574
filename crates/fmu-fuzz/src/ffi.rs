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

/// A struct of every function of one FMI version, resolved from one loaded library.
macro_rules! api {
    ($(#[$doc:meta])* $api:ident; $($field:ident : $ty:ident = $sym:literal,)*) => {
        $(#[$doc])*
        pub struct $api {
            pub path: std::path::PathBuf,
            $(pub $field: <$ty as $crate::ffi::Unwrap>::F,)*
            _lib: libloading::Library,
        }
        impl $api {
            /// Load the library and resolve every symbol (a missing one is an error).
            pub fn load(path: &std::path::Path) -> Result<$api, String> {
                // SAFETY: loading a shared library runs its initialisers; ours are Rust cdylibs
                // with none of their own.
                let lib = unsafe { libloading::Library::new(path) }
                    .map_err(|e| format!("{}: {e}", path.display()))?;
                $(
                    // SAFETY: the symbol has the signature of the header's type (checked by
                    // the glue's `const _: fmi…TYPE` assertions at build time).
                    let $field: $ty = *unsafe { lib.get::<$ty>($sym) }
                        .map_err(|e| format!("{}: {e}", path.display()))?;
                    let $field = $field.ok_or_else(|| format!("{} is NULL", stringify!($field)))?;
                )*
                Ok($api { path: path.to_path_buf(), $($field,)* _lib: lib })
            }
        }
    };
}
pub(crate) use api;

/// The function type inside an `Option<fn>` binding type.
pub trait Unwrap {
    type F: Copy;
}
impl<F: Copy> Unwrap for Option<F> {
    type F = F;
}

type GetTypesPlatform = Option<unsafe extern "C" fn() -> *const c_char>;

api! {
    /// Every fmi2* function of one loaded FMU library.
    Api;
    get_types_platform: GetTypesPlatform = b"fmi2GetTypesPlatform\0",
    get_version: GetTypesPlatform = b"fmi2GetVersion\0",
    set_debug_logging: fmi2SetDebugLoggingTYPE = b"fmi2SetDebugLogging\0",
    instantiate: fmi2InstantiateTYPE = b"fmi2Instantiate\0",
    free_instance: fmi2FreeInstanceTYPE = b"fmi2FreeInstance\0",
    setup_experiment: fmi2SetupExperimentTYPE = b"fmi2SetupExperiment\0",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = b"fmi2EnterInitializationMode\0",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = b"fmi2ExitInitializationMode\0",
    terminate: fmi2TerminateTYPE = b"fmi2Terminate\0",
    reset: fmi2ResetTYPE = b"fmi2Reset\0",
    get_real: fmi2GetRealTYPE = b"fmi2GetReal\0",
    get_integer: fmi2GetIntegerTYPE = b"fmi2GetInteger\0",
    get_boolean: fmi2GetBooleanTYPE = b"fmi2GetBoolean\0",
    get_string: fmi2GetStringTYPE = b"fmi2GetString\0",
    set_real: fmi2SetRealTYPE = b"fmi2SetReal\0",
    set_integer: fmi2SetIntegerTYPE = b"fmi2SetInteger\0",
    set_boolean: fmi2SetBooleanTYPE = b"fmi2SetBoolean\0",
    set_string: fmi2SetStringTYPE = b"fmi2SetString\0",
    get_fmu_state: fmi2GetFMUstateTYPE = b"fmi2GetFMUstate\0",
    set_fmu_state: fmi2SetFMUstateTYPE = b"fmi2SetFMUstate\0",
    free_fmu_state: fmi2FreeFMUstateTYPE = b"fmi2FreeFMUstate\0",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = b"fmi2SerializedFMUstateSize\0",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = b"fmi2SerializeFMUstate\0",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = b"fmi2DeSerializeFMUstate\0",
    get_directional_derivative:
        fmi2GetDirectionalDerivativeTYPE = b"fmi2GetDirectionalDerivative\0",
    enter_event_mode: fmi2EnterEventModeTYPE = b"fmi2EnterEventMode\0",
    new_discrete_states: fmi2NewDiscreteStatesTYPE = b"fmi2NewDiscreteStates\0",
    enter_continuous_time_mode: fmi2EnterContinuousTimeModeTYPE = b"fmi2EnterContinuousTimeMode\0",
    completed_integrator_step: fmi2CompletedIntegratorStepTYPE = b"fmi2CompletedIntegratorStep\0",
    set_time: fmi2SetTimeTYPE = b"fmi2SetTime\0",
    set_continuous_states: fmi2SetContinuousStatesTYPE = b"fmi2SetContinuousStates\0",
    get_derivatives: fmi2GetDerivativesTYPE = b"fmi2GetDerivatives\0",
    get_event_indicators: fmi2GetEventIndicatorsTYPE = b"fmi2GetEventIndicators\0",
    get_continuous_states: fmi2GetContinuousStatesTYPE = b"fmi2GetContinuousStates\0",
    get_nominals: fmi2GetNominalsOfContinuousStatesTYPE = b"fmi2GetNominalsOfContinuousStates\0",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = b"fmi2SetRealInputDerivatives\0",
    get_real_output_derivatives:
        fmi2GetRealOutputDerivativesTYPE = b"fmi2GetRealOutputDerivatives\0",
    do_step: fmi2DoStepTYPE = b"fmi2DoStep\0",
    cancel_step: fmi2CancelStepTYPE = b"fmi2CancelStep\0",
    get_status: fmi2GetStatusTYPE = b"fmi2GetStatus\0",
    get_real_status: fmi2GetRealStatusTYPE = b"fmi2GetRealStatus\0",
    get_integer_status: fmi2GetIntegerStatusTYPE = b"fmi2GetIntegerStatus\0",
    get_boolean_status: fmi2GetBooleanStatusTYPE = b"fmi2GetBooleanStatus\0",
    get_string_status: fmi2GetStringStatusTYPE = b"fmi2GetStringStatus\0",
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
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogSink we passed as componentEnvironment; it outlives the instance.
    let sink = unsafe { &*(env as *const LogSink) };
    // SAFETY: NUL-terminated strings from the FMU.
    let (instance, category, raw) = unsafe { (text(instance), text(category), text(message)) };
    sink.push_printf(instance, status, category, &raw);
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
    // SAFETY: see `logger`: same fixed parameters, no variadic arguments are ever read.
    let variadic: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(fixed)
    });
    fmi2CallbackFunctions {
        logger: variadic,
        allocateMemory: Some(allocate_memory),
        freeMemory: Some(free_memory),
        stepFinished: None,
        componentEnvironment: sink as *const LogSink as *mut c_void,
    }
}

//! One FMU binary, loaded and instantiated for Co-Simulation: FMI 2.0 (`fmi2*`) or FMI 3.0
//! (`fmi3*`), chosen by the `fmiVersion` of the FMU's modelDescription.xml. Only the calls
//! the importer makes are declared, with their C signatures (fmi2FunctionTypes.h,
//! fmi3FunctionTypes.h): instantiate, initialise, set/get floating-point values and set
//! integers, step, terminate, free. The callbacks and the log sink are fmu-support's.

use std::ffi::{c_char, c_int, c_void, CString};
use std::path::Path;

use fmu_support::callbacks::{callbacks2, logger3_for, Callbacks2, Logger3};
use fmu_support::loader::{open, sym};
use fmu_support::log::LogSink;
use fmu_support::md::{self, Ty};
use fmu_support::md3;
use fmu_support::status::{status_name, status_name3, Status, ERROR, OK};
use libloading::Library;

/// One model variable as both versions describe it.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    /// FMI 2.0 Real or FMI 3.0 Float64: the only type the harness sets and reads.
    pub float: bool,
}

impl Var {
    fn new(name: &str, vr: u32, causality: &str, variability: &str, float: bool) -> Var {
        let (name, causality, variability) = (name.into(), causality.into(), variability.into());
        Var { name, vr, causality, variability, float }
    }
}

impl From<&md::Variable> for Var {
    fn from(v: &md::Variable) -> Var {
        Var::new(&v.name, v.vr, &v.causality, &v.variability, v.ty == Ty::Real)
    }
}

impl From<&md3::Variable> for Var {
    fn from(v: &md3::Variable) -> Var {
        Var::new(&v.name, v.vr, &v.causality, &v.variability, v.ty == "Float64")
    }
}

type Component = *mut c_void;

// --- FMI 2.0 ---

type Instantiate2 = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks2,
    c_int,
    c_int,
) -> Component;
type SetupExperiment2 = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type OneArg = unsafe extern "C" fn(Component) -> Status;
type Free = unsafe extern "C" fn(Component);
type GetReal2 = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
type SetReal2 = unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
type SetInteger2 = unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status;
type DoStep2 = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;

type Api2 = Fns<OneArg, OneArg, GetReal2, SetReal2, SetInteger2, DoStep2>;

// --- FMI 3.0 ---

/// `fmi3InstantiateCoSimulation`; fmi3Boolean is C `bool` (Rust `bool` has its ABI).
type Instantiate3 = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<Logger3>,
    *const c_void,
) -> Component;
type EnterInit3 = unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> Status;
type GetFloat64 = unsafe extern "C" fn(Component, *const u32, usize, *mut f64, usize) -> Status;
type SetFloat64 = unsafe extern "C" fn(Component, *const u32, usize, *const f64, usize) -> Status;
type SetInt32 = unsafe extern "C" fn(Component, *const u32, usize, *const i32, usize) -> Status;
type DoStep3 = unsafe extern "C" fn(
    Component,
    f64,
    f64,
    bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> Status;

type Api3 = Fns<EnterInit3, OneArg, GetFloat64, SetFloat64, SetInt32, DoStep3>;

/// The functions the importer calls, of either version (`E`: enter initialisation, `O`: the
/// one-argument calls, `G`/`S`: get/set the float type, `I`: set the 32-bit integer type,
/// `D`: step).
struct Fns<E, O, G, S, I, D> {
    enter_init: E,
    exit_init: O,
    terminate: O,
    free: Free,
    get: G,
    set: S,
    set_int: I,
    do_step: D,
}

impl<E: Copy, O: Copy, G: Copy, S: Copy, I: Copy, D: Copy> Fns<E, O, G, S, I, D> {
    /// `fmi<v>EnterInitializationMode`, ..., `fmi<v>Get<float>`, `fmi<v>Set<float>`,
    /// `fmi<v>Set<int>`.
    ///
    /// # Safety
    /// The type parameters are the C signatures of those functions of FMI `v`.
    unsafe fn load(lib: &Library, v: u8, float: &str, int: &str) -> Result<Self, String> {
        let f = |name: &str| format!("fmi{v}{name}");
        // SAFETY: the caller names the types.
        unsafe {
            Ok(Fns {
                enter_init: sym(lib, &f("EnterInitializationMode"))?,
                exit_init: sym(lib, &f("ExitInitializationMode"))?,
                terminate: sym(lib, &f("Terminate"))?,
                free: sym(lib, &f("FreeInstance"))?,
                get: sym(lib, &f(&format!("Get{float}")))?,
                set: sym(lib, &f(&format!("Set{float}")))?,
                set_int: sym(lib, &f(&format!("Set{int}")))?,
                do_step: sym(lib, &f("DoStep"))?,
            })
        }
    }
}

enum Api {
    /// With fmi2SetupExperiment.
    V2(Api2, SetupExperiment2),
    V3(Api3),
}

/// One loaded, instantiated FMU.
pub struct Unit {
    /// The instance name.
    pub name: String,
    pub vars: Vec<Var>,
    api: Api,
    comp: Component,
    /// What the FMU logged (the environment of its callbacks), until taken.
    pub sink: Box<LogSink>,
    /// After each call, print the non-OK messages logged to stderr and drop them (the
    /// binary's units, see [`Unit::load`]) instead of keeping them in `sink`.
    pub echo: bool,
    /// FMI 2.0 callback struct, kept at a fixed address for the instance's lifetime.
    _callbacks: Box<Callbacks2>,
    /// Keeps the library mapped while `api` is in use; dropped (dlclose/FreeLibrary) last.
    _lib: Library,
}

// SAFETY: an instance may be used from any one thread at a time (the FMUs keep no global
// state: canBeInstantiatedOnlyOncePerProcess = false); the sink it logs into is Sync and
// boxed with it. `Unit` is not Sync.
unsafe impl Send for Unit {}

/// The native path form of `dir` (Windows verbatim prefix `\\?\` removed).
fn native(dir: &Path) -> String {
    let s = dir.to_string_lossy();
    s.strip_prefix(r"\\?\").unwrap_or(&s).to_string()
}

fn file_uri(dir: &Path) -> String {
    let s = native(dir).replace('\\', "/");
    if s.starts_with('/') {
        format!("file://{s}")
    } else {
        format!("file:///{s}")
    }
}

fn cstring(s: &str) -> Result<CString, String> {
    CString::new(s).map_err(|e| format!("`{s}`: {e}"))
}

impl Unit {
    /// Load `<dir>/binaries/<platform>/<modelIdentifier>.<so|dll>` and instantiate it for
    /// Co-Simulation as `instance` (FMI 3.0: eventModeUsed = false, earlyReturnAllowed =
    /// false, so a step is a plain step with the inputs sampled at its start). The unit
    /// echoes what the FMU logs (`echo`).
    pub fn load(dir: &Path, instance: &str, platform: &str) -> Result<Unit, String> {
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let at = |e: String| format!("{}: {e}", xml_path.display());
        let fmi_version = md3::fmi_version(&xml).map_err(at)?;
        let (identifier, token, vars) = if fmi_version == "2.0" {
            let m = md::parse(&xml).map_err(at)?;
            (m.model_identifier, m.guid, m.vars.iter().map(Var::from).collect())
        } else if fmi_version.starts_with("3.") {
            let m = md3::parse(&xml).map_err(at)?;
            (m.model_identifier, m.instantiation_token, m.vars.iter().map(Var::from).collect())
        } else {
            return Err(at(format!("fmiVersion `{fmi_version}` is neither 2.0 nor 3.x")));
        };
        let windows = platform.starts_with("win") || platform.ends_with("-windows");
        let ext = if windows { "dll" } else { "so" };
        let lib_path = dir.join("binaries").join(platform).join(format!("{identifier}.{ext}"));
        let fmi3 = fmi_version != "2.0";
        let mut unit =
            Unit::instantiate(&lib_path, fmi3, &token, vars, instance, &dir.join("resources"))?;
        unit.echo = true;
        Ok(unit)
    }

    /// The FMI 2.0 library at `lib` described by `md` (a shared library outside an FMU and
    /// its model description), instantiated for Co-Simulation as `instance` with
    /// `resources` as the resource location; what it logs stays in `sink`.
    pub fn open(
        lib: &Path,
        md: &md::ModelDescription,
        instance: &str,
        resources: &Path,
    ) -> Result<Unit, String> {
        let vars = md.vars.iter().map(Var::from).collect();
        Unit::instantiate(lib, false, &md.guid, vars, instance, resources)
    }

    /// [`Unit::open`] for an FMI 3.0 description.
    pub fn open3(
        lib: &Path,
        md: &md3::ModelDescription,
        instance: &str,
        resources: &Path,
    ) -> Result<Unit, String> {
        let vars = md.vars.iter().map(Var::from).collect();
        Unit::instantiate(lib, true, &md.instantiation_token, vars, instance, resources)
    }

    fn instantiate(
        lib_path: &Path,
        fmi3: bool,
        token: &str,
        vars: Vec<Var>,
        instance: &str,
        resources: &Path,
    ) -> Result<Unit, String> {
        let lib = open(lib_path)?;
        let sink = LogSink::new(64);
        let callbacks = Box::new(callbacks2(&sink));
        let iname = cstring(instance)?;
        let token = cstring(token)?;
        let (api, comp) = if !fmi3 {
            // SAFETY: the types are fmi2FunctionTypes.h's.
            let (instantiate, setup): (Instantiate2, SetupExperiment2) =
                unsafe { (sym(&lib, "fmi2Instantiate")?, sym(&lib, "fmi2SetupExperiment")?) };
            // SAFETY: as above.
            let api = unsafe { Api2::load(&lib, 2, "Real", "Integer")? };
            let uri = cstring(&file_uri(resources))?;
            let cb: *const Callbacks2 = &*callbacks;
            // SAFETY: valid C strings alive for the call (the FMU copies them); the callback
            // struct and the sink it names are boxed in the Unit and outlive the instance.
            // 1 = fmi2CoSimulation.
            let comp =
                unsafe { instantiate(iname.as_ptr(), 1, token.as_ptr(), uri.as_ptr(), cb, 0, 0) };
            (Api::V2(api, setup), comp)
        } else {
            // SAFETY: the types are fmi3FunctionTypes.h's.
            let instantiate: Instantiate3 = unsafe { sym(&lib, "fmi3InstantiateCoSimulation")? };
            // SAFETY: as above.
            let api = unsafe { Api3::load(&lib, 3, "Float64", "Int32")? };
            // FMI 3.0 passes a native path with a trailing separator, not a URI.
            let path = format!("{}{}", native(resources), std::path::MAIN_SEPARATOR);
            let path = cstring(&path)?;
            let (logger, env) = logger3_for(&sink);
            // SAFETY: valid C strings alive for the call; env is the boxed sink, alive until
            // after fmi3FreeInstance; no intermediate variables or callback.
            let comp = unsafe {
                instantiate(
                    iname.as_ptr(),
                    token.as_ptr(),
                    path.as_ptr(),
                    false,
                    false,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    env,
                    logger,
                    std::ptr::null(),
                )
            };
            (Api::V3(api), comp)
        };
        if comp.is_null() {
            let v = if fmi3 { "3.0" } else { "2.0" };
            let logged: Vec<String> = sink.take().into_iter().map(|e| e.message).collect();
            return Err(format!(
                "{instance}: instantiation (FMI {v}) returned NULL{}",
                tail(&logged)
            ));
        }
        let name = instance.to_string();
        Ok(Unit { name, vars, api, comp, sink, echo: false, _callbacks: callbacks, _lib: lib })
    }

    fn status_name(&self, st: Status) -> &'static str {
        match self.api {
            Api::V2(..) => status_name(st),
            Api::V3(_) => status_name3(st),
        }
    }

    /// `st` of the call `what` as a result; an error names what the FMU logged (unless
    /// echoed: then every non-OK message has been printed to stderr).
    fn check(&self, what: &str, st: Status) -> Result<(), String> {
        if self.echo {
            for e in self.sink.take().into_iter().filter(|e| e.status != OK) {
                let n = if e.instance.is_empty() { &self.name } else { &e.instance };
                let st = self.status_name(e.status);
                eprintln!("fmu-harness: [{n}] {st} {}: {}", e.category, e.message);
            }
        }
        if st == OK {
            return Ok(());
        }
        let logged: Vec<String> = self.sink.take().into_iter().map(|e| e.message).collect();
        Err(format!(
            "{}: {what} returned {} ({st}){}",
            self.name,
            self.status_name(st),
            tail(&logged)
        ))
    }

    /// FMI 2.0: fmi2SetupExperiment (no tolerance; the stop time if given) and
    /// fmi2EnterInitializationMode; FMI 3.0: fmi3EnterInitializationMode with the same.
    pub fn enter_init(&self, start: f64, stop: Option<f64>) -> Result<(), String> {
        let (defined, stop) = (stop.is_some(), stop.unwrap_or(0.0));
        match &self.api {
            Api::V2(a, setup) => {
                // SAFETY: live component.
                let st = unsafe { (setup)(self.comp, 0, 0.0, start, defined.into(), stop) };
                self.check("fmi2SetupExperiment", st)?;
                // SAFETY: live component.
                self.check("fmi2EnterInitializationMode", unsafe { (a.enter_init)(self.comp) })
            }
            Api::V3(a) => {
                // SAFETY: live instance.
                let st = unsafe { (a.enter_init)(self.comp, false, 0.0, start, defined, stop) };
                self.check("fmi3EnterInitializationMode", st)
            }
        }
    }

    /// `fmi<v>ExitInitializationMode`'s status and the error messages logged until then,
    /// joined by ` | ` (for a caller that expects refusals).
    pub fn exit_init_status(&self) -> (Status, String) {
        let st = match &self.api {
            // SAFETY: live component.
            Api::V2(a, _) => unsafe { (a.exit_init)(self.comp) },
            // SAFETY: live instance.
            Api::V3(a) => unsafe { (a.exit_init)(self.comp) },
        };
        let logged = self.sink.take().into_iter().filter(|e| e.status == ERROR);
        (st, logged.map(|e| e.message).collect::<Vec<_>>().join(" | "))
    }

    pub fn exit_init(&self) -> Result<(), String> {
        let (what, exit) = match &self.api {
            Api::V2(a, _) => ("fmi2ExitInitializationMode", a.exit_init),
            Api::V3(a) => ("fmi3ExitInitializationMode", a.exit_init),
        };
        // SAFETY: live instance.
        self.check(what, unsafe { exit(self.comp) })
    }

    /// [`Unit::enter_init`] at `start` without a stop time, then [`Unit::exit_init`].
    pub fn initialize(&self, start: f64) -> Result<(), String> {
        self.enter_init(start, None)?;
        self.exit_init()
    }

    /// The floating-point values of `vrs` into `out` (as many as the shorter has).
    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        let n = vrs.len().min(out.len());
        let (vr, v) = (vrs.as_ptr(), out.as_mut_ptr());
        let (call, st) = match &self.api {
            // SAFETY: n value references, room for n values.
            Api::V2(a, _) => ("fmi2GetReal", unsafe { (a.get)(self.comp, vr, n, v) }),
            // SAFETY: n scalar value references, room for n values.
            Api::V3(a) => ("fmi3GetFloat64", unsafe { (a.get)(self.comp, vr, n, v, n) }),
        };
        self.check(call, st)
    }

    /// Set the floating-point variables `vrs` to `values` (one each).
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        let n = same_length("set_reals", vrs, values)?;
        let (vr, v) = (vrs.as_ptr(), values.as_ptr());
        let (call, st) = match &self.api {
            // SAFETY: n value references, n values.
            Api::V2(a, _) => ("fmi2SetReal", unsafe { (a.set)(self.comp, vr, n, v) }),
            // SAFETY: n scalar value references, n values.
            Api::V3(a) => ("fmi3SetFloat64", unsafe { (a.set)(self.comp, vr, n, v, n) }),
        };
        self.check(call, st)
    }

    /// Set the integer variables `vrs` to `values` (one each): fmi2SetInteger (Integer and
    /// Enumeration) or fmi3SetInt32 (Int32 only: an FMI 3.0 enumeration is an Int64).
    pub fn set_integers(&self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        let n = same_length("set_integers", vrs, values)?;
        let (vr, v) = (vrs.as_ptr(), values.as_ptr());
        let (call, st) = match &self.api {
            // SAFETY: n value references, n values.
            Api::V2(a, _) => ("fmi2SetInteger", unsafe { (a.set_int)(self.comp, vr, n, v) }),
            // SAFETY: n scalar value references, n values.
            Api::V3(a) => ("fmi3SetInt32", unsafe { (a.set_int)(self.comp, vr, n, v, n) }),
        };
        self.check(call, st)
    }

    pub fn get(&self, vr: u32) -> Result<f64, String> {
        let mut v = [0.0];
        self.get_reals(&[vr], &mut v)?;
        Ok(v[0])
    }

    pub fn set(&self, vr: u32, v: f64) -> Result<(), String> {
        self.set_reals(&[vr], &[v])
    }

    /// One communication step [t, t + h]; FMI 3.0 must neither ask for event handling nor
    /// return early (event mode is off), which is checked.
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        match &self.api {
            Api::V2(a, _) => {
                // SAFETY: live component.
                self.check("fmi2DoStep", unsafe { (a.do_step)(self.comp, t, h, 1) })
            }
            Api::V3(a) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
                // SAFETY: live instance; the four out-pointers are valid locals.
                let st = unsafe {
                    (a.do_step)(
                        self.comp,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                self.check("fmi3DoStep", st)?;
                if event || terminate || early {
                    return Err(format!(
                        "{}: fmi3DoStep({t}, {h}) set eventHandlingNeeded = {event}, \
                         terminateSimulation = {terminate}, earlyReturn = {early} \
                         (last successful time {last})",
                        self.name
                    ));
                }
                Ok(())
            }
        }
    }

    pub fn terminate(&self) -> Result<(), String> {
        match &self.api {
            // SAFETY: live component.
            Api::V2(a, _) => self.check("fmi2Terminate", unsafe { (a.terminate)(self.comp) }),
            // SAFETY: live instance.
            Api::V3(a) => self.check("fmi3Terminate", unsafe { (a.terminate)(self.comp) }),
        }
    }

    /// The instance handle, for the calls this importer does not make (valid until the unit
    /// is dropped; it logs into `sink`).
    pub fn component(&self) -> *mut c_void {
        self.comp
    }

    pub fn var(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.var(name).map(|v| v.vr).ok_or_else(|| format!("{}: no variable `{name}`", self.name))
    }

    /// The floating-point outputs, in model-description order.
    pub fn float_outputs(&self) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(|v| v.causality == "output" && v.float)
    }
}

/// `: m1 | m2` for logged messages, nothing for none.
fn tail(logged: &[String]) -> String {
    if logged.is_empty() {
        String::new()
    } else {
        format!(": {}", logged.join(" | "))
    }
}

/// The common length of value references and values, or an error naming the call.
fn same_length<T>(call: &str, vrs: &[u32], values: &[T]) -> Result<usize, String> {
    if vrs.len() == values.len() {
        Ok(vrs.len())
    } else {
        Err(format!("{call}: {} value references but {} values", vrs.len(), values.len()))
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        let free = match &self.api {
            Api::V2(a, _) => a.free,
            Api::V3(a) => a.free,
        };
        // SAFETY: comp came from this library's instantiate and is freed once; the callback
        // struct and the sink are dropped after this.
        unsafe { free(self.comp) };
    }
}

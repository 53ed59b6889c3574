//! `cargo xtask cross-check`: the FMUs as an exporting tool's entry of the FMI cross-check
//! (modelica/fmi-cross-check, FMI-CROSS-CHECK-RULES.md 4.1, sections 9.1.4–9.1.5 and
//! Appendix B), in `target/cross-check/`:
//!
//! ```text
//! fmus/{2.0,3.0}/cs/{linux64,win64,aarch64-linux}/quad-ftc/<version>/<Model>/
//!     <Model>.fmu  <Model>_in.csv (FMUs with inputs)  <Model>_ref.csv  <Model>_ref.opt
//!     README.md
//! ```
//!
//! The FMUs come from `cargo xtask fmu` (`target/fmu/*.fmu` FMI 2.0, `target/fmu/fmi3/*.fmu`
//! FMI 3.0; both must exist with all three platforms' binaries, otherwise this fails and
//! says so). The reference files are the FMU's own fmi-ls-ref files (crate::ls_ref); before
//! they are written here the FMU is extracted and run again with its `_in.csv` on the host
//! binary by `fmu-harness run`, and that run must reproduce its `_ref.csv` byte for byte.
//! Platform folders are the cross-check's names (`linux64`, `win64`); the rules name no
//! ARM platform, so the aarch64 copy goes into `aarch64-linux`, the FMI 3.0 tuple (fmpy's
//! validator skips folders it does not know; docs/fmu.md).

use crate::fmu::FMUS;
use crate::ls_ref::{self, Reference, Runner, LS_DIR};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The tool name in the tree (`fmus/.../<tool>/<version>/`).
const TOOL: &str = "quad-ftc";

/// (cross-check platform folder, the FMU's binaries folder, library extension).
type Platform = (&'static str, &'static str, &'static str);

struct Version {
    fmi: &'static str,
    /// Directory of the FMUs under the cargo target directory.
    dir: &'static str,
    /// Host first: its binary records the reference.
    platforms: [Platform; 3],
}

const VERSIONS: [Version; 2] = [
    Version {
        fmi: "2.0",
        dir: "fmu",
        platforms: [
            ("linux64", "linux64", "so"),
            ("win64", "win64", "dll"),
            ("aarch64-linux", "aarch64-linux", "so"),
        ],
    },
    Version {
        fmi: "3.0",
        dir: "fmu/fmi3",
        platforms: [
            ("linux64", "x86_64-linux", "so"),
            ("win64", "x86_64-windows", "dll"),
            ("aarch64-linux", "aarch64-linux", "so"),
        ],
    },
];

pub fn run(args: &[String]) -> Result<(), String> {
    if let Some(a) = args.first() {
        if a == "-h" || a == "--help" {
            println!(
                "usage: cargo xtask cross-check\n  writes target/cross-check/fmus/{{2.0,3.0}}/cs/\
                 <platform>/{TOOL}/<version>/<Model>/ from the FMUs of `cargo xtask fmu`"
            );
            return Ok(());
        }
        return Err(format!("cross-check: unknown option `{a}` (try --help)"));
    }
    let root = crate::workspace_root();
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    // Every FMU of both versions is looked for before anything is built or written, so a
    // missing FMI 3.0 build fails the command instead of leaving a tree without it.
    let mut jobs = Vec::new();
    for v in &VERSIONS {
        for f in &FMUS {
            let path = target_dir.join(v.dir).join(format!("{}.fmu", f.name));
            if !path.is_file() {
                return Err(format!(
                    "{} not found: run `cargo xtask fmu` first (it writes the FMI 2.0 FMUs to \
                     target/fmu/ and the FMI 3.0 FMUs to target/fmu/fmi3/, all platforms)",
                    path.display()
                ));
            }
            jobs.push((v, f, path));
        }
    }
    let out = target_dir.join("cross-check");
    let fmus = out.join("fmus");
    if fmus.exists() {
        std::fs::remove_dir_all(&fmus).map_err(|e| format!("{}: {e}", fmus.display()))?;
    }
    let runner = Runner::build(&root, &target_dir)?;
    let version = env!("CARGO_PKG_VERSION");
    for (v, f, path) in jobs {
        let model = f.name;
        let fmu = read_fmu(&path, v)?;
        let r = verify(&runner, &out.join("work").join(v.fmi), v, model, &path, &fmu)?;
        for (platform, folder, _) in v.platforms {
            let dir =
                fmus.join(v.fmi).join("cs").join(platform).join(TOOL).join(version).join(model);
            std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            let write = |name: &str, bytes: &[u8]| {
                let p = dir.join(name);
                std::fs::write(&p, bytes).map_err(|e| format!("{}: {e}", p.display()))
            };
            write(&format!("{model}.fmu"), &fmu.bytes)?;
            for (name, text) in ls_ref::files(model, &r) {
                write(&name, text.as_bytes())?;
            }
            let text = readme(f, v.fmi, platform, folder, version, &r)?;
            write("README.md", text.as_bytes())?;
        }
        println!("cross-check: FMI {} {model}: {} platforms", v.fmi, v.platforms.len());
    }
    let work = out.join("work");
    std::fs::remove_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    println!("cross-check: wrote {}", fmus.display());
    Ok(())
}

/// What the cross-check needs from one `.fmu`.
struct Fmu {
    bytes: Vec<u8>,
    xml: String,
    /// The host binary: (entry name, bytes).
    host: (String, Vec<u8>),
    /// The fmi-ls-ref files: `_in.csv` (None if absent), `_ref.csv`, `_ref.opt`.
    input: Option<String>,
    result: String,
    options: String,
}

fn read_fmu(path: &Path, v: &Version) -> Result<Fmu, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(&bytes))
        .map_err(|e| format!("{}: not a zip archive: {e}", path.display()))?;
    let mut entry = |name: &str| -> Result<Option<Vec<u8>>, String> {
        match z.by_name(name) {
            Ok(mut f) => {
                let mut b = Vec::new();
                f.read_to_end(&mut b).map_err(|e| format!("{}: {name}: {e}", path.display()))?;
                Ok(Some(b))
            }
            Err(zip::result::ZipError::FileNotFound) => Ok(None),
            Err(e) => Err(format!("{}: {name}: {e}", path.display())),
        }
    };
    let text = |b: Vec<u8>, name: &str| {
        String::from_utf8(b).map_err(|e| format!("{}: {name}: {e}", path.display()))
    };
    let xml = entry("modelDescription.xml")?
        .ok_or_else(|| format!("{}: no modelDescription.xml", path.display()))?;
    let xml = text(xml, "modelDescription.xml")?;
    let version = fmu_support::md3::fmi_version(&xml)
        .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
    if version != v.fmi {
        return Err(format!(
            "{}: an FMI {version} FMU where FMI {} belongs",
            path.display(),
            v.fmi
        ));
    }
    let model = path.file_stem().and_then(|s| s.to_str()).ok_or("FMU without a name")?;
    let mut host = None;
    for (_, folder, ext) in v.platforms {
        let name = format!("binaries/{folder}/{model}.{ext}");
        let b = entry(&name)?.ok_or_else(|| {
            format!(
                "{} lacks {name}: the cross-check tree needs every platform; run `cargo xtask \
                 fmu` (not --host-only)",
                path.display()
            )
        })?;
        host.get_or_insert((name, b));
    }
    let ls = |f: &str| format!("{LS_DIR}/{model}{f}");
    let missing = |f: &str| {
        format!("{}: no {} (fmi-ls-ref); rebuild it with `cargo xtask fmu`", path.display(), ls(f))
    };
    let input = match entry(&ls("_in.csv"))? {
        Some(b) => Some(text(b, "_in.csv")?),
        None => None,
    };
    let result = text(entry(&ls("_ref.csv"))?.ok_or_else(|| missing("_ref.csv"))?, "_ref.csv")?;
    let options = text(entry(&ls("_ref.opt"))?.ok_or_else(|| missing("_ref.opt"))?, "_ref.opt")?;
    Ok(Fmu { bytes, xml, host: host.ok_or("no platform")?, input, result, options })
}

/// Run the extracted FMU with its own `_in.csv`; the result must be its `_ref.csv`.
fn verify(
    runner: &Runner,
    work: &Path,
    v: &Version,
    model: &str,
    path: &Path,
    fmu: &Fmu,
) -> Result<Reference, String> {
    if fmu.options != ls_ref::options_text(model)? {
        return Err(format!(
            "{}: its {model}_ref.opt is not this experiment's; rebuild with `cargo xtask fmu`",
            path.display()
        ));
    }
    let dir = work.join(model);
    if dir.exists() {
        std::fs::remove_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let lib = dir.join(&fmu.host.0);
    let parent = lib.parent().ok_or("binary entry without a folder")?;
    std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    std::fs::write(&lib, &fmu.host.1).map_err(|e| format!("{}: {e}", lib.display()))?;
    let md = dir.join("modelDescription.xml");
    std::fs::write(&md, &fmu.xml).map_err(|e| format!("{}: {e}", md.display()))?;
    let host_folder = v.platforms[0].1;
    let result = runner.record(&dir, host_folder, model, fmu.input.as_deref())?;
    if result != fmu.result {
        return Err(format!(
            "{}: running it with its {model}_in.csv does not give its {model}_ref.csv; rebuild \
             with `cargo xtask fmu`",
            path.display()
        ));
    }
    let r = Reference { input: fmu.input.clone(), result, options: fmu.options.clone() };
    ls_ref::check_limits(model, &r)?;
    Ok(r)
}

fn readme(
    f: &crate::fmu::Fmu,
    fmi: &str,
    platform: &str,
    folder: &str,
    version: &str,
    r: &Reference,
) -> Result<String, String> {
    let (model, preset) = (f.name, f.preset);
    let outputs = ls_ref::outputs(model)?;
    let (stop, interval) = ls_ref::experiment(model)?;
    let step = ls_ref::STEP;
    let rows = r.result.lines().count().saturating_sub(1);
    let (input, input_arg) = match &r.input {
        Some(_) => (
            format!(
                "- `{model}_in.csv`: every continuous input of the FMU at every communication \
                 point (t = 0, {step}, … {stop} s), from the project's native closed loop \
                 (preset `{preset}`, the paper's Case 1). The FMU samples its inputs at the \
                 start of each step, so with a row at each point no interpolation is needed \
                 (between rows: linear, rules 9.1.4).\n"
            ),
            format!(", input=read_csv(\"{model}_in.csv\")"),
        ),
        None => ("- no `_in.csv`: the FMU has no inputs.\n".to_string(), String::new()),
    };
    let start = ls_ref::START;
    let names = outputs.iter().map(|o| format!("`{o}`")).collect::<Vec<_>>().join(", ");
    let no_events = if fmi == "3.0" { ", event mode off" } else { "" };
    let every = (interval / step).round() as usize;
    let host = if fmi == "3.0" { "x86_64-linux" } else { "linux64" };
    Ok(format!(
        "# {model} — FMI {fmi} Co-Simulation, {platform}\n\n\
         Exported by {TOOL} {version} (`cargo xtask fmu`, then `cargo xtask cross-check`).\n\n\
         - `{model}.fmu`: the FMU; this platform's binary is `binaries/{folder}/`. The same \
         FMU carries the binaries of all three platforms (linux64, win64, aarch64-linux; \
         FMI {fmi} folder names).\n\
         {input}\
         - `{model}_ref.csv`: {rows} rows (t = {start} … {stop} s, every {interval} s) of \
         {names}.\n\
         - `{model}_ref.opt`: start {start} s, stop {stop} s, fixed communication step \
         {step} s, output interval {interval} s; every parameter at its start value.\n\n\
         ## How the reference was made\n\n\
         The FMU's own Linux x86-64 binary (`binaries/{host}/`) was run with \
         `{model}_in.csv` by the project's test importer (`fmu-harness run`, FMI {fmi} \
         Co-Simulation{no_events}); the same files ship inside the FMU under `{LS_DIR}/` \
         (layered standard fmi-ls-ref). The project's portable tests run the win64 (Wine) \
         and aarch64-linux (qemu-user) binaries with this `_in.csv` and record this \
         `_ref.csv` byte for byte. fmpy reproduces the reference exactly:\n\n\
         ```python\n\
         from fmpy import simulate_fmu\nfrom fmpy.util import read_csv\n\
         res = simulate_fmu(\"{model}.fmu\", stop_time={stop}, output_interval={step}\
         {input_arg})\n\
         ```\n\n\
         (every {every}th row of `res` is a row of `{model}_ref.csv`). No license check; the \
         FMU needs only the C runtime.\n"
    ))
}

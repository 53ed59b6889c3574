//! `cargo xtask fmu [--bless] [--host-only]`: build the five FMUs, FMI 2.0 Co-Simulation
//! into `target/fmu/` and FMI 3.0 (Co-Simulation; the controllers also Scheduled Execution)
//! into `target/fmu/fmi3/`.
//!
//! Per FMU: build the cdylib (profile `fmu-release`, see [`FMU_PROFILE`]; only `fmi2*` and
//! `fmi3*` exported, stripped — see `crates/fmu-glue/build_cdylib.rs`), generate both
//! modelDescription.xml files, documentation/index.html and (FMI 3.0)
//! terminalsAndIcons.xml with the shell's
//! `<Model>-describe` binary (the same variable table the library uses), compare the XML with
//! `modelDescription/<Model>.xml` and `modelDescription/fmi3/<Model>.xml` (drift is an error;
//! `--bless` rewrites the checked-in files), check the library's exported symbols and its
//! `ldd` dependencies, record each FMU's reference experiment with its own host binary (the
//! fmi-ls-ref files under `extra/org.fmi-standard.fmi-ls-ref/`, see `crate::ls_ref`), and
//! zip it all with the `zip` crate. The same library goes into both FMUs.
//!
//! Platforms: the host (linux64) plus the cross targets of `crate::cross` (win64,
//! aarch64-linux; built and checked there); `--host-only` keeps only the host.

use crate::workspace_root;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One FMU: model identifier, cargo package and the preset its reference inputs come from.
pub struct Fmu {
    pub name: &'static str,
    pub package: &'static str,
    pub preset: &'static str,
}

pub const FMUS: [Fmu; 5] = [
    Fmu { name: "FtcController", package: "fmu-ftc-controller", preset: "paper-case1-dx-m4cm" },
    Fmu {
        name: "SmcNdoController",
        package: "fmu-smc-ndo-controller",
        preset: "paper-case1-smc-ndo-dx-m4cm",
    },
    Fmu { name: "PidController", package: "fmu-pid-controller", preset: "pid-case1-dx-m4cm" },
    Fmu { name: "QuadrotorPlant", package: "fmu-quadrotor-plant", preset: "paper-case1-dx-m4cm" },
    Fmu {
        name: "AttitudeReference",
        package: "fmu-attitude-reference",
        preset: "paper-case1-dx-m4cm",
    },
];

/// The cargo profile of the FMU binaries (Cargo.toml: release plus size settings), apart from
/// `release` so that the CLI and the benchmarks keep theirs.
pub const FMU_PROFILE: &str = "fmu-release";

/// A three-platform FMU must stay below this many bytes (the .fmu zip).
const MAX_FMU_BYTES: u64 = 1_000_000;

/// Where a platform's binary goes in the FMU and how cargo builds it.
pub struct Platform {
    /// FMI 2.0 platform folder under binaries/.
    pub folder: &'static str,
    /// FMI 3.0 platform tuple, the folder under binaries/ of the FMI 3.0 FMU.
    pub tuple: &'static str,
    /// `--target` triple; None = the host.
    pub triple: Option<&'static str>,
    /// Library file name for crate `c` (lib<c>.so, <c>.dll, lib<c>.dylib).
    pub lib_file: fn(&str) -> String,
    pub lib_ext: &'static str,
}

fn host_platform() -> Result<Platform, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok(Platform {
            folder: "linux64",
            tuple: "x86_64-linux",
            triple: None,
            lib_file: |c| format!("lib{c}.so"),
            lib_ext: "so",
        }),
        (os, arch) => Err(format!("host {os}/{arch} is not supported yet (linux x86_64 is)")),
    }
}

/// The platforms to build. Cross targets join this list; `--host-only` keeps the host.
pub fn platforms(host_only: bool) -> Result<Vec<Platform>, String> {
    let mut v = vec![host_platform()?];
    if !host_only {
        v.extend(crate::cross::platforms());
    }
    Ok(v)
}

struct Options {
    bless: bool,
    host_only: bool,
}

pub fn run(args: &[String]) -> Result<(), String> {
    let mut opt = Options { bless: false, host_only: false };
    for a in args {
        match a.as_str() {
            "--bless" => opt.bless = true,
            "--host-only" => opt.host_only = true,
            "-h" | "--help" => {
                println!(concat!(
                    "usage: cargo xtask fmu [--bless] [--host-only]\n",
                    "  --bless      rewrite modelDescription/*.xml from the code instead of ",
                    "failing on drift\n",
                    "  --host-only  build only the host platform's binary",
                ));
                return Ok(());
            }
            other => return Err(format!("fmu: unknown option `{other}` (try --help)")),
        }
    }
    let root = workspace_root();
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let plats = platforms(opt.host_only)?;
    for p in &plats {
        match p.triple {
            None => build(&root, p)?,
            Some(_) => crate::cross::build(&root, p, &FMUS.map(|f| f.package))?,
        }
    }
    let out_dir = target_dir.join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let runner = crate::ls_ref::Runner::build(&root, &target_dir)?;
    let md_dir = root.join("modelDescription");
    let mut drifted = Vec::new();
    let mut too_big = Vec::new();
    let mut docs = String::new();
    for f in &FMUS {
        let lib_dir = |p: &Platform| match p.triple {
            Some(t) => target_dir.join(t).join(FMU_PROFILE),
            None => target_dir.join(FMU_PROFILE),
        };
        let host_release = target_dir.join("release");
        let xml = describe(&host_release, f.name, "xml")?;
        let html = describe(&host_release, f.name, "html")?;
        docs.push_str(&describe(&host_release, f.name, "md")?);
        let md_path = md_dir.join(format!("{}.xml", f.name));
        let checked_in = std::fs::read_to_string(&md_path).ok();
        if checked_in.as_deref() != Some(xml.as_str()) {
            if opt.bless {
                std::fs::create_dir_all(&md_dir)
                    .map_err(|e| format!("{}: {e}", md_dir.display()))?;
                std::fs::write(&md_path, &xml)
                    .map_err(|e| format!("{}: {e}", md_path.display()))?;
                println!("fmu: wrote {}", md_path.display());
            } else {
                drifted.push(md_path.display().to_string());
            }
        }
        let xml3 = describe(&host_release, f.name, "xml3")?;
        let md3_path = md_dir.join("fmi3").join(format!("{}.xml", f.name));
        if std::fs::read_to_string(&md3_path).ok().as_deref() != Some(xml3.as_str()) {
            if opt.bless {
                std::fs::create_dir_all(md_dir.join("fmi3"))
                    .map_err(|e| format!("{}: {e}", md_dir.display()))?;
                std::fs::write(&md3_path, &xml3)
                    .map_err(|e| format!("{}: {e}", md3_path.display()))?;
                println!("fmu: wrote {}", md3_path.display());
            } else {
                drifted.push(md3_path.display().to_string());
            }
        }
        let html3 = describe(&host_release, f.name, "html3")?;
        let terminals = describe(&host_release, f.name, "terminals")?;
        let mut binaries = Vec::new();
        let mut binaries3 = Vec::new();
        for p in &plats {
            let so = lib_dir(p).join((p.lib_file)(&f.package.replace('-', "_")));
            if p.triple.is_none() {
                check_exports(&so)?;
                check_ldd(&so)?;
            } else {
                crate::cross::check(p, &so)?;
            }
            let bytes = std::fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
            // One library serves both versions: it exports the fmi2* and the fmi3* functions.
            binaries3
                .push((format!("binaries/{}/{}.{}", p.tuple, f.name, p.lib_ext), bytes.clone()));
            binaries.push((format!("binaries/{}/{}.{}", p.folder, f.name, p.lib_ext), bytes));
        }
        let extra = reference(&runner, f, "2.0", &xml, &binaries)?;
        let html = crate::ls_ref::link_documentation(&html)?;
        let fmu_path = out_dir.join(format!("{}.fmu", f.name));
        let mut entries: Vec<(&str, &[u8])> = vec![
            ("modelDescription.xml", xml.as_bytes()),
            ("documentation/index.html", html.as_bytes()),
        ];
        entries.extend(binaries.iter().map(|(n, b)| (n.as_str(), b.as_slice())));
        entries.extend(extra.iter().map(|(n, b)| (n.as_str(), b.as_slice())));
        write_zip(&fmu_path, &entries)?;
        let size = std::fs::metadata(&fmu_path).map(|m| m.len()).unwrap_or(0);
        println!("fmu: {} ({} bytes)", fmu_path.display(), size);
        if size >= MAX_FMU_BYTES {
            too_big.push(format!("{} ({size} bytes)", fmu_path.display()));
        }

        let fmu3_path = out_dir.join("fmi3").join(format!("{}.fmu", f.name));
        std::fs::create_dir_all(out_dir.join("fmi3"))
            .map_err(|e| format!("{}: {e}", out_dir.display()))?;
        let extra3 = reference(&runner, f, "3.0", &xml3, &binaries3)?;
        let html3 = crate::ls_ref::link_documentation(&html3)?;
        let mut entries: Vec<(&str, &[u8])> = vec![
            ("modelDescription.xml", xml3.as_bytes()),
            ("documentation/index.html", html3.as_bytes()),
        ];
        if !terminals.is_empty() {
            entries.push(("terminalsAndIcons/terminalsAndIcons.xml", terminals.as_bytes()));
        }
        entries.extend(binaries3.iter().map(|(n, b)| (n.as_str(), b.as_slice())));
        entries.extend(extra3.iter().map(|(n, b)| (n.as_str(), b.as_slice())));
        write_zip(&fmu3_path, &entries)?;
        let size = std::fs::metadata(&fmu3_path).map(|m| m.len()).unwrap_or(0);
        println!("fmu: {} ({} bytes)", fmu3_path.display(), size);
        if size >= MAX_FMU_BYTES {
            too_big.push(format!("{} ({size} bytes)", fmu3_path.display()));
        }
    }
    if let Some(p) = variables_doc(&root, &docs, opt.bless)? {
        drifted.push(p);
    }
    if !drifted.is_empty() {
        return Err(format!(
            "modelDescription drift: {} differ from the code; run `cargo xtask fmu --bless` and \
             commit",
            drifted.join(", ")
        ));
    }
    if !too_big.is_empty() {
        // The size target of the FMUs (three platforms); `cargo xtask fmu-size` shows what
        // weighs.
        return Err(format!("FMUs of {MAX_FMU_BYTES} bytes or more: {}", too_big.join(", ")));
    }
    Ok(())
}

/// Markers around the generated variable tables in `docs/fmu.md`.
const DOC_BEGIN: &str = "<!-- BEGIN variables: generated by `cargo xtask fmu --bless` -->\n";
const DOC_END: &str = "<!-- END variables -->\n";

/// Check (or with `--bless` rewrite) the variable tables of `docs/fmu.md` against the
/// FMUs' `md` descriptions. Returns the path when it has drifted.
fn variables_doc(root: &Path, generated: &str, bless: bool) -> Result<Option<String>, String> {
    let path = root.join("docs/fmu.md");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let (Some(a), Some(b)) = (text.find(DOC_BEGIN), text.find(DOC_END)) else {
        return Err(format!(
            "{}: markers `{}` / `{}` not found",
            path.display(),
            DOC_BEGIN.trim(),
            DOC_END.trim()
        ));
    };
    let start = a + DOC_BEGIN.len();
    if &text[start..b] == generated {
        return Ok(None);
    }
    if !bless {
        return Ok(Some(path.display().to_string()));
    }
    let new = format!("{}{generated}{}", &text[..start], &text[b..]);
    std::fs::write(&path, new).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("fmu: wrote {}", path.display());
    Ok(None)
}

/// The host's FMU binaries and the `<Model>-describe` binaries (release) that print the model
/// descriptions.
fn build(root: &Path, p: &Platform) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root).args(["build", "--release", "--quiet", "--bins"]);
    for f in &FMUS {
        cmd.args(["-p", f.package]);
    }
    let st = cmd.status().map_err(|e| format!("cargo build: {e}"))?;
    if !st.success() {
        return Err("cargo build of the describe binaries failed".into());
    }
    for f in &FMUS {
        let st = cdylib_command(root, p, f.package, FMU_PROFILE, &[])
            .status()
            .map_err(|e| format!("cargo rustc: {e}"))?;
        if !st.success() {
            return Err(format!("cargo rustc of {} for {} failed", f.package, p.folder));
        }
    }
    Ok(())
}

/// The build of one FMU binary: `cargo rustc --crate-type cdylib` (in [`FMU_PROFILE`] for the
/// FMUs; `config` as `cargo --config`). The FMU crates are `["cdylib", "rlib"]` (the describe
/// binaries link the rlib), and cargo runs no LTO for a crate with an rlib among its types;
/// built as a cdylib alone, the library gets the profile's LTO (`cargo xtask fmu-size
/// --options` measures what that saves).
pub fn cdylib_command(
    root: &Path,
    p: &Platform,
    package: &str,
    profile: &str,
    config: &[String],
) -> Command {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root).args(["rustc", "--quiet", "--lib", "--crate-type", "cdylib"]);
    cmd.args(["--profile", profile, "-p", package]);
    if let Some(t) = p.triple {
        cmd.args(["--target", t]);
    }
    for c in config {
        cmd.args(["--config", c]);
    }
    cmd
}

fn describe(release: &Path, name: &str, what: &str) -> Result<String, String> {
    let exe = release.join(format!("{name}-describe"));
    let out =
        Command::new(&exe).arg(what).output().map_err(|e| format!("{}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!("{} {what}: {}", exe.display(), String::from_utf8_lossy(&out.stderr)));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("{} {what}: {e}", exe.display()))
}

/// Every dynamic symbol the library defines must be an `fmi2*` function.
fn check_exports(so: &Path) -> Result<(), String> {
    let out = match Command::new("nm").args(["-D", "--defined-only"]).arg(so).output() {
        Ok(o) if o.status.success() => o,
        _ => {
            eprintln!(
                "fmu: warning: `nm` not available; exported symbols of {} not checked",
                so.display()
            );
            return Ok(());
        }
    };
    let text = String::from_utf8_lossy(&out.stdout);
    let bad: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| !(s.starts_with("fmi2") || s.starts_with("fmi3")))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!("{} exports non-FMI symbols: {}", so.display(), bad.join(", ")))
    }
}

/// The shared library may depend only on the C runtime (libc, libm, libgcc_s for unwinding,
/// the loader and the vDSO).
fn check_ldd(so: &Path) -> Result<(), String> {
    let out = match Command::new("ldd").arg(so).output() {
        Ok(o) if o.status.success() => o,
        _ => {
            eprintln!(
                "fmu: warning: `ldd` not available; dependencies of {} not checked",
                so.display()
            );
            return Ok(());
        }
    };
    let allowed = [
        "linux-vdso.so",
        "libc.so",
        "libm.so",
        "libgcc_s.so",
        "ld-linux",
        "libdl.so",
        "libpthread.so",
    ];
    let text = String::from_utf8_lossy(&out.stdout);
    let bad: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .filter(|l| !allowed.iter().any(|a| l.contains(a)))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!("{} depends on more than the C runtime:\n  {}", so.display(), bad.join("\n  ")))
    }
}

/// The fmi-ls-ref entries of the FMI `version` FMU, recorded with its host binary (the
/// first of `binaries`).
fn reference(
    runner: &crate::ls_ref::Runner,
    f: &Fmu,
    version: &str,
    xml: &str,
    binaries: &[(String, Vec<u8>)],
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let host = binaries.first().ok_or("no host binary")?;
    let folder = host.0.split('/').nth(1).ok_or("binary entry without a platform folder")?;
    let r = runner.reference(version, f.name, f.preset, xml, folder, host)?;
    crate::ls_ref::entries(f.name, version, &r)
}

fn write_zip(path: &Path, entries: &[(&str, &[u8])]) -> Result<(), String> {
    use zip::write::SimpleFileOptions;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::DEFAULT)
        .unix_permissions(0o644);
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    for &(name, data) in entries {
        // Entry names: forward slashes, no leading "./" (checked, not assumed).
        if name.starts_with("./") || name.starts_with('/') || name.contains('\\') {
            return Err(format!("illegal zip entry name `{name}`"));
        }
        let o = if name.starts_with("binaries/") { opts.unix_permissions(0o755) } else { opts };
        z.start_file(name, o).map_err(|e| err(&e))?;
        z.write_all(data).map_err(|e| err(&e))?;
    }
    z.finish().map_err(|e| err(&e))?;
    Ok(())
}

//! Cross-built FMU binaries, so the FMUs run on the platforms importers use: win64
//! (`x86_64-pc-windows-gnu`, Debian's mingw-w64) and aarch64-linux
//! (`aarch64-unknown-linux-gnu`, Debian's aarch64 cross gcc).
//!
//! Linkers, `CC_<target>` and the static-libgcc/winpthread flags live in
//! `.cargo/config.toml`; scripts/setup.sh installs the toolchains. Each binary is one
//! `cargo rustc` (`crate::fmu::cdylib_command`) and is checked:
//!
//! * win64: the PE export table (`objdump -p`) holds only `fmi2*` names, and every imported
//!   DLL is a Windows system DLL (no libgcc_s, libwinpthread, libstdc++).
//! * aarch64-linux: the dynamic symbols (`nm -D --defined-only`) are only `fmi2*`, and the
//!   ELF NEEDED entries (`readelf -d`) are only the C runtime.
//!
//! Folder names: `win64` is FMI 2.0's own name; FMI 2.0 names no ARM platform, so the
//! aarch64 binary goes into `aarch64-linux`, the FMI 3.0 platform tuple (see docs/fmu.md,
//! "Platforms and tools").

use crate::fmu::Platform;
use std::path::Path;
use std::process::Command;

pub fn platforms() -> Vec<Platform> {
    vec![
        Platform {
            folder: "win64",
            tuple: "x86_64-windows",
            triple: Some("x86_64-pc-windows-gnu"),
            lib_file: |c| format!("{c}.dll"),
            lib_ext: "dll",
        },
        Platform {
            folder: "aarch64-linux",
            tuple: "aarch64-linux",
            triple: Some("aarch64-unknown-linux-gnu"),
            lib_file: |c| format!("lib{c}.so"),
            lib_ext: "so",
        },
    ]
}

/// The cdylibs of `packages` (no describe binaries), one cargo invocation each.
pub fn build(root: &Path, p: &Platform, packages: &[&str]) -> Result<(), String> {
    let triple = p.triple.ok_or("cross::build called for the host")?;
    let env = build_env(p)?;
    for pkg in packages {
        let mut cmd = crate::fmu::cdylib_command(root, p, pkg, crate::fmu::FMU_PROFILE, &[]);
        cmd.envs(env.iter().cloned());
        let st = cmd.status().map_err(|e| format!("cargo rustc --target {triple}: {e}"))?;
        if !st.success() {
            return Err(format!(
                "cargo rustc of {pkg} for {} ({triple}) failed; the cross toolchains come from \
                 `bash scripts/setup.sh`, or build with `cargo xtask fmu --host-only`",
                p.folder
            ));
        }
    }
    Ok(())
}

/// Environment of a cargo build for `p` (none for the host).
pub fn build_env(p: &Platform) -> Result<Vec<(String, String)>, String> {
    let mut env = Vec::new();
    if let (Some(triple), "dll") = (p.triple, p.lib_ext) {
        // fmi-sys runs bindgen. libclang finds the mingw headers but, with no clang
        // executable installed, not its own resource headers (mingw's malloc.h includes
        // <mm_malloc.h>); the cross gcc's compiler headers stand in, searched last.
        let var = format!("BINDGEN_EXTRA_CLANG_ARGS_{}", triple.replace('-', "_"));
        if std::env::var_os(&var).is_none() {
            let inc = Command::new("x86_64-w64-mingw32-gcc")
                .arg("-print-file-name=include")
                .output()
                .map_err(|e| {
                    format!("x86_64-w64-mingw32-gcc: {e} (run `bash scripts/setup.sh`)")
                })?;
            let inc = String::from_utf8_lossy(&inc.stdout).trim().to_string();
            env.push((var, format!("-idirafter {inc}")));
        }
    }
    Ok(env)
}

fn tool_output(candidates: &[&str], args: &[&str], file: &Path) -> Result<String, String> {
    for tool in candidates {
        if let Ok(o) = Command::new(tool).args(args).arg(file).output() {
            if o.status.success() {
                return Ok(String::from_utf8_lossy(&o.stdout).into_owned());
            }
            return Err(format!(
                "{tool} {} {}: {}",
                args.join(" "),
                file.display(),
                String::from_utf8_lossy(&o.stderr)
            ));
        }
    }
    Err(format!(
        "none of {} found (scripts/setup.sh installs binutils and the cross toolchains)",
        candidates.join(", ")
    ))
}

/// Windows DLLs every Windows has (compared case-insensitively). api-ms-win-* are API sets.
const SYSTEM_DLLS: [&str; 10] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "advapi32.dll",
    "user32.dll",
    "ws2_32.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
];

/// (imported DLL names, exported symbol names) from `objdump -p` of a PE file.
fn pe_tables(text: &str) -> (Vec<String>, Vec<String>) {
    let imports = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("DLL Name:"))
        .map(|s| s.trim().to_string())
        .collect();
    // The export name table: "[Ordinal/Name Pointer] Table" followed by lines "[   n] name".
    let mut exports = Vec::new();
    let mut in_names = false;
    for l in text.lines() {
        let t = l.trim();
        if t.starts_with("[Ordinal/Name Pointer] Table") {
            in_names = true;
            continue;
        }
        if in_names {
            match t.strip_prefix('[').and_then(|r| r.split_once(']')) {
                Some((_, name)) => exports.push(name.trim().to_string()),
                None => in_names = false,
            }
        }
    }
    (imports, exports)
}

pub fn check(p: &Platform, lib: &Path) -> Result<(), String> {
    match p.lib_ext {
        "dll" => {
            let text = tool_output(&["x86_64-w64-mingw32-objdump", "objdump"], &["-p"], lib)?;
            let (imports, exports) = pe_tables(&text);
            if exports.is_empty() {
                return Err(format!("{}: objdump -p shows no export name table", lib.display()));
            }
            let bad: Vec<&String> = exports
                .iter()
                .filter(|s| !(s.starts_with("fmi2") || s.starts_with("fmi3")))
                .collect();
            if !bad.is_empty() {
                return Err(format!("{} exports non-FMI symbols: {bad:?}", lib.display()));
            }
            let foreign: Vec<&String> = imports
                .iter()
                .filter(|d| {
                    !(SYSTEM_DLLS.contains(&d.to_ascii_lowercase().as_str())
                        || d.to_ascii_lowercase().starts_with("api-ms-win-"))
                })
                .collect();
            if !foreign.is_empty() {
                return Err(format!(
                    "{} imports DLLs that Windows lacks: {foreign:?} (imports: {imports:?})",
                    lib.display()
                ));
            }
            Ok(())
        }
        _ => {
            let syms =
                tool_output(&["aarch64-linux-gnu-nm", "nm"], &["-D", "--defined-only"], lib)?;
            let bad: Vec<&str> = syms
                .lines()
                .filter_map(|l| l.split_whitespace().nth(2))
                .filter(|s| !(s.starts_with("fmi2") || s.starts_with("fmi3")))
                .collect();
            if !bad.is_empty() {
                return Err(format!(
                    "{} exports non-FMI symbols: {}",
                    lib.display(),
                    bad.join(", ")
                ));
            }
            let dynamic = tool_output(&["aarch64-linux-gnu-readelf", "readelf"], &["-d"], lib)?;
            let allowed =
                ["libc.so", "libm.so", "libgcc_s.so", "ld-linux", "libdl.so", "libpthread.so"];
            let needed: Vec<&str> = dynamic
                .lines()
                .filter(|l| l.contains("(NEEDED)"))
                .filter_map(|l| l.split('[').nth(1))
                .map(|s| s.trim_end_matches(']'))
                .collect();
            let bad: Vec<&&str> =
                needed.iter().filter(|n| !allowed.iter().any(|a| n.contains(a))).collect();
            if !bad.is_empty() {
                return Err(format!("{} needs more than the C runtime: {bad:?}", lib.display()));
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::pe_tables;

    #[test]
    fn reads_pe_imports_and_export_names() {
        let text = "The Import Tables (interpreted .idata section contents)\n\
            \tDLL Name: KERNEL32.dll\n\
            \tvma:  Hint/Ord Member-Name Bound-To\n\
            \tDLL Name: libgcc_s_seh-1.dll\n\n\
            [Ordinal/Name Pointer] Table\n\
            \t[   0] fmi2CancelStep\n\
            \t[   1] rust_eh_personality\n\n\
            The Function Table";
        let (imports, exports) = pe_tables(text);
        assert_eq!(imports, ["KERNEL32.dll", "libgcc_s_seh-1.dll"]);
        assert_eq!(exports, ["fmi2CancelStep", "rust_eh_personality"]);
    }
}

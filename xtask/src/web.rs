//! `cargo xtask web [--no-opt]`: the static demo site in `target/web/`.
//!
//! 1. `cargo build -p ftc-wasm --target wasm32-unknown-unknown --release`, in a target
//!    directory of its own (`target/wasm-build`): the wasm shares no artefact with the host
//!    builds, and a build of its own never waits for cargo's lock on `target/` (scripts/test.sh
//!    runs it beside the FMU builds);
//! 2. the project-local `wasm-bindgen --target web` (`.tools/bin`, installed by
//!    `scripts/setup.sh` at exactly the version `crates/ftc-wasm` pins);
//! 3. `wasm-opt -O3` from Debian's binaryen (skipped with `--no-opt`);
//! 4. copy `web/index.html`, `web/css`, `web/js` and uPlot's dist from `web/node_modules`.
//!
//! `python3 -m http.server -d target/web` then serves the page.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Features rustc enables by default for wasm32-unknown-unknown; binaryen 108 must be told.
const WASM_OPT_FEATURES: [&str; 6] = [
    "--enable-bulk-memory",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-mutable-globals",
    "--enable-multivalue",
    "--enable-reference-types",
];

pub fn run(args: &[String]) -> Result<(), String> {
    let mut optimize = true;
    for a in args {
        match a.as_str() {
            "--no-opt" => optimize = false,
            other => {
                return Err(format!(
                    "web: unknown option `{other}`; usage: cargo xtask web [--no-opt]"
                ))
            }
        }
    }
    let root = crate::workspace_root();
    let out = root.join("target/web");
    let pkg = out.join("pkg");

    let version = pinned_wasm_bindgen(&root)?;
    let bindgen = root.join(".tools/bin/wasm-bindgen");
    check_bindgen(&bindgen, &version)?;
    let uplot = root.join("web/node_modules/uplot/dist");
    if !uplot.join("uPlot.esm.js").is_file() {
        return Err(format!(
            "{} is missing: run `bash scripts/setup.sh` (it runs `npm ci` in web/)",
            uplot.join("uPlot.esm.js").display()
        ));
    }

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let build_dir = root.join("target/wasm-build");
    eprintln!("web: cargo build -p ftc-wasm --target wasm32-unknown-unknown --release");
    run_cmd(
        Command::new(&cargo)
            .current_dir(&root)
            .arg("build")
            .arg("--target-dir")
            .arg(&build_dir)
            .args(["-p", "ftc-wasm", "--target", "wasm32-unknown-unknown", "--release"]),
    )?;
    let wasm = build_dir.join("wasm32-unknown-unknown/release/ftc_wasm.wasm");

    if out.exists() {
        std::fs::remove_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    mkdir(&pkg)?;
    eprintln!("web: wasm-bindgen {version} --target web");
    run_cmd(
        Command::new(&bindgen)
            .arg("--target")
            .arg("web")
            .arg("--no-typescript")
            .arg("--out-dir")
            .arg(&pkg)
            .arg(&wasm),
    )?;

    let bg = pkg.join("ftc_wasm_bg.wasm");
    if optimize {
        let wasm_opt = find_on_path("wasm-opt").ok_or(
            "wasm-opt not found: install Debian's `binaryen` (bash scripts/setup.sh does), or pass \
             --no-opt",
        )?;
        eprintln!("web: wasm-opt -O3");
        let before = std::fs::read(&bg).map_err(|e| format!("{}: {e}", bg.display()))?;
        run_cmd(
            Command::new(wasm_opt).arg("-O3").args(WASM_OPT_FEATURES).arg(&bg).arg("-o").arg(&bg),
        )?;
        let after = std::fs::read(&bg).map_err(|e| format!("{}: {e}", bg.display()))?;
        let (repaired, n) = repair_table_exports(&before, &after)?;
        if n > 0 {
            eprintln!(
                "web: re-pointed {n} table export(s) that wasm-opt mis-numbered (binaryen 108)"
            );
            std::fs::write(&bg, repaired).map_err(|e| format!("{}: {e}", bg.display()))?;
        }
    }

    let web = root.join("web");
    copy_file(&web.join("index.html"), &out.join("index.html"))?;
    copy_dir(&web.join("css"), &out.join("css"))?;
    copy_dir(&web.join("js"), &out.join("js"))?;
    let vendor = out.join("vendor");
    mkdir(&vendor)?;
    copy_file(&uplot.join("uPlot.esm.js"), &vendor.join("uPlot.esm.js"))?;
    copy_file(&uplot.join("uPlot.min.css"), &vendor.join("uPlot.min.css"))?;
    let lic = root.join("web/node_modules/uplot/LICENSE");
    if lic.is_file() {
        copy_file(&lic, &vendor.join("uPlot.LICENSE"))?;
    }
    let size = std::fs::metadata(&bg).map(|m| m.len()).unwrap_or(0);
    eprintln!(
        "web: site in {} (ftc_wasm_bg.wasm {} bytes); serve with \
         `python3 -m http.server -d target/web`",
        out.display(),
        size
    );
    Ok(())
}

/// The exact version `crates/ftc-wasm/Cargo.toml` pins (`wasm-bindgen = "=X"`).
fn pinned_wasm_bindgen(root: &Path) -> Result<String, String> {
    let path = root.join("crates/ftc-wasm/Cargo.toml");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("wasm-bindgen = \"="))
        .find_map(|rest| rest.split('"').next().map(str::to_string))
        .ok_or_else(|| format!("{}: no exact `wasm-bindgen = \"=X\"` pin found", path.display()))
}

fn check_bindgen(bin: &Path, version: &str) -> Result<(), String> {
    let hint = format!(
        "run `bash scripts/setup.sh` (it runs `cargo install wasm-bindgen-cli --version ={version} \
         --root .tools`)"
    );
    let out = Command::new(bin)
        .arg("--version")
        .output()
        .map_err(|e| format!("{}: {e}; {hint}", bin.display()))?;
    let got = String::from_utf8_lossy(&out.stdout).trim().to_string();
    if got != format!("wasm-bindgen {version}") {
        return Err(format!(
            "{} reports `{got}`, the crate pins wasm-bindgen {version}; {hint}",
            bin.display()
        ));
    }
    Ok(())
}

fn run_cmd(cmd: &mut Command) -> Result<(), String> {
    let shown = format!("{cmd:?}");
    let status = cmd.status().map_err(|e| format!("{shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed ({status})"))
    }
}

fn find_on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path).map(|d| d.join(name)).find(|p| p.is_file())
}

fn mkdir(p: &Path) -> Result<(), String> {
    std::fs::create_dir_all(p).map_err(|e| format!("{}: {e}", p.display()))
}

fn copy_file(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::copy(from, to)
        .map(|_| ())
        .map_err(|e| format!("copy {} -> {}: {e}", from.display(), to.display()))
}

fn copy_dir(from: &Path, to: &Path) -> Result<(), String> {
    mkdir(to)?;
    let entries = std::fs::read_dir(from).map_err(|e| format!("{}: {e}", from.display()))?;
    for entry in entries {
        let entry = entry.map_err(|e| format!("{}: {e}", from.display()))?;
        let p = entry.path();
        let dest = to.join(entry.file_name());
        if p.is_dir() {
            copy_dir(&p, &dest)?;
        } else {
            copy_file(&p, &dest)?;
        }
    }
    Ok(())
}

// ---- binaryen 108 work-around --------------------------------------------------------
//
// Debian bookworm's wasm-opt (binaryen 108) writes every table export with index 0, so the
// externref table wasm-bindgen exports as `__wbindgen_externrefs` comes out pointing at the
// funcref table and the module fails at `initSync` ("WebAssembly.Table.set(): Argument 1 is
// invalid"). After wasm-opt we compare each exported table's element type with the one it
// had before, and re-point an export whose type changed at the one table of the right type.

/// Tables (element type byte, in index order, imports first) and exports of a module.
struct WasmIndex {
    tables: Vec<u8>,
    /// (name, kind, index)
    exports: Vec<(String, u8, u32)>,
}

fn leb_u32(b: &[u8], i: &mut usize) -> Result<u32, String> {
    let mut r: u64 = 0;
    let mut shift = 0;
    loop {
        let byte = *b.get(*i).ok_or("wasm: truncated LEB128")?;
        *i += 1;
        r |= u64::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            break;
        }
        shift += 7;
        if shift > 35 {
            return Err("wasm: LEB128 too long".into());
        }
    }
    u32::try_from(r).map_err(|_| "wasm: LEB128 overflows u32".to_string())
}

fn put_leb(out: &mut Vec<u8>, mut v: u32) {
    loop {
        let byte = (v & 0x7f) as u8;
        v >>= 7;
        if v == 0 {
            out.push(byte);
            break;
        }
        out.push(byte | 0x80);
    }
}

fn name(b: &[u8], i: &mut usize) -> Result<String, String> {
    let n = leb_u32(b, i)? as usize;
    let s = b.get(*i..*i + n).ok_or("wasm: truncated name")?;
    *i += n;
    Ok(String::from_utf8_lossy(s).into_owned())
}

fn limits(b: &[u8], i: &mut usize) -> Result<(), String> {
    let flags = *b.get(*i).ok_or("wasm: truncated limits")?;
    *i += 1;
    leb_u32(b, i)?;
    if flags & 1 != 0 {
        leb_u32(b, i)?;
    }
    Ok(())
}

fn reftype(b: &[u8], i: &mut usize) -> Result<u8, String> {
    let t = *b.get(*i).ok_or("wasm: truncated table type")?;
    *i += 1;
    match t {
        0x70 | 0x6f => Ok(t),
        other => Err(format!("wasm: table element type 0x{other:02x} is not handled")),
    }
}

/// Sections as (id, payload range).
fn sections(b: &[u8]) -> Result<Vec<(u8, std::ops::Range<usize>)>, String> {
    if b.len() < 8 || &b[0..4] != b"\0asm" {
        return Err("not a wasm module".into());
    }
    let mut i = 8;
    let mut v = Vec::new();
    while i < b.len() {
        let id = b[i];
        i += 1;
        let n = leb_u32(b, &mut i)? as usize;
        if i + n > b.len() {
            return Err("wasm: section runs past the end".into());
        }
        v.push((id, i..i + n));
        i += n;
    }
    Ok(v)
}

fn index(b: &[u8]) -> Result<WasmIndex, String> {
    let mut w = WasmIndex { tables: Vec::new(), exports: Vec::new() };
    for (id, r) in sections(b)? {
        let s = &b[r];
        let mut i = 0;
        match id {
            2 => {
                for _ in 0..leb_u32(s, &mut i)? {
                    name(s, &mut i)?;
                    name(s, &mut i)?;
                    let kind = *s.get(i).ok_or("wasm: truncated import")?;
                    i += 1;
                    match kind {
                        0 => {
                            leb_u32(s, &mut i)?;
                        }
                        1 => {
                            w.tables.push(reftype(s, &mut i)?);
                            limits(s, &mut i)?;
                        }
                        2 => limits(s, &mut i)?,
                        3 => i += 2,
                        4 => {
                            i += 1;
                            leb_u32(s, &mut i)?;
                        }
                        k => return Err(format!("wasm: import kind {k} is not handled")),
                    }
                }
            }
            4 => {
                for _ in 0..leb_u32(s, &mut i)? {
                    w.tables.push(reftype(s, &mut i)?);
                    limits(s, &mut i)?;
                }
            }
            7 => {
                for _ in 0..leb_u32(s, &mut i)? {
                    let n = name(s, &mut i)?;
                    let kind = *s.get(i).ok_or("wasm: truncated export")?;
                    i += 1;
                    let idx = leb_u32(s, &mut i)?;
                    w.exports.push((n, kind, idx));
                }
            }
            _ => {}
        }
    }
    Ok(w)
}

/// `after` with its table exports pointing at tables of the element type they had in `before`.
pub fn repair_table_exports(before: &[u8], after: &[u8]) -> Result<(Vec<u8>, usize), String> {
    let (b, a) = (index(before)?, index(after)?);
    let mut exports = a.exports.clone();
    let mut fixed = 0;
    for e in exports.iter_mut().filter(|e| e.1 == 1) {
        let Some(want) = b
            .exports
            .iter()
            .find(|x| x.1 == 1 && x.0 == e.0)
            .and_then(|x| b.tables.get(x.2 as usize).copied())
        else {
            continue;
        };
        if a.tables.get(e.2 as usize) == Some(&want) {
            continue;
        }
        let candidates: Vec<usize> =
            a.tables.iter().enumerate().filter(|(_, t)| **t == want).map(|(k, _)| k).collect();
        match candidates.as_slice() {
            [k] => {
                e.2 = *k as u32;
                fixed += 1;
            }
            _ => {
                return Err(format!(
                    "wasm-opt changed the type of exported table `{}` and {} tables have the old \
                     type; cannot repair",
                    e.0,
                    candidates.len()
                ))
            }
        }
    }
    if fixed == 0 {
        return Ok((after.to_vec(), 0));
    }
    let mut out = after[..8].to_vec();
    for (id, r) in sections(after)? {
        let payload = if id == 7 {
            let mut p = Vec::new();
            put_leb(&mut p, exports.len() as u32);
            for (n, kind, idx) in &exports {
                put_leb(&mut p, n.len() as u32);
                p.extend_from_slice(n.as_bytes());
                p.push(*kind);
                put_leb(&mut p, *idx);
            }
            p
        } else {
            after[r].to_vec()
        };
        out.push(id);
        put_leb(&mut out, payload.len() as u32);
        out.extend_from_slice(&payload);
    }
    Ok((out, fixed))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]
mod tests {
    use super::*;

    /// A module with a funcref table 0 and an externref table 1 exported as "x" (index given).
    fn module(export_index: u8) -> Vec<u8> {
        let mut m = b"\0asm\x01\0\0\0".to_vec();
        m.extend_from_slice(&[4, 7, 2, 0x70, 0, 1, 0x6f, 0, 1]); // table section: 2 tables
        m.extend_from_slice(&[7, 5, 1, 1, b'x', 1, export_index]); // export "x" = table idx
        m
    }

    #[test]
    fn repairs_a_table_export_that_lost_its_type() {
        let (fixed, n) = repair_table_exports(&module(1), &module(0)).unwrap();
        assert_eq!(n, 1);
        assert_eq!(fixed, module(1));
        let (same, n) = repair_table_exports(&module(1), &module(1)).unwrap();
        assert_eq!((same, n), (module(1), 0));
    }

    #[test]
    fn rejects_what_it_cannot_read() {
        assert!(repair_table_exports(b"nope", &module(0)).is_err());
        let mut bad = module(0);
        bad[11] = 0x63; // a typed-reference table
        assert!(repair_table_exports(&module(1), &bad).unwrap_err().contains("0x63"));
    }

    #[test]
    fn leb_round_trip() {
        for v in [0u32, 1, 127, 128, 300, 16384, u32::MAX] {
            let mut b = Vec::new();
            put_leb(&mut b, v);
            let mut i = 0;
            assert_eq!(leb_u32(&b, &mut i).unwrap(), v);
            assert_eq!(i, b.len());
        }
    }
}

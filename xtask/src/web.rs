//! `cargo xtask web [--no-opt]`: the static demo site in `target/web/`.
//!
//! 1. `cargo build -p ftc-wasm --target wasm32-unknown-unknown --release`;
//! 2. the project-local `wasm-bindgen --target web` (`.tools/bin`, installed by
//!    `scripts/setup.sh` at exactly the version `crates/ftc-wasm` pins);
//! 3. `wasm-opt -O3` from Debian's binaryen (skipped with `--no-opt`);
//! 4. copy `web/index.html`, `web/css`, `web/js` and uPlot's dist from `web/node_modules`.
//!
//! `python3 -m http.server -d target/web` then serves the page.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Features rustc enables by default for wasm32-unknown-unknown; binaryen 108 must be told.
const WASM_OPT_FEATURES: [&str; 6] =
    ["--enable-bulk-memory", "--enable-nontrapping-float-to-int", "--enable-sign-ext", "--enable-mutable-globals", "--enable-multivalue", "--enable-reference-types"];

pub fn run(args: &[String]) -> Result<(), String> {
    let mut optimize = true;
    for a in args {
        match a.as_str() {
            "--no-opt" => optimize = false,
            other => return Err(format!("web: unknown option `{other}`; usage: cargo xtask web [--no-opt]")),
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
        return Err(format!("{} is missing: run `bash scripts/setup.sh` (it runs `npm ci` in web/)", uplot.join("uPlot.esm.js").display()));
    }

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    eprintln!("web: cargo build -p ftc-wasm --target wasm32-unknown-unknown --release");
    run_cmd(Command::new(&cargo).current_dir(&root).args(["build", "-p", "ftc-wasm", "--target", "wasm32-unknown-unknown", "--release"]))?;
    let wasm = root.join("target/wasm32-unknown-unknown/release/ftc_wasm.wasm");

    if out.exists() {
        std::fs::remove_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    mkdir(&pkg)?;
    eprintln!("web: wasm-bindgen {version} --target web");
    run_cmd(Command::new(&bindgen).arg("--target").arg("web").arg("--no-typescript").arg("--out-dir").arg(&pkg).arg(&wasm))?;

    let bg = pkg.join("ftc_wasm_bg.wasm");
    if optimize {
        let wasm_opt = find_on_path("wasm-opt").ok_or("wasm-opt not found: install Debian's `binaryen` (bash scripts/setup.sh does), or pass --no-opt")?;
        eprintln!("web: wasm-opt -O3");
        run_cmd(Command::new(wasm_opt).arg("-O3").args(WASM_OPT_FEATURES).arg(&bg).arg("-o").arg(&bg))?;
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
    eprintln!("web: site in {} (ftc_wasm_bg.wasm {} bytes); serve with `python3 -m http.server -d target/web`", out.display(), size);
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
    let hint = format!("run `bash scripts/setup.sh` (it runs `cargo install wasm-bindgen-cli --version ={version} --root .tools`)");
    let out = Command::new(bin).arg("--version").output().map_err(|e| format!("{}: {e}; {hint}", bin.display()))?;
    let got = String::from_utf8_lossy(&out.stdout).trim().to_string();
    if got != format!("wasm-bindgen {version}") {
        return Err(format!("{} reports `{got}`, the crate pins wasm-bindgen {version}; {hint}", bin.display()));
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
    std::fs::copy(from, to).map(|_| ()).map_err(|e| format!("copy {} -> {}: {e}", from.display(), to.display()))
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

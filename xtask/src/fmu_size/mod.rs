//! `cargo xtask fmu-size [--options] [--breakdown]`: what the FMUs and their binaries weigh
//! (the tables of docs/benchmarks.md, "FMU size").
//!
//! * no flag: the FMUs of `target/fmu/` (build them with `cargo xtask fmu`): per FMU, each
//!   platform's binary (bytes; bytes deflated in the zip) and the .fmu.
//! * `--options`: the four FMU binaries for every platform under each build option of
//!   [`VARIANTS`], and the .fmu each set makes: the FMU of `target/fmu/` with its binaries
//!   replaced, deflated as `cargo xtask fmu` does. Each option builds in a scratch profile
//!   `fmu-size-*` (declared with `cargo --config`, so Cargo.toml holds only the profile that
//!   ships) and never touches the shipped binaries. The first run builds the dependencies once
//!   per option (45 minutes in all on 2 cores); later runs reuse them (`rm -rf target/fmu-size-*
//!   target/*/fmu-size-*` frees the space).
//! * `--breakdown`: FtcController's binaries before and now: their sections, and their code
//!   by origin (symbol sizes of `nm` on an unstripped build, `FMU_NO_STRIP=1`).

use crate::fmu::{Platform, FMUS, FMU_PROFILE};
use std::io::Write;
use std::path::{Path, PathBuf};

mod elf;
mod variants;

use elf::*;
use variants::*;

pub fn run(args: &[String]) -> Result<(), String> {
    let mut options = false;
    let mut breakdown = false;
    let mut only: Option<Vec<String>> = None;
    let mut args = args.iter();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--options" => options = true,
            "--only" => {
                let list = args.next().ok_or("fmu-size: --only needs NAME[,NAME...]")?;
                let names: Vec<String> = list.split(',').map(str::to_string).collect();
                if let Some(bad) = names.iter().find(|n| !VARIANTS.iter().any(|v| v.name == *n)) {
                    return Err(format!("fmu-size: no option `{bad}` (see --help)"));
                }
                only = Some(names);
                options = true;
            }
            "--breakdown" => breakdown = true,
            "-h" | "--help" => {
                println!(concat!(
                    "usage: cargo xtask fmu-size [--options | --only NAME,...] [--breakdown]\n",
                    "  (no flag)    sizes of target/fmu/*.fmu and of their binaries\n",
                    "  --options    build the FMU binaries under each build option and print ",
                    "their sizes\n",
                    "  --only       the same for these options (and `before`)\n",
                    "  --breakdown  sections and code by origin of FtcController's binaries\n",
                    "options:",
                ));
                for v in &VARIANTS {
                    println!("  {:20} {}", v.name, v.what);
                }
                return Ok(());
            }
            other => return Err(format!("fmu-size: unknown option `{other}` (try --help)")),
        }
    }
    let ctx = Ctx::new()?;
    ctx.shipped_table()?;
    if options {
        let chosen: Vec<&Variant> = VARIANTS
            .iter()
            .enumerate()
            .filter(|(i, v)| match &only {
                None => true,
                Some(o) => *i == 0 || o.iter().any(|n| n == v.name),
            })
            .map(|(_, v)| v)
            .collect();
        ctx.options_tables(&chosen)?;
    }
    if breakdown {
        ctx.breakdown()?;
    }
    Ok(())
}

struct Ctx {
    root: PathBuf,
    target_dir: PathBuf,
    plats: Vec<Platform>,
}

/// A variant's binaries: `[fmu][platform]` bytes.
type Binaries = Vec<Vec<Vec<u8>>>;

impl Ctx {
    fn new() -> Result<Ctx, String> {
        let root = crate::workspace_root();
        let target_dir = std::env::var_os("CARGO_TARGET_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| root.join("target"));
        Ok(Ctx { root, target_dir, plats: crate::fmu::platforms(false)? })
    }

    fn fmu_path(&self, name: &str) -> PathBuf {
        self.target_dir.join("fmu").join(format!("{name}.fmu"))
    }

    fn entry_name(p: &Platform, model: &str) -> String {
        format!("binaries/{}/{}.{}", p.folder, model, p.lib_ext)
    }

    /// The FMUs as `cargo xtask fmu` wrote them.
    fn shipped_table(&self) -> Result<(), String> {
        println!("FMUs of target/fmu (bytes; deflated: the entry's size in the zip)\n");
        let mut head = String::from("| FMU |");
        let mut rule = String::from("|---|");
        for p in &self.plats {
            head.push_str(&format!(" {0} | {0} deflated |", p.folder));
            rule.push_str("---:|---:|");
        }
        println!("{head} rest deflated | .fmu |");
        println!("{rule}---:|---:|");
        for f in &FMUS {
            let path = self.fmu_path(f.name);
            let entries = zip_entries(&path)?;
            let total = std::fs::metadata(&path).map_err(|e| err(&path, e))?.len();
            let mut row = format!("| {} |", f.name);
            let mut binaries = 0;
            for p in &self.plats {
                let name = Self::entry_name(p, f.name);
                let e = entries.iter().find(|e| e.name == name).ok_or_else(|| {
                    format!("{} lacks {name}; run `cargo xtask fmu`", path.display())
                })?;
                binaries += e.deflated;
                row.push_str(&format!(" {} | {} |", e.size, e.deflated));
            }
            let all: u64 = entries.iter().map(|e| e.deflated).sum();
            println!("{row} {} | {total} |", all - binaries);
        }
        println!();
        Ok(())
    }

    /// Build the four FMU binaries of `v` for every platform and read them.
    fn build(&self, v: &Variant) -> Result<Binaries, String> {
        eprintln!("fmu-size: building `{}` (profile {})", v.name, v.profile);
        let mut config = vec![format!("profile.{}.inherits=\"{}\"", v.profile, v.inherits)];
        if let Some(lto) = v.lto {
            config.push(format!("profile.{}.lto={lto}", v.profile));
        }
        config.extend(v.settings.iter().map(|s| format!("profile.{}.{s}", v.profile)));
        let mut out: Binaries = FMUS.iter().map(|_| Vec::new()).collect();
        for p in &self.plats {
            let env = crate::cross::build_env(p)?;
            for (i, f) in FMUS.iter().enumerate() {
                let mut cmd =
                    crate::fmu::cdylib_command(&self.root, p, f.package, v.profile, &config);
                cmd.envs(env.iter().cloned());
                if v.no_strip {
                    cmd.env("FMU_NO_STRIP", "1");
                } else {
                    cmd.env_remove("FMU_NO_STRIP");
                }
                let elf = p.lib_ext == "so";
                if !v.rustc_args.is_empty() && (elf || !v.elf_only) {
                    cmd.arg("--").args(v.rustc_args);
                }
                let st = cmd.status().map_err(|e| format!("cargo rustc: {e}"))?;
                if !st.success() {
                    return Err(format!(
                        "fmu-size: the build of `{}` for {} failed",
                        v.name, p.folder
                    ));
                }
                let lib = self.lib_path(p, v.profile, f.package);
                out[i].push(std::fs::read(&lib).map_err(|e| err(&lib, e))?);
            }
        }
        Ok(out)
    }

    fn lib_path(&self, p: &Platform, profile: &str, package: &str) -> PathBuf {
        let dir = match p.triple {
            Some(t) => self.target_dir.join(t).join(profile),
            None => self.target_dir.join(profile),
        };
        dir.join((p.lib_file)(&package.replace('-', "_")))
    }

    /// The .fmu bytes with these binaries: the shipped FMU's other entries copied as they are.
    fn fmu_bytes(&self, model: &str, binaries: &[Vec<u8>]) -> Result<u64, String> {
        let path = self.fmu_path(model);
        let file = std::fs::File::open(&path).map_err(|e| err(&path, e))?;
        let mut zin = zip::ZipArchive::new(file).map_err(|e| err(&path, e))?;
        let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        for i in 0..zin.len() {
            let e = zin.by_index_raw(i).map_err(|e| err(&path, e))?;
            if !e.name().map_err(|e| err(&path, e))?.starts_with("binaries/") {
                z.raw_copy_file(e).map_err(|e| err(&path, e))?;
            }
        }
        // The options of `cargo xtask fmu` (crate::fmu::write_zip) for a binary.
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::DEFAULT)
            .unix_permissions(0o755);
        for (p, b) in self.plats.iter().zip(binaries) {
            z.start_file(Self::entry_name(p, model), opts).map_err(|e| err(&path, e))?;
            z.write_all(b).map_err(|e| err(&path, e))?;
        }
        let out = z.finish().map_err(|e| err(&path, e))?;
        Ok(out.into_inner().len() as u64)
    }

    fn options_tables(&self, variants: &[&Variant]) -> Result<(), String> {
        let mut rows: Vec<(&Variant, Vec<u64>, Vec<u64>)> = Vec::new();
        for v in variants {
            let bins = self.build(v)?;
            let fmus = FMUS
                .iter()
                .zip(&bins)
                .map(|(f, b)| self.fmu_bytes(f.name, b))
                .collect::<Result<Vec<_>, _>>()?;
            let sizes = bins.iter().flatten().map(|b| b.len() as u64).collect();
            rows.push((v, sizes, fmus));
        }
        let (_, base_bins, base_fmus) = &rows[0];
        let (base_bins, base_fmus) = (base_bins.clone(), base_fmus.clone());
        let n = self.plats.len();
        for (v, bins, fmus) in &rows {
            println!("`{}`: {} (profile `{}`)\n", v.name, v.what, v.profile);
            let mut head = String::from("| FMU |");
            for p in &self.plats {
                head.push_str(&format!(" {} |", p.folder));
            }
            println!("{head} .fmu | .fmu vs before |");
            println!("|---|{}---:|---:|", "---:|".repeat(n));
            for (i, f) in FMUS.iter().enumerate() {
                let mut row = format!("| {} |", f.name);
                for k in 0..n {
                    row.push_str(&format!(" {} |", bins[i * n + k]));
                }
                println!("{row} {} | {} |", fmus[i], signed(fmus[i], base_fmus[i]));
            }
            println!();
        }
        println!("Summary: all {} binaries (4 FMUs x {n} platforms) and the largest .fmu\n", 4 * n);
        let mut head = String::from("| option |");
        for p in &self.plats {
            head.push_str(&format!(" {} (4 FMUs) |", p.folder));
        }
        println!("{head} all binaries | vs before | largest .fmu | every .fmu < 1 MB |");
        println!("|---|{}---:|---:|---:|---|", "---:|".repeat(n));
        let base_total: u64 = base_bins.iter().sum();
        for (v, bins, fmus) in &rows {
            let mut row = format!("| `{}` |", v.name);
            for k in 0..n {
                let s: u64 = (0..FMUS.len()).map(|i| bins[i * n + k]).sum();
                row.push_str(&format!(" {s} |"));
            }
            let total: u64 = bins.iter().sum();
            let largest = fmus.iter().copied().max().unwrap_or(0);
            let ok = if fmus.iter().all(|&s| s < 1_000_000) { "yes" } else { "no" };
            println!("{row} {total} | {} | {largest} | {ok} |", percent(total, base_total));
        }
        println!();
        // What ships must be what `shipped` measured (same settings, another profile name).
        let Some((_, bins, _)) = rows.iter().find(|(v, _, _)| v.name == "shipped") else {
            return Ok(());
        };
        for (i, f) in FMUS.iter().enumerate() {
            for (k, p) in self.plats.iter().enumerate() {
                let lib = self.lib_path(p, FMU_PROFILE, f.package);
                let shipped = std::fs::metadata(&lib).map(|m| m.len()).unwrap_or(0);
                if shipped != bins[i * n + k] {
                    println!(
                        "note: {} is {shipped} bytes, `shipped` measured {} (rebuild with \
                         `cargo xtask fmu`)",
                        lib.display(),
                        bins[i * n + k]
                    );
                }
            }
        }
        Ok(())
    }

    fn breakdown(&self) -> Result<(), String> {
        let model = &FMUS[0];
        let before = &BEFORE;
        let shipped = &VARIANTS[VARIANTS.len() - 1];
        let pairs = [(before, "fmu-size-before-nostrip"), (shipped, "fmu-size-shipped-nostrip")];
        let n = self.plats.len();
        let mut head = String::from("|");
        let mut rule = String::from("|---|");
        for p in &self.plats {
            head.push_str(&format!(" {0} before | {0} now |", p.folder));
            rule.push_str("---:|---:|");
        }
        // [platform][before, now]: stripped and unstripped files.
        let mut stripped = vec![Vec::new(); n];
        let mut unstripped = vec![Vec::new(); n];
        for (v, nostrip_profile) in pairs {
            let nostrip = Variant { profile: nostrip_profile, no_strip: true, ..*v };
            self.build(v)?;
            self.build(&nostrip)?;
            for k in 0..n {
                stripped[k].push(self.lib_path(&self.plats[k], v.profile, model.package));
                unstripped[k].push(self.lib_path(&self.plats[k], nostrip.profile, model.package));
            }
        }
        println!(
            "Sections of {}'s binaries (bytes in the file; before = `before`, now = \
                  `shipped` of --options)\n",
            model.name
        );
        println!("| section group {head}");
        println!("{rule}");
        let mut cols = Vec::new();
        for (p, files) in self.plats.iter().zip(&stripped) {
            for file in files {
                cols.push(sections(p, file)?);
            }
        }
        let rest = "headers, padding (and the symbol table if unstripped)";
        print_groups(&cols, &SECTION_GROUPS.map(|(g, _)| g), rest);
        println!();
        println!(
            "Code of {} by origin (bytes of code symbols, `nm -S --size-sort -C` on a build \
                  with FMU_NO_STRIP=1)\n",
            model.name
        );
        println!("| origin {head}");
        println!("{rule}");
        let mut cols = Vec::new();
        for (p, files) in self.plats.iter().zip(&unstripped) {
            for file in files {
                cols.push(code_by_origin(p, file)?);
            }
        }
        print_groups(&cols, &ORIGINS.map(|(g, _)| g), "code no symbol covers");
        println!();
        Ok(())
    }
}

fn err(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

fn signed(a: u64, b: u64) -> String {
    if a == b {
        "0".into()
    } else if a > b {
        format!("+{}", a - b)
    } else {
        format!("−{}", b - a)
    }
}

fn percent(a: u64, b: u64) -> String {
    if b == 0 {
        return "—".into();
    }
    let d = (a as f64 - b as f64) / b as f64 * 100.0;
    if d.abs() < 0.05 {
        "0 %".into()
    } else {
        format!("{d:+.1} %").replace('-', "−")
    }
}

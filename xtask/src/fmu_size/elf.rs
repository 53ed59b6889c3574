//! Reading what was built: zip entries of an .fmu, binary sections (`size`), and code by
//! origin (`nm` symbol sizes).

use crate::fmu::Platform;
use std::path::Path;
use std::process::Command;

use super::err;

pub(super) struct Entry {
    pub(super) name: String,
    pub(super) size: u64,
    pub(super) deflated: u64,
}

pub(super) fn zip_entries(path: &Path) -> Result<Vec<Entry>, String> {
    let file = std::fs::File::open(path)
        .map_err(|e| format!("{}: {e} (run `cargo xtask fmu`)", path.display()))?;
    let mut z = zip::ZipArchive::new(file).map_err(|e| err(path, e))?;
    let mut v = Vec::new();
    for i in 0..z.len() {
        let e = z.by_index_raw(i).map_err(|e| err(path, e))?;
        let name = e.name().map_err(|e| err(path, e))?.into_owned();
        v.push(Entry { name, size: e.size(), deflated: e.compressed_size() });
    }
    Ok(v)
}

/// Run the platform's binutils tool (`objdump`, `nm`) on `file`.
pub(super) fn tool(p: &Platform, tool: &str, args: &[&str], file: &Path) -> Result<String, String> {
    let prefixed = match p.triple {
        Some("x86_64-pc-windows-gnu") => format!("x86_64-w64-mingw32-{tool}"),
        Some("aarch64-unknown-linux-gnu") => format!("aarch64-linux-gnu-{tool}"),
        _ => tool.to_string(),
    };
    let out = Command::new(&prefixed)
        .args(args)
        .arg(file)
        .output()
        .map_err(|e| format!("{prefixed}: {e} (scripts/setup.sh installs binutils)"))?;
    if !out.status.success() {
        return Err(format!(
            "{prefixed} {}: {}",
            file.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Section groups, by section name (the first group whose prefix matches).
pub(super) const SECTION_GROUPS: [(&str, &[&str]); 7] = [
    ("code (.text, .plt, .init, .fini)", &[".text", ".plt", ".init", ".fini"]),
    ("read-only data (.rodata, .rdata)", &[".rodata", ".rdata"]),
    (
        "unwind tables (.eh_frame, .gcc_except_table, .pdata, .xdata)",
        &[".eh_frame", ".gcc_except_table", ".pdata", ".xdata"],
    ),
    (
        "dynamic linking (relocations, dynamic symbols, GOT, import/export tables)",
        &[".rela", ".reloc", ".dyn", ".gnu", ".got", ".edata", ".idata"],
    ),
    (
        "data (.data, .data.rel.ro, TLS, constructors)",
        &[".data", ".tdata", ".tls", ".CRT", ".init_array", ".fini_array"],
    ),
    ("debug info (.debug_*)", &[".debug"]),
    ("other sections", &[""]),
];

/// Bytes per section group of `file` (sections with contents, from `objdump -h`), then the
/// rest of the file (headers, padding, symbol table).
pub(super) fn sections(p: &Platform, file: &Path) -> Result<Vec<u64>, String> {
    let text = tool(p, "objdump", &["-h"], file)?;
    let mut sums = vec![0u64; SECTION_GROUPS.len() + 1];
    let lines: Vec<&str> = text.lines().collect();
    for (i, l) in lines.iter().enumerate() {
        let w: Vec<&str> = l.split_whitespace().collect();
        // "Idx Name Size VMA LMA File-off Algn", then a line of flags.
        if w.len() < 7 || w[0].parse::<u32>().is_err() {
            continue;
        }
        let flags = lines.get(i + 1).copied().unwrap_or("");
        if !flags.contains("CONTENTS") {
            continue;
        }
        let size = u64::from_str_radix(w[2], 16).map_err(|e| format!("objdump -h: {e}"))?;
        let g = SECTION_GROUPS
            .iter()
            .position(|(_, prefixes)| prefixes.iter().any(|x| w[1].starts_with(x)))
            .unwrap_or(SECTION_GROUPS.len() - 1);
        sums[g] += size;
    }
    let len = std::fs::metadata(file).map_err(|e| err(file, e))?.len();
    let listed: u64 = sums.iter().sum();
    sums[SECTION_GROUPS.len()] = len.saturating_sub(listed);
    Ok(sums)
}

/// Where a function comes from, by its demangled name (the first match wins, so a
/// `<ftc_core::X as core::fmt::Debug>::fmt` counts for ftc-core).
pub(super) const ORIGINS: [(&str, &[&str]); 10] = [
    (
        "backtrace printing of std's panic hook (gimli, addr2line, rustc_demangle, miniz_oxide)",
        &[
            "gimli::",
            "addr2line::",
            "rustc_demangle",
            "miniz_oxide::",
            "adler2::",
            "backtrace",
            "object::",
            "memchr::",
        ],
    ),
    ("serde, serde_json", &["serde"]),
    ("nalgebra", &["nalgebra::", "simba::"]),
    ("libm", &["libm::"]),
    ("ftc-core: control laws, plant", &["ftc_core::"]),
    (
        "FMU glue and shells (the fmi2* functions)",
        &[
            "fmi2",
            "fmi3",
            "fmu_glue::",
            "fmu_ftc_controller",
            "fmu_smc_ndo_controller",
            "fmu_quadrotor_plant",
            "fmu_attitude_reference",
        ],
    ),
    (
        "formatting (core::fmt, float printing)",
        &["core::fmt", "fmt::", "flt2dec", "dec2flt", "bignum"],
    ),
    (
        "panic and unwinding",
        &["panic", "unwind", "Unwind", "eh_personality", "rust_eh", "register_frame"],
    ),
    ("rest of std, alloc, core", &["std::", "alloc::", "core::", "__rustc", "<"]),
    ("C runtime, libgcc, winpthread", &[""]),
];

/// Bytes of code symbols per origin (`nm -S --size-sort -C`: on PE, nm derives the sizes from
/// the addresses), then the code that no symbol covers (`.text` minus the symbols).
pub(super) fn code_by_origin(p: &Platform, file: &Path) -> Result<Vec<u64>, String> {
    let text = tool(p, "nm", &["-S", "--size-sort", "-C"], file)?;
    let mut sums = vec![0u64; ORIGINS.len() + 1];
    for l in text.lines() {
        let mut w = l.splitn(4, ' ');
        let (Some(_), Some(size), Some(kind), Some(name)) =
            (w.next(), w.next(), w.next(), w.next())
        else {
            continue;
        };
        if !matches!(kind, "t" | "T" | "w" | "W") {
            continue;
        }
        let size = u64::from_str_radix(size, 16).map_err(|e| format!("nm: {e}"))?;
        let g = ORIGINS
            .iter()
            .position(|(_, keys)| keys.iter().any(|k| name.contains(k)))
            .unwrap_or(ORIGINS.len() - 1);
        sums[g] += size;
    }
    let code = sections(p, file)?[0];
    let listed: u64 = sums.iter().sum();
    sums[ORIGINS.len()] = code.saturating_sub(listed);
    Ok(sums)
}

/// Rows `names` then `rest`, one column per `cols` entry, and the totals.
pub(super) fn print_groups(cols: &[Vec<u64>], names: &[&str], rest: &str) {
    for (g, name) in names.iter().chain(std::iter::once(&rest)).enumerate() {
        let mut row = format!("| {name} |");
        for c in cols {
            row.push_str(&format!(" {} |", c[g]));
        }
        println!("{row}");
    }
    let mut row = String::from("| **total** |");
    for c in cols {
        row.push_str(&format!(" **{}** |", c.iter().sum::<u64>()));
    }
    println!("{row}");
}

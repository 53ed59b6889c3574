// Shared build script of the FMU shell crates: on ELF targets, export only the fmi2*
// symbols (version script); strip the shared library (ELF and PE alike).
fn main() {
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default();
    let map = std::path::Path::new(&dir).join("../fmu-glue/fmi2.map");
    println!("cargo:rerun-if-changed={}", map.display());
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    // Cross builds link with GNU ld, which refuses a second anonymous version
    // script next to the one rustc writes; scripts/cross/link.sh trims rustc's script to the
    // fmi2* names instead (cargo xtask fmu checks the exports of every binary).
    let cross = std::env::var("TARGET").ok() != std::env::var("HOST").ok();
    let elf = os == "linux" || os == "freebsd" || os == "android";
    if elf && !cross {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
    }
    // The symbol table is a fifth of an unstripped binary and no importer reads it.
    // FMU_NO_STRIP=1 keeps it (profiling, `cargo xtask fmu-size --breakdown`); exports are
    // hidden either way. GNU ld (mingw) and lld take the same flag.
    let gnu_pe = os == "windows" && std::env::var("CARGO_CFG_TARGET_ENV").as_deref() == Ok("gnu");
    println!("cargo:rerun-if-env-changed=FMU_NO_STRIP");
    if (elf || gnu_pe) && std::env::var_os("FMU_NO_STRIP").is_none() {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
    }
}

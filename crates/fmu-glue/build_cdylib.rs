// Shared build script of the FMU shell crates: on ELF targets, export only the fmi2*
// symbols (version script) and strip the shared library.
fn main() {
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default();
    let map = std::path::Path::new(&dir).join("../fmu-glue/fmi2.map");
    println!("cargo:rerun-if-changed={}", map.display());
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if os == "linux" || os == "freebsd" || os == "android" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
        println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
    }
}

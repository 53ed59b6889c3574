//! Build tasks: `cargo xtask fmu` (FMUs into target/fmu/), `cargo xtask fmu-size` (what they
//! weigh), `cargo xtask cross-check` (the FMI cross-check tree into target/cross-check/) and
//! `cargo xtask web` (demo site into target/web/).

mod cross;
mod cross_check;
mod fmu;
mod fmu_size;
mod ls_ref;
mod web;

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu::run(&args[1..]),
        Some("cross-check") => cross_check::run(&args[1..]),
        Some("fmu-size") => fmu_size::run(&args[1..]),
        Some("web") => web::run(&args[1..]),
        _ => Err("usage: cargo xtask <fmu|fmu-size|cross-check|web> [options]".to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Workspace root (the parent of xtask/).
pub fn workspace_root() -> std::path::PathBuf {
    let here = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(|p| p.to_path_buf()).unwrap_or(here)
}

//! `cargo xtask fmu` (not yet implemented).

pub fn run(_args: &[String]) -> Result<(), String> {
    Err("`cargo xtask fmu` is not implemented yet".to_string())
}

//! `cargo xtask web` (not yet implemented).

pub fn run(_args: &[String]) -> Result<(), String> {
    Err("`cargo xtask web` is not implemented yet".to_string())
}

//! The one way the importers of this repo load an FMU's shared library.

use libloading::Library;
use std::path::Path;

/// Load the shared library at `path` (the error names it).
pub fn open(path: &Path) -> Result<Library, String> {
    // SAFETY: loading a shared library runs its initialisers; the FMUs are Rust cdylibs with
    // none of their own, and running them is what an importer does.
    unsafe { Library::new(path) }.map_err(|e| format!("loading {}: {e}", path.display()))
}

/// The function `name` of `lib`.
///
/// # Safety
/// `T` is the C signature of `name` (from the FMI headers).
pub unsafe fn sym<T: Copy>(lib: &Library, name: &str) -> Result<T, String> {
    // SAFETY: the caller names T as the symbol's signature.
    unsafe { lib.get::<T>(name.as_bytes()) }.map(|s| *s).map_err(|e| format!("{name}: {e}"))
}

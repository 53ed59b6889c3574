#!/usr/bin/env bash
# Linker wrapper for the cross-built FMU binaries (.cargo/config.toml points the
# win64 and aarch64-linux targets here through link-<target>.sh). rustc exports every
# #[no_mangle] function of every crate from a cdylib; fmi-sys contributes `callback_log`.
# FMUs must export only fmi2* and fmi3*, so before calling the real cross gcc ($1) this rewrites
# rustc's export list: the .def file (PE) or the --version-script list (ELF), keeping only
# fmi2* and fmi3* names. Nothing else changes; cargo xtask fmu checks the result (objdump -p / nm -D).
set -euo pipefail
cc=$1; shift
for a in "$@"; do
  f=
  case "$a" in
    -Wl,*.def) f=${a#-Wl,} ;;
    *.def) f=$a ;;
    -Wl,--version-script=*) f=${a#-Wl,--version-script=} ;;
  esac
  if [ -n "$f" ] && [ -f "$f" ]; then
    # Drop export entries (an identifier, maybe quoted, maybe ending in ';') not starting with
    # fmi2 or fmi3.
    sed -i -E '/^[[:space:]]*"?fmi[23][A-Za-z0-9_]*"?;?[[:space:]]*$/b; /^[[:space:]]*(EXPORTS|LIBRARY|global:|local:)/b; /^[[:space:]]*"?[A-Za-z_][A-Za-z0-9_@]*"?;?[[:space:]]*$/d' "$f"
  fi
done
exec "$cc" "$@"

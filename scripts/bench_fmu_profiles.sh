#!/usr/bin/env bash
# fmi2DoStep of FtcController through the C ABI (crates/fmu-ftc-controller/examples/bench_ffi.rs)
# for the linux64 FMU binaries of several cargo profiles: fmu-release (what cargo xtask fmu
# ships) and the scratch profiles of `cargo xtask fmu-size --options` (fmu-size-before, ...).
# The profiles take turns, ROUNDS times (default 15); prints the median per profile of
# bench_ffi's figures (each the minimum over its 11 repeats of 30 000 calls).
#
#   bash scripts/bench_fmu_profiles.sh fmu-size-before fmu-release
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -eq 0 ]; then
  echo "usage: bash scripts/bench_fmu_profiles.sh PROFILE..." >&2
  exit 2
fi
target=${CARGO_TARGET_DIR:-target}
rounds=${ROUNDS:-15}
cargo build --quiet --release -p fmu-ftc-controller --example bench_ffi
exe="$target/release/examples/bench_ffi"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# bench_ffi loads $CARGO_TARGET_DIR/release/libfmu_ftc_controller.so.
for p in "$@"; do
  lib="$target/$p/libfmu_ftc_controller.so"
  if [ ! -f "$lib" ]; then
    echo "$lib not found: run cargo xtask fmu or cargo xtask fmu-size --options" >&2
    exit 1
  fi
  mkdir -p "$tmp/$p"
  ln -s "$(realpath "$target/$p")" "$tmp/$p/release"
done
for _ in $(seq "$rounds"); do
  for p in "$@"; do
    CARGO_TARGET_DIR="$tmp/$p" "$exe" >"$tmp/out"
    # "fmi2DoStep via the C ABI (same inputs)  0.322 us/call ..." and
    # "fmi2SetReal(12) + fmi2DoStep + fmi2GetReal(3)  0.460 us/step ..."
    grep 'fmi2DoStep via' "$tmp/out" | sed -E 's/.* ([0-9.]+) us\/call.*/\1/' >>"$tmp/$p.step"
    grep '^ *fmi2SetReal' "$tmp/out" | sed -E 's/.* ([0-9.]+) us\/step.*/\1/' >>"$tmp/$p.cycle"
  done
done
median() { sort -g "$1" | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "FtcController linux64, median of $rounds alternating runs of bench_ffi (us):"
echo "| profile | fmi2DoStep (constant inputs) | fmi2SetReal(12) + fmi2DoStep + fmi2GetReal(3) |"
echo "|---|---:|---:|"
for p in "$@"; do
  echo "| $p | $(median "$tmp/$p.step") | $(median "$tmp/$p.cycle") |"
done

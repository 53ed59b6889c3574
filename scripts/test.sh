#!/usr/bin/env bash
# Every test: Rust workspace, no_std build, Python (fmpy, libcosim), Node and Chromium.
# Each phase prints its wall and CPU time (scripts/phase.sh); docs/ci-time.md tabulates them.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/phase.sh
# The release builds here (the quad_ftc wheel, the `ftc` CLI, the describe binaries, the
# harness) without LTO and with 16 codegen units, as scripts/setup.sh builds the wheel: one
# set of release artefacts for all of them instead of a second, single-unit LTO build of
# parquet and arrow for the CLI. LTO and codegen units change speed and size, not results
# (`ftc simulate` CSVs and campaign Parquet byte-identical either way; docs/ci-time.md). The
# FMUs' profile sets both itself (Cargo.toml), and the web phase builds the wasm as declared.
export CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16
# A clean clone gains nothing from incremental compilation's bookkeeping: without it the
# workspace crates build in about 15 % less CPU time (docs/ci-time.md).
export CARGO_INCREMENTAL=0

# --- background work, at the lowest CPU priority ---
# The web phases (wasm-bindgen-cli, cargo xtask web, node --test) need nothing the other
# phases make. They run beside them in the background under `nice -n 19`, so they take only
# the CPU time the others leave idle (apt's and pip's downloads, the single-threaded LTO links,
# pytest, Wine and qemu) and do not slow them. Their output goes to target/ci/, printed at the
# end.
mkdir -p target/ci
# On a failure, stop the background work too (each job and what it runs).
kill_tree() {
  local child
  for child in $(pgrep -P "$1" || true); do kill_tree "$child"; done
  kill "$1" 2>/dev/null || true
}
bg_pids=()
trap 'for p in "${bg_pids[@]}"; do kill_tree "$p"; done' EXIT
# wasm-bindgen-cli builds with cargo alone (no apt, no venv), in a directory of its own: from
# the start. Its exit status goes to a file, for the web phases below (a sibling job cannot
# `wait` for it).
rm -f target/ci/wasm-bindgen.status
(
  status=0
  phase "web: wasm-bindgen-cli (bash scripts/setup.sh wasm-bindgen)" \
    nice -n 19 bash scripts/setup.sh wasm-bindgen || status=$?
  echo "$status" >target/ci/wasm-bindgen.status
) >target/ci/wasm-bindgen.log 2>&1 &
bg_pids+=("$!")

phase "setup (bash scripts/setup.sh tools; wasm-bindgen-cli in the background)" \
  bash scripts/setup.sh tools

# --- lint gates: formatting, clippy (unsafe blocks and unsafe fns documented), ruff ---
phase "cargo fmt --all --check" cargo fmt --all --check
phase "line width (Rust sources ≤ 100 columns)" bash scripts/check_line_width.sh
phase "cargo clippy --workspace --all-targets -- -D warnings" \
  cargo clippy --workspace --all-targets --quiet -- -D warnings
phase "ruff check (Python: examples, benches, tests)" .venv/bin/ruff check .

phase "cargo test --workspace (the README's core snippet is a doc test of ftc-core)" \
  cargo test --workspace --quiet
rustup target add thumbv7em-none-eabihf >/dev/null 2>&1 || true
phase "no_std build (thumbv7em-none-eabihf)" \
  cargo build -p ftc-core --no-default-features --target thumbv7em-none-eabihf --quiet

# --- web: cargo xtask web, node --test, Chromium (in the background, from here) ---
# They need setup's wasm target, binaryen, Chromium and npm packages, wasm-bindgen-cli and the
# `ftc` CLI (the wasm's native reference; pytest runs it too), built here first. The wasm builds
# in a target directory of its own, so neither side waits for the other's cargo lock.
phase "cargo build --release -p ftc-cli" cargo build --release -p ftc-cli --quiet
web_phases() {
  while [ ! -s target/ci/wasm-bindgen.status ]; do sleep 2; done
  cat target/ci/wasm-bindgen.log
  [ "$(cat target/ci/wasm-bindgen.status)" = 0 ]
  phase "web: cargo xtask web" env -u CARGO_PROFILE_RELEASE_LTO \
    -u CARGO_PROFILE_RELEASE_CODEGEN_UNITS nice -n 19 cargo xtask web
  phase "web: node --test (wasm = native to 1e-9; page in Chromium)" \
    bash -c 'cd web && nice -n 19 node --test --test-concurrency=1 tests/*.test.mjs'
}
web_phases >target/ci/web.log 2>&1 &
web_pid=$!
bg_pids+=("$web_pid")
echo "== web phases started in the background (target/ci/web.log)"

# --- FMUs: cargo xtask fmu, pytest through fmpy and libcosim ---
# tests/python/test_cross_check.py runs `cargo xtask cross-check` itself (about 2 s on the FMUs
# built here) and validates target/cross-check/ with fmpy's cross-check validator.
phase "cargo xtask fmu (FMUs into target/fmu/, modelDescription drift check)" cargo xtask fmu
phase "pytest tests/python (fmpy, libcosim, FMI cross-check tree)" .venv/bin/python -m pytest -q tests/python
# docs/controllers.md: the tuner and held-out pipeline twice at a reduced budget (same text),
# and the checked-in report's intervals and verdicts against its own tables.
phase "docs/controllers.md --check (reduced run twice, the doc's tables and verdicts)" \
  .venv/bin/python examples/controllers_report.py --check

# --- portable FMUs ---
# The FMUs above hold linux64, win64 and aarch64-linux binaries. The harness (crates/fmu-harness)
# runs each platform's binaries (Wine with a fresh WINEPREFIX, qemu-aarch64-static) and must match
# linux64 to 1e-12; the SSP and OSP system files run 30 s under fmpy and libcosim.
phase "portable: win64 (Wine) and aarch64-linux (qemu-user) = linux64; SSP (fmpy), OSP (libcosim)" \
  .venv/bin/python -m pytest -q tests/portable

web_status=0
wait "$web_pid" || web_status=$?
trap - EXIT
echo "== web phases (run in the background beside the phases above), from target/ci/web.log:"
cat target/ci/web.log
if [ "$web_status" -ne 0 ]; then
  echo "== the web phases failed (exit $web_status)" >&2
  exit "$web_status"
fi

echo "== all tests passed in $SECONDS s wall, $(cpu_seconds) s CPU"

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
phase "setup (bash scripts/setup.sh test)" bash scripts/setup.sh test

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

# --- web: cargo xtask web, node --test, Chromium ---
phase "web: cargo xtask web" \
  env -u CARGO_PROFILE_RELEASE_LTO -u CARGO_PROFILE_RELEASE_CODEGEN_UNITS cargo xtask web
phase "web: cargo build --release -p ftc-cli" cargo build --release -p ftc-cli --quiet
phase "web: node --test (wasm = native to 1e-9; page in Chromium)" \
  bash -c 'cd web && node --test --test-concurrency=1 tests/*.test.mjs'

echo "== all tests passed in $SECONDS s wall, $(cpu_seconds) s CPU"

#!/usr/bin/env bash
# Every test: Rust workspace, no_std build, Python (fmpy, libcosim), Node and Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test

# --- lint gates: formatting, clippy (unsafe blocks and unsafe fns documented), ruff ---
echo "== cargo fmt --all --check"
cargo fmt --all --check
echo "== line width (Rust sources ≤ 100 columns)"
bash scripts/check_line_width.sh
echo "== cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets --quiet -- -D warnings
echo "== ruff check (Python: examples, benches, tests)"
.venv/bin/ruff check .

echo "== cargo test --workspace (the README's core snippet is a doc test of ftc-core)"
cargo test --workspace --quiet
echo "== no_std build (thumbv7em-none-eabihf)"
rustup target add thumbv7em-none-eabihf >/dev/null 2>&1 || true
cargo build -p ftc-core --no-default-features --target thumbv7em-none-eabihf --quiet

# --- fmu tests (owned by the FMU work: cargo xtask fmu, pytest through fmpy and libcosim) ---
echo "== cargo xtask fmu (FMUs into target/fmu/, modelDescription drift check)"
cargo xtask fmu
echo "== pytest tests/python (fmpy and libcosim)"
.venv/bin/python -m pytest -q tests/python

# --- portable tests (owned by the portable-FMU work: tests/portable) ---
# The FMUs above hold linux64, win64 and aarch64-linux binaries. The harness (crates/fmu-harness)
# runs each platform's binaries (Wine with a fresh WINEPREFIX, qemu-aarch64-static) and must match
# linux64 to 1e-12; the SSP and OSP system files run 30 s under fmpy and libcosim.
echo "== portable: win64 (Wine) and aarch64-linux (qemu-user) = linux64; SSP (fmpy), OSP (libcosim)"
.venv/bin/python -m pytest -q tests/portable

# --- web tests (owned by the web work: cargo xtask web, node --test, Chromium) ---
echo "== web: cargo xtask web, node --test (wasm = native to 1e-9; page in Chromium)"
cargo xtask web
cargo build --release -p ftc-cli --quiet
(cd web && node --test --test-concurrency=1 tests/*.test.mjs)

echo "== all tests passed"

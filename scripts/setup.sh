#!/usr/bin/env bash
# Installs everything the main job and the tests need, idempotently, on a fresh machine
# (Rust toolchain, Python 3, Node and apt as root are assumed). Safe to re-run.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

apt_install() {
  local missing=()
  for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: apt-get install ${missing[*]}"
    if [ ! -f /tmp/.quadftc-apt-updated ]; then apt-get update -qq && touch /tmp/.quadftc-apt-updated; fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

# --- system packages ---
apt_install libclang-dev

# --- Python venv with pinned requirements ---
if [ ! -x .venv/bin/python ]; then python3 -m venv .venv; fi
if ! cmp -s requirements.txt .venv/.requirements.installed 2>/dev/null; then
  .venv/bin/pip install -q --upgrade pip
  .venv/bin/pip install -q -r requirements.txt
  cp requirements.txt .venv/.requirements.installed
fi

# --- fmu toolchain (owned by the FMU work) ---
# fmi-sys runs bindgen (libclang-dev, installed above); ldd and nm check the FMU binaries.
apt_install binutils
if ! .venv/bin/python -c "import fmpy, libcosimpy, numpy, pytest" 2>/dev/null; then
  echo "setup: the venv lacks fmpy/libcosimpy/numpy/pytest; reinstalling requirements.txt"
  .venv/bin/pip install -q -r requirements.txt
fi

# --- web toolchain (owned by the web work: wasm target, wasm-bindgen-cli, binaryen, chromium, npm packages) ---
# wasm-bindgen-cli must be exactly the version crates/ftc-wasm pins (no --locked: it fails here).
WASM_BINDGEN_VERSION=$(sed -n 's/^wasm-bindgen = "=\([0-9.]*\)".*/\1/p' crates/ftc-wasm/Cargo.toml)
[ -n "$WASM_BINDGEN_VERSION" ] || { echo "setup: no exact wasm-bindgen pin in crates/ftc-wasm/Cargo.toml" >&2; exit 1; }
rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
apt_install binaryen
[ -x /usr/bin/chromium ] || apt_install chromium
if [ "$(.tools/bin/wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  echo "setup: cargo install wasm-bindgen-cli $WASM_BINDGEN_VERSION into .tools/ (a few minutes)"
  # A build directory outside the clone lets a fresh clone on the same machine reuse the build.
  CARGO_TARGET_DIR="${XDG_CACHE_HOME:-$HOME/.cache}/quad-ftc/wasm-bindgen-cli-build" \
    cargo install wasm-bindgen-cli --version "=$WASM_BINDGEN_VERSION" --root .tools --quiet
fi
if ! cmp -s web/package-lock.json web/node_modules/.package-lock.installed 2>/dev/null; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json web/node_modules/.package-lock.installed
fi

# --- bench toolchain (owned by the benchmark work) ---
# pythonfmu (pinned in requirements.txt) packages the NumPy peer controller as an FMU for
# benches/peer_comparison.py; it is installed with the venv above. Criterion comes from
# Cargo. Nothing else: the native, FMU and peer builds are done by the bench scripts.
.venv/bin/python -c "import pythonfmu" 2>/dev/null || .venv/bin/pip install -q "$(grep -E '^pythonfmu==' requirements.txt)"

# --- portable toolchain (owned by the portable-FMU work, issue 8) ---
# cargo xtask fmu also builds win64 (x86_64-pc-windows-gnu, mingw-w64) and aarch64-linux
# (aarch64-unknown-linux-gnu) binaries into every FMU; .cargo/config.toml names the linkers.
# tests/portable runs them under Wine (wine64) and qemu-user (qemu-user-static, with the
# cross sysroot /usr/aarch64-linux-gnu from libc6-dev-arm64-cross).
apt_install gcc-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-dev-arm64-cross wine64 qemu-user-static
for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
  rustup target list --installed 2>/dev/null | grep -qx "$t" || rustup target add "$t"
done

# --- campaign toolchain (owned by the campaign work: the quad_ftc Python package) ---
# maturin, pyarrow and dask[distributed] come pinned from requirements.txt. The wheel is
# rebuilt only when a source it is made of changed (a stamp of their hash in the venv).
.venv/bin/python -c "import maturin, pyarrow, dask.distributed" 2>/dev/null \
  || .venv/bin/pip install -q $(grep -E '^(maturin|pyarrow|dask\[distributed\])==' requirements.txt)
QUAD_FTC_HASH=$(cat Cargo.lock $(find crates/quad-ftc-py crates/ftc-campaign crates/ftc-core \
  -type f \( -name '*.rs' -o -name '*.toml' -o -name '*.py' -o -name '*.pyi' \) | sort) \
  | sha256sum | cut -d' ' -f1)
if [ "$(cat .venv/.quad_ftc.installed 2>/dev/null)" != "$QUAD_FTC_HASH" ] \
   || ! .venv/bin/python -c "import quad_ftc" 2>/dev/null; then
  echo "setup: building the quad_ftc wheel (maturin) and installing it into .venv"
  WHEELS="${CARGO_TARGET_DIR:-$ROOT/target}/wheels"
  rm -f "$WHEELS"/quad_ftc-*.whl
  # Without LTO: the wheel links parquet and PyO3 in a fraction of the time, same floats.
  CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
    .venv/bin/maturin build --release --quiet -m crates/quad-ftc-py/Cargo.toml -o "$WHEELS" \
    -i .venv/bin/python
  .venv/bin/pip install -q --force-reinstall --no-deps "$WHEELS"/quad_ftc-*.whl
  echo "$QUAD_FTC_HASH" > .venv/.quad_ftc.installed
fi

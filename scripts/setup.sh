#!/usr/bin/env bash
# Installs what a job needs, idempotently, on a fresh machine (Rust toolchain, Python 3, Node
# and apt as root are assumed). Safe to re-run.
#
#   bash scripts/setup.sh main   what scripts/main.sh needs: libclang-dev (bindgen in fmi-sys)
#                                and a .venv with requirements-main.txt (fmpy, numpy,
#                                matplotlib). Host FMUs are built by main.sh itself.
#   bash scripts/setup.sh tools  main, then what scripts/test.sh needs besides wasm-bindgen-cli:
#                                requirements.txt (pytest, libcosimpy, ecospy, pythonfmu, ruff,
#                                …) and libtbb12 for ecospy's binaries, the wasm target,
#                                binaryen, Chromium and the npm packages, the cross toolchains,
#                                Wine and qemu for the portable FMUs, the quad_ftc wheel.
#   bash scripts/setup.sh wasm-bindgen
#                                wasm-bindgen-cli into .tools/, built by cargo (no apt, no venv),
#                                so scripts/test.sh runs it beside other phases.
#   bash scripts/setup.sh test   (the default) tools and wasm-bindgen: everything test.sh needs.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

PROFILE=${1:-test}
case "$PROFILE" in
  main | tools | wasm-bindgen | test) ;;
  *)
    echo "setup: unknown profile \`$PROFILE\`; allowed: main, tools, wasm-bindgen, test" >&2
    exit 2
    ;;
esac

# wasm-bindgen-cli must be exactly the version crates/ftc-wasm pins (no --locked: it fails here).
install_wasm_bindgen() {
  local version
  version=$(sed -n 's/^wasm-bindgen = "=\([0-9.]*\)".*/\1/p' crates/ftc-wasm/Cargo.toml)
  if [ -z "$version" ]; then
    echo "setup: no exact wasm-bindgen pin in crates/ftc-wasm/Cargo.toml" >&2
    exit 1
  fi
  if [ "$(.tools/bin/wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $version" ]; then
    echo "setup: cargo install wasm-bindgen-cli $version into .tools/ (a minute or two)"
    # Only the `wasm-bindgen` binary, in the dev profile: it builds in less than half the CPU
    # time of the release build (157 s against 369 s here) and writes the same files, in 0.7 s
    # instead of 0.1 s (docs/ci-time.md). A build directory outside the clone lets a fresh
    # clone on the same machine reuse the build.
    CARGO_TARGET_DIR="${XDG_CACHE_HOME:-$HOME/.cache}/quad-ftc/wasm-bindgen-cli-build" \
      cargo install wasm-bindgen-cli --version "=$version" --bin wasm-bindgen --debug \
      --root .tools --quiet
  fi
}
if [ "$PROFILE" = wasm-bindgen ]; then
  install_wasm_bindgen
  exit 0
fi

apt_install() {
  local missing=()
  for p in "$@"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: apt-get install ${missing[*]}"
    if [ ! -f /tmp/.quadftc-apt-updated ]; then
      apt-get update -qq && touch /tmp/.quadftc-apt-updated
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

# Install a pinned requirements file into .venv unless the same text was installed last
# (requirements.txt includes requirements-main.txt, so the marker holds both).
pip_install() {
  local req=$1
  local marker=".venv/.$req.installed"
  [ -x .venv/bin/python ] || python3 -m venv .venv
  if ! cat "$req" requirements-main.txt | cmp -s - "$marker" 2>/dev/null; then
    echo "setup: pip install -r $req"
    .venv/bin/pip install -q --disable-pip-version-check -r "$req"
    cat "$req" requirements-main.txt >"$marker"
  fi
}

# --- main: what scripts/main.sh needs ---
# fmi-sys generates its FMI bindings with bindgen, which loads libclang.
apt_install libclang-dev
pip_install requirements-main.txt
# examples/ as importable modules in the .venv (the scripts import each other, and
# examples/system/make_system.py imports them from a subfolder).
site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
echo "$ROOT/examples" >"$site/quad_ftc_examples.pth"
if [ "$PROFILE" = main ]; then exit 0; fi

# --- tools: the rest of the Python tools (pytest, libcosimpy, ecospy, pythonfmu, ruff) ---
pip_install requirements.txt
# ldd and nm check the FMU binaries.
apt_install binutils
# ecospy's binaries (the `ecos` CLI, libecosc.so, proxyfmu) link libtbb.so.12. The wheel ships
# the two executables without the execute bit, so the CLI cannot be run as installed.
apt_install libtbb12
chmod +x .venv/lib/python3*/site-packages/ecospy/binaries/ecos \
  .venv/lib/python3*/site-packages/ecospy/binaries/proxyfmu

# --- web toolchain (wasm target, binaryen, chromium, npm packages; wasm-bindgen-cli at the end) ---
rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown \
  || rustup target add wasm32-unknown-unknown
apt_install binaryen
[ -x /usr/bin/chromium ] || apt_install chromium
if ! cmp -s web/package-lock.json web/node_modules/.package-lock.installed 2>/dev/null; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json web/node_modules/.package-lock.installed
fi

# --- bench toolchain ---
# pythonfmu (pinned in requirements.txt) packages the NumPy peer controller as an FMU for
# benches/peer_comparison.py. Criterion comes from Cargo. The native, FMU and peer builds
# are done by the bench scripts.

# --- portable toolchain ---
# cargo xtask fmu also builds win64 (x86_64-pc-windows-gnu, mingw-w64) and aarch64-linux
# (aarch64-unknown-linux-gnu) binaries into every FMU; .cargo/config.toml names the linkers.
# tests/portable runs them under Wine (wine64) and qemu-user (qemu-user-static, with the
# cross sysroot /usr/aarch64-linux-gnu from libc6-dev-arm64-cross).
apt_install gcc-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-dev-arm64-cross wine64 \
  qemu-user-static
for t in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu; do
  rustup target list --installed 2>/dev/null | grep -qx "$t" || rustup target add "$t"
done

# --- campaign toolchain (owned by the campaign work: the quad_ftc Python package) ---
# maturin, pyarrow and dask[distributed] come pinned from requirements.txt. The wheel is
# rebuilt only when a source it is made of changed (a stamp of their hash in the venv).
.venv/bin/python -c "import maturin, pyarrow, dask.distributed" 2>/dev/null \
  || .venv/bin/pip install -q $(grep -E '^(maturin|pyarrow|dask\[distributed\])==' requirements.txt)
QUAD_FTC_HASH=$(cat Cargo.toml Cargo.lock $(find crates/quad-ftc-py crates/ftc-campaign crates/ftc-core \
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

# --- wasm-bindgen-cli (test; `tools` leaves it to scripts/test.sh's web phases) ---
if [ "$PROFILE" = test ]; then install_wasm_bindgen; fi

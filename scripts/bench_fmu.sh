#!/usr/bin/env bash
# FMU benchmark figures for docs/benchmarks.md ("FMU" section): fmi2DoStep through the C ABI
# vs the bare core update, the fmpy 30 s closed-loop wall time, and the .fmu sizes.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${CARGO_TARGET_DIR:-target}
cargo xtask fmu --host-only >/dev/null
cargo build --quiet --release -p fmu-ftc-controller --example bench_ffi
# bench_ffi loads $CARGO_TARGET_DIR/release/libfmu_ftc_controller.so; give it the binary the
# FMU ships (profile fmu-release), not the release build of the crate.
shipped=$(mktemp -d)
trap 'rm -rf "$shipped"' EXIT
ln -s "$(realpath "$target/fmu-release")" "$shipped/release"
CARGO_TARGET_DIR=$shipped "$target/release/examples/bench_ffi"
.venv/bin/python examples/bench_fmpy.py

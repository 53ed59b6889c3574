#!/usr/bin/env bash
# FMU benchmark figures for docs/benchmarks.md ("FMU" section): fmi2DoStep through the C ABI
# vs the bare core update, the fmpy 30 s closed-loop wall time, and the .fmu sizes.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo xtask fmu --host-only >/dev/null
cargo run --quiet --release -p fmu-ftc-controller --example bench_ffi
.venv/bin/python examples/bench_fmpy.py

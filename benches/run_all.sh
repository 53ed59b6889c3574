#!/usr/bin/env bash
# Every benchmark figure of docs/benchmarks.md (sections Core, Peers, Floor), in one
# sequential run, outputs kept under target/bench-results/. Run on a quiet machine:
#   bash benches/run_all.sh            (about 10 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=target/bench-results
mkdir -p "$OUT"
PY=.venv/bin/python
[ -x "$PY" ] || { echo "run scripts/setup.sh first (it creates .venv with fmpy, numpy, pythonfmu)"; exit 1; }
{ date -u; uname -a; grep -m1 "model name" /proc/cpuinfo; nproc; uptime; rustc --version; git rev-parse --short HEAD; } > "$OUT/machine.txt"
cargo bench -p ftc-core --bench core 2>&1 | tee "$OUT/criterion.txt"
cargo run --release -q -p ftc-core --example floor 2>&1 | tee "$OUT/floor.txt"
"$PY" benches/peer_comparison.py 2>&1 | tee "$OUT/peers.txt"
"$PY" benches/horizon.py 2>&1 | tee "$OUT/horizon.txt"
uptime >> "$OUT/machine.txt"
"$PY" benches/report.py
echo "results in $OUT (and target/peers/*.json, docs/img/bench_horizon.png); docs/benchmarks.md updated"

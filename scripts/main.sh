#!/usr/bin/env bash
# The main job: build the four FMUs for this machine, then co-simulate FtcController.fmu
# (and the SMC+NDO baseline) against QuadrotorPlant.fmu through fmpy on the paper's Case 1.
# Writes out/<run>.csv (one per run), out/fig/case1_*.png and out/summary.json.
#
# The FMUs built here hold the host's binary only (binaries/linux64 on Linux). The portable
# FMUs (linux64, win64 and aarch64-linux in each) need the cross toolchains:
#   bash scripts/setup.sh test && cargo xtask fmu
# Case 2 and the full report: `.venv/bin/python examples/paper_case2.py`,
# `.venv/bin/python examples/report.py`.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each phase prints its wall and CPU time (scripts/phase.sh).
source scripts/phase.sh
phase "setup (bash scripts/setup.sh main)" bash scripts/setup.sh main
phase "cargo xtask fmu --host-only" cargo xtask fmu --host-only
phase "Case 1 through fmpy (FMUs in target/fmu/)" \
  .venv/bin/python examples/paper_case1.py --backend fmu --out out
echo "== done in $SECONDS s wall, $(cpu_seconds) s CPU: CSVs in out/, figures in out/fig/, summary in out/summary.json"

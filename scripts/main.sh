#!/usr/bin/env bash
# The main job: build the four FMUs, then co-simulate FtcController.fmu (and the SMC+NDO
# baseline) against QuadrotorPlant.fmu through fmpy on the paper's Case 1 scenario.
# Writes out/<run>.csv (one per run), out/fig/case1_*.png and out/summary.json.
# Case 2 and the full report: `.venv/bin/python examples/paper_case2.py`, `.venv/bin/python examples/report.py`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== cargo xtask fmu"
cargo xtask fmu
echo "== Case 1 through fmpy (FMUs in target/fmu/)"
.venv/bin/python examples/paper_case1.py --backend fmu --out out
echo "== done: CSVs in out/, figures in out/fig/, summary in out/summary.json"

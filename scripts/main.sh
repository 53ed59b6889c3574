#!/usr/bin/env bash
# The main job: build the FMUs, co-simulate the controller FMU against the plant FMU on the
# paper's scenario, write plots, CSVs and a summary into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo build --release -p ftc-cli
./target/release/ftc simulate paper-case1 --out out/native/run.csv --summary out/native/summary.json

# --- paper reproduction (owned by the results work): Case 1 and Case 2 through fmpy ---
# (FtcController/SmcNdoController.fmu against QuadrotorPlant.fmu via examples/cosim.py)
echo "== paper's Case 1 and Case 2 through fmpy: CSV per run, Figures 3-10, out/summary.json"
.venv/bin/python examples/paper_case1.py --out out
.venv/bin/python examples/paper_case2.py --out out

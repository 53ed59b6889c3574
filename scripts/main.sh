#!/usr/bin/env bash
# The main job: build the FMUs, co-simulate the controller FMU against the plant FMU on the
# paper's scenario, write plots, CSVs and a summary into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo build --release -p ftc-cli
./target/release/ftc simulate paper-case1 --out out/native/run.csv --summary out/native/summary.json

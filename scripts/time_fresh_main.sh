#!/usr/bin/env bash
# Time `bash scripts/main.sh` on a fresh clone of this repo (no .venv, .tools, target/, out/):
#   bash scripts/time_fresh_main.sh [DIR]     (DIR defaults to a new temporary directory)
# Prints main.sh's own per-phase times and the total. What the machine already holds is not
# removed: apt packages, ~/.cargo (registry downloads) and pip's cache make it faster than a
# machine that never ran the project.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
DIR=${1:-$(mktemp -d /tmp/quadftc-fresh-main.XXXXXX)}
[ ! -e "$DIR/.git" ] || { echo "time_fresh_main: $DIR already holds a clone" >&2; exit 2; }
git clone -q "$SRC" "$DIR"
cd "$DIR"
unset CARGO_TARGET_DIR
echo "fresh clone of $(git -C "$SRC" rev-parse --short HEAD) in $DIR"
t0=$(date +%s)
bash scripts/main.sh 2>&1 | tee main.log | grep --line-buffered '^== '
echo "main.sh total: $(($(date +%s) - t0)) s (log: $DIR/main.log)"

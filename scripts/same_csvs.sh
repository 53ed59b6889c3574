#!/usr/bin/env bash
# Behaviour-unchanged check for a refactor: run the same presets with two `ftc` binaries
# (for example one built from main and one from a branch) and compare the CSVs and summaries
# byte for byte. Usage: scripts/same_csvs.sh OLD_FTC NEW_FTC [preset...]
set -euo pipefail
old=$1 new=$2
shift 2
presets=("$@")
if [ ${#presets[@]} -eq 0 ]; then
  presets=(paper-case1-dx-m4cm paper-case2-constrained tuned-case2-smc-ndo
    hardened-case2-constrained pid-case1-dx-m4cm family-lee-rotor30 family-small-roll-step)
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
status=0
for p in "${presets[@]}"; do
  "$old" simulate "$p" --out "$dir/old.csv" >/dev/null 2>&1
  "$new" simulate "$p" --out "$dir/new.csv" >/dev/null 2>&1
  for f in csv summary.json; do
    if cmp -s "$dir/old.$f" "$dir/new.$f"; then
      echo "same  $p.$f ($(wc -c <"$dir/old.$f") bytes)"
    else
      echo "DIFF  $p.$f"
      status=1
    fi
  done
done
exit $status

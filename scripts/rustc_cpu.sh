#!/usr/bin/env bash
# A RUSTC_WRAPPER that logs each rustc run's CPU time (user + system), wall time, crate,
# target and profile flags, one line per crate, to $RUSTC_CPU_LOG (default rustc_cpu.log):
#
#   RUSTC_WRAPPER=$PWD/scripts/rustc_cpu.sh RUSTC_CPU_LOG=/tmp/cli.log \
#     CARGO_TARGET_DIR=/tmp/fresh cargo build --release -p ftc-cli
#   sort -rn /tmp/cli.log | head                          # the costliest crates
#   awk '{ s += $1 } END { print s }' /tmp/cli.log        # CPU seconds of all rustc runs
#
# docs/ci-time.md's per-crate figures come from it. A fresh CARGO_TARGET_DIR has every crate
# compiled, and so logged.
set -uo pipefail
rustc=$1
shift
name=? target=host types= opt= lto= cgu= prev=
for a in "$@"; do
  case "$prev" in
    --crate-name) name=$a ;;
    --target) target=$a ;;
    --crate-type) types="$types$a," ;;
  esac
  case "$a" in
    opt-level=*) opt=$a ;;
    lto*) lto=$a ;;
    codegen-units=*) cgu=$a ;;
  esac
  prev=$a
done
# cargo's probes (rustc -vV, --print) are not compilations.
if [ "$name" = "?" ] || [ "$name" = ___ ]; then exec "$rustc" "$@"; fi
times=$(mktemp)
t0=$(date +%s.%N)
/usr/bin/time -f "%U %S" -o "$times" "$rustc" "$@"
rc=$?
t1=$(date +%s.%N)
read -r user sys <"$times"
rm -f "$times"
printf '%.2f %.2f %s %s %s %s %s %s\n' "$(echo "$user + $sys" | bc)" "$(echo "$t1 - $t0" | bc)" \
  "$name" "$target" "${types:-?}" "${opt:-opt-level=0}" "${lto:-lto=off}" "${cgu:-cgu=default}" \
  >>"${RUSTC_CPU_LOG:-rustc_cpu.log}"
exit $rc

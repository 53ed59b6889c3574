# Sourced by scripts/main.sh and scripts/test.sh: `phase NAME CMD...` runs CMD and prints its
# wall time and the CPU time (user + system) of the processes it ran, so docs/ci-time.md can
# be re-measured from the output. CPU time tells a busy machine's figures from a quiet one's:
# wall time grows with the load, CPU time much less.
cpu_seconds() {
  # Fields 16 and 17 of /proc/<pid>/stat: CPU time of the waited-for children of shell $1
  # (default: this script's shell, $$).
  awk -v hz="$(getconf CLK_TCK)" '{ printf "%.0f", ($16 + $17) / hz }' "/proc/${1:-$$}/stat"
}
phase() {
  local name=$1
  shift
  echo "== $name"
  # CMD runs in a subshell that reads its own children's CPU time when CMD ends: a phase
  # counts only what it ran, not a background job the calling shell reaps meanwhile.
  local t0=$SECONDS rc=0 cpu
  cpu=$(mktemp)
  (
    set +e
    "$@"
    status=$?
    cpu_seconds "$BASHPID" >"$cpu"
    exit "$status"
  ) || rc=$?
  if [ "$rc" -eq 0 ]; then
    echo "== $name: $((SECONDS - t0)) s wall, $(cat "$cpu") s CPU"
  else
    echo "== $name: failed (exit $rc) after $((SECONDS - t0)) s" >&2
  fi
  rm -f "$cpu"
  return "$rc"
}

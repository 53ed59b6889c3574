# Sourced by scripts/main.sh and scripts/test.sh: `phase NAME CMD...` runs CMD and prints its
# wall time and the CPU time (user + system) of the processes it ran, so docs/ci-time.md can
# be re-measured from the output. CPU time tells a busy machine's figures from a quiet one's:
# wall time grows with the load, CPU time much less.
cpu_seconds() {
  # Fields 16 and 17 of /proc/<pid>/stat: CPU time of this shell's waited-for children.
  awk -v hz="$(getconf CLK_TCK)" '{ printf "%.0f", ($16 + $17) / hz }' "/proc/$$/stat"
}
phase() {
  local name=$1
  shift
  echo "== $name"
  local t0=$SECONDS c0
  c0=$(cpu_seconds)
  "$@"
  echo "== $name: $((SECONDS - t0)) s wall, $(($(cpu_seconds) - c0)) s CPU"
}

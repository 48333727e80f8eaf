#!/usr/bin/env bash
# Start-up of every tool as a user feels it: the whole process of `TOOL --version`, RUNS times
# (default 9), median and minimum wall time, and the number of shared libraries ldd lists.
#   bench/startup.sh [BIN_DIR] [RUNS]
set -euo pipefail
bin=${1:-$(cd "$(dirname "$0")/.." && pwd)/build/bin}
runs=${2:-9}
printf '%-16s %10s %10s %10s\n' tool median_ms min_ms libraries
for t in ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-grasp ccvfh-synth ccvfh-dataset; do
  [[ -x "$bin/$t" ]] || { echo "startup: $bin/$t is not built" >&2; exit 2; }
  times=()
  for ((i = 0; i < runs; i++)); do
    start=$(date +%s%N)
    "$bin/$t" --version >/dev/null
    times+=($(( ($(date +%s%N) - start) / 1000 )))
  done
  sorted=($(printf '%s\n' "${times[@]}" | sort -n))
  printf '%-16s %10.1f %10.1f %10d\n' "$t" "$(echo "${sorted[$((runs / 2))]} / 1000" | bc -l)" \
    "$(echo "${sorted[0]} / 1000" | bc -l)" "$(ldd "$bin/$t" | wc -l)"
done

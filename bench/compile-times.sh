#!/usr/bin/env bash
# Where the build's time goes: configures BUILD_DIR with a compiler launcher that logs every
# compiler call's wall time, builds TARGETS (default: everything) with -j2, then prints the 15
# slowest calls and the sum (docs/conventions.md, "Building"). Extra cmake arguments after "--",
# e.g. bench/compile-times.sh /tmp/ct -- -DCCVFH_UNITY_BUILD=OFF
#   bench/compile-times.sh BUILD_DIR [TARGET...] [-- CMAKE_ARG...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -ge 1 ]] || { echo "usage: bench/compile-times.sh BUILD_DIR [TARGET...] [-- CMAKE_ARG...]" >&2; exit 2; }
build=$(mkdir -p "$1" && cd "$1" && pwd)
shift
targets=() cmake_args=()
while [[ $# -gt 0 && $1 != -- ]]; do targets+=("$1"); shift; done
[[ ${1:-} == -- ]] && { shift; cmake_args=("$@"); }
log=$build/compile-times.log
launcher=$build/log-compile-time.sh
cat > "$launcher" <<'LAUNCHER'
#!/usr/bin/env bash
start=$(date +%s%N)
"$@"
rc=$?
out=?
prev=
for a in "$@"; do [[ $prev == -o ]] && out=$a; prev=$a; done
echo "$(( ($(date +%s%N) - start) / 1000000 )) $out" >> "${CCVFH_COMPILE_LOG:?}"
exit $rc
LAUNCHER
chmod +x "$launcher"
: > "$log"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" "${cmake_args[@]}" >/dev/null
start=$(date +%s)
CCVFH_COMPILE_LOG=$log cmake --build "$build" -j2 ${targets[@]:+--target "${targets[@]}"} >/dev/null
wall=$(( $(date +%s) - start ))
echo "slowest compiler calls (ms, object):"
sort -rn "$log" | head -15
awk -v wall="$wall" '{ms += $1} END {printf "%d calls, %.0f s of compiler time, %d s wall\n", NR, ms / 1000, wall}' "$log"

#!/usr/bin/env bash
# Builds the libFuzzer targets with clang + ASan/UBSan and runs each for SECONDS (default 60).
#   scripts/fuzz.sh [SECONDS]
# Exit 1: a finding (the input is kept under build-fuzz/); exit 3: the targets did not build.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/install-deps.sh --fuzz
build=${CCVFH_FUZZ_BUILD_DIR:-build-fuzz}
source scripts/lib/cmake_generator.sh
# shellcheck disable=SC2046  # the generator is two words or none
CC=clang CXX=clang++ cmake -S . -B "$build" $(cmake_generator "$build") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCCVFH_FUZZ=ON -DCCVFH_SANITIZE=ON \
  -DCCVFH_BUILD_TESTS=OFF -DCCVFH_BUILD_BENCHMARKS=OFF >/dev/null
targets=$(cat fuzz/CMakeLists.txt fuzz/stages.cmake 2>/dev/null | sed -n 's/^ccvfh_fuzz_target(\([a-z_0-9]*\) .*/\1/p' || true)
cmake --build "$build" -j"$(nproc)" --target $targets || { echo "fuzz: the fuzz targets did not build" >&2; exit 3; }
# One target per core at a time: each fuzzer is a single process, so on 2 cores two run in the
# time of one. Their reports are printed in the targets' order once all have run.
fuzz_one() {
  local t=$1 corpus=fuzz/corpus/${1#fuzz_} work
  rm -f "$build/$t.status"  # a run stopped before its end leaves none: reported as a finding, never as a stale pass
  mkdir -p "$corpus"
  work=$(mktemp -d)
  # New inputs go to a scratch folder so the committed corpus stays small; crashes land in $build.
  # allocator_may_return_null: a file that claims a huge matrix makes OpenCV's allocation fail,
  # which must surface as a clean error (cv::Exception -> InputError), not as ASan's OOM report.
  local status=0
  ASAN_OPTIONS=allocator_may_return_null=1 "$build/fuzz/$t" "$work" "$corpus" -rss_limit_mb=4096 -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -artifact_prefix="$build/$t-" -print_final_stats=1 2>"$build/$t.log" || status=$?
  rm -rf "$work"
  echo "$status" > "$build/$t.status"
}
slots=$(nproc)
for t in $targets; do
  while (( $(jobs -rp | wc -l) >= slots )); do wait -n || true; done
  fuzz_one "$t" &
done
wait
findings=()
for t in $targets; do
  echo "fuzz: $t for ${seconds}s (corpus fuzz/corpus/${t#fuzz_})" >&2
  if [[ "$(cat "$build/$t.status" 2>/dev/null)" != 0 ]]; then tail -40 "$build/$t.log"; findings+=("$t"); fi
  grep -E 'stat::number_of_executed_units|Done' "$build/$t.log" | tail -2 >&2 || true  # a crash may end before the stats
done
if [[ ${#findings[@]} -gt 0 ]]; then
  echo "fuzz: findings in ${findings[*]} (inputs under $build/)" >&2
  exit 1
fi
echo "fuzz: no findings" >&2

#!/bin/sh
# Scores ccvfh-segment on mOSD scenes with per-point labels: overall and per scene group.
# Usage: scripts/score-mosd.sh [BIN_DIR] [OUT_DIR] [-- extra ccvfh-segment options]
#   BIN_DIR defaults to build/bin, OUT_DIR to mosd-score/. Scenes: every learnN.pcd or testN.pcd in
#   MOSD_DIR (default ../shared/data/real/mosd-learn; ../shared/data/real/mosd-test-dev for the test
#   scenes at hand). Groups: the mOSD ranges of that set (ccvfh-eval segmentation --groups mosd-learn
#   or mosd-test); MOSD_GROUPS=FILE overrides. Writes OUT_DIR/metrics.json and prints one line per group.
#   SKIP_SEGMENT=1 re-scores the labels already in OUT_DIR without segmenting again.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build/bin}; [ $# -gt 0 ] && shift
out=${1:-mosd-score}; [ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
data=${MOSD_DIR:-$here/../shared/data/real/mosd-learn}
[ -d "$data" ] || { echo "score-mosd: $data is absent (the mOSD scenes are not in the repository)" >&2; exit 2; }
scenes=$(cd "$data" && ls | sed -n 's/^\(learn\|test\)\([0-9]*\)\.pcd$/\2 \1\2/p' | sort -n | cut -d" " -f2)
[ -n "$scenes" ] || { echo "score-mosd: no learnN.pcd or testN.pcd in $data" >&2; exit 2; }
case "$scenes" in test*) preset=mosd-test ;; *) preset=mosd-learn ;; esac
mkdir -p "$out"
args=""
for s in $scenes; do
  [ -n "${SKIP_SEGMENT:-}" ] || "$bin/ccvfh-segment" -q "$data/$s.pcd" --output "$out/$s" "$@"
  args="$args --truth $data/$s.pcd --labels $out/$s/labels.pcd"
done
# shellcheck disable=SC2086
"$bin/ccvfh-eval" segmentation $args --groups "${MOSD_GROUPS:-$preset}" --output "$out/metrics.json" 2>&1 |
  sed -n 's/^ccvfh-eval: info: //p'

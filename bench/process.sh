#!/usr/bin/env bash
# Whole processes, as a user times them in a shell loop: each tool against the program a PCL user
# would write for the same step (bench/process/), on the same file, RUNS times each (default 9),
# median wall time and the ratio. Then 150 Table II scenes segmented by one ccvfh-segment call, and
# the whole chain on one real Washington table_1 frame: segment, describe, classify and grasp (four
# processes) against the chain a PCL user writes (bench/process/pcl_user_chain.cpp: the tutorial
# segmentation, stock CVFH per cluster, the same SVM), both with models trained on frames 33-62,
# and each of the chain's four processes alone.
#   bench/process.sh [BUILD_DIR] [RUNS]
# Needs ../shared/data/real (a mOSD frame and the Washington banana). BASELINE_BATCH=1 also runs the
# tutorial program once over the 150 scenes (about two and a half minutes).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/lib/table1-robot.sh"
build=${1:-$root/build}
runs=${2:-9}
real=${CCVFH_REAL_DIR:-$root/../shared/data/real}
bin=$build/bin
base=$build/bench/process
frame=$real/mosd-learn/learn0.pcd
banana=$real/wrgbd-sample/banana_1_1_1.pcd
table=$real/wrgbd-scenes/table_1
for f in "$bin/ccvfh-segment" "$bin/ccvfh-describe" "$bin/ccvfh-synth" "$bin/ccvfh-eval" "$bin/ccvfh-grasp" "$bin/ccvfh-dataset" \
         "$base/pcl_tutorial_segment" "$base/pcl_cvfh_describe" "$base/pcl_user_chain"; do
  [[ -x $f ]] || { echo "process: $f is not built (cmake --build $build)" >&2; exit 2; }
done
for f in "$frame" "$banana" "$table/table_1_32.png" "$real/wrgbd-scenes/table_1.mat"; do
  [[ -f $f ]] || { echo "process: $f is missing (the real data of ../shared/data/real)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# median_ms RUNS CMD...: CMD gets the run number as its last argument (for a fresh output each run;
# "warm" for the uncounted first run).
median_ms() {
  local n=$1 times=() start i
  shift
  # One run first, not counted: the first start of a program reads its libraries from disk.
  "$@" warm >/dev/null 2>&1 || { echo "process: failed: $*" >&2; exit 1; }
  for ((i = 0; i < n; i++)); do
    start=$(date +%s%N)
    "$@" "$i" >/dev/null 2>&1 || { echo "process: failed: $*" >&2; exit 1; }
    times+=($(( ($(date +%s%N) - start) / 1000 )))
  done
  local sorted
  mapfile -t sorted < <(printf '%s\n' "${times[@]}" | sort -n)
  echo "scale=1; ${sorted[$((n / 2))]} / 1000" | bc
}
row() { printf '%-46s %11s %12s %8s\n' "$1" "$2" "$3" "$4"; }
ratio() { echo "scale=1; $2 / $1" | bc; }

ours_segment() { "$bin/ccvfh-segment" -q "$frame" --output "$work/seg.$1"; }
tutorial_segment() { "$base/pcl_tutorial_segment" "$frame" "$work/tut.$1"; }
tutorial_full() { "$base/pcl_tutorial_segment" "$frame" "$work/tutf.$1" 0; }
ours_describe() { "$bin/ccvfh-describe" -q "$banana" --output "$work/f.$1.csv"; }
pcl_describe() { "$base/pcl_cvfh_describe" "$banana" "$work/p.$1.csv"; }
ours_batch() { "$bin/ccvfh-segment" -q "$work"/scenes/scene_???.pcd --jobs 2 --output "$work/batch.$1"; }
# The chain: frame 32 (the blinds, the sill and the robot's cables in view), models of frames 33-62
# (every class has three examples or more there; frames 1-31 hold one flashlight).
# Ours leaves segments larger than 0.5 m undescribed (--max-extent; the largest labelled object of
# frames 1-62 is 0.31 m), as a user who knows the size of their objects would.
chain_frame=$table/table_1_32.png
ours_chain() {
  local o=$work/chain.$1
  "$bin/ccvfh-segment" -q "$chain_frame" --output "$o/seg" &&
    "$bin/ccvfh-describe" -q "$o/seg" --descriptor color-cvfh --max-extent 0.5 --jobs 2 --output "$o/f.csv" &&
    "$bin/ccvfh-eval" -q classify --model "$work/models/color-cvfh/model.yml" "$o/f.csv" --output "$o/eval" &&
    "$bin/ccvfh-grasp" -q --segments "$o/seg/segments.json" --predictions "$o/eval/predictions.csv" \
      --robot "$work/robot.json" --output "$o/plan.json"
}
pcl_chain() { "$base/pcl_user_chain" "$chain_frame" "${chain_frame%.png}_depth.png" "$work/models/cvfh/model.yml" >"$work/pc.$1"; }
pcl_chain_full() {
  "$base/pcl_user_chain" "$chain_frame" "${chain_frame%.png}_depth.png" "$work/models/cvfh/model.yml" 0 >"$work/pcf.$1"
}
tutorial_batch() {
  local s
  for s in "$work"/scenes/scene_???.pcd; do "$base/pcl_tutorial_segment" "$s" "$work/tb.$1/$(basename "$s" .pcd)"; done
}

row step ccvfh_ms baseline_ms ratio
a=$(median_ms "$runs" ours_segment); b=$(median_ms "$runs" tutorial_segment)
row "segment one mOSD frame (learn0, 640x480)" "$a" "$b" "$(ratio "$a" "$b")x"
# The same steps without the voxel grid, as issue 16 timed the tutorial (1,077 ms at 175ebce); ours
# is timed again beside it, so that each ratio is of one stretch of the machine's time.
a=$(median_ms "$runs" ours_segment); b=$(median_ms "$runs" tutorial_full)
row "  the same, tutorial at full resolution" "$a" "$b" "$(ratio "$a" "$b")x"
a=$(median_ms "$runs" ours_describe); b=$(median_ms "$runs" pcl_describe)
row "describe the Washington banana (color-cvfh)" "$a" "$b" "$(ratio "$a" "$b")x"
"$bin/ccvfh-synth" -q scenes --output "$work/scenes" --count 150 --seed 1 >/dev/null
a=$(median_ms 3 ours_batch)
if [[ ${BASELINE_BATCH:-0} == 1 ]]; then
  b=$(median_ms 1 tutorial_batch)
  row "segment 150 Table II scenes (--jobs 2)" "$a" "$b" "$(ratio "$a" "$b")x"
else
  row "segment 150 Table II scenes (--jobs 2)" "$a" "-" "-"
fi
mkdir -p "$work/frames"
for n in $(seq 33 62); do cp "$table/table_1_$n.png" "$table/table_1_${n}_depth.png" "$work/frames/"; done
BIN=$bin TRAIN_FRAMES=33-62 TEST_FRAMES=32-32 CV_BLOCK=0 JOBS=2 "$root/scripts/scenes-table.sh" "$work/frames" \
  "$real/wrgbd-scenes/table_1.mat" "$work/models" >/dev/null 2>&1 || { echo "process: training the chain's models failed" >&2; exit 1; }
# The robot stands beside the table as in scripts/grasp-real.sh: a place pose for each class, the
# base placed from the frame's support plane, so that the chain plans real picks.
PATH=$bin:$PATH table1_robot "$work/robot-base.json"
"$bin/ccvfh-segment" -q "$chain_frame" --output "$work/chain-seg"
"$bin/ccvfh-dataset" -q robot-for-plane "$work/chain-seg/segments.json" --robot "$work/robot-base.json" \
  --output "$work/robot.json"
a=$(median_ms "$runs" ours_chain); b=$(median_ms "$runs" pcl_chain)
row "whole chain, one table_1 frame (4 processes)" "$a" "$b" "$(ratio "$a" "$b")x"
a=$(median_ms "$runs" ours_chain); b=$(median_ms 3 pcl_chain_full)
row "  the same, PCL chain at full resolution" "$a" "$b" "$(ratio "$a" "$b")x"
# Each of the chain's four processes alone, on the outputs of one chain run (where its time goes).
steps=$work/chain.warm
step_segment() { "$bin/ccvfh-segment" -q "$chain_frame" --output "$work/step-seg.$1"; }
step_describe() {
  "$bin/ccvfh-describe" -q "$steps/seg" --descriptor color-cvfh --max-extent 0.5 --jobs 2 --output "$work/step-f.$1.csv"
}
step_classify() {
  "$bin/ccvfh-eval" -q classify --model "$work/models/color-cvfh/model.yml" "$steps/f.csv" --output "$work/step-eval.$1"
}
step_grasp() {
  "$bin/ccvfh-grasp" -q --segments "$steps/seg/segments.json" --predictions "$steps/eval/predictions.csv" \
    --robot "$work/robot.json" --output "$work/step-plan.$1.json"
}
for step in segment describe classify grasp; do row "  chain step: $step" "$(median_ms "$runs" "step_$step")" - -; done

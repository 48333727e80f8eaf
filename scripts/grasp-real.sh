#!/usr/bin/env bash
# The search planner on real frames: a Washington RGB-D Scenes video (table_1), each frame's
# labelled objects planned for a UR5 with a Robotiq 2F-140 standing beside the table. The camera's
# mount is unknown, so each frame's support plane places the robot (ccvfh-dataset
# robot-for-plane). The objects get the class of the box they match (label-boxes); a segment of
# no box is unknown, never planned. Every plan is re-checked (--check: kinematics and collisions)
# and each frame drawn with its chosen grasps (ccvfh-eval overlay --plan).
#   scripts/grasp-real.sh FRAMES_DIR LABELS_MAT OUT_DIR
# Writes OUT_DIR/summary.txt: the labelled objects, how many got a grasp, and why the rest did not.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=grasp-real
source "$root/scripts/lib/pipeline.sh"
source "$root/scripts/lib/table1-robot.sh"
[[ $# -eq 3 ]] || die "usage: scripts/grasp-real.sh FRAMES_DIR LABELS_MAT OUT_DIR"
frames=$1 mat=$2 out=$3
require_tools ccvfh-segment ccvfh-eval ccvfh-grasp ccvfh-dataset
mkdir -p "$out/frames"
mapfile -t pngs < <(find "$frames" -maxdepth 1 -name '*.png' ! -name '*_depth.png' | sort -V)
(( ${#pngs[@]} > 0 )) || die "$frames holds no colour PNG"
step "segment ${#pngs[@]} frames" "$out/segments" ccvfh-segment -q "${pngs[@]}" --jobs "${JOBS:-$(nproc)}" \
  --method organized --seed 1 --output "$out/segments"
base=$out/robot-base.json
table1_robot "$base"
for png in "${pngs[@]}"; do
  stem=$(basename "$png" .png) n=${stem##*_} seg=$out/segments/$stem dir=$out/frames/$stem
  mkdir -p "$dir"
  step "match $stem" "$dir/truth.csv" ccvfh-dataset -q label-boxes "$seg" --boxes "$mat" --frame "$n" --output "$dir/truth.csv"
  awk -F, 'NR == 1 { print "id,label,predicted,score"; next }
           { print $1 "," $2 "," ($2 == "" ? "unknown" : $2) ",1" }' "$dir/truth.csv" > "$dir/predictions.csv"
  step "robot for $stem" "$dir/robot.json" ccvfh-dataset -q robot-for-plane "$seg/segments.json" --robot "$base" \
    --output "$dir/robot.json"
  step "plan $stem" "$dir/plan.json" ccvfh-grasp -q --segments "$seg/segments.json" --predictions "$dir/predictions.csv" \
    --robot "$dir/robot.json" --output "$dir/plan.json"
  ccvfh-grasp --check "$dir/plan.json" --robot "$dir/robot.json" > "$dir/check.txt" 2>&1 ||
    die "$dir/plan.json fails --check: see $dir/check.txt"
  step "draw $stem" "$dir/grasps.png" ccvfh-eval -q overlay "$seg" --predictions "$dir/predictions.csv" \
    --plan "$dir/plan.json" --output "$dir/grasps.png"
done
# Object statuses over all frames, from each plan's summary (the objects of a labelled box).
summary() { sed -n '/^  "summary": {/,/^  }/p' "$1" | sed -n 's/^ *"\([a-z_]*\)": \([0-9]*\),*$/\1 \2/p'; }
for d in "$out"/frames/*/; do summary "$d/plan.json"; done |
  awk '{ n[$1] += $2 } END { labelled = n["objects"] - n["unknown"];
         printf "frames %d\nlabelled objects %d\nplanned %d (%.3f)\n", frames, labelled, n["planned"], n["planned"] / labelled;
         for (k in n) if (k != "objects" && k != "planned" && k != "unknown" && n[k] > 0) printf "%s %d\n", k, n[k] | "sort" }' \
    frames="${#pngs[@]}" > "$out/summary.txt"
cat "$out/summary.txt" >&2

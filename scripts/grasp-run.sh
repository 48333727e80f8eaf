#!/usr/bin/env bash
# The grasp run (paper section II.C / III.C): recognise every object of a scene with a model of
# Table II and plan its pick and place with the UR5: grasp point, IK solutions, chosen joint
# angles per waypoint; then re-check every waypoint by forward kinematics and measure each grasp
# point against the true visible-surface centroid. An object the model calls unknown is not
# planned (status unknown).
#   scripts/grasp-run.sh TABLE2_OUT SCENES_DIR OUT_DIR [SCENE_COUNT]
# TABLE2_OUT is scripts/table2.sh's output (segments and the model are reused). TRAINING names the
# model: by default Color-CVFH + size of the scene-cut captures when table2.sh made it (the one
# whose every-segment run recognises most objects, docs/scenes.md), else the paper's Color-CVFH.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=grasp
source "$root/scripts/lib/pipeline.sh"
[[ $# -ge 3 ]] || die "usage: scripts/grasp-run.sh TABLE2_OUT SCENES_DIR OUT_DIR [SCENE_COUNT]"
t2=$1 scenes=$2 out=$3 count=${4:-3}
training=${TRAINING:-}
if [[ -z $training ]]; then
  if [[ -f $t2/color-cvfh-size/model.yml ]]; then training=color-cvfh-size; else training=color-cvfh; fi
fi
descriptor=color-cvfh
[[ $training != color-cvfh-size ]] || descriptor=color-cvfh-size
model="$t2/$training/model.yml" robot_model=${ROBOT_MODEL:-ur5}
require_tools ccvfh-describe ccvfh-eval ccvfh-grasp ccvfh-dataset
[[ -f "$model" ]] || die "$model is missing (run scripts/table2.sh first)"
mkdir -p "$out"
step "default robot" "$out/robot-base.json" ccvfh-grasp --print-robot "$robot_model" --output "$out/robot-base.json"

for seg in $(find "$t2/segments" -mindepth 1 -maxdepth 1 -type d -name 'scene_*' | sort | head -n "$count"); do
  name=$(basename "$seg") dir="$out/$(basename "$seg")"
  mkdir -p "$dir"
  step "describe $name" "$dir/features.csv" ccvfh-describe -q "$seg" --descriptor "$descriptor" --output "$dir/features.csv"
  step "classify $name" "$dir/eval" ccvfh-eval classify -q --model "$model" "$dir/features.csv" --output "$dir/eval"
  # Each synthetic scene has its own camera pose: the robot stands at the table's near edge and
  # its hand-eye transform is derived from the scene's ground truth.
  step "robot for $name" "$dir/robot.json" ccvfh-dataset robot-for-scene "$scenes/$name.json" \
    --robot "$out/robot-base.json" --output "$dir/robot.json"
  step "plan $name" "$dir/plan.json" ccvfh-grasp --segments "$seg/segments.json" --predictions "$dir/eval/predictions.csv" \
    --robot "$dir/robot.json" --output "$dir/plan.json"
  ccvfh-grasp --check "$dir/plan.json" --robot "$dir/robot.json" > "$dir/check.txt" 2>&1 || die "$dir/plan.json fails --check: see $dir/check.txt"
  step "grasp errors $name" "$dir/grasp-errors.json" ccvfh-dataset grasp-errors "$dir/plan.json" \
    --truth "$seg.truth.csv" --scene-json "$scenes/$name.json" --output "$dir/grasp-errors.json"
done
log "plans in $out/*/plan.json"

#!/usr/bin/env bash
# Table II of the paper: train on single-object captures (bottle0, cup, ball, others), then
# segment each tabletop scene, describe and classify every object found, and score the classes
# of the objects that match a ground-truth object (IoU >= 0.5).
#   scripts/table2.sh TRAIN_DATASET_DIR SCENES_DIR OUT_DIR
# SCENES_DIR holds scene_NNN.pcd, scene_NNN_labels.pcd and scene_NNN.json (ccvfh-synth scenes).
# SEGMENT_METHOD (default ransac-euclidean, the paper's) chooses ccvfh-segment's method.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=table2
source "$root/scripts/lib/pipeline.sh"
[[ $# -eq 3 ]] || die "usage: scripts/table2.sh TRAIN_DATASET_DIR SCENES_DIR OUT_DIR"
train_dir=$1 scenes=$2 out=$3
jobs=${JOBS:-$(nproc)} method=${SEGMENT_METHOD:-ransac-euclidean} seed=${SEED:-1}
require_tools ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-dataset
mkdir -p "$out/segments"

for d in cvfh color-cvfh; do
  mkdir -p "$out/$d"
  step "describe training $d" "$out/$d/train.csv" \
    ccvfh-describe "$train_dir/rgbd-dataset" --descriptor "$d" --jobs "$jobs" --output "$out/$d/train.csv"
  step "train $d" "$out/$d/model.yml" ccvfh-train "$out/$d/train.csv" --seed "$seed" --jobs "$jobs" ${TRAIN_ARGS:-} \
    --expect-descriptor "$d" --output "$out/$d/model.yml"
done

find "$scenes" -maxdepth 1 -name 'scene_*.pcd' ! -name '*_labels.pcd' | sort > "$out/scenes.txt"
[[ -s "$out/scenes.txt" ]] || die "$scenes: no scene_NNN.pcd files (make -f Makefile.datasets synth-table2)"
mapfile -t scene_pcds < "$out/scenes.txt"
# One ccvfh-segment call for all scenes (segments/<scene name>/ each; a single scene is written
# into the folder itself, so it gets its name here), then each scene matched, $jobs at a time.
seg_out="$out/segments"
(( ${#scene_pcds[@]} > 1 )) || seg_out="$out/segments/$(basename "${scene_pcds[0]}" .pcd)"
log "segmenting ${#scene_pcds[@]} scenes ($method)"
step "segment ${#scene_pcds[@]} scenes" "$seg_out" ccvfh-segment -q "${scene_pcds[@]}" --jobs "$jobs" \
  --method "$method" --seed "$seed" --output "$seg_out"
match_scene() {
  local pcd=$1 name
  name=$(basename "$pcd" .pcd)
  step "match $name" "$out/segments/$name.truth.csv" ccvfh-dataset -q label-segments "$out/segments/$name" \
    --truth "$scenes/${name}_labels.pcd" --scene-json "$scenes/$name.json" --output "$out/segments/$name.truth.csv"
}
export -f match_scene step log die
export out scenes PIPELINE_NAME FORCE PATH
xargs -P "$jobs" -I{} bash -c 'match_scene "$1"' _ {} < "$out/scenes.txt"

mapfile -t seg_dirs < <(sed -e "s#.*/#$out/segments/#" -e 's#\.pcd$##' "$out/scenes.txt")
pairs=()
while read -r pcd; do
  name=$(basename "$pcd" .pcd)
  pairs+=(--truth "$scenes/${name}_labels.pcd" --labels "$out/segments/$name/labels.pcd")
done < "$out/scenes.txt"
step "score segmentation" "$out/segmentation.json" ccvfh-eval segmentation "${pairs[@]}" --output "$out/segmentation.json"

for d in cvfh color-cvfh; do
  mkdir -p "$out/$d"
  step "describe scene objects $d" "$out/$d/scene-objects.csv" \
    ccvfh-describe "${seg_dirs[@]}" --descriptor "$d" --jobs "$jobs" --output "$out/$d/scene-objects.csv"
  step "label scene objects $d" "$out/$d/test.csv" ccvfh-dataset relabel "$out/$d/scene-objects.csv" \
    --truth "${seg_dirs[@]/%/.truth.csv}" --output "$out/$d/test.csv"
  step "evaluate $d" "$out/$d/eval" ccvfh-eval classify --model "$out/$d/model.yml" "$out/$d/test.csv" --output "$out/$d/eval"
done
step "compare" "$out/comparison" ccvfh-eval compare "$out/cvfh/eval/metrics.json" "$out/color-cvfh/eval/metrics.json" \
  --names CVFH,Color-CVFH --paper table2 --paper-results "$root/data-manifests/paper-results.json" --output "$out/comparison"
log "Table II: $out/comparison/comparison.md"

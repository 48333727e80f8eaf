#!/usr/bin/env bash
# Table I of the paper: CVFH against Color-CVFH on six Washington RGB-D categories.
#   scripts/table1.sh DATASET_DIR OUT_DIR [MANIFEST]
# DATASET_DIR holds rgbd-dataset/<category>/<instance>/*.pcd: the real release
# (make -f Makefile.datasets wrgbd-table1) or ccvfh-synth's stand-in; or the same frames as the
# cropped or full image release (*_crop.png ..., make -f Makefile.datasets wrgbd-table1-crops). MANIFEST (default
# data-manifests/wrgbd-table1.json) says which clouds are used and how they are split.
# PART runs one part of it, as a cluster job does (scripts/slurm/table1.sh, docs/scale-out.md):
#   select | describe | merge | cells | fit | compare; describe and cells are sharded: SHARDS=N
#   slices per descriptor, TASK = descriptor x N + shard (default $SLURM_ARRAY_TASK_ID); merge and
#   fit take TASK = the descriptor's index. Unsharded, on one machine (scripts/reproduce.mk):
#   PART=features describes both in one pass, then PART=chain TASK=I splits, trains and evaluates
#   descriptor I, the two side by side under `make -j`. Without PART, everything runs here, unsharded.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=table1
source "$root/scripts/lib/pipeline.sh"
[[ $# -ge 2 ]] || die "usage: scripts/table1.sh DATASET_DIR OUT_DIR [MANIFEST]"
dataset=$1 out=$2 manifest=${3:-$root/data-manifests/wrgbd-table1.json}
jobs=${JOBS:-$(nproc)}  # TRAIN_ARGS: extra ccvfh-train options, e.g. "--folds 2" for tiny sets
descriptors=(cvfh color-cvfh)
# Images become points through a camera: CAMERA=FILE, else DATASET_DIR/camera.json when there is
# one (ccvfh-synth objects --form crop writes its renderer's), else the Washington Kinect default.
camera=${CAMERA:-}
[[ -z $camera && -f $dataset/camera.json ]] && camera=$dataset/camera.json
camera_args=()
[[ -n $camera ]] && camera_args=(--camera "$camera")
require_tools ccvfh-dataset ccvfh-describe ccvfh-train ccvfh-eval
mkdir -p "$out"

# The manifest's selection (which 840 clouds per category) as a folder of links in the
# Washington layout, so that ccvfh-describe takes the labels from the folder names as usual.
select_clouds() {
  step "select clouds" "$out/selected" ccvfh-dataset select "$manifest" "$dataset" --output "$out/clouds.tsv" \
    --link-into "$out/selected"
}
seed() { ccvfh-dataset get "$manifest" split.seed; }

# describe D: the features of descriptor D (in a sharded part, slice $SHARD of them).
describe() {
  mkdir -p "$out/$1"
  describe_step "describe $1" "$out/$1/features.csv" "$1" "$out/selected/rgbd-dataset" "${camera_args[@]}"
}
split() {
  local d=$1
  step "split $d" "$out/$d/test.csv" ccvfh-train split "$out/$d/features.csv" \
    --train-per-class "$(ccvfh-dataset get "$manifest" split.train_per_category)" \
    --seed "$(seed)" --output-train "$out/$d/train.csv" --output-test "$out/$d/test.csv"
}
# Both descriptors in one pass: Color-CVFH is the colour histogram followed by CVFH, so
# --also-output cuts the CVFH table from it (the same file, byte for byte, as describing cvfh
# alone) and the normals and smooth regions, nearly all of the work, are computed once.
describe_both() {
  mkdir -p "$out/cvfh" "$out/color-cvfh"
  # The step's record sits beside the CVFH table; without the Color-CVFH table it must run again.
  [[ -f $out/color-cvfh/features.csv ]] || rm -f "$out/cvfh/features.csv.step"
  step "describe color-cvfh and cvfh" "$out/cvfh/features.csv" ccvfh-describe "$out/selected/rgbd-dataset" "${camera_args[@]}" \
    --descriptor color-cvfh --also-output "cvfh=$out/cvfh/features.csv" --jobs "$jobs" --output "$out/color-cvfh/features.csv"
}
# merge D: the $SHARDS parts of D joined (the merge names any missing shard), then split.
merge() { MERGE=1 describe "$1"; split "$1"; }
# train D: the grid search and the final fit in one process. cells D I N: shard I of N of the
# grid search's cells. fit D N: the final fit from the N cell parts.
train() {
  local d=$1
  step "train $d" "$out/$d/model.yml" ccvfh-train "$out/$d/train.csv" --seed "$(seed)" --jobs "$jobs" ${TRAIN_ARGS:-} \
    --expect-descriptor "$d" --output "$out/$d/model.yml"
}
cells() {
  local d=$1 shard=$2 n=$3
  mkdir -p "$out/$d/parts"
  step "cells $d $shard/$n" "$out/$d/parts/cells-$shard-of-$n.json" ccvfh-train cells -q "$out/$d/train.csv" \
    --seed "$(seed)" --jobs "$jobs" ${TRAIN_ARGS:-} --expect-descriptor "$d" --shard "$shard/$n" \
    --output "$out/$d/parts/cells-$shard-of-$n.json"
}
fit() {
  local d=$1 n=$2 parts=() p
  for ((i = 0; i < n; i++)); do p=$out/$d/parts/cells-$i-of-$n.json; [[ -f $p ]] && parts+=("$p"); done
  (( ${#parts[@]} > 0 )) || die "fit $d: none of the $n cell parts exists (every cells shard failed; see their logs)"
  step "fit $d" "$out/$d/model.yml" ccvfh-train "$out/$d/train.csv" --seed "$(seed)" ${TRAIN_ARGS:-} \
    --expect-descriptor "$d" --cell-scores "${parts[@]}" --output "$out/$d/model.yml"
  evaluate "$d"
}
# The paper's protocol is a closed set: every test cloud is an object of a class, so nothing is
# rejected as unknown (--reject-below 0).
evaluate() {
  local d=$1
  step "evaluate $d" "$out/$d/eval" ccvfh-eval classify --model "$out/$d/model.yml" --reject-below 0 "$out/$d/test.csv" \
    --output "$out/$d/eval"
}
compare() {
  step "compare" "$out/comparison" ccvfh-eval compare "$out/cvfh/eval/metrics.json" "$out/color-cvfh/eval/metrics.json" \
    --names CVFH,Color-CVFH --paper table1 --paper-results "$root/data-manifests/paper-results.json" --output "$out/comparison"
  log "Table I: $out/comparison/comparison.md"
}

case ${PART:-all} in
  all)
    select_clouds
    describe_both
    for d in "${descriptors[@]}"; do split "$d"; train "$d"; evaluate "$d"; done
    compare ;;
  select) select_clouds ;;
  features) describe_both ;;
  chain)
    SHARDS=1 task_group "${#descriptors[@]}"
    d=${descriptors[$task_group]}
    split "$d"; train "$d"; evaluate "$d" ;;
  describe)
    task_shard "${#descriptors[@]}"
    SHARD=$task_index describe "${descriptors[$task_group]}" ;;
  cells)
    task_shard "${#descriptors[@]}"
    cells "${descriptors[$task_group]}" "$task_index" "$SHARDS" ;;
  merge|fit)
    task_group "${#descriptors[@]}"
    "$PART" "${descriptors[$task_group]}" "$SHARDS" ;;
  compare) compare ;;
  *) die "PART=$PART: expected select, features, chain, describe, merge, cells, fit or compare" ;;
esac

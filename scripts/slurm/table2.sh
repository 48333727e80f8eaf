#!/usr/bin/env bash
# Table II on a Slurm cluster: scripts/table2.sh's parts as jobs, sharded, with --dependency.
#   scripts/slurm/table2.sh [--wait] TRAIN_DATASET_DIR SCENES_DIR OUT_DIR
# Same arguments, same outputs (byte for byte) as scripts/table2.sh; settings (partition, array
# width, work folder, waiting) in scripts/slurm/submit.sh. docs/scale-out.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
PIPELINE_NAME=slurm-table2
source "$root/scripts/lib/pipeline.sh"
[[ ${1:-} == --wait ]] && { export CCVFH_SLURM_WAIT=1; shift; }
[[ $# -eq 3 ]] || die "usage: scripts/slurm/table2.sh [--wait] TRAIN_DATASET_DIR SCENES_DIR OUT_DIR"
source "$root/scripts/slurm/submit.sh"
pipeline_run table2.sh "$3" "$@"

# The scenes' segmentation and the training features need nothing else; the scene objects need
# every scene segmented. finish runs after any outcome, so that it names a failed shard.
submit segment "$w" "" PART=segment SHARDS="$w" -- "${run[@]}"; segment=$job
# scripts/table2.sh's trainings and scene descriptors: one more training with matched captures,
# one more of each with scene-cut captures.
trainings=3 descriptors=2
[[ -z ${MATCHED_CAPTURES:-} ]] || trainings=$((trainings + 1))
[[ -z ${SCENE_CUT_CAPTURES:-} ]] || { trainings=$((trainings + 1)); descriptors=$((descriptors + 1)); }
submit describe-train $((trainings * w)) "" PART=describe-train SHARDS="$w" -- "${run[@]}"; train=$job
submit describe-scenes $((descriptors * w)) "afterok:$segment" PART=describe-scenes SHARDS="$w" -- "${run[@]}"
submit finish 1 "afterany:$train:$job" PART=finish SHARDS="$w" -- "${run[@]}"
submitted "Table II: $3/comparison/comparison.md"

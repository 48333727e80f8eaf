#!/usr/bin/env bash
# The real-scenes table on a Slurm cluster: scripts/scenes-table.sh's parts as jobs, sharded.
#   scripts/slurm/scenes-table.sh [--wait] FRAMES_DIR LABELS_MAT OUT_DIR
# Same arguments and environment (TRAIN_FRAMES, TEST_FRAMES, ...), same outputs (byte for byte)
# as scripts/scenes-table.sh; settings in scripts/slurm/submit.sh. docs/scale-out.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
PIPELINE_NAME=slurm-scenes-table
source "$root/scripts/lib/pipeline.sh"
[[ ${1:-} == --wait ]] && { export CCVFH_SLURM_WAIT=1; shift; }
[[ $# -eq 3 ]] || die "usage: scripts/slurm/scenes-table.sh [--wait] FRAMES_DIR LABELS_MAT OUT_DIR"
source "$root/scripts/slurm/submit.sh"
pipeline_run scenes-table.sh "$3" "$@"

# Describing needs every frame matched (--matched); finish runs after any outcome, so that it
# names a failed shard.
submit segment "$w" "" PART=segment SHARDS="$w" -- "${run[@]}"
submit describe $((2 * w)) "afterok:$job" PART=describe SHARDS="$w" -- "${run[@]}"
submit finish 1 "afterany:${slurm_jobs[0]}:$job" PART=finish SHARDS="$w" -- "${run[@]}"
submitted "real scenes: $3/comparison-cv/comparison.md"

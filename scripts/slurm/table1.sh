#!/usr/bin/env bash
# Table I on a Slurm cluster: scripts/table1.sh's parts as jobs, sharded, with --dependency.
#   scripts/slurm/table1.sh [--wait] DATASET_DIR OUT_DIR [MANIFEST]
# Same arguments, same outputs (byte for byte) as scripts/table1.sh; settings (partition, array
# width, work folder, waiting) in scripts/slurm/submit.sh. docs/scale-out.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
PIPELINE_NAME=slurm-table1
source "$root/scripts/lib/pipeline.sh"
[[ ${1:-} == --wait ]] && { export CCVFH_SLURM_WAIT=1; shift; }
[[ $# -ge 2 ]] || die "usage: scripts/slurm/table1.sh [--wait] DATASET_DIR OUT_DIR [MANIFEST]"
source "$root/scripts/slurm/submit.sh"
pipeline_run table1.sh "$2" "$@"

# Two descriptors: describe and cells are 2 x w tasks, merge and fit one task per descriptor.
# Merge and fit run after any outcome of their shards, so that a failed shard fails them with a
# message naming it; everything else waits for success.
submit select 1 "" PART=select -- "${run[@]}"; select=$job
submit describe $((2 * w)) "afterok:$select" PART=describe SHARDS="$w" -- "${run[@]}"
submit merge 2 "afterany:$job" PART=merge SHARDS="$w" -- "${run[@]}"
submit cells $((2 * w)) "afterok:$job" PART=cells SHARDS="$w" -- "${run[@]}"
submit fit 2 "afterany:$job" PART=fit SHARDS="$w" -- "${run[@]}"
submit compare 1 "afterok:$job" PART=compare -- "${run[@]}"
submitted "Table I: $2/comparison/comparison.md"

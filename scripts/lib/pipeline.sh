# Shared by the pipeline scripts (sourced, not run). OpenMVG-style steps: each step records the
# exact command that made its output next to it (<output>.step); a finished step whose command
# has not changed is skipped, FORCE=1 redoes everything.

# Where the tools are: $BIN, or build/bin of this checkout.
: "${BIN:=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/bin}"
export PATH="$BIN:$PATH"

log() { printf '%s: %s\n' "${PIPELINE_NAME:-pipeline}" "$*" >&2; }
die() { log "error: $*"; exit 2; }

# step LABEL OUTPUT COMMAND...   (OUTPUT: the file or folder the command makes)
step() {
  local label=$1 out=$2
  shift 2
  local stamp="${out%/}.step" cmdline
  cmdline=$(printf '%q ' "$@")
  if [[ -z "${FORCE:-}" && -e "$out" && -f "$stamp" && "$(cat "$stamp")" == "$cmdline" ]]; then
    log "skip $label (done; FORCE=1 redoes it)"
    return 0
  fi
  log "run  $label"
  local t0=$SECONDS
  "$@"
  printf '%s' "$cmdline" > "$stamp.tmp" && mv "$stamp.tmp" "$stamp"
  log "done $label in $((SECONDS - t0)) s"
}

require_tools() {
  local t
  for t in "$@"; do
    command -v "$t" >/dev/null || die "$t not found in $BIN (run scripts/build.sh first)"
  done
}

# For PART=... runs of a sharded pipeline (one cluster array task each). TASK (default
# $SLURM_ARRAY_TASK_ID) numbers GROUPS x SHARDS tasks: task_group = TASK / SHARDS (which
# descriptor, say), task_index = TASK % SHARDS (which shard of it).
task_shard() {
  local groups=$1 task=${TASK:-${SLURM_ARRAY_TASK_ID:-}}
  [[ ${SHARDS:-} =~ ^[1-9][0-9]*$ ]] || die "PART=$PART needs SHARDS=N (N >= 1), not '${SHARDS:-}'"
  [[ $task =~ ^[0-9]+$ ]] && (( task < groups * SHARDS )) \
    || die "PART=$PART needs TASK (or SLURM_ARRAY_TASK_ID) in 0..$((groups * SHARDS - 1)), not '$task'"
  task_group=$((task / SHARDS)) task_index=$((task % SHARDS))
}
task_group() {
  local groups=$1 task=${TASK:-${SLURM_ARRAY_TASK_ID:-}}
  [[ ${SHARDS:-} =~ ^[1-9][0-9]*$ ]] || die "PART=$PART needs SHARDS=N (N >= 1), not '${SHARDS:-}'"
  [[ $task =~ ^[0-9]+$ ]] && (( task < groups )) \
    || die "PART=$PART needs TASK (or SLURM_ARRAY_TASK_ID) in 0..$((groups - 1)), not '$task'"
  task_group=$task
}

# Sourced by scripts/slurm/*.sh: submits a pipeline script's parts (PART=..., see
# scripts/table1.sh) as Slurm jobs, and waits for them when asked. Settings from the environment:
#   CCVFH_SLURM_PARTITION   partition (default: the cluster's default)
#   CCVFH_SLURM_WIDTH       shards per sharded part, i.e. the array width per descriptor (default 4)
#   CCVFH_SLURM_WORK        shared folder for job logs (default OUT/slurm); OUT, the data and this
#                           checkout must be on a file system every node sees at the same path
#   CCVFH_SLURM_WAIT=1      wait for the jobs and exit with their outcome (or --wait first)
#   CCVFH_SLURM_ARGS        extra sbatch options, e.g. "--account=lab --time=01:00:00"
#   CCVFH_SLURM_TIMEOUT     with CCVFH_SLURM_WAIT: give up (and scancel) after this many seconds
# A finished step is skipped inside its job, so resubmitting after a failure reruns only what
# is missing.
# The caller sets root and PIPELINE_NAME and sources scripts/lib/pipeline.sh first.
: "${CCVFH_SLURM_WIDTH:=4}"
[[ $CCVFH_SLURM_WIDTH =~ ^[1-9][0-9]*$ ]] || die "CCVFH_SLURM_WIDTH=$CCVFH_SLURM_WIDTH: expected a whole number >= 1"
command -v sbatch >/dev/null || die "sbatch not found: run on a Slurm submit host (or scripts/slurm/cluster.sh for a test cluster)"
slurm_jobs=()

# pipeline_run SCRIPT OUT_DIR ARG...: run=(the local script with ARG...), w = the array width,
# work = the log folder. The jobs start in this folder, so relative paths (and the ids made
# from them) are the ones a local run in this folder sees.
pipeline_run() {
  run=("$root/scripts/$1")
  local out=$2
  shift 2
  run+=("$@")
  w=$CCVFH_SLURM_WIDTH work=${CCVFH_SLURM_WORK:-$out/slurm}
  mkdir -p "$out" "$work"
}

# submit NAME TASKS DEPENDENCY VAR=VALUE... -- COMMAND...   sets $job to the job id
# TASKS > 1 makes an array 0..TASKS-1. DEPENDENCY is sbatch's --dependency (empty: none).
submit() {
  local name=$1 tasks=$2 dep=$3 env=() args
  shift 3
  while [[ $1 != -- ]]; do env+=("$1"); shift; done
  shift
  args=(--parsable --job-name="ccvfh-$PIPELINE_NAME-$name" --chdir="$PWD" --cpus-per-task=1 --kill-on-invalid-dep=yes
        --output="$work/%x-%A_%a.log" ${CCVFH_SLURM_ARGS:-})
  [[ -n ${CCVFH_SLURM_PARTITION:-} ]] && args+=(--partition="$CCVFH_SLURM_PARTITION")
  (( tasks > 1 )) && args+=(--array="0-$((tasks - 1))")
  [[ -n $dep ]] && args+=(--dependency="$dep")
  job=$(env "${env[@]}" JOBS=1 BIN="$BIN" sbatch "${args[@]}" --wrap "$(printf '%q ' "$@")") \
    || die "sbatch refused the $name job"
  job=${job%%;*}
  slurm_jobs+=("$job")
  log "submitted $name: job $job${dep:+ (after $dep)}$( (( tasks > 1 )) && echo ", $tasks tasks")"
}

# submitted RESULT: prints the job ids; with CCVFH_SLURM_WAIT=1 waits for them (wait_jobs) and
# says where RESULT is.
submitted() {
  echo "${slurm_jobs[*]}"
  [[ ${CCVFH_SLURM_WAIT:-} == 1 ]] || return 0
  wait_jobs
  log "$1"
}

# Waits until every submitted job has left the queue, then fails (exit 2) naming each task
# that did not complete, with the last lines of its log.
wait_jobs() {
  local ids line id state file bad=0
  ids=$(IFS=,; echo "${slurm_jobs[*]}")
  local queued stuck t0=$SECONDS
  while queued=$(squeue -h -j "$ids" -o '%i %T %r' 2>/dev/null) && [[ -n $queued ]]; do
    # A job that cannot start never leaves the queue by itself: held after a failed launch, or
    # waiting for a dependency that can no longer be met.
    stuck=$(grep -E 'launch failed|held|DependencyNeverSatisfied' <<<"$queued" | head -n 1 || true)
    if [[ -n $stuck ]]; then scancel "${slurm_jobs[@]}"; die "job ${stuck%% *} cannot run (${stuck#* }): cancelled all; see slurmd's log"; fi
    if [[ -n ${CCVFH_SLURM_TIMEOUT:-} ]] && (( SECONDS - t0 > CCVFH_SLURM_TIMEOUT )); then
      scancel "${slurm_jobs[@]}"; die "jobs still queued after ${CCVFH_SLURM_TIMEOUT} s: cancelled"
    fi
    sleep 0.25
  done
  while read -r line; do
    state=$(grep -oP 'JobState=\K\S+' <<<"$line")
    [[ $state == COMPLETED ]] && continue
    bad=1
    id=$(grep -oP 'ArrayJobId=\K[0-9]+' <<<"$line")_$(grep -oP 'ArrayTaskId=\K[0-9]+' <<<"$line") \
      || id=$(grep -oP '^JobId=\K[0-9]+' <<<"$line")
    file=$(grep -oP 'StdOut=\K\S+' <<<"$line")
    log "job $id ($(grep -oP 'JobName=\K\S+' <<<"$line")) ended $state ($(grep -oP ' Reason=\K\S+' <<<"$line")); log: $file"
    [[ -f $file ]] && tail -n 2 "$file" | sed 's/^/    /' >&2
  done < <(for j in "${slurm_jobs[@]}"; do scontrol -o show job "$j" 2>/dev/null; done)
  (( bad == 0 )) || die "jobs failed (fix the cause, then resubmit: finished steps are skipped)"
  log "all ${#slurm_jobs[@]} jobs completed"
}

#!/usr/bin/env bash
# Scale-out, measured: SCALE=small Table I through the make target of the local run (make -j2,
# scripts/reproduce.mk) and through the same target with SLURM=1 on a single-node cluster
# started here (scripts/slurm/cluster.sh), RUNS times each (default 3): median wall time, the
# ratio, and whether every output is byte-identical. Then the per-item times behind the cost
# model of docs/scale-out.md, each from one process on one core.
#   bench/slurm.sh [RUNS]            (root, Slurm and munge: scripts/install-deps.sh --slurm)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
bin=$root/build/bin
for t in ccvfh-describe ccvfh-train ccvfh-segment ccvfh-synth ccvfh-dataset ccvfh-eval; do
  [[ -x $bin/$t ]] || { echo "slurm-bench: $bin/$t is not built (scripts/build.sh)" >&2; exit 2; }
done
work=$(mktemp -d)
cluster=$work/cluster
trap '"$root/scripts/slurm/cluster.sh" stop "$cluster"; rm -rf "$work"' EXIT
CCVFH_CLUSTER_OWNER=$$ "$root/scripts/slurm/cluster.sh" start "$cluster"
export SLURM_CONF=$cluster/slurm.conf CCVFH_SLURM_WIDTH=${CCVFH_SLURM_WIDTH:-4}
cd "$root"
make -s -f Makefile.datasets synth-table1 SYNTH_SCALE=small DATA="$work/data" BIN="$bin" >/dev/null 2>&1

# run_ms NAME MAKE_ARGS...: one reproduce.mk Table I run, then moved to $work/NAME; prints ms.
# Both runs write into the same folder first: the features' ids are the paths of the clouds.
run_ms() {
  local results=$work/run start ms
  rm -rf "$results" "${work:?}/$1"
  start=$(date +%s%N)
  make -s -f scripts/reproduce.mk -j2 SCALE=small DATA="$work/data" RESULTS="$results" "${@:2}" \
    "$results/table1/.complete" >"$work/$1.log" 2>&1 || { cat "$work/$1.log" >&2; exit 1; }
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  mv "$results" "$work/$1"
  echo "$ms"
}
median() { printf '%s\n' "$@" | sort -n | sed -n "$(( ($# + 1) / 2 ))p"; }
local_ms=() slurm_ms=()
for ((i = 0; i < runs; i++)); do
  local_ms+=("$(run_ms local)")
  slurm_ms+=("$(run_ms slurm SLURM=1)")
done
same=yes
while read -r f; do
  cmp -s "$work/local/table1/$f" "$work/slurm/table1/$f" || { same=no; echo "slurm-bench: differs: $f" >&2; }
done < <(cd "$work/local/table1" && find . -type f ! -name '*.step' ! -path './slurm/*')
l=$(median "${local_ms[@]}") s=$(median "${slurm_ms[@]}")
echo "SCALE=small Table I, median of $runs: local make -j2 ${l} ms, Slurm (width $CCVFH_SLURM_WIDTH, 1 node, 2 CPUs) ${s} ms," \
     "ratio $(awk -v a="$s" -v b="$l" 'BEGIN { printf "%.2f", a / b }'); outputs byte-identical: $same"

# Per-item times on one core, from the tools' own work (whole processes, start-up included).
per_item() {  # per_item LABEL COUNT CMD...: ms per item
  local label=$1 count=$2 start
  shift 2
  start=$(date +%s%N)
  "$@" >/dev/null 2>&1
  awk -v t="$(( ($(date +%s%N) - start) / 1000 ))" -v n="$count" -v l="$label" \
    'BEGIN { printf "%s: %.2f ms per item (%d items)\n", l, t / 1000 / n, n }'
}
sel=$work/local/table1/selected/rgbd-dataset
n=$(find "$sel" -name '*.pcd' | wc -l)
per_item "describe, color-cvfh, synthetic Washington-layout cloud" "$n" \
  "$bin/ccvfh-describe" "$sel" --descriptor color-cvfh --jobs 1 --output "$work/f.csv"
banana=$root/../shared/data/real/wrgbd-sample/banana_1_1_1.pcd
if [[ -f $banana ]]; then
  per_item "describe, color-cvfh, the real Washington banana_1_1_1" 1 "$bin/ccvfh-describe" "$banana" --output "$work/b.csv"
fi
"$bin/ccvfh-train" split "$work/local/table1/color-cvfh/features.csv" --train-per-class 63 --seed 1 \
  --output-train "$work/train.csv" --output-test "$work/test.csv" >/dev/null 2>&1
per_item "grid-search cell (C, gamma, fold), 378 x 500 rows" 27 \
  "$bin/ccvfh-train" cells "$work/train.csv" --shard 0/1 --jobs 1 --output "$work/cells.json"
"$bin/ccvfh-synth" scenes --count 20 --seed 9 --output "$work/scenes" >/dev/null 2>&1
per_item "segment, synthetic 640x480 scene (ransac-euclidean, Table II's)" 20 \
  "$bin/ccvfh-segment" "$work"/scenes/scene_0??.pcd --method ransac-euclidean --jobs 1 --output "$work/seg"

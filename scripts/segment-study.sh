#!/usr/bin/env bash
# Segmentation on the synthetic clutter groups (docs/segment.md, "Measuring it"; the groups:
# docs/synth.md, "Clutter groups"): each group rendered by `ccvfh-synth scenes --clutter GROUP`,
# segmented by ccvfh-segment (default method), by the PCL tutorial pipeline (ccvfh-segment
# --method ransac-euclidean, the pipeline bench/segment times) and by Open3D's pipeline
# (bench/segment/open3d_pipeline.py), every method on the same scenes, each scored by
# `ccvfh-eval segmentation --groups`; one table per group in OUT/study.md.
#   scripts/segment-study.sh OUT
# Environment: SEED (1), COUNT scenes per group (20), JOBS (all cores), CLUTTER_GROUPS (comma
# separated, default all six), SCENES=DIR to score the scenes already in DIR/<group>/ instead of
# rendering them (scene numbers must not repeat across groups), BIN, FORCE=1 (redo every step).
# Open3D is skipped, saying so, when /usr/bin/python3 cannot import open3d
# (scripts/install-deps.sh --open3d installs it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=segment-study
source "$root/scripts/lib/pipeline.sh"
[[ $# -eq 1 ]] || die "usage: scripts/segment-study.sh OUT"
out=$1
seed=${SEED:-1} count=${COUNT:-20} jobs=${JOBS:-$(nproc)}
[[ $count =~ ^[1-9][0-9]*$ ]] || die "COUNT must be a number of scenes per group >= 1, not '$count'"
[[ $seed =~ ^[0-9]+$ ]] || die "SEED must be a non-negative integer, not '$seed'"
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "JOBS must be a number of threads >= 1, not '$jobs'"
IFS=, read -r -a groups <<< "${CLUTTER_GROUPS:-stacked,touching,thin,heaps,background,cropped,hollow}"
require_tools ccvfh-synth ccvfh-segment ccvfh-eval
mkdir -p "$out"

# 1. The scenes: group i takes the scene numbers i COUNT .. (i + 1) COUNT - 1, so one group file
#    names every group's range.
scene_dirs=()
for i in "${!groups[@]}"; do
  g=${groups[$i]}
  if [[ -n ${SCENES:-} ]]; then
    [[ -d $SCENES/$g ]] || die "SCENES=$SCENES has no folder $g (one folder of scenes per group)"
    scene_dirs+=("$SCENES/$g")
  else
    step "render $g" "$out/scenes/$g" ccvfh-synth -q scenes --clutter "$g" --count "$count" --seed "$seed" \
      --first-index $((i * count)) --jobs "$jobs" --output "$out/scenes/$g"
    scene_dirs+=("$out/scenes/$g")
  fi
done

# 2. The group file and the truth under names that end in the scene number (scene_NNN.pcd), as
#    ccvfh-eval's --groups reads them.
scenes=() truth=()
declare -A seen=()
rm -rf "$out/truth"
mkdir -p "$out/truth"
: > "$out/groups.txt.tmp"
for i in "${!groups[@]}"; do
  dir=${scene_dirs[$i]}
  mapfile -t numbers < <(cd "$dir" && ls | sed -n 's/^scene_\([0-9]*\)\.pcd$/\1/p' | sort -n)
  (( ${#numbers[@]} > 0 )) || die "$dir holds no scene_NNN.pcd"
  echo "${groups[$i]} $((10#${numbers[0]})) $((10#${numbers[-1]}))" >> "$out/groups.txt.tmp"
  for n in "${numbers[@]}"; do
    [[ -z ${seen[$n]:-} ]] || die "scene_$n is in the folders of ${seen[$n]} and ${groups[$i]} (numbers must not repeat)"
    seen[$n]=${groups[$i]}
    ln -sfn "$(cd "$dir" && pwd)/scene_${n}_labels.pcd" "$out/truth/scene_$n.pcd"
    scenes+=("$dir/scene_$n.pcd") truth+=("$out/truth/scene_$n.pcd")
  done
done
mv "$out/groups.txt.tmp" "$out/groups.txt"

# 3. Each method on every scene, into OUT/METHOD/scene_NNN/labels.pcd.
# (step's own `out` shadows ours inside the commands it runs: the log's path is fixed here.)
open3d_log=$out/open3d.log
open3d_run() { OMP_NUM_THREADS=1 /usr/bin/python3 "$root/bench/segment/open3d_pipeline.py" "$@" > "$open3d_log"; }
step "ccvfh-segment" "$out/ours" ccvfh-segment -q "${scenes[@]}" --jobs "$jobs" --output "$out/ours"
step "PCL tutorial" "$out/tutorial" ccvfh-segment -q "${scenes[@]}" --method ransac-euclidean --jobs "$jobs" --output "$out/tutorial"
methods=(ours tutorial)
if /usr/bin/python3 -c 'import open3d' 2>/dev/null; then
  step "Open3D" "$out/open3d" open3d_run "$out/open3d" "${scenes[@]}"
  methods+=(open3d)
else
  log "Open3D skipped: /usr/bin/python3 cannot import open3d (scripts/install-deps.sh --open3d installs it)"
fi

# 4. Scores.
for m in "${methods[@]}"; do
  args=()
  for i in "${!scenes[@]}"; do
    args+=(--truth "${truth[$i]}" --labels "$out/$m/$(basename "${scenes[$i]}" .pcd)/labels.pcd")
  done
  step "score $m" "$out/$m.metrics.json" ccvfh-eval -q segmentation "${args[@]}" --groups "$out/groups.txt" \
    --output "$out/$m.metrics.json"
done

# 5. One table per group: object F1 at IoU >= 0.5, recall, precision, and ours minus the better
#    baseline. A method that gives no segment has F1 0 here (ccvfh-eval writes null: P undefined).
jq_defs='
  def f: if . == null then "-" else (. * 1000 | round) as $n | (if $n < 0 then -$n else $n end) as $a |
    (if $n < 0 then "-" else "" end) + ($a / 1000 | floor | tostring) + "." + (1000 + $a % 1000 | tostring | .[1:]) end;
  def signed: if . == null then "-" elif . > 0 then "+" + f else f end;
  def f1: if .f1 == null and .objects > 0 then 0 else .f1 end;'
commit=$(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)
has_open3d=0
[[ " ${methods[*]} " == *" open3d "* ]] && has_open3d=1
{
  echo "# Segmentation on the synthetic clutter groups"
  echo
  echo "\`SEED=$seed COUNT=$count scripts/segment-study.sh OUT\`${SCENES:+ (SCENES=$SCENES)}, commit $commit."
  echo "Object F1 at IoU >= 0.5 (ccvfh-eval segmentation; recall = objects found, precision = segments correct);"
  echo "F1 0 where a method gives no segment at all (ccvfh-eval writes null)."
  (( has_open3d )) || echo "Open3D: skipped (/usr/bin/python3 cannot import open3d)."
  echo
  echo "| group | scenes | objects | ccvfh-segment F1 | PCL tutorial F1 | Open3D F1 | ours - better baseline |"
  echo "|---|---|---|---|---|---|---|"
  jq -rn --slurpfile o "$out/ours.metrics.json" --slurpfile t "$out/tutorial.metrics.json" \
    --slurpfile d "$( (( has_open3d )) && echo "$out/open3d.metrics.json" || echo /dev/null)" "$jq_defs"'
    range(0; $o[0].groups | length) as $i | $o[0].groups[$i] as $g | $t[0].groups[$i] as $tg |
    (if $d[0] == null then null else $d[0].groups[$i] end) as $dg |
    ([($tg | f1), (if $dg == null then null else ($dg | f1) end)] | map(select(. != null)) | max) as $best |
    "| \($g.name) | \($g.scenes) | \($g.objects) | \($g | f1 | f) | \($tg | f1 | f) | " +
    "\(if $dg == null then "skipped" else ($dg | f1 | f) end) | " +
    "\(if ($g | f1) == null or $best == null then "-" else (($g | f1) - $best | signed) end) |"'
  for i in "${!groups[@]}"; do
    echo
    echo "## ${groups[$i]} ($(sed -n "$((i + 1))p" "$out/groups.txt" | awk '{ print "scenes " $2 "-" $3 }'))"
    echo
    echo "| method | F1 | recall | precision | objects found | segments correct |"
    echo "|---|---|---|---|---|---|"
    for m in "${methods[@]}"; do
      case $m in
        ours) name="ccvfh-segment (organized)" ;;
        tutorial) name="PCL tutorial (ransac-euclidean)" ;;
        *) name="Open3D segment_plane + cluster_dbscan" ;;
      esac
      jq -r --arg n "$name" --argjson i "$i" "$jq_defs"'
        .groups[$i] | "| \($n) | \(f1 | f) | \(.recall | f) | \(.precision | f) | \(.objects_found) of \(.objects) | \(.correct_segments) of \(.segments) |"' \
        "$out/$m.metrics.json"
    done
  done
} > "$out/study.md.tmp"
mv "$out/study.md.tmp" "$out/study.md"
sed -n '/^| group/,/^$/p' "$out/study.md"
log "wrote $out/study.md"

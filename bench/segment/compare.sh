#!/usr/bin/env bash
# Segmentation against the two pipelines a user would otherwise write, on the same real frames in
# one run, one core: the PCL tutorial pipeline (bench_segment, in-process) and Open3D's
# segment_plane + cluster_dbscan (open3d_pipeline.py, Debian's python3-open3d), each timed without
# file decoding, then the object F1 of each on the mOSD learn scenes (scripts/score-mosd.sh rules).
#   bench/segment/compare.sh [BUILD_DIR] [FRAMES]     FRAMES: how many of the 48 (default all)
# Skips the Open3D rows, saying so, when /usr/bin/python3 cannot import open3d.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
frames=${2:-48}
real=${CCVFH_REAL_DIR:-$root/../shared/data/real}
[[ -x $build/bench/segment/bench_segment ]] || { echo "compare: $build/bench/segment/bench_segment is not built" >&2; exit 2; }
[[ -d $real/mosd-learn ]] || { echo "compare: $real/mosd-learn is missing (the real data of ../shared/data/real)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

# The frames bench_segment uses, in its order: 45 mOSD learn scenes, then three PCL frames.
list=()
for i in $(seq 0 44); do list+=("$real/mosd-learn/learn$i.pcd"); done
list+=("$real/pcl/milk_cartoon_all_small_clorox.pcd" "$real/pcl/frame_20121214T142255.814212.pcd"
       "$real/pcl/frame_20121214T142256.068683.pcd")
list=("${list[@]:0:$frames}")

taskset -c 0 "$build/bench/segment/bench_segment" "$real" --frames "$frames" | tee "$work/pcl.txt"
ours=$(sed -n 's/^median per frame: ccvfh-segment default \([0-9.]*\) ms.*/\1/p' "$work/pcl.txt")

have_open3d=0
if /usr/bin/python3 -c 'import open3d' 2>/dev/null; then have_open3d=1; fi
if [[ $have_open3d == 1 ]]; then
  taskset -c 0 /usr/bin/python3 "$root/bench/segment/open3d_pipeline.py" "$work/open3d" "${list[@]}" > "$work/o3d.txt"
  o3d=$(sed -n 's/^median per frame: Open3D segment_plane + cluster_dbscan \([0-9.]*\) ms/\1/p' "$work/o3d.txt")
  echo "median per frame: Open3D segment_plane + cluster_dbscan $o3d ms, ratio $(echo "scale=1; $o3d / $ours" | bc)x (Open3D / ccvfh-segment)"
else
  echo "compare: Open3D rows skipped: /usr/bin/python3 cannot import open3d (apt-get install python3-open3d)"
fi

# Object F1 on the mOSD learn scenes among the frames (IoU >= 0.5, one to one; docs/segment.md).
mosd=$(( frames < 45 ? frames : 45 ))
mkdir -p "$work/mosd"
for ((i = 0; i < mosd; i++)); do ln -s "$real/mosd-learn/learn$i.pcd" "$work/mosd/learn$i.pcd"; done
score() {
  MOSD_DIR=$work/mosd "$root/scripts/score-mosd.sh" "$build/bin" "$@" |
    awk '$1 == "all" { print "F1 " $9 " (recall " $7 ", precision " $8 ")" }'
}
echo "object F1 on $mosd mOSD learn scenes:"
echo "  ccvfh-segment default:            $(score "$work/ours")"
echo "  PCL tutorial (ransac-euclidean):  $(score "$work/paper" -- --method ransac-euclidean)"
if [[ $have_open3d == 1 ]]; then
  echo "  Open3D:                           $(SKIP_SEGMENT=1 score "$work/open3d")"
fi

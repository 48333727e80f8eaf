#!/usr/bin/env bash
# Recognition on real scenes (Washington RGB-D Scenes v1 layout): segment every frame, match the
# segments to the video's labelled boxes, describe the matched objects with CVFH and Color-CVFH,
# train on the training frames' objects and classify the test frames' objects. docs/scenes.md.
#   scripts/scenes-table.sh FRAMES_DIR LABELS_MAT OUT_DIR
# FRAMES_DIR holds <place>_<video>_<N>.png with <place>_<video>_<N>_depth.png beside each.
#   TRAIN_FRAMES=A-B, TEST_FRAMES=C-D   frame ranges (default: first and second half of the frames present;
#                                        for 125 frames 1-62 and 63-125). A TEST_FRAMES range that holds
#                                        no frame present skips the held-out part (the cross-validation stays)
#   CV_BLOCK=10                          blocked cross-validation on the training frames: each run of
#                                        CV_BLOCK consecutive frames is held out in turn (0: none)
#   JOBS, SEED, SEGMENT_METHOD (default organized), SEGMENT_ARGS, DESCRIBE_ARGS, TRAIN_ARGS, CAMERA (JSON)
#   SIZE_WEIGHT=W                        also color-cvfh-size (Color-CVFH + the object's extents), its 3
#                                        extent columns weighed W in training (issue 14's size rows, docs/scenes.md)
# PART runs one part of it, as a cluster job does (scripts/slurm/scenes-table.sh, docs/scale-out.md),
# SHARDS=N slices each, TASK (default $SLURM_ARRAY_TASK_ID) picks the slice:
#   segment    TASK = shard: segments a slice of the frames (sorted by path) and matches them
#   describe   TASK = descriptor x N + shard: a part of the matched objects' features
#   finish     merges the parts (naming any missing shard), then trains, scores, compares
# Without PART, everything runs here, unsharded.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
PIPELINE_NAME=scenes-table
source "$root/scripts/lib/pipeline.sh"
[[ $# -eq 3 ]] || die "usage: scripts/scenes-table.sh FRAMES_DIR LABELS_MAT OUT_DIR"
frames_dir=$1 mat=$2 out=$3
jobs=${JOBS:-$(nproc)} method=${SEGMENT_METHOD:-organized} seed=${SEED:-1} cv_block=${CV_BLOCK:-10}
require_tools ccvfh-segment ccvfh-describe ccvfh-train ccvfh-eval ccvfh-dataset
[[ -d "$frames_dir" ]] || die "$frames_dir is not a folder of frames"
[[ -f "$mat" ]] || die "$mat does not exist (the video's label file, <place>_<video>.mat)"
camera_args=()
[[ -n "${CAMERA:-}" ]] && camera_args=(--camera "$CAMERA")
mkdir -p "$out/segments"

# "<frame number> <colour image>" for every colour image with a frame number, by frame number.
find "$frames_dir" -maxdepth 1 -name '*.png' ! -name '*_depth.png' | sed -n 's#^\(.*_\([0-9][0-9]*\)\.png\)$#\2 \1#p' \
  | sort -n > "$out/frames.txt.$$"
mv "$out/frames.txt.$$" "$out/frames.txt"  # a temporary of its own: cluster jobs write it at once
[[ -s "$out/frames.txt" ]] || die "$frames_dir: no <place>_<video>_<N>.png frames"
nframes=$(wc -l < "$out/frames.txt")
first=$(head -1 "$out/frames.txt" | cut -d' ' -f1) last=$(tail -1 "$out/frames.txt" | cut -d' ' -f1)
half=$(sed -n "$(( nframes > 1 ? nframes / 2 : 1 ))p" "$out/frames.txt" | cut -d' ' -f1)
train_range=${TRAIN_FRAMES:-$first-$half} test_range=${TEST_FRAMES:-$((half + 1))-$last}
range_ok() { [[ $1 =~ ^[0-9]+-[0-9]+$ ]] && (( ${1%-*} <= ${1#*-} )); }
range_ok "$train_range" || die "TRAIN_FRAMES=$train_range is not A-B"
range_ok "$test_range" || die "TEST_FRAMES=$test_range is not C-D"
# frames_in A B: the frame numbers present in [A, B]
frames_in() { awk -v a="$1" -v b="$2" '$1 >= a && $1 <= b { print $1 }' "$out/frames.txt"; }
mapfile -t train_frames < <(frames_in "${train_range%-*}" "${train_range#*-}")
mapfile -t test_frames < <(frames_in "${test_range%-*}" "${test_range#*-}")
(( ${#train_frames[@]} > 0 )) || die "TRAIN_FRAMES=$train_range holds no frame of $frames_dir"
if (( ${#test_frames[@]} == 0 )); then
  [[ -n "${TEST_FRAMES:-}" ]] || die "$frames_dir: too few frames for a training and a test half"
  log "TEST_FRAMES=$test_range holds no frame of $frames_dir: the held-out evaluation is skipped"
fi
log "$nframes frames; training frames $train_range (${#train_frames[@]}), test frames $test_range (${#test_frames[@]})"

# One ccvfh-segment call for every frame (segments/<frame file stem>/ each), then each frame's
# segments matched to its boxes, $jobs at a time. segment_frames I N: slice I of N of the frames
# sorted by path (as ccvfh-segment --shard slices them); its step output is a stamp of its own.
mapfile -t pngs < <(cut -d' ' -f2- "$out/frames.txt")
seg_out="$out/segments/all"  # a single scene is written into the folder itself: give it its name
(( nframes > 1 )) || seg_out="$out/segments/all/$(basename "${pngs[0]}" .png)"
segment_frames() {
  local mine=$out/frames.txt
  if [[ $# -eq 2 ]]; then
    step "segment frames $1/$2" "$out/segments/shard-$1-of-$2" stamped "$out/segments/shard-$1-of-$2" \
      ccvfh-segment -q "${pngs[@]}" --shard "$1/$2" --jobs "$jobs" --method "$method" --seed "$seed" "${camera_args[@]}" \
      ${SEGMENT_ARGS:-} --output "$seg_out"
    mine=$out/segments/shard-$1-of-$2.frames
    LC_ALL=C sort -k2 "$out/frames.txt" | shard_slice "$1" "$2" > "$mine"
  else
    step "segment $nframes frames" "$seg_out" ccvfh-segment -q "${pngs[@]}" --jobs "$jobs" --method "$method" \
      --seed "$seed" "${camera_args[@]}" ${SEGMENT_ARGS:-} --output "$seg_out"
  fi
  export -f match_frame step log die
  export out mat PIPELINE_NAME FORCE PATH
  # One line per frame, "N path": the path may hold spaces, so it is the rest of the line.
  while read -r n png; do printf '%s\0%s\0' "$n" "$png"; done < "$mine" \
    | xargs -0 -r -n2 -P "$jobs" bash -c 'match_frame "$1" "$2"' _
}
match_frame() {
  local n=$1 png=$2 dir
  dir="$out/segments/all/$(basename "$png" .png)"
  step "match frame $n" "$out/segments/$n.truth.csv" ccvfh-dataset -q label-boxes "$dir" --boxes "$mat" \
    --frame "$n" --output "$out/segments/$n.truth.csv"
}

declare -A stem_of
while read -r n png; do stem_of[$n]=$(basename "$png" .png); done < "$out/frames.txt"
seg_dirs() { local n; for n in "$@"; do printf '%s\n' "$out/segments/all/${stem_of[$n]}"; done; }
truth_of() { local n; for n in "$@"; do printf '%s\n' "$out/segments/$n.truth.csv"; done; }
mapfile -t all_dirs < <(cut -d' ' -f1 "$out/frames.txt" | while read -r n; do seg_dirs "$n"; done)

# describe D: every segment's features, matched or not (in a sharded part, slice $SHARD of them):
# the matched ones train and test the classes, all of them the end-to-end rows.
describe() {
  mkdir -p "$out/$1"
  describe_step "describe $1" "$out/$1/segments.csv" "$1" -q "${all_dirs[@]}" "${camera_args[@]}" ${DESCRIBE_ARGS:-}
}

finish() {
  held_out=$(( ${#test_frames[@]} > 0 ))
  mapfile -t test_dirs < <(seg_dirs "${test_frames[@]}")
  mapfile -t train_dirs < <(seg_dirs "${train_frames[@]}")
  if (( held_out )); then
    step "detection, test frames" "$out/detection.json" ccvfh-eval -q detection --boxes "$mat" "${test_dirs[@]}" \
      --output "$out/detection.json"
  fi
  step "detection, training frames" "$out/detection-train.json" ccvfh-eval -q detection --boxes "$mat" "${train_dirs[@]}" \
    --output "$out/detection-train.json"

  # labelled SET FEATURES FRAME...: the rows of FEATURES whose segment matched a box in one of the
  # frames. every_segment: all of the frames' rows, the unmatched ones labelled unknown (the
  # examples of a background class, and the rows an end-to-end run classifies).
  labelled() {
    local set=$1 features=$2 truth; shift 2
    mapfile -t truth < <(truth_of "$@")
    step "label $set" "$set" ccvfh-dataset -q relabel "$features" --truth "${truth[@]}" \
      ${unmatched:+--unmatched-label "$unmatched"} --output "$set"
  }
  every_segment() { unmatched=unknown labelled "$@"; }
  # The end-to-end rows (docs/scenes.md, "Every segment"): (a) a known room, a model that also
  # learnt the training frames' unmatched segments as the class unknown; (b) a room never seen,
  # the objects' own model, whose novelty score rejects. Each with the model's default threshold;
  # the curve in metrics.json scores the others (for (a): the novelty score on top of the
  # background class). end_to_end_models DIR FRAME...: DIR/model-background.yml beside DIR/model.yml.
  end_to_end_models() {
    local dir=$1; shift
    every_segment "$dir/train-background.csv" "$out/$d/segments.csv" "$@"
    step "train $d background ${dir#"$out/"}" "$dir/model-background.yml" ccvfh-train -q "$dir/train-background.csv" \
      --seed "$seed" --jobs "$jobs" $(train_options "$d") --expect-descriptor "$d" --output "$dir/model-background.yml"
  }
  # end_to_end_classify DIR FRAME...: every segment of the frames classified by DIR's two models,
  # into DIR/end-to-end{,-open}/classify.
  end_to_end_classify() {
    local dir=$1; shift
    every_segment "$dir/every-segment.csv" "$out/$d/segments.csv" "$@"
    step "classify $d every segment ${dir#"$out/"}" "$dir/end-to-end/classify" ccvfh-eval -q classify \
      --model "$dir/model-background.yml" "$dir/every-segment.csv" --output "$dir/end-to-end/classify"
    step "classify $d every segment, open ${dir#"$out/"}" "$dir/end-to-end-open/classify" ccvfh-eval -q classify \
      --model "$dir/model.yml" "$dir/every-segment.csv" --output "$dir/end-to-end-open/classify"
  }
  # end_to_end_score DIR PREDICTION_DIR... -- FRAME...: the rows' predictions pooled and scored.
  end_to_end_score() {
    local dir=$1 row preds=() frames=(); shift
    while [[ $1 != -- ]]; do preds+=("$1"); shift; done; shift
    mapfile -t frames < <(seg_dirs "$@")
    for row in end-to-end end-to-end-open; do
      step "score $d ${row} ${dir#"$out/"}" "$dir/$row/metrics.json" ccvfh-eval -q end-to-end "${frames[@]}" \
        --boxes "$mat" --predictions "${preds[@]/%//$row/classify/predictions.csv}" --thresholds "$end_to_end_thresholds" \
        --output "$dir/$row"
    done
  }

  for d in "${descriptors[@]}"; do
    describe "$d"
    labelled "$out/$d/train.csv" "$out/$d/segments.csv" "${train_frames[@]}"
    step "train $d" "$out/$d/model.yml" ccvfh-train -q "$out/$d/train.csv" --seed "$seed" --jobs "$jobs" $(train_options "$d") \
      --expect-descriptor "$d" --output "$out/$d/model.yml"
    end_to_end_models "$out/$d" "${train_frames[@]}"
    if (( held_out )); then
      labelled "$out/$d/test.csv" "$out/$d/segments.csv" "${test_frames[@]}"
      # The classes of the matched objects: a closed set, as Tables I and II score them.
      step "evaluate $d" "$out/$d/eval" ccvfh-eval -q classify --model "$out/$d/model.yml" --reject-below 0 \
        "$out/$d/test.csv" --output "$out/$d/eval"
      end_to_end_classify "$out/$d" "${test_frames[@]}"
      end_to_end_score "$out/$d" "$out/$d" -- "${test_frames[@]}"
    fi

    # Blocked cross-validation on the training frames: consecutive frames see the table from almost
    # the same place, so a random split would test on near-copies of training views.
    (( cv_block > 0 )) || continue
    folds=() fold_dirs=()
    for (( b = 0; b * cv_block < ${#train_frames[@]}; b++ )); do
      held=("${train_frames[@]:b * cv_block:cv_block}")
      rest=("${train_frames[@]:0:b * cv_block}" "${train_frames[@]:(b + 1) * cv_block}")
      f="$out/$d/cv/fold$b"
      mkdir -p "$f"
      labelled "$f/train.csv" "$out/$d/segments.csv" "${rest[@]}"
      labelled "$f/test.csv" "$out/$d/segments.csv" "${held[@]}"
      step "train $d fold $b" "$f/model.yml" ccvfh-train -q "$f/train.csv" --seed "$seed" --jobs "$jobs" $(train_options "$d") \
        --expect-descriptor "$d" --output "$f/model.yml"
      step "evaluate $d fold $b" "$f/eval" ccvfh-eval -q classify --model "$f/model.yml" --reject-below 0 "$f/test.csv" \
        --output "$f/eval"
      folds+=("$f/eval/predictions.csv") fold_dirs+=("$f")
      end_to_end_models "$f" "${rest[@]}"
      end_to_end_classify "$f" "${held[@]}"
    done
    step "score $d cross-validation" "$out/$d/cv/eval" ccvfh-eval -q score "${folds[@]}" --descriptor "$d" \
      --output "$out/$d/cv/eval"
    end_to_end_score "$out/$d/cv" "${fold_dirs[@]}" -- "${train_frames[@]}"
  done

  if (( held_out )); then
    step "compare" "$out/comparison" ccvfh-eval -q compare "$out/cvfh/eval/metrics.json" "$out/color-cvfh/eval/metrics.json" \
      --names CVFH,Color-CVFH --output "$out/comparison"
  fi
  if (( cv_block > 0 )); then
    step "compare cross-validation" "$out/comparison-cv" ccvfh-eval -q compare "$out/cvfh/cv/eval/metrics.json" \
      "$out/color-cvfh/cv/eval/metrics.json" --names CVFH,Color-CVFH --output "$out/comparison-cv"
  fi
  # One frame with each object's predicted class on it: the middle test frame, classified by the
  # model; without test frames, the middle training frame, classified by the fold that held it out.
  # overlay-frameN.png: the matched objects only ("?" on the rest); overlay-frameN-<row>.png:
  # every segment of an end-to-end row, the unknown ones in grey.
  classified_by=
  if (( held_out )); then
    shown=${test_frames[$(( ${#test_frames[@]} / 2 ))]} classified_by="$out/color-cvfh"
  elif (( cv_block > 0 )); then
    i=$(( ${#train_frames[@]} / 2 ))
    shown=${train_frames[$i]} classified_by="$out/color-cvfh/cv/fold$(( i / cv_block ))"
  fi
  if [[ -n "${shown:-}" ]]; then
    step "overlay frame $shown" "$out/overlay-frame$shown.png" ccvfh-eval -q overlay "$out/segments/all/${stem_of[$shown]}" \
      --predictions "$classified_by/eval/predictions.csv" --output "$out/overlay-frame$shown.png"
    for row in end-to-end end-to-end-open; do
      step "overlay frame $shown $row" "$out/overlay-frame$shown-$row.png" ccvfh-eval -q overlay \
        "$out/segments/all/${stem_of[$shown]}" --predictions "$classified_by/$row/classify/predictions.csv" \
        --output "$out/overlay-frame$shown-$row.png"
    done
  fi
  log "real scenes: $out/comparison/comparison.md (held-out), $out/comparison-cv/comparison.md (cross-validation), $out/detection.json"
}

descriptors=(cvfh color-cvfh)
[[ -z ${SIZE_WEIGHT:-} ]] || descriptors+=(color-cvfh-size)
case ${PART:-all} in
  all) segment_frames; finish ;;
  segment) task_shard 1; segment_frames "$task_index" "$SHARDS" ;;
  describe) task_shard "${#descriptors[@]}"; SHARD=$task_index describe "${descriptors[$task_group]}" ;;
  finish) require_stamps "segment frames" "$out/segments"; MERGE=1 finish ;;
  *) die "PART=$PART: expected segment, describe or finish" ;;
esac

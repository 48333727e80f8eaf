#pragma once
// Object-level scoring of a segmentation against per-point ground truth (the mOSD convention:
// truth label 0 = invalid point, 1..9 = table, 10*k + j (k >= 2) = part j of object k).
//
// Matching rule (docs/segment.md):
//  - only valid points count: truth label != 0 (the mOSD files mark NaN points with 0);
//  - a truth object is every valid point with label >= 20, merged by label / 10;
//  - a segment is every valid point with the same non-zero label in labels.pcd;
//  - IoU(object, segment) = |both| / |either|, over valid points;
//  - an object is found when its best IoU over segments is >= 0.5; a segment is correct when its
//    best IoU over objects is >= 0.5 (at 0.5 both matchings are necessarily one-to-one);
//  - recall = found / objects, precision = correct / segments, F1 = 2PR / (P + R);
//    overall figures pool the counts of all scenes (micro average); undefined ratios are null.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/cloud_io.hpp"

namespace ccvfh::evaluate {

struct SegmentMatch {
  std::uint32_t segment = 0;
  std::optional<std::uint32_t> truth_object;  // label / 10 of the best-overlapping object
  double iou = 0;
};

struct SegmentationScore {
  std::size_t objects = 0, segments = 0, objects_found = 0, correct_segments = 0;
  double sum_best_iou = 0;  // over objects
  std::vector<SegmentMatch> matches;  // one per segment, by segment label
  std::vector<std::pair<std::uint32_t, double>> object_best_iou;  // (object, best IoU)
};

// Throws io::InputError when the two images differ in size (names both files).
SegmentationScore scoreSegmentation(const io::LabelImage& truth, const io::LabelImage& labels,
                                    const std::string& truth_name = "truth",
                                    const std::string& labels_name = "labels");

struct ScoredScene {
  std::string truth, labels;  // file names as given
  SegmentationScore score;
};

// A named set of scenes, by scene number: the trailing digits of a truth file's name
// (learn17.pcd is scene 17). Ranges are inclusive.
struct SceneGroup {
  std::string name;
  std::vector<std::pair<int, int>> ranges;
};

// The scene number of a file name, when its stem ends in digits.
std::optional<int> sceneNumber(const std::string& path);

// "mosd-learn" and "mosd-test" are the mOSD groups (boxes, stacked, occluded, cylinders; the test
// set adds mixed and complex). Anything else is a file: one range per line, "NAME FIRST LAST",
// a name given again adds a range, '#' starts a comment. Throws io::InputError for a file that
// cannot be read or a line that is not a range.
std::vector<SceneGroup> sceneGroups(const std::string& preset_or_file);

// {"scenes": [...], "overall": {...}, "rule": "..."}; every ratio is a number or null. With `groups`,
// also "groups": one summary per group, as "overall" but over the scenes whose number is in its
// ranges (in the order given; a scene may be in several groups or in none).
nlohmann::json segmentationMetricsJson(const std::vector<ScoredScene>& scenes,
                                       const std::vector<SceneGroup>& groups = {});

}  // namespace ccvfh::evaluate

#pragma once
// Gives each segmented object the ground-truth class of the object it overlaps (Table II: the
// paper classifies the objects found in 150 scenes and scores the classes). Matching is the one of
// segmentation_metrics.hpp (IoU over valid points, >= 0.5), so a segment that counts as a correct
// segment there is exactly a segment that gets a class here.
#include <filesystem>
#include <string>
#include <vector>

#include "io/feature_table.hpp"

namespace ccvfh::evaluate {

struct SegmentTruth {
  std::string id;           // "<segments.json input.path>#<segment id>", as ccvfh-describe writes it
  std::string label;        // class of the matched truth object; empty when IoU < 0.5
  std::string instance;     // physical object (bottle1 ...), empty when unmatched
  int truth_object = 0;     // k of the truth object (label / 10), 0 when unmatched
  double iou = 0;
};

// `segments_dir` holds segments.json and labels.pcd (ccvfh-segment); `truth` is the scene's label
// PCD; `scene_json` lists the truth objects with "k", "class", "instance" (ccvfh-synth's scene_NNN.json).
// `visible_classes`, when given, receives the class of every truth object with points in the
// label PCD, found or not (what an end-to-end score counts as labelled).
std::vector<SegmentTruth> matchSegmentsToTruth(const std::filesystem::path& segments_dir,
                                               const std::filesystem::path& truth,
                                               const std::filesystem::path& scene_json,
                                               std::vector<std::string>* visible_classes = nullptr);

// CSV with header id,label,instance,truth_object,iou (written atomically) and its reader.
void writeSegmentTruth(const std::filesystem::path& csv, const std::vector<SegmentTruth>& rows);
std::vector<SegmentTruth> readSegmentTruth(const std::filesystem::path& csv);

// Sets each feature row's label from `truth` by id; rows without a matched truth object are dropped,
// or, with `unmatched_label`, those of the truth's segments kept with it (io::kUnknownLabel: the
// examples of a background class); rows of no segment in `truth` are always dropped.
// Returns the number of rows dropped.
std::size_t relabelFeatures(io::FeatureTable& table, const std::vector<SegmentTruth>& truth,
                            const std::string& unmatched_label = "");

}  // namespace ccvfh::evaluate

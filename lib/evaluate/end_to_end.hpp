#pragma once
// The whole chain scored as a user runs it: every segment a scene gave is classified, none is
// chosen by the truth. A segment is a true positive when it matched (IoU >= 0.5, one segment per
// object) a labelled object of the class it was given; every other segment given a class is a
// false positive; a labelled object without such a segment is a false negative; a segment called
// "unknown" is neither. Precision, recall and F1 per class and pooled over classes (micro).
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluate/box_truth.hpp"
#include "evaluate/classification_metrics.hpp"
#include "evaluate/segment_truth.hpp"

namespace ccvfh::evaluate {

// Every segment of the scored scenes with its match, and every labelled object by class, found
// by the segmentation or not.
struct EndToEndTruth {
  std::vector<SegmentTruth> segments;           // label empty: matched no labelled object
  std::map<std::string, std::size_t> labelled;  // class -> labelled objects
};

// From segmentations matched to labelled boxes (Washington RGB-D Scenes): every box is an object.
EndToEndTruth endToEndTruth(const std::vector<FrameBoxMatch>& frames);
// From segmentations of scenes with label PCDs (ccvfh-synth's layout): the segments.json input
// path's stem names `<scenes_dir>/<stem>_labels.pcd` and `<stem>.json`; every truth object with
// points in the label PCD is an object, except distractors (class io::kUnknownLabel).
EndToEndTruth endToEndTruth(const std::vector<std::filesystem::path>& segments_dirs,
                            const std::filesystem::path& scenes_dir);

struct EndToEndScores {
  std::string name;  // class, or "overall"
  std::size_t labelled = 0, tp = 0, fp = 0, fn = 0;
  double precision = 0, recall = 0, f1 = 0;
  std::vector<std::string> undefined;  // ratios that were 0/0 (reported as 0)
};

struct EndToEndMetrics {
  std::vector<EndToEndScores> per_class;  // labelled or predicted classes, sorted by name
  EndToEndScores overall;                 // micro: the counts of every class pooled
  std::size_t segments = 0;               // every segment of the truth
  std::size_t unknown = 0;                // called unknown (matched or not)
  std::size_t unknown_matched = 0;        // of those, segments of a labelled object
  std::size_t unpredicted = 0;            // segments without a prediction: neither TP nor FP
  std::size_t background_fp = 0;          // segments of no labelled object given a class
  std::size_t confused_fp = 0;            // segments of a labelled object given another class
  // Segments matched to a labelled object of no class (label io::kUnknownLabel: ccvfh-synth's
  // distractors), and how many of them were called unknown. They count as background.
  std::size_t distractor_segments = 0, distractor_rejected = 0;
};

// `predicted` maps a segment id to its class (or io::kUnknownLabel). Class names are compared by
// classKey (cereal_box = "Cereal box"). Throws io::InputError naming `predictions_name` when a
// prediction's id is no segment of the truth: the two belong to different runs.
EndToEndMetrics scoreEndToEnd(const EndToEndTruth& truth, const std::map<std::string, std::string>& predicted,
                              const std::string& predictions_name);

nlohmann::json toJson(const EndToEndMetrics& m);

// table.md: one row per class and the overall row (precision, recall, F1 as the paper prints
// them; TP, FP, FN), then a line counting the segments.
std::string endToEndTable(const EndToEndMetrics& m);

// One prediction of a segment, as predictions.csv holds it.
struct SegmentPrediction {
  std::string predicted;
  std::optional<double> score;
};
// predictions.csv of the end-to-end run, header id,predicted,score: every segment of `truth` that
// has a prediction, in the truth's order.
std::string endToEndPredictionsCsv(const EndToEndTruth& truth, const std::map<std::string, SegmentPrediction>& p);

}  // namespace ccvfh::evaluate

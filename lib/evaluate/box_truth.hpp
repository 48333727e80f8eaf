#pragma once
// Scoring segments against labelled 2D boxes (Washington RGB-D Scenes): a segment's pixel box
// (segments.json "pixel_box") matches a labelled box at IoU >= 0.5, one to one, greedily by IoU.
// A segment that matches no box is an unlabelled thing (a stapler, a spray can): it is counted,
// and kept out of the class metrics.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluate/segment_truth.hpp"
#include "io/scene_box_labels.hpp"

namespace ccvfh::evaluate {

// Inclusive pixel rectangle.
struct PixelRect {
  int left = 0, top = 0, right = -1, bottom = -1;
  long long area() const { return right < left || bottom < top ? 0 : (1LL + right - left) * (1LL + bottom - top); }
};
double rectIou(const PixelRect& a, const PixelRect& b);

struct BoxMatch {
  std::size_t segment = 0, box = 0;
  double iou = 0;
};
// Every (segment, box) pair at IoU >= min_iou, highest IoU first (ties: lower segment, then lower
// box index), taken while neither side is used. Returned in segment order.
std::vector<BoxMatch> matchRectsGreedy(const std::vector<PixelRect>& segments, const std::vector<PixelRect>& boxes,
                                       double min_iou = 0.5);

// The frame number of a Washington Scenes image: the last "_N" of its stem (table_1_60.png -> 60).
// Throws InputError when the name has none.
int washingtonFrameNumber(const std::filesystem::path& image);

// One segmentation against its frame's boxes.
struct FrameBoxMatch {
  std::string scene;                       // segments.json input.path
  int frame = 0;                           // 1-based
  std::vector<SegmentTruth> segments;      // every segment; label empty when it matched no box
  std::vector<io::LabelledBox> boxes;      // the frame's labelled boxes
  std::vector<bool> box_found;             // per box
  std::vector<double> box_best_iou;        // per box: the highest IoU of any segment, matched or not
};
// `frame` 0: washingtonFrameNumber of the scene. Throws InputError when the frame is beyond the
// label file or the segmentation has no pixel boxes (an unorganised scene).
FrameBoxMatch matchSegmentsToBoxes(const std::filesystem::path& segments_dir, const io::SceneBoxLabels& labels,
                                   int frame = 0, double min_iou = 0.5);

// detection.json: per category and "overall": labelled boxes, found, recall (found / labelled);
// unmatched segments in total and per frame; per frame every box, found or not, with the best IoU
// any segment reached (a box missed at IoU 0.45 is a cut, one at 0.1 a merge or a miss).
nlohmann::json detectionSummary(const std::vector<FrameBoxMatch>& frames, double min_iou);

}  // namespace ccvfh::evaluate

// label-boxes: the Washington RGB-D Scenes counterpart of label-segments (labelled 2D boxes
// instead of per-point labels); its CSV feeds `relabel` unchanged.
#include <memory>

#include <spdlog/spdlog.h>

#include "dataset_commands.hpp"
#include "evaluate/box_truth.hpp"
#include "io/scene_box_labels.hpp"

namespace ccvfh::tools {

DatasetCommand addLabelBoxesCommand(CLI::App& parent) {
  struct Args { std::string segments, boxes, output; int frame = 0; double min_iou = 0.5; };
  auto a = std::make_shared<Args>();
  DatasetCommand c;
  c.app = parent.add_subcommand("label-boxes",
                                "Match a segmentation to a frame's labelled boxes (Washington RGB-D Scenes .mat) and "
                                "give each matched segment its category");
  c.app->add_option("SEGMENTS_DIR", a->segments, "ccvfh-segment output folder of one frame")->required();
  c.app->add_option("--boxes", a->boxes, "the video's label file (<place>_<video>.mat)")->required();
  c.app->add_option("--frame", a->frame, "1-based frame number (default: the last _N of the scene's file name)");
  c.app->add_option("--min-iou", a->min_iou, "pixel-box IoU a match needs")->capture_default_str();
  c.app->add_option("--output", a->output, "CSV: id,label,instance,truth_object,iou")->required();
  c.run = [a] {
    const auto labels = io::readSceneBoxLabels(a->boxes);
    const auto m = evaluate::matchSegmentsToBoxes(a->segments, labels, a->frame, a->min_iou);
    std::size_t matched = 0;
    for (const auto& s : m.segments) matched += !s.label.empty();
    evaluate::writeSegmentTruth(a->output, m.segments);
    spdlog::info("{}: frame {}: {} of {} segments matched one of {} labelled boxes (IoU >= {})", a->segments, m.frame,
                 matched, m.segments.size(), m.boxes.size(), a->min_iou);
    return 0;
  };
  return c;
}

}  // namespace ccvfh::tools
